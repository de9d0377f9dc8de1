"""File safety shared by every reader and writer of timejerk (task files, JSON records, exports).

Reading (every file a user names is hostile until checked):

- ``read_text(path, what=..., max_bytes=...)``: the text of a *regular* file of at most
  ``max_bytes`` bytes, UTF-8 with an optional byte-order mark. A FIFO, a device (``/dev/zero``), a
  directory, an oversized file or undecodable bytes raise ``ValueError`` naming ``what`` and the
  path; a missing or unreadable file the usual ``OSError`` (FileNotFoundError, ...). Nothing
  blocks: the file is opened non-blocking and checked with fstat before the first read.
- ``loads_json(text, what=...)`` / ``loads_toml(text, what=...)``: parsed documents whose
  arrays and tables nest at most ``max_depth`` deep, else ``ValueError`` (never RecursionError).
- ``check_depth(value, what=..., max_depth=...)``: the same bound for an already parsed value.

Writing (all-or-nothing):

- ``atomic_write_set(paths, binary=(), directories=())``: a context manager yielding one text
  stream per path (a byte stream for those in ``binary``; for those in ``directories`` the
  pathlib.Path of a fresh, not yet existing directory the caller builds, e.g. a rosbag2). Every
  stream writes a temporary in the target's folder; when the block ends without an exception each is
  flushed and fsynced, then all are renamed into place (SIGINT/SIGTERM held back while renaming)
  and the folder is fsynced. On any exception, including KeyboardInterrupt and SIGTERM (turned into
  an exception while the block runs in the main thread, then re-delivered after the clean-up), the
  temporaries are removed and the previous files stay untouched.
"""

from __future__ import annotations

import contextlib
import errno
import json
import os
import pathlib
import shutil
import signal
import stat
import sys
import tempfile
import threading
import tomllib
from collections.abc import Iterator, Sequence
from typing import IO, Any


MAX_TEXT_BYTES = 16 * 1024 * 1024  # [B] task files (a few kB); callers may pass more
MAX_DEPTH = 64                     # arrays/tables: the task file needs 4, a JSON record 3

_BOM = "\ufeff"


