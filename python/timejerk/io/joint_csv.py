"""The CSV joint-path reader: one waypoint per row, bounded while it reads.

- Blank lines and lines starting with ``#`` are skipped.
- The first row is a header when every cell is recognisably a name (``is_joint_name``: a letter or
  ``_`` first, then letters, digits, ``_ . / : -``; no number). A first row that mixes names and
  numbers, or holds a cell that is neither (``1.3x``, a NUL byte), is a ValueError naming the
  line and column, never silently a header.
- Every other cell is read by ``timejerk.io.values.cell`` (a finite decimal number), else a
  ValueError naming the file, line and column.
- At most ``MAX_ROWS`` rows and ``MAX_COLUMNS`` columns: refused as soon as the row past the
  cap is seen, before the rest is parsed, so the work is bounded by the caps and the file size
  (``timejerk.io.reading.MAX_BYTES``).
"""

from __future__ import annotations

import csv
import io
import pathlib
import string

import numpy as np

from timejerk.errors import shown
from timejerk.io.reading import read_file
from timejerk.io.values import cell, is_cell_number

MAX_ROWS = 100_001     # a task's waypoint cap (N <= 100,000 intervals)
MAX_COLUMNS = 512      # t + 4 x 127 joints of an export; far beyond any arm
_NAME_FIRST = string.ascii_letters + "_"
_NAME_REST = _NAME_FIRST + string.digits + "./:-"
TIME_COLUMNS = ("t", "time", "time_from_start")
_ROW = string.digits + "eE+-., \t"  # the characters of a row float() reads as cell() does


def is_joint_name(text: str) -> bool:
    """A letter or _ first, then letters, digits, _ . / : - (at most 256 characters)."""
    return 0 < len(text) <= 256 and text[0] in _NAME_FIRST and not text.strip(_NAME_REST)


def _header(path: pathlib.Path, line: int, cells: list[str]) -> list[str] | None:
    """The names of a header row, None for a row of numbers; ValueError for anything else."""
    numbers = [is_cell_number(c) for c in cells]
    if all(numbers):
        return None
    names = [c.strip() for c in cells]
    if any(numbers):  # a data row with a bad cell
        column = numbers.index(False)
        raise ValueError(f"{path}: line {line} column {column + 1}: {shown(names[column])} is not "
                         "a number (a header row names every column, a data row holds only "
                         "numbers)")
    for column, text in enumerate(names, start=1):
        if not is_joint_name(text):
            raise ValueError(f"{path}: line {line} column {column}: {shown(text)} is neither a "
                             "number nor a joint name (a header row names every column, a data "
                             "row holds only numbers)")
    return names


def read_csv(path: pathlib.Path) -> tuple[np.ndarray, list[str] | None, np.ndarray | None]:
    """(positions (M, n) [rad], header names or None, times (M,) [s] or None) of a CSV file."""
    text = read_file(path, "joint path")
    reader = csv.reader(io.StringIO(text))
    header: list[str] | None = None
    width = -1
    values: list[list[float]] = []
    lines: list[int] = []
    try:
        for cells in reader:
            if not cells or not any(c.strip() for c in cells) or \
                    cells[0].lstrip().startswith("#"):
                continue
            line = reader.line_num
            if len(cells) > MAX_COLUMNS:
                raise ValueError(f"{path}: line {line} has {len(cells)} columns, more than the "
                                 f"{MAX_COLUMNS} allowed")
            if width < 0:
                width = len(cells)
                header = _header(path, line, cells)
                if header is not None:
                    continue
            if len(cells) != width:
                raise ValueError(f"{path}: line {line} has {len(cells)} columns, expected {width}")
            if len(values) == MAX_ROWS:
                raise ValueError(f"{path}: more than {MAX_ROWS} waypoint rows (line {line}); "
                                 "thin the path first (a task takes at most 100,000 intervals)")
            try:  # the fast path: only digits, signs, points, exponents; float() in C
                if ",".join(cells).strip(_ROW):
                    raise ValueError
                values.append(list(map(float, cells)))
            except ValueError:  # the cell to blame, by the one number reader
                values.append([cell(c, f"{path}: line {line} column {k}")
                               for k, c in enumerate(cells, start=1)])
            lines.append(line)
    except csv.Error as error:  # a field beyond csv's limit, a NUL byte, ...
        raise ValueError(f"{path}: line {reader.line_num + 1}: not valid CSV ({error})") from None
    if not values:
        raise ValueError(f"{path}: no waypoints")
    data = np.array(values, dtype=float).reshape(len(values), width)
    bad = np.argwhere(~np.isfinite(data))
    if len(bad):  # beyond float range (1e400): float() gave inf
        i, j = bad[0]
        raise ValueError(f"{path}: line {lines[i]} column {j + 1}: the number is beyond float "
                         f"range (|x| <= 1.8e308)")
    times = None
    if header and header[0].lower() in TIME_COLUMNS:
        times, data, header = data[:, 0], data[:, 1:], header[1:]
        exported = [h for h in header if h.startswith(("qd", "qdd", "qddd"))]
        if exported:  # a timejerk export: positions q1..qn in the robot's joint order
            data = data[:, :len(header) - len(exported)]
            header = None
    if header is not None and len(set(header)) != len(header):
        twice = sorted({h for h in header if header.count(h) > 1})
        raise ValueError(f"{path}: the header must name every column once; "
                         f"{shown(twice[0])} appears twice")
    return data, header, times
