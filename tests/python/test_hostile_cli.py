"""Every subcommand over a corpus of hostile files and arguments: exit 1 or 2, exactly one line on
stderr, no traceback, nothing written to --out, and the inputs untouched."""

import os
import pathlib

import numpy as np
import pytest
from rosbags.rosbag2 import StoragePlugin, Writer
from rosbags.typesys import Stores, get_typestore

import timejerk as tj
from timejerk.cli import main
from timejerk.io import ros

STORE = get_typestore(Stores.ROS2_HUMBLE)
NAMES = list(tj.Robot.ur10().joint_names)
Q = tj.Task.paper().waypoints[::10].copy()
TASKS = pathlib.Path(__file__).resolve().parents[2] / "examples" / "tasks"
PAPER = (TASKS / "paper_ur10.toml").read_text(encoding="utf-8")

BOMB = "{" + ", ".join(["a0: &a0 [1, 2, 3, 4, 5, 6, 7, 8, 9]"] + [
    f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 9) + "]" for i in range(1, 9)]) + "}"


def _good_csv():
    return ",".join(NAMES) + "\n" + "\n".join(",".join(map(repr, r)) for r in Q.tolist()) + "\n"


def _good_yaml(points=Q):
    return "joint_names: [" + ", ".join(NAMES) + "]\npoints:\n" + "".join(
        f"  - positions: [{', '.join(map(repr, p))}]\n    time_from_start: {{sec: {k}, "
        "nanosec: 0}\n" for k, p in enumerate(points.tolist()))


def _bag(path, topic, msgtype, payloads):
    with Writer(path, version=9, storage_plugin=StoragePlugin.MCAP) as writer:
        conn = writer.add_connection(topic, msgtype, typestore=STORE)
        for k, data in enumerate(payloads):
            writer.write(conn, k, data)
    return path


