"""Hostile files and interrupted writes: _files' readers (regular files only, size cap, BOM,
nesting depth) and atomic_write_set, and the exports built on them (all-or-nothing on a full disk,
on SIGINT and on SIGTERM; streamed with bounded memory; rate caps checked before any work)."""

import errno
import json
import os
import pathlib
import signal
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import timejerk
import timejerk.cli
from timejerk import Task
from timejerk.io import files as _files
from timejerk.io import export
from timejerk.io.export import export_all, export_csv
from timejerk.io.record import load_trajectory_json, read_trajectory_json
from timejerk.taskfile import load_task_file

TASKS = pathlib.Path(__file__).resolve().parents[2] / "examples" / "tasks"


@pytest.fixture(scope="module")
def result():
    return timejerk.optimize(Task.paper().replace(intervals=20), particles=8, iterations=4, seed=1)


# ---- reading ----

def test_read_text_refuses_a_fifo_without_blocking(tmp_path):
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    with pytest.raises(ValueError, match=r"task file: '.*pipe' is not a regular file"):
        _files.read_text(fifo, "task file")


@pytest.mark.parametrize("path", ["/dev/zero", "/dev/null", "/"])
def test_read_text_refuses_devices_and_folders(path):
    with pytest.raises(ValueError, match="is not a regular file"):
        _files.read_text(path, "x")


def test_read_text_caps_the_size_and_drops_a_bom(tmp_path):
    file = tmp_path / "a.toml"
    file.write_bytes(b"\xef\xbb\xbfkey = 1\n")
    assert _files.read_text(file) == "key = 1\n"
    with pytest.raises(ValueError, match=r"has 11 bytes, more than the 10 allowed"):
        _files.read_text(file, max_bytes=10)
    file.write_bytes(b"\xff\xfe")
    with pytest.raises(ValueError, match="is not UTF-8 text"):
        _files.read_text(file)
    with pytest.raises(FileNotFoundError):
        _files.read_text(tmp_path / "missing")


def test_parsers_bound_the_nesting_depth():
    assert _files.loads_json("[[1]]") == [[1]]
    for depth in (65, 500, 100_000):
        with pytest.raises(ValueError, match="nest more than 64 deep"):
            _files.loads_json("[" * depth + "]" * depth)
        with pytest.raises(ValueError, match="nest more than 64 deep"):
            _files.loads_toml("a = " + "[" * depth + "]" * depth)
    assert _files.loads_toml("\ufeffa = 1") == {"a": 1}


def test_a_task_file_nested_500_deep_is_a_value_error(tmp_path):
    file = tmp_path / "deep.toml"
    file.write_text("x = " + "[" * 500 + "]" * 500 + "\n")
    with pytest.raises(ValueError, match="task file: arrays and tables nest more than 64 deep"):
        load_task_file(file)
    assert timejerk.cli.main(["validate", str(file)]) == 1


def test_a_task_file_with_a_bom_reads(tmp_path):
    file = tmp_path / "bom.toml"
    file.write_bytes(b"\xef\xbb\xbf" + (TASKS / "ur5_glue_seam.toml").read_bytes())
    assert load_task_file(file).task.intervals == load_task_file(
        TASKS / "ur5_glue_seam.toml").task.intervals


def test_validate_refuses_dev_zero_and_a_fifo(tmp_path, capsys):
    fifo = tmp_path / "t.toml"
    os.mkfifo(fifo)
    for path in ("/dev/zero", str(fifo)):
        assert timejerk.cli.main(["validate", path]) == 1
        assert "is not a regular file" in capsys.readouterr().err


def test_json_readers_turn_deep_nesting_into_value_errors(tmp_path, result):
    file = tmp_path / "t.json"
    export.export_json(result, file)
    record = json.loads(file.read_text())
    record["result"]["x"] = json.loads("[" * 100 + "]" * 100)
    file.write_text(json.dumps(record))
    for read in (read_trajectory_json, load_trajectory_json):
        with pytest.raises(ValueError, match="nest more than 64 deep"):
            read(file)
    file.write_text("[" * 100_000 + "]" * 100_000)
    with pytest.raises(ValueError, match="nest more than 64 deep"):
        read_trajectory_json(file)