def read_text(path: str | os.PathLike[str], what: str = "file",
              max_bytes: int = MAX_TEXT_BYTES) -> str:
    """The UTF-8 text (BOM dropped) of the regular file `path` of at most `max_bytes` bytes."""
    name = os.fspath(path)
    fd = os.open(name, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    try:
        info = os.fstat(fd)
        if not stat.S_ISREG(info.st_mode):
            raise ValueError(f"{what}: {name!r} is not a regular file")
        if info.st_size > max_bytes:
            raise ValueError(f"{what}: {name!r} has {info.st_size} bytes, more than the "
                             f"{max_bytes} allowed")
        chunks, total = [], 0
        while True:  # the file may grow after fstat: read at most max_bytes + 1
            chunk = os.read(fd, min(1 << 20, max_bytes + 1 - total))
            if not chunk:
                break
            chunks.append(chunk)
            total += len(chunk)
            if total > max_bytes:
                raise ValueError(f"{what}: {name!r} has more than the {max_bytes} bytes allowed")
    finally:
        os.close(fd)
    try:
        text = b"".join(chunks).decode("utf-8")
    except UnicodeDecodeError as error:
        raise ValueError(f"{what}: {name!r} is not UTF-8 text ({error.reason} at byte "
                         f"{error.start})") from None
    return text[1:] if text.startswith(_BOM) else text


def check_depth(value: Any, what: str = "document", max_depth: int = MAX_DEPTH) -> Any:
    """`value` itself; ValueError when its lists/dicts nest deeper than `max_depth` (iterative)."""
    stack = [(value, 1)]
    while stack:
        item, depth = stack.pop()
        if isinstance(item, dict):
            children = item.values()
        elif isinstance(item, list):
            children = item
        else:
            continue
        if depth > max_depth:
            raise ValueError(f"{what}: arrays and tables nest more than {max_depth} deep")
        stack.extend((child, depth + 1) for child in children)
    return value


def _parsed(parse: Any, text: str, what: str, max_depth: int) -> Any:
    try:
        value = parse(text)
    except RecursionError:
        raise ValueError(f"{what}: arrays and tables nest more than {max_depth} deep") from None
    return check_depth(value, what, max_depth)


def loads_json(text: str, what: str = "JSON", max_depth: int = MAX_DEPTH) -> Any:
    """json.loads with the depth bound; ValueError (json.JSONDecodeError is one) otherwise."""
    return _parsed(json.loads, text[1:] if text.startswith(_BOM) else text, what, max_depth)


def loads_toml(text: str, what: str = "TOML", max_depth: int = MAX_DEPTH) -> dict[str, Any]:
    """tomllib.loads with the depth bound; ValueError (TOMLDecodeError is one) otherwise."""
    return _parsed(tomllib.loads, text[1:] if text.startswith(_BOM) else text, what, max_depth)


# ---- all-or-nothing writing ----

class _Terminated(BaseException):
    """SIGTERM arrived while a file set was being written."""


def _file_mode() -> int:
    """0o666 minus the umask (what open() would give), read without changing it if possible."""
    try:
        with open("/proc/self/status", encoding="ascii") as status:
            for line in status:
                if line.startswith("Umask:"):
                    return 0o666 & ~int(line.split()[1], 8)
    except (OSError, ValueError):
        pass
    return 0o644


@contextlib.contextmanager
def _sigterm_raises() -> Iterator[None]:
    """While the block runs (main thread only), SIGTERM raises _Terminated; afterwards the
    previous handler is back and a SIGTERM that arrived is re-delivered to it."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    def handler(signum: int, frame: Any) -> None:
        raise _Terminated()
    previous = signal.signal(signal.SIGTERM, handler)
    try:
        yield
    except _Terminated:
        signal.signal(signal.SIGTERM, previous)
        os.kill(os.getpid(), signal.SIGTERM)  # the default action ends the process here
        raise SystemExit(128 + signal.SIGTERM) from None  # a Python handler that returned
    finally:
        signal.signal(signal.SIGTERM, previous)


@contextlib.contextmanager
def _signals_held() -> Iterator[None]:
    """SIGINT and SIGTERM are blocked (delivered after the block), so a set is renamed whole."""
    held = {signal.SIGINT, signal.SIGTERM}
    if threading.current_thread() is not threading.main_thread() or sys.platform == "win32":
        yield
        return
    before = signal.pthread_sigmask(signal.SIG_BLOCK, held)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, before)


@contextlib.contextmanager
def atomic_write_set(paths: Sequence[str | os.PathLike[str]], encoding: str = "utf-8",
                     binary: Sequence[str | os.PathLike[str]] = (),
                     directories: Sequence[str | os.PathLike[str]] = ()
                     ) -> Iterator[list[Any]]:
    """Streams for `paths` (same order): text, or bytes for the paths also named in `binary`
    (e.g. a PNG), or for those named in `directories` the path of a directory to build (it
    replaces a previous directory of that name whole); all appear together or not at all."""
    targets = [pathlib.Path(p) for p in paths]
    binary_targets = {os.path.abspath(p) for p in binary}
    directory_targets = {os.path.abspath(p) for p in directories}
    if len(set(map(os.path.abspath, targets))) != len(targets):
        raise ValueError(f"paths: the same file is named twice in {[str(p) for p in targets]}")
    temporaries: list[tuple[pathlib.Path, Any]] = []
    with _sigterm_raises():
        try:
            mode = _file_mode()
            for target in targets:
                if os.path.abspath(target) in directory_targets:
                    scratch = pathlib.Path(_scratch(tempfile.mkdtemp, target))
                    temporaries.append((scratch, scratch / target.name))
                    continue
                fd, name = _scratch(tempfile.mkstemp, target)
                if os.path.abspath(target) in binary_targets:
                    stream: IO[Any] = os.fdopen(fd, "wb")
                else:
                    stream = os.fdopen(fd, "w", encoding=encoding, newline="")
                temporaries.append((pathlib.Path(name), stream))
                os.fchmod(fd, mode)
            yield [stream for _, stream in temporaries]
            for _, stream in temporaries:
                if isinstance(stream, pathlib.Path):
                    _fsync_tree(stream)
                    continue
                stream.flush()
                os.fsync(stream.fileno())
                stream.close()
            with _signals_held():
                _replace_all([(stream if isinstance(stream, pathlib.Path) else temporary, target)
                              for (temporary, stream), target in zip(temporaries, targets)])
            for temporary, stream in temporaries:  # the emptied scratch folders of directories
                if isinstance(stream, pathlib.Path):
                    shutil.rmtree(temporary, ignore_errors=True)
            temporaries.clear()
            for folder in {t.parent for t in targets}:
                _fsync_folder(folder)
        finally:
            with _signals_held():  # a second signal must not cut the clean-up short
                for temporary, stream in temporaries:
                    if isinstance(stream, pathlib.Path):
                        shutil.rmtree(temporary, ignore_errors=True)
                        continue
                    with contextlib.suppress(OSError):
                        stream.close()
                    with contextlib.suppress(OSError):
                        temporary.unlink()


def _scratch(make: Any, target: pathlib.Path) -> Any:
    """make(...) of a temporary beside `target`; its OSError names the target (a read-only
    folder), not the temporary name the user never chose."""
    try:
        return make(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    except OSError as error:
        raise OSError(error.errno, f"cannot write {target}: {error.strerror}") from None


def _replace_all(pairs: Sequence[tuple[pathlib.Path, pathlib.Path]]) -> None:
    """Renames each temporary onto its target. When one rename fails, the targets already
    replaced get their previous files back (kept as hard links, or copies where the file system
    has none) and the new ones are removed, so the set stays as it was; the OSError names the
    target, not the temporary."""
    for temporary, target in pairs:  # the usual failure, found before anything moves
        if temporary.is_dir() and os.path.lexists(target) and not target.is_dir():
            raise FileExistsError(errno.EEXIST, f"cannot write {target}: it is not a directory")
        if not temporary.is_dir() and target.is_dir():
            raise IsADirectoryError(errno.EISDIR, f"cannot write {target}: it is a directory")
    done: list[tuple[pathlib.Path, pathlib.Path | None]] = []
    try:
        for temporary, target in pairs:
            backup = None
            if os.path.lexists(target):
                backup = target.with_name(f".{target.name}.{os.getpid()}.{id(done):x}.bak")
            if backup is not None and temporary.is_dir():  # a directory moves aside whole
                os.rename(target, backup)
            elif backup is not None:
                try:
                    os.link(target, backup, follow_symlinks=False)
                except OSError:
                    shutil.copy2(target, backup, follow_symlinks=False)
            try:
                os.replace(temporary, target)
            except OSError as error:
                if backup is not None and temporary.is_dir():
                    os.rename(backup, target)
                elif backup is not None:
                    backup.unlink()
                raise OSError(error.errno, f"cannot write {target}: {error.strerror}") from None
            done.append((target, backup))
    except BaseException:
        for target, backup in reversed(done):
            with contextlib.suppress(OSError):
                if backup is None:
                    _remove(target)
                elif backup.is_dir():
                    shutil.rmtree(target)
                    os.rename(backup, target)
                else:
                    os.replace(backup, target)
        raise
    for _, backup in done:
        if backup is not None:
            with contextlib.suppress(OSError):
                _remove(backup)


def _remove(path: pathlib.Path) -> None:
    if path.is_dir() and not path.is_symlink():
        shutil.rmtree(path)
    else:
        path.unlink()


def _fsync_tree(folder: pathlib.Path) -> None:
    """fsyncs every file below `folder`, then the folders themselves."""
    for file in folder.rglob("*"):
        if file.is_file() and not file.is_symlink():
            with open(file, "rb") as handle:
                os.fsync(handle.fileno())
    for sub in [folder, *(d for d in folder.rglob("*") if d.is_dir())]:
        _fsync_folder(sub)


def _fsync_folder(folder: pathlib.Path) -> None:
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError as error:  # some file systems cannot fsync a directory
        if error.errno not in (errno.EINVAL, errno.EBADF, errno.ENOTSUP):
            raise
    finally:
        os.close(fd)


def check_folder(directory: str | pathlib.Path, name: str = "directory") -> pathlib.Path:
    """pathlib.Path(directory); ValueError naming `name` when it, or a parent, is not a folder."""
    out = pathlib.Path(directory)
    for folder in (out, *out.parents):
        if folder.exists():
            if not folder.is_dir():
                raise ValueError(f"{name}: {str(folder)!r} exists and is not a directory")
            break
    return out


def output_folder(directory: str | pathlib.Path, name: str = "directory") -> pathlib.Path:
    """The folder the exports go to, made if missing; ValueError when a file is in the way."""
    out = check_folder(directory, name)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except FileExistsError:  # a parent is a file
        raise ValueError(f"{name}: cannot make the directory {str(out)!r}: a parent is a file"
                         ) from None
    return out
