"""Fuzzing the joint-path readers (hypothesis: derandomized, no example database, bounded example
counts, as tests/python/test_fuzz.py does for task files): mutations of a valid CSV, JointTrajectory
YAML, joint_limits.yaml and of rosbag2 bags written with rosbags (their CDR payloads and their
storage files) are a ValueError or a valid result, never another exception, and every message is
one bounded line. The counts are listed in the README's "Guarantees"."""

import atexit
import pathlib
import shutil
import tempfile

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from rosbags.rosbag2 import StoragePlugin, Writer
from rosbags.typesys import Stores, get_typestore

import timejerk as tj
from fuzz_support import mutated_text
from timejerk.io import ros
from timejerk.io.joint_limits import JointLimits, read_joint_limits
from timejerk.io.joint_path import JointPath, read_joint_path

STORE = get_typestore(Stores.ROS2_HUMBLE)
NAMES = list(tj.Robot.ur10().joint_names)
Q = np.round(tj.Task.paper().waypoints[::20], 6)  # 6 waypoints: a small, valid path
TEXT_CASES = 200   # each of CSV, JointTrajectory YAML, joint_limits.yaml
BAG_CASES = 100    # each of CDR payloads and storage files
FUZZ = settings(max_examples=TEXT_CASES, deadline=None, database=None, derandomize=True,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                       HealthCheck.function_scoped_fixture])
BAG_FUZZ = settings(FUZZ, max_examples=BAG_CASES)

CSV = ",".join(NAMES) + "\n" + "".join(",".join(map(repr, r)) + "\n" for r in Q.tolist())
YAML = ("header: {stamp: {sec: 0, nanosec: 0}, frame_id: ''}\njoint_names: [" + ", ".join(NAMES)
        + "]\npoints:\n" + "".join(
            f"  - positions: [{', '.join(map(repr, p))}]\n    velocities: []\n"
            f"    time_from_start: {{sec: {k}, nanosec: 500}}\n" for k, p in enumerate(Q.tolist())))
LIMITS = ("default_velocity_scaling_factor: 0.5\ndefault_acceleration_scaling_factor: 0.5\n"
          "joint_limits:\n" + "".join(
              f"  {name}:\n    has_velocity_limits: true\n    max_velocity: 2.0\n"
              "    has_acceleration_limits: true\n    max_acceleration: 3.5\n"
              "    has_position_limits: true\n    min_position: -6.28\n    max_position: 6.28\n"
              for name in NAMES))
ODD_NUMBERS = ["0", "-0.0", "1e308", "-1e308", "1e-320", "nan", ".nan", "inf", ".inf", "-.inf",
               "9" * 400, "2147483648", "9223372036854775808", "-1", "true", "null", "'1'",
               "0x10", "1_000", "[]", "{}", "[1, 2]", "*a", "&a 1", "1.3x", "1e400", "~"]
ODD_TEXT = ["[", "]", "{", "}", ",", ":", "- ", "&a ", "*a", "*b", "!!python/object:os.system ",
            "!!binary ", "? ", "---\n", "...\n", "'", "\"", "#", "\n", "\t", "\x00", "\ufeff",
            "é", "\udcff", "[" * 200, "{a: " * 100, "a: &b [1, 2]\n", "<<: *b\n", "t,", "x" * 300]


def mutated(text):
    """Mutations of `text` (fuzz_support.mutated_text) with this file's odd numbers and text."""
    return mutated_text(text, ODD_NUMBERS, ODD_TEXT)


def _assert_value_error_or(call, kind):
    """call() returns a `kind`, or raises a ValueError of one bounded line."""
    try:
        got = call()
    except ValueError as error:
        message = str(error)
        assert message and len(message) < 1200, message[:2000]
        return None
    assert isinstance(got, kind)
    return got


def _write(folder: pathlib.Path, name: str, text: str) -> pathlib.Path:
    file = folder / name
    file.write_bytes(text.encode("utf-8", "surrogateescape"))
    return file


SCRATCH = pathlib.Path(tempfile.mkdtemp(prefix="timejerk-fuzz-readers-"))
atexit.register(shutil.rmtree, SCRATCH, True)


def test_the_seeds_are_valid():
    assert np.array_equal(read_joint_path(_write(SCRATCH, "seed.csv", CSV)).positions, Q)
    got = read_joint_path(_write(SCRATCH, "seed.yaml", YAML))
    assert got.joint_names == NAMES and np.array_equal(got.positions, Q)
    limits = read_joint_limits(_write(SCRATCH, "seed_limits.yaml", LIMITS), NAMES)
    assert np.array_equal(limits.vmax, [1.0] * 6)


@FUZZ
@given(mutated(CSV))
def test_mutated_csv_is_a_value_error_or_a_joint_path(text):
    path = _write(SCRATCH, "m.csv", text)
    got = _assert_value_error_or(lambda: read_joint_path(path), JointPath)
    if got is not None:
        assert np.all(np.isfinite(got.positions)) and len(got) >= 2