def test_load_trajectory_json_rejects_a_degree_its_task_does_not_have(tmp_path):
    task = Task.paper().replace(intervals=40, degree=5)
    file = tmp_path / "t.json"
    export.export_json(timejerk.Trajectory(task, task.uniform_dt), file)
    assert load_trajectory_json(file).degree == 5
    record = json.loads(file.read_text())
    record["task"] = record["task"].replace("degree = 5", "degree = 7")
    file.write_text(json.dumps(record))
    assert read_trajectory_json(file).spline().degree == 5
    with pytest.raises(ValueError, match="degree 5 but its task's objective.degree is 7"):
        load_trajectory_json(file)


# ---- all-or-nothing writing ----

def test_atomic_write_set_renames_all_or_nothing(tmp_path):
    a, b = tmp_path / "a.txt", tmp_path / "b.txt"
    a.write_text("old a")
    with _files.atomic_write_set([a, b]) as (fa, fb):
        fa.write("new a")
        fb.write("new b")
        assert a.read_text() == "old a" and not b.exists()
    assert (a.read_text(), b.read_text()) == ("new a", "new b")
    assert oct(a.stat().st_mode & 0o777) == oct(b.stat().st_mode & 0o777)
    with pytest.raises(RuntimeError):
        with _files.atomic_write_set([a, b]) as (fa, fb):
            fa.write("newer")
            raise RuntimeError
    assert (a.read_text(), b.read_text()) == ("new a", "new b")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.txt", "b.txt"]
    with pytest.raises(ValueError, match="the same file is named twice"):
        with _files.atomic_write_set([a, tmp_path / "." / "a.txt"]):
            pass


def test_a_failing_rename_puts_the_renamed_files_back(tmp_path, monkeypatch):
    a, b, c = tmp_path / "a.txt", tmp_path / "b.txt", tmp_path / "c.txt"
    a.write_text("old a")
    c.write_text("old c")
    real, calls = os.replace, []

    def replace(src, dst):  # the third rename of the set fails (a full or read-only folder)
        calls.append(dst)
        if len(calls) == 3:
            raise OSError(errno.EROFS, "Read-only file system")
        return real(src, dst)

    monkeypatch.setattr(_files.os, "replace", replace)
    with pytest.raises(OSError, match=r"cannot write .*c\.txt: Read-only file system"):
        with _files.atomic_write_set([a, b, c]) as streams:
            for stream in streams:
                stream.write("new")
    monkeypatch.undo()
    assert (a.read_text(), b.exists(), c.read_text()) == ("old a", False, "old c")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.txt", "c.txt"]


def test_a_target_that_is_a_folder_changes_nothing(tmp_path):
    a, b = tmp_path / "a.txt", tmp_path / "b.script"
    a.write_text("old a")
    b.mkdir()
    with pytest.raises(IsADirectoryError, match=r"cannot write .*b\.script: it is a directory"):
        with _files.atomic_write_set([a, b]) as streams:
            for stream in streams:
                stream.write("new")
    assert a.read_text() == "old a" and b.is_dir()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.txt", "b.script"]


def _full_disk(monkeypatch, after_bytes):
    """os.write and file writes raise ENOSPC once `after_bytes` were written in total."""
    written = [0]
    real = _files.os.fsync

    class Full:
        def __init__(self, stream):
            self.stream = stream

        def write(self, text):
            written[0] += len(text)
            if written[0] > after_bytes:
                raise OSError(errno.ENOSPC, "No space left on device")
            return self.stream.write(text)

        def __getattr__(self, name):
            return getattr(self.stream, name)

    real_fdopen = _files.os.fdopen
    monkeypatch.setattr(_files.os, "fdopen", lambda *a, **k: Full(real_fdopen(*a, **k)))
    monkeypatch.setattr(_files.os, "fsync", real)


