"""Reading the files of the ROS interfaces (joint paths, joint_limits.yaml) through
``timejerk.io.files.read_text``: regular UTF-8 files of bounded size, errors as ValueError."""

from __future__ import annotations

import os

from timejerk.io.files import read_text

MAX_BYTES = 256 * 1024 * 1024  # [B] a CSV of ~2e6 waypoints of 7 joints


def read_file(path: str | os.PathLike[str], what: str, max_bytes: int = MAX_BYTES) -> str:
    """The file's text; an OSError becomes a ValueError naming `what` and the file."""
    try:
        return read_text(path, what=what, max_bytes=max_bytes)
    except OSError as error:
        raise ValueError(f"{what}: cannot read {os.fspath(path)!r}: "
                         f"{error.strerror or error}") from None