def _path_corpus(root: pathlib.Path) -> dict[str, pathlib.Path]:
    """Hostile joint-path files (CSV, JointTrajectory YAML, rosbag2) by name."""
    root.mkdir()
    texts = {
        "empty.csv": "", "header_only.csv": ",".join(NAMES) + "\n",
        "bad_first_row.csv": _good_csv().splitlines()[1].replace(",", "x,", 1) + "\n" +
        "\n".join(_good_csv().splitlines()[2:]) + "\n",
        "nul.csv": _good_csv().replace(",", "\x00,", 1), "nan.csv": _good_csv().replace(
            repr(float(Q[3][1])), "nan"), "ragged.csv": _good_csv() + "1,2\n",
        "huge_number.csv": _good_csv().replace(repr(float(Q[3][1])), "9" * 400),
        "hex.csv": _good_csv().replace(repr(float(Q[3][1])), "0x1p3"),
        "binary.csv": "\udcff", "one_row.csv": _good_csv().splitlines()[0] + "\n" +
        _good_csv().splitlines()[1] + "\n",
        "jump.csv": _good_csv().replace(repr(float(Q[3][1])), "40.0"),
        "dup_header.csv": _good_csv().replace(NAMES[1], NAMES[0], 1),
        ".csv": "t\n", "wide.csv": ",".join(["1"] * 600) + "\n",
        "deep.yaml": "[" * 5000 + "]" * 5000, "recursive.yaml": "&a {trajectory: *a}",
        "bomb.yaml": f"header: {{frame_id: '', stamp: {BOMB}}}\njoint_names: *a8\n",
        "bomb_points.yaml": f"header: {{stamp: {BOMB}}}\njoint_names: [{NAMES[0]}]\n"
                            "points: [{positions: *a8}]\n",
        "big_int.yaml": _good_yaml().replace(repr(float(Q[2][2])), "9" * 400, 1),
        "big_sec.yaml": _good_yaml().replace("{sec: 10,", f"{{sec: {2**63},"),
        "neg_sec.yaml": _good_yaml().replace("{sec: 10,", "{sec: -1,"),
        "bool.yaml": _good_yaml().replace(repr(float(Q[2][2])), "true", 1),
        "string.yaml": _good_yaml().replace(repr(float(Q[2][2])), "'1.0'", 1),
        "dup_names.yaml": _good_yaml().replace(NAMES[1], NAMES[0], 1),
        "python_tag.yaml": "!!python/object/apply:os.system ['true']\n",
        "two_docs.yaml": _good_yaml() + "---\n" + _good_yaml(),
        "not_mapping.yaml": "- 1\n- 2\n", "unknown_key.yaml": _good_yaml() + "pointz: []\n",
        "huge_key.yaml": _good_yaml() + "x" * 100_000 + ": 1\n",
        "wrong.txt2": "1,2\n3,4\n",
    }
    out = {}
    for name, text in texts.items():
        file = root / name
        file.write_bytes(text.encode("utf-8", "surrogateescape"))
        out[name] = file
    fifo = root / "fifo.csv"
    os.mkfifo(fifo)
    out["fifo.csv"] = fifo
    out["missing.csv"] = root / "missing.csv"
    out["directory"] = root / "plain_dir"
    out["directory"].mkdir()
    state = STORE.serialize_cdr(STORE.types[ros.JOINT_STATE](
        header=STORE.types["std_msgs/msg/Header"](
            stamp=STORE.types["builtin_interfaces/msg/Time"](sec=0, nanosec=0), frame_id=""),
        name=NAMES, position=Q[0], velocity=np.zeros(0), effort=np.zeros(0)), ros.JOINT_STATE)
    state = bytes(state)
    out["empty_bag"] = _bag(root / "empty_bag", "/joint_states", ros.JOINT_STATE, [])
    out["garbage_bag"] = _bag(root / "garbage_bag", "/t", ros.TRAJECTORY, [b"\x00\x01\x02"])
    out["long_seq_bag"] = _bag(root / "long_seq_bag", "/joint_states", ros.JOINT_STATE,
                               [state[:12] + (2**31 - 1).to_bytes(4, "little") + state[16:]])
    out["string_bag"] = _bag(root / "string_bag", "/chatter", "std_msgs/msg/String", [
        STORE.serialize_cdr(STORE.types["std_msgs/msg/String"](data="x"), "std_msgs/msg/String")])
    out["one_state_bag"] = _bag(root / "one_state_bag", "/joint_states", ros.JOINT_STATE, [state])
    truncated = root / "truncated.mcap"
    bag = _bag(root / "for_truncation", "/joint_states", ros.JOINT_STATE, [state, state])
    mcap = next(bag.glob("*.mcap")).read_bytes()
    truncated.write_bytes(mcap[:len(mcap) // 2])
    out["truncated.mcap"] = truncated
    return out


def _limits_corpus(root: pathlib.Path) -> dict[str, pathlib.Path]:
    texts = {
        "bomb_limits.yaml": f"cartesian_limits: {BOMB}\njoint_limits:\n  {NAMES[0]}:\n"
                            "    max_velocity: *a8\n",
        "deep_limits.yaml": "joint_limits: " + "{a: " * 3000 + "1" + "}" * 3000,
        "big_limits.yaml": f"joint_limits:\n  {NAMES[0]}:\n    has_velocity_limits: true\n"
                           f"    max_velocity: {'9' * 400}\n",
        "tiny_jerk.yaml": f"joint_limits:\n  {NAMES[0]}:\n    has_jerk_limits: true\n"
                          "    max_jerk: 1.0e-300\n",
        "bool_limit.yaml": f"joint_limits:\n  {NAMES[0]}:\n    has_velocity_limits: true\n"
                           "    max_velocity: true\n",
        "unknown_joint.yaml": "joint_limits:\n  elbow:\n    max_velocity: 1\n",
        "scaling.yaml": "default_velocity_scaling_factor: 2\n",
    }
    root.mkdir()
    out = {}
    for name, text in texts.items():
        (root / name).write_text(text)
        out[name] = root / name
    fifo = root / "fifo.yaml"
    os.mkfifo(fifo)
    out["fifo.yaml"] = fifo
    return out


def _task_corpus(root: pathlib.Path) -> dict[str, pathlib.Path]:
    texts = {"empty.toml": "", "deep.toml": "x = " + "[" * 5000, "binary.toml": "\udcff\x00",
             "nan.toml": PAPER.replace("intervals = 100", "intervals = nan"),
             "huge.toml": PAPER.replace("intervals = 100", "intervals = 10000000000"),
             "devzero.toml": PAPER.replace("[robot]", "[robot]\nurdf = \"/dev/zero\""),
             "unknown.toml": PAPER + "\n[nonsense]\nx = 1\n"}
    root.mkdir()
    out = {}
    for name, text in texts.items():
        (root / name).write_bytes(text.encode("utf-8", "surrogateescape"))
        out[name] = root / name
    fifo = root / "fifo.toml"
    os.mkfifo(fifo)
    out["fifo.toml"] = fifo
    out["missing.toml"] = root / "missing.toml"
    return out


@pytest.fixture(scope="module")
def corpus(tmp_path_factory):
    root = tmp_path_factory.mktemp("hostile")
    good = root / "good.csv"
    good.write_text(_good_csv())
    return {"paths": _path_corpus(root / "paths"), "limits": _limits_corpus(root / "limits"),
            "tasks": _task_corpus(root / "tasks"), "good": good, "root": root}


def _snapshot(root):
    return {p: (p.stat().st_size, p.stat().st_mtime_ns) for p in root.rglob("*")
            if p.is_file() and not p.is_fifo()}


def _assert_clean_failure(argv, out, capsys):
    try:
        code = main([str(a) for a in argv])
    except SystemExit as exit:  # argparse: a usage error
        code = exit.code
    captured = capsys.readouterr()
    assert code in (1, 2), (argv, captured)
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1, (argv, captured.err)
    assert "Traceback" not in captured.err
    assert not out.exists() or not any(out.iterdir()), (argv, list(out.iterdir()))
    return lines[0]


RETIME = ["--robot", "ur10", "--method", "uniform", "--quiet", "--vmax", "1", "--amax", "1"]


def test_retime_over_hostile_paths(corpus, tmp_path, capsys):
    before = _snapshot(corpus["root"])
    for name, path in corpus["paths"].items():
        line = _assert_clean_failure(["retime", path, *RETIME, "--out", tmp_path / "out"],
                                     tmp_path / "out", capsys)
        assert line.startswith("timejerk retime: "), (name, line)
        assert len(line) < 700, (name, line)
    assert _snapshot(corpus["root"]) == before


def test_retime_over_hostile_limits_urdfs_and_arguments(corpus, tmp_path, capsys):
    good, out = corpus["good"], tmp_path / "out"
    urdf = tmp_path / "bad.urdf"
    urdf.write_text("<robot")
    cases = [[good, *RETIME, "--joint-limits", f] for f in corpus["limits"].values()]
    cases += [[good, "--urdf", u, "--base", "a", "--tip", "b", "--method", "uniform"]
              for u in (urdf, corpus["limits"]["fifo.yaml"], "/dev/zero", tmp_path)]
    hostile_args = [["--vmax", "1e-300"], ["--vmax", "1e308", "--amax", "1e308"],
                    ["--vmax", "nan"], ["--vmax", "abc"], ["--vmax", "1,2"], ["--a", "0", "--b", "0"],
                    ["--a", "-1"], ["--b", "inf"], ["--knot-rate", "1e-300"],
                    ["--knot-rate", "1e9"], ["--check-rate", "0"], ["--reduce-tolerance", "nan"],
                    ["--reduce-tolerance", "-1"], ["--max-joint-step", "0"],
                    ["--velocity-scaling", "1e-300"], ["--acceleration-scaling", "2"],
                    ["--degree", "4"], ["--degree", str(2**40)], ["--method", "foo"],
                    ["--export", "csv,foo"],
                    ["--export", "urscript", "--period", "1e-9"], ["--storage", "zip"],
                    ["--a", "abc"], ["--vmax", "1e-6"], ["--joint-limits", "/dev/zero"],
                    ["--urdf", "x.urdf"], ["--robot", "ur10", "--urdf", "x.urdf"]]
    cases += [[good, "--robot", "ur10", "--method", "uniform", "--quiet", "--vmax", "1",
               "--amax", "1", *args] for args in hostile_args]
    file_as_out = tmp_path / "file"
    file_as_out.write_text("x")
    for argv in cases:
        _assert_clean_failure(["retime", *argv, "--out", out], out, capsys)
    _assert_clean_failure(["retime", good, *RETIME, "--out", file_as_out / "sub"], out, capsys)
    _assert_clean_failure(["retime", good, *RETIME, "--out", good.parent, "--export", "csv"],
                          out, capsys)  # would overwrite the input good.csv
    assert file_as_out.read_text() == "x"


@pytest.mark.parametrize("command", ["plan", "validate", "pareto"])
def test_task_commands_over_hostile_task_files(corpus, tmp_path, capsys, command):
    for name, path in corpus["tasks"].items():
        line = _assert_clean_failure([command, path, *(["--out", tmp_path / "out"]
                                                       if command != "validate" else [])],
                                     tmp_path / "out", capsys)
        assert line.startswith(f"timejerk {command}: "), (name, line)


def test_task_commands_over_hostile_arguments(tmp_path, capsys):
    task = TASKS / "paper_ur10.toml"
    out = tmp_path / "out"
    for argv in (["plan", task, "--rate", "0"], ["plan", task, "--rate", "1e9"],
                 ["plan", task, "--export", "foo"], ["plan", task, "--period", "5"],
                 ["plan", task, "--method", "foo"], ["plan", task, "--threads", "abc"],
                 ["pareto", task, "--points", "1"], ["pareto", task, "--points", str(10**9)],
                 ["reproduce", "--runs", "abc"], ["reproduce", "--init", "foo", "--runs", "1"],
                 ["reproduce", "--runs", "0"], ["reproduce", "--particles", "0"],
                 ["nonsense"], []):
        _assert_clean_failure([*argv, "--out", out] if argv and argv[0] in ("plan", "pareto",
                                                                             "reproduce")
                              else argv, out, capsys)