@pytest.mark.parametrize("after_bytes", [0, 10_000, 300_000])
def test_a_full_disk_leaves_the_previous_exports_untouched(tmp_path, result, monkeypatch,
                                                           after_bytes):
    out = tmp_path / "out"
    first = export_all(result, out, "p", rate_hz=500.0)
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    assert sorted(before) == ["p.csv", "p.json", "p.script"]
    _full_disk(monkeypatch, after_bytes)
    with pytest.raises(OSError, match="No space left"):
        export_all(result, out, "p", rate_hz=1000.0)
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before
    assert first.samples["csv"] < len(result.trajectory.sample(1000.0))


def test_a_full_disk_leaves_no_file_at_all_on_a_first_run(tmp_path, result, monkeypatch):
    _full_disk(monkeypatch, 50_000)
    with pytest.raises(OSError):
        export_csv(result, tmp_path / "t.csv")
    assert list(tmp_path.iterdir()) == []


SIGNAL_SCRIPT = textwrap.dedent("""
    import pathlib, sys, time
    import timejerk
    from timejerk.io import files as _files
    from timejerk.io import export
    out = pathlib.Path(sys.argv[1])
    result = timejerk.optimize(timejerk.Task.paper().replace(intervals=20), particles=8,
                               iterations=4, seed=1)
    export.export_all(result, out, "p", rate_hz=100.0)
    real = export._csv_chunks
    def slow(*args):
        for chunk in real(*args):
            yield chunk
            print("writing", flush=True)
            time.sleep(0.05)
    export._csv_chunks = slow
    export.export_all(result, out, "p", rate_hz=10000.0)
    print("finished", flush=True)
""")


@pytest.mark.parametrize("signum, code", [(signal.SIGINT, -signal.SIGINT),
                                          (signal.SIGTERM, -signal.SIGTERM)])
