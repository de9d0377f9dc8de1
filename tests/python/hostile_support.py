"""What the hostile-input tests share: the README's UR10 seam as a CSV or YAML joint path
(and as a ROS 2 bag), the CLI run that must end in one line on stderr, and the check that
nothing was written."""

import pathlib

import numpy as np
from rosbags.rosbag2 import Writer
from rosbags.typesys import Stores, get_typestore

import timejerk as tj
from timejerk.cli import main
from timejerk.io import ros

STORE = get_typestore(Stores.ROS2_HUMBLE)
UR10 = tj.Robot.ur10()
NAMES = list(UR10.joint_names)
Q = tj.Task.paper().waypoints[::10].copy()  # 11 waypoints of the README's UR10 seam
UR10_URDF = pathlib.Path(__file__).resolve().parents[2] / "third_party" / "ur10" / "ur10.urdf"


def write_csv(path, q=Q, header=True):
    path.write_text((",".join(NAMES) + "\n" if header else "") + "\n".join(
        ",".join(map(repr, row)) for row in np.asarray(q).tolist()) + "\n")
    return path


def yaml_text(points, names=NAMES):
    return "joint_names: [" + ", ".join(names) + "]\npoints:\n" + "".join(
        f"  - positions: [{', '.join(map(repr, p))}]\n    time_from_start: {{sec: {k}, "
        "nanosec: 0}\n" for k, p in enumerate(np.asarray(points).tolist()))


def cli_error(capsys, *argv):
    """(exit code, stderr) of `timejerk ...`; asserts one line and no traceback."""
    code = main([str(a) for a in argv])
    err = capsys.readouterr().err
    assert code in (1, 2), err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in err, err
    return code, lines[0]


def retime_error(capsys, path, out, *extra):
    return cli_error(capsys, "retime", path, "--robot", "ur10", "--method", "uniform", "--quiet",
                "--out", out, *extra)


def nothing_written(out):
    assert not out.exists() or not any(out.iterdir())



def never(*args, **kwargs):
    raise AssertionError("work that the bound should have refused ran")


def write_bag(path, topic, msgtype, payloads, storage="mcap"):
    from rosbags.rosbag2 import StoragePlugin

    plugin = StoragePlugin.MCAP if storage == "mcap" else StoragePlugin.SQLITE3
    with Writer(path, version=9, storage_plugin=plugin) as writer:
        conn = writer.add_connection(topic, msgtype, typestore=STORE)
        for k, data in enumerate(payloads):
            writer.write(conn, k * 10**8, data)
    return path


def joint_state_cdr(q, names=NAMES, stamp=0):
    types = STORE.types
    msg = types[ros.JOINT_STATE](
        header=types["std_msgs/msg/Header"](stamp=types["builtin_interfaces/msg/Time"](
            sec=stamp, nanosec=0), frame_id=""),
        name=list(names), position=np.asarray(q, dtype=float), velocity=np.zeros(0),
        effort=np.zeros(0))
    return STORE.serialize_cdr(msg, ros.JOINT_STATE)