@FUZZ
@given(mutated(YAML))
def test_mutated_joint_trajectory_yaml_is_a_value_error_or_a_joint_path(text):
    path = _write(SCRATCH, "m.yaml", text)
    got = _assert_value_error_or(lambda: read_joint_path(path), JointPath)
    if got is not None:
        assert np.all(np.isfinite(got.positions)) and len(set(got.joint_names)) == got.dof


@FUZZ
@given(mutated(LIMITS))
def test_mutated_joint_limits_yaml_is_a_value_error_or_limits(text):
    path = _write(SCRATCH, "m_limits.yaml", text)
    got = _assert_value_error_or(lambda: read_joint_limits(path, NAMES), JointLimits)
    if got is not None:
        for values in (got.vmax, got.amax, got.jmax):
            assert np.all((values > 0) & ~np.isnan(values))


def _trajectory_cdr():
    msg = ros.joint_trajectory_message(NAMES, type("K", (), {
        "__len__": lambda self: len(Q), "t_ns": np.arange(len(Q)) * 10**9, "q": Q,
        "qd": np.zeros_like(Q), "qdd": np.zeros_like(Q)})())
    return STORE.serialize_cdr(ros._ros_message(STORE, msg), ros.TRAJECTORY)


def _state_cdr(k):
    types = STORE.types
    return STORE.serialize_cdr(types[ros.JOINT_STATE](
        header=types["std_msgs/msg/Header"](stamp=types["builtin_interfaces/msg/Time"](
            sec=k, nanosec=0), frame_id=""),
        name=NAMES, position=Q[k], velocity=np.zeros(0), effort=np.zeros(0)), ros.JOINT_STATE)


PAYLOADS = {ros.TRAJECTORY: [_trajectory_cdr()],
            ros.JOINT_STATE: [_state_cdr(k) for k in range(len(Q))]}


@st.composite
def mutated_bytes(draw, data: bytes):
    data = bytearray(data)
    for _ in range(draw(st.integers(1, 4))):
        kind = draw(st.sampled_from(["flip", "length", "cut", "insert"]))
        a = draw(st.integers(0, max(len(data) - 1, 0)))
        if kind == "flip" and data:
            data[a] ^= 1 << draw(st.integers(0, 7))
        elif kind == "length" and len(data) >= 4:  # a sequence length or string size
            a -= a % 4
            value = draw(st.sampled_from([0, 1, 7, 2**31 - 1, 2**32 - 1, 2**16]))
            data[a:a + 4] = value.to_bytes(4, "little")
        elif kind == "cut":
            del data[a:a + draw(st.integers(1, 64))]
        else:
            data[a:a] = draw(st.binary(max_size=16))
    return bytes(data)


def _bag(folder, msgtype, payloads):
    if folder.exists():
        shutil.rmtree(folder)
    with Writer(folder, version=9, storage_plugin=StoragePlugin.MCAP) as writer:
        conn = writer.add_connection("/t", msgtype, typestore=STORE)
        for k, data in enumerate(payloads):
            writer.write(conn, k * 10**8, data)
    return folder


def test_the_bag_seeds_are_valid():
    for msgtype, payloads in PAYLOADS.items():
        got = read_joint_path(_bag(SCRATCH / "seed_bag", msgtype, payloads))
        assert np.array_equal(got.positions, Q)


@BAG_FUZZ
@given(st.sampled_from(sorted(PAYLOADS)), st.data())
def test_mutated_cdr_in_a_bag_is_a_value_error_or_a_joint_path(msgtype, data):
    payloads = list(PAYLOADS[msgtype])
    k = data.draw(st.integers(0, len(payloads) - 1))
    payloads[k] = data.draw(mutated_bytes(payloads[k]))
    bag = _bag(SCRATCH / "m_bag", msgtype, payloads)
    _assert_value_error_or(lambda: read_joint_path(bag), JointPath)


STORAGE = {}
for _msgtype, _payloads in PAYLOADS.items():
    _folder = _bag(SCRATCH / f"storage_{_msgtype.split('/')[0]}", _msgtype, _payloads)
    STORAGE[_msgtype] = (next(_folder.glob("*.mcap")).name,
                         next(_folder.glob("*.mcap")).read_bytes(),
                         (_folder / "metadata.yaml").read_text())


@BAG_FUZZ
@given(st.sampled_from(sorted(STORAGE)), st.booleans(), st.data())
def test_mutated_bag_files_are_a_value_error_or_a_joint_path(msgtype, metadata, data):
    name, mcap, meta = STORAGE[msgtype]
    folder = SCRATCH / "m_storage"
    if folder.exists():
        shutil.rmtree(folder)
    folder.mkdir()
    if metadata:
        meta = data.draw(mutated(meta))
    else:
        mcap = data.draw(mutated_bytes(mcap))
    (folder / name).write_bytes(mcap)
    (folder / "metadata.yaml").write_bytes(meta.encode("utf-8", "surrogateescape"))
    _assert_value_error_or(lambda: read_joint_path(folder), JointPath)
    (folder / "metadata.yaml").unlink()  # a bare .mcap file too
    _assert_value_error_or(lambda: read_joint_path(folder / name), JointPath)