def test_a_signal_while_writing_leaves_the_previous_exports(tmp_path, signum, code):
    out = tmp_path / "out"
    process = subprocess.Popen([sys.executable, "-c", SIGNAL_SCRIPT, str(out)],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert process.stdout.readline() == "writing\n"  # the second run is half-way
    before = {p.name: p.read_bytes() for p in out.iterdir() if not p.name.startswith(".")}
    assert sorted(before) == ["p.csv", "p.json", "p.script"]
    assert len(list(out.iterdir())) == 6  # and the second run's three temporaries
    process.send_signal(signum)
    _, err = process.communicate(timeout=60)
    assert process.returncode == code, err
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before  # no temporaries left
    if signum == signal.SIGINT:
        assert "KeyboardInterrupt" in err


# ---- bounded memory, rate caps ----

def test_rates_beyond_the_cap_fail_before_any_work(tmp_path, result):
    for rate in (5e6, 1e4 + 1, 0.0, -1.0, float("nan"), True):
        with pytest.raises(ValueError, match=r"rate_hz must be"):
            export_all(result, tmp_path / "out", "p", rate_hz=rate)
    with pytest.raises(ValueError, match=r"period must be in \[0.001, 0.1\] s, got 1e-06"):
        export_all(result, tmp_path / "out", "p", period=1e-6)
    assert not (tmp_path / "out").exists()


def test_numpy_rates_are_accepted(tmp_path, result):
    export_csv(result, tmp_path / "t.csv", rate_hz=np.float32(100.0))
    assert len(np.loadtxt(tmp_path / "t.csv", delimiter=",", skiprows=1)) == len(
        result.trajectory.sample(100.0))


def test_csv_streams_in_chunks_with_the_samples_values(tmp_path, result, monkeypatch):
    monkeypatch.setattr(export, "CHUNK_ROWS", 7)
    file = tmp_path / "t.csv"
    export_csv(result, file, rate_hz=300.0)
    table = np.loadtxt(file, delimiter=",", skiprows=1)
    s = result.trajectory.sample(300.0)
    np.testing.assert_array_equal(table, np.column_stack([s.t, s.q, s.qd, s.qdd, s.qddd]))


def test_sample_count_matches_trajectory_sample(result):
    trajectory = result.trajectory
    for rate in (1e-20, 1e-9, 0.1, 1.0, 125.0, 333.0, 500.0, 1000.0, 1.0 / trajectory.duration):
        assert export.sample_count(trajectory, rate) == len(trajectory.sample(rate)), rate


def test_export_memory_stays_constant_at_10_khz(tmp_path):
    # before the rows were streamed, each held ~2 KB: 400+ MB here, growing with the count
    code = textwrap.dedent("""
        import resource, sys, timejerk
        from timejerk.io import export
        task = timejerk.Task.paper().replace(intervals=20)
        trajectory = timejerk.Trajectory(task, task.uniform_dt)
        trajectory.check(1000.0)
        before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
        export.export_csv(trajectory, sys.argv[1], rate_hz=1e4)
        print(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before)
    """)
    run = subprocess.run([sys.executable, "-c", code, str(tmp_path / "t.csv")],
                         capture_output=True, text=True, check=True)
    with open(tmp_path / "t.csv") as f:
        rows = sum(1 for _ in f) - 1
    assert rows >= 200_000
    assert int(run.stdout) < 60_000  # [KiB]


def test_out_that_is_a_file_is_named(tmp_path, result):
    file = tmp_path / "afile"
    file.write_text("x")
    with pytest.raises(ValueError, match="directory: '.*afile' exists and is not a directory"):
        export_all(result, file, "p")
    with pytest.raises(ValueError, match="exists and is not a directory"):
        export_all(result, file / "sub", "p")
    assert file.read_text() == "x"


def test_trajectory_sample_keeps_the_first_sample_at_tiny_rates(result):
    trajectory = result.trajectory
    for rate in (1e-9, 1e-20, 1e-300):
        s = trajectory.sample(rate)
        np.testing.assert_array_equal(s.t, [0.0, trajectory.duration])


def test_validate_a_task_whose_urdf_is_hostile(tmp_path, capsys):
    # the deep one crashed the process (SIGSEGV in TinyXML); the FIFO blocked forever
    deep = tmp_path / "deep.urdf"
    deep.write_text('<robot name="x">' + "<a>" * 50000 + "</a>" * 50000 + "</robot>")
    fifo = tmp_path / "fifo.urdf"
    os.mkfifo(fifo)
    text = (TASKS / "ur5_glue_seam.toml").read_text()
    model = next(line for line in text.splitlines() if line.startswith("model"))
    for urdf, message in ((deep, "nests elements more than 200 deep"),
                          (fifo, "is not a regular file")):
        task = tmp_path / f"{urdf.stem}.toml"
        task.write_text(text.replace(model, f'urdf = "{urdf.name}"\nbase = "a"\ntip = "b"'))
        assert timejerk.cli.main(["validate", str(task)]) == 1
        err = capsys.readouterr().err
        assert f"robot.urdf: source: URDF file '{urdf}' {message}" in err, err


def test_a_directory_in_the_set_replaces_the_old_one_or_nothing(tmp_path, monkeypatch):
    from timejerk.io import files as _files

    bag, note = tmp_path / "bag", tmp_path / "note.txt"
    bag.mkdir()
    (bag / "old.db3").write_text("old")
    note.write_text("old note")
    real, calls = os.replace, []

    def failing(src, dst):  # the second rename (the note) fails after the bag moved in
        calls.append(dst)
        if len(calls) == 2:
            raise OSError(28, "No space left on device")
        return real(src, dst)

    def write_set():
        with _files.atomic_write_set([bag, note], directories=[bag]) as (folder, stream):
            folder.mkdir()
            (folder / "new.mcap").write_text("new")
            stream.write("new note")

    monkeypatch.setattr(_files.os, "replace", failing)
    with pytest.raises(OSError, match="cannot write .*note.txt"):
        write_set()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bag", "note.txt"]
    assert [p.name for p in bag.iterdir()] == ["old.db3"] and note.read_text() == "old note"
    monkeypatch.setattr(_files.os, "replace", real)
    write_set()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bag", "note.txt"]
    assert [p.name for p in bag.iterdir()] == ["new.mcap"] and note.read_text() == "new note"
