"""The JointTrajectory that replaces a running goal with a spliced plan.

``replacement_yaml_text(joined, old_start_ns)`` returns the message for the new part of a
``timejerk.splice`` result and the certificate of what joint_trajectory_controller executes
across the replacement (``timejerk.certify.replacement``): ``header.stamp`` is the absolute
time of the splice, ``old_start_ns + at`` [ns] (old_start_ns: when the running goal's time 0
was, i.e. its own non-zero header.stamp, or the time the controller started it when that was
zero), and the first point, at time_from_start 0, holds the spliced state. It must arrive
before the stamp; the controller then keeps the old goal's points up to it. Nothing is written
when the certificate fails (ControllerLimitError).
"""

from __future__ import annotations

import pathlib
from collections.abc import Sequence
from typing import Any

import yaml

from timejerk.certify import controller as ctl
from timejerk.certify.replacement import ReplacementCertificate, certify_replacement
from timejerk.errors import ControllerLimitError
from timejerk.io.files import atomic_write_set, output_folder
from timejerk.io.ros import joint_trajectory_message
from timejerk.io.values import integer


def replacement_message(joined: Any, old_start_ns: int, joint_names: Sequence[str] | None = None,
                        interpolation: str | ctl.Interpolation = "quintic",
                        old_knots: ctl.Knots | None = None, arrival: float | None = None
                        ) -> tuple[dict[str, Any], ReplacementCertificate]:
    """The message (plain data) and its certificate; see the module. joined: what
    timejerk.splice returned (its results: the running plan, then the new one); old_knots: the
    running goal's knots as it was sent (default: controller_knots of the running plan);
    arrival [s]: when the message arrives, on the running goal's time axis (None: before its
    last knot preceding the splice)."""
    old_start_ns = integer(old_start_ns, "old_start_ns", 0, 2**63 - 1)
    old, new = joined.results[0], joined.results[-1]
    at = float(joined.junctions[0])
    mode = ctl.as_interpolation(interpolation)
    new_knots = ctl.controller_knots(new.trajectory, interpolation=mode).knots
    certificate = certify_replacement(old, at, new, old_knots, new_knots, mode, arrival)
    if not certificate.within_limits:
        raise ControllerLimitError("what the controller executes across the replacement "
                                   "breaks a limit (" + "; ".join(certificate.violations) +
                                   "): not exported")
    names = list(joint_names) if joint_names is not None else list(new.trajectory.task.joint_names)
    msg = joint_trajectory_message(names, new_knots, mode)
    stamp = old_start_ns + certificate.at_ns
    msg["header"]["stamp"] = {"sec": stamp // ctl.NS, "nanosec": stamp % ctl.NS}
    return msg, certificate


def replacement_yaml_text(joined: Any, old_start_ns: int, **options: Any
                          ) -> tuple[str, ReplacementCertificate]:
    """replacement_message as the YAML text ``ros2 topic pub`` takes."""
    msg, certificate = replacement_message(joined, old_start_ns, **options)
    return yaml.safe_dump(msg, default_flow_style=None, sort_keys=False,
                          width=1 << 16), certificate


def export_replacement_yaml(joined: Any, path: str | pathlib.Path, old_start_ns: int,
                            **options: Any) -> ReplacementCertificate:
    """Writes replacement_yaml_text to path all-or-nothing; returns the certificate."""
    text, certificate = replacement_yaml_text(joined, old_start_ns, **options)
    path = pathlib.Path(path)
    output_folder(path.parent, "path")
    with atomic_write_set([path]) as (stream,):
        stream.write(text)
    return certificate
