"""A forgiving CSV time-history reader: any delimiter, comments, a units row, bad cells.

The first non-comment row is the header. A second row that is mostly non-numeric is
taken as a units row (``s, ft, kt, deg ...``). Cells that are not numbers become NaN;
short rows are padded with NaN and long rows cut; each problem is counted and reported.
Files that are binary, empty or have no numeric rows raise :class:`UnreadableError`.
"""

from __future__ import annotations

import csv
import io
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from agility_sim.input_files import MAX_CSV_BYTES, InputFileError, read_bytes

from agility_metrics.reduction.errors import UnreadableError

_MAX_ISSUES_LISTED = 5


@dataclass
class CsvTable:
    """The numeric content of a CSV file."""

    path: str
    columns: dict[str, np.ndarray]
    units: dict[str, str] = field(default_factory=dict)
    issues: list[str] = field(default_factory=list)

    @property
    def rows(self) -> int:
        return len(next(iter(self.columns.values()))) if self.columns else 0


def _is_number(cell: str) -> bool:
    try:
        float(cell)
    except ValueError:
        return False
    return True


def _parse_float(cell: str) -> float:
    try:
        return float(cell)
    except ValueError:
        return float("nan")


def read_csv(path: str | Path, data: bytes | None = None) -> CsvTable:
    """Read a CSV time history; UnreadableError (one line) if it is not one."""
    p = Path(path)
    if data is None:
        try:
            data = read_bytes(p, "CSV file", MAX_CSV_BYTES)
        except InputFileError as exc:
            raise UnreadableError(str(exc)) from None
    if not data.strip():
        raise UnreadableError(f"{p}: empty file")
    if b"\x00" in data[:65536]:
        raise UnreadableError(f"{p}: binary file, not a bag (no MCAP/SQLite signature) "
                              "and not a CSV")
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError:
        text = data.decode("latin-1")
    lines = [ln for ln in text.splitlines() if ln.strip() and not ln.lstrip().startswith("#")]
    if len(lines) < 2:
        raise UnreadableError(f"{p}: not a CSV time history (fewer than two rows)")
    try:
        dialect = csv.Sniffer().sniff("\n".join(lines[:20]), delimiters=",;\t|")
        delim = dialect.delimiter
    except csv.Error:
        delim = "," if "," in lines[0] else ("\t" if "\t" in lines[0] else ";")
    rows = list(csv.reader(io.StringIO("\n".join(lines)), delimiter=delim))
    header = [h.strip() for h in rows[0]]
    if len(header) < 2 or sum(_is_number(h) for h in header) > len(header) // 2:
        raise UnreadableError(f"{p}: not a CSV time history (no header row of column names)")
    issues: list[str] = []
    seen: dict[str, int] = {}
    for i, h in enumerate(header):
        if not h:
            header[i] = h = f"column_{i + 1}"
        if h in seen:
            issues.append(f"duplicate column {h!r}; the first one is used")
        seen.setdefault(h, i)
    body = rows[1:]
    units: dict[str, str] = {}
    if body and sum(not _is_number(c) for c in body[0] if c.strip()) > len(header) // 2:
        units = {h: c.strip() for h, c in zip(header, body[0], strict=False) if c.strip()}
        body = body[1:]
    ncol = len(header)
    short = long = 0
    first_bad: list[int] = []
    fixed = []
    for k, r in enumerate(body):
        if len(r) < ncol:
            short += 1
            if len(first_bad) < _MAX_ISSUES_LISTED:
                first_bad.append(k)
            r = r + [""] * (ncol - len(r))
        elif len(r) > ncol:
            long += 1
            r = r[:ncol]
        fixed.append(r)
    if not fixed:
        raise UnreadableError(f"{p}: not a CSV time history (no data rows)")
    try:
        mat = np.array(fixed, dtype=float)
        bad_cells = 0
    except ValueError:
        mat = np.array([[_parse_float(c) for c in r] for r in fixed], dtype=float)
        bad_cells = int(np.isnan(mat).sum())
    if not np.isfinite(mat).any():
        raise UnreadableError(f"{p}: not a CSV time history (no numeric cells)")
    if short:
        issues.append(f"{short} short rows (truncated?) padded with NaN, first at data row "
                      f"{first_bad[0] + 1}")
    if long:
        issues.append(f"{long} rows with extra cells; extra cells ignored")
    if bad_cells:
        issues.append(f"{bad_cells} cells are not numbers (read as NaN)")
    cols = {h: mat[:, i] for h, i in seen.items()}
    return CsvTable(str(p), cols, units, issues)
