"""The thesis's Tables 2-33 (Fox 1991, Chapter III and Appendix B), parsed from their data file.

The tables are kept in ``thesis_tables.txt`` (package data beside this module) in the
thesis's own layout: the same rows, columns, printed digits and units (ft, s, deg, KCAS).
They were taken from the OCR text of the thesis (lines 637-1560); every departure from that
text is an ``@note`` of its table. The file is parsed once, at import, into
:class:`ThesisTable`.

Two views of every table (:data:`VIEWS`): ``"printed"``, the cells as the thesis prints
them (a lost cell has no value), and ``"reconstructed"``, with the cells that the thesis's
own other tables show to be misprinted or lost replaced by the value they imply (each with
its evidence, :class:`Reconstruction`). Comparisons are made against both.

Format of the data file (``#`` starts a comment line):

``@table N kind=K [traj=T] [mach=M] | title | condition``
    kind: ``metric`` (Tables 2, 7-22), ``slopes`` (3-6), ``trajectory`` (23-28, 33),
    ``control`` (29-32). ``traj`` is the trajectory whose initial condition it belongs to.
``@note text``
    a remark on the table (an OCR loss, a thesis inconsistency).
``@block variation=V | header`` / ``@block metric=KEY scale=S units=U | header`` /
``@block section=metrics|trajectory | header``
    a block of rows under the thesis's header. In a ``metric=`` block (Dorn, Tables 17-19)
    the rows are the variations and ``scale`` is the printed factor (x 10^-5 etc.).
``@columns -10 -5 0 5 10`` or ``@columns key=label; key=label``
    the columns of this block and the following ones: variation levels in %, or the
    slope columns of Tables 3-6.
``key | label | units | cell cell ...``
    a row: its key (metric, trajectory output, or variation in a ``metric=`` block), the
    thesis's label and units, and its cells. ``-`` is the thesis's dash (no value), ``?``
    a cell lost in the OCR text, ``a/b`` or ``a/b/c`` a composite cell (Table 13's TR/M,
    Tables 14-16's M_end/M_corner V/Vc); the value of a composite cell is its first part
    for two parts and its last (the ratio) for three.
``@reconstructed row=KEY [block=V] column=C value=X | evidence``
    the value the thesis's other tables imply for one cell of this table (the printed cell
    is kept); ``block`` names the row's block variation where the key repeats.
``@duplicate row=KEY column=C of=C2 | reason``
    a slope cell that repeats another column's cell rather than fitting its own data
    (Table 6's trajectory-3 columns); comparisons count it once.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from importlib import resources

LEVELS_DESIGN_PCT = (-10.0, -5.0, 0.0, 5.0, 10.0)
LEVELS_CONTROL_PCT = (-50.0, -25.0, 0.0, 25.0, 50.0)
DESIGN_MODES = ("tw_w_fixed", "tw_thrust_fixed", "ws_w_fixed", "ws_s_fixed")
CONTROL_MODES = ("g_onset", "roll_rate", "power_time")
#: the columns of Table 6: (trajectory, control-rate variation)
CONTROL_COLUMNS = {"t1_g_onset": (1, "g_onset"), "t2_roll_rate": (2, "roll_rate"),
                   "t3_g_onset": (3, "g_onset"), "t3_power_time": (3, "power_time")}
MODE_LABELS = {
    "tw_w_fixed": "T/W (Wt = 20000 lbs)", "tw_thrust_fixed": "T/W (Fn = const)",
    "ws_w_fixed": "W/S (Wt = 20000 lbs)", "ws_s_fixed": "W/S (S = 300 ft^2)",
    "g_onset": "G-onset rate", "roll_rate": "Roll rate", "power_time": "Power transition time",
}
#: Tables 3-5 belong to trajectories 1-3; their metrics are at that trajectory's initial Mach
SLOPE_TABLE_OF_TRAJECTORY = {1: 3, 2: 4, 3: 5}
CONTROL_SLOPE_TABLE = 6
#: the two views of the thesis's tables: as printed, and with the reconstructed cells
VIEWS = ("printed", "reconstructed")
DATA_FILE = "thesis_tables.txt"


@dataclass(frozen=True)
class Reconstruction:
    """A cell whose printed value the thesis's own other tables contradict (or lost)."""

    table: int
    key: str  #: row key
    variation: str | None  #: the row's block variation (None: slope tables)
    column: str  #: level % (as printed in ``@columns``) or slope-column key
    printed_text: str  #: the cell as printed (``?``: lost)
    printed: float | None
    value: float  #: the value the evidence implies
    evidence: str


@dataclass(frozen=True)
class Duplicate:
    """A slope cell of Table 6 that repeats another column's cell."""

    table: int
    key: str
    column: str
    of: str  #: the column it repeats
    reason: str


@dataclass(frozen=True)
class Row:
    """One printed row. ``values`` are floats in the thesis's printed units (None: no value)."""

    key: str  #: metric or output key (in a ``metric=`` block: the variation)
    label: str
    units: str
    cells: tuple[str, ...]  #: the cells as printed
    values: tuple[float | None, ...]
    parts: tuple[tuple[float, ...] | None, ...]  #: composite cells split, else None
    #: per cell, the reconstructed value (None: the printed one stands)
    reconstructed: tuple[float | None, ...] = ()

    def value_in(self, view: str) -> tuple[float | None, ...]:
        """The row's values in ``view`` ("printed" or "reconstructed")."""
        if view == "printed" or not self.reconstructed:
            return self.values
        return tuple(v if r is None else r
                     for v, r in zip(self.values, self.reconstructed, strict=True))


@dataclass(frozen=True)
class Block:
    """Rows under one header. ``columns`` are level % (as text) or slope-column keys."""

    header: str
    columns: tuple[str, ...]
    column_labels: tuple[str, ...]
    rows: tuple[Row, ...]
    variation: str | None = None  #: the design/control variation of every row
    metric: str | None = None  #: Dorn blocks: the metric of every row (rows are variations)
    section: str | None = None  #: slope tables: "metrics" or "trajectory"
    scale: float = 1.0  #: printed value x scale = value in the units of ``units``
    units: str = ""

    @property
    def levels_pct(self) -> tuple[float, ...]:
        return tuple(float(c) for c in self.columns)

    def entries(self):
        """(metric, variation, row) for each row, whichever way the block is keyed."""
        for r in self.rows:
            if self.metric is not None:
                yield self.metric, r.key, r
            else:
                yield r.key, self.variation, r


@dataclass(frozen=True)
class ThesisTable:
    number: int
    kind: str
    title: str
    condition: str
    blocks: tuple[Block, ...]
    trajectory: int | None = None
    mach: float | None = None
    notes: tuple[str, ...] = field(default_factory=tuple)
    reconstructions: tuple[Reconstruction, ...] = ()
    duplicates: tuple[Duplicate, ...] = ()

    def row(self, metric: str, variation: str | None = None) -> tuple[Block, Row]:
        """The (block, row) of ``metric`` under ``variation`` (the first match)."""
        for b in self.blocks:
            for m, v, r in b.entries():
                if m == metric and (variation is None or v == variation):
                    return b, r
        raise KeyError(f"Table {self.number}: no row {metric!r} for {variation!r}")

    def keys(self) -> list[tuple[str, str | None]]:
        """(metric, variation) of every row, in print order (duplicates kept once)."""
        seen: list[tuple[str, str | None]] = []
        for b in self.blocks:
            for m, v, _ in b.entries():
                if (m, v) not in seen:
                    seen.append((m, v))
        return seen


def _cell(text: str) -> tuple[float | None, tuple[float, ...] | None]:
    if text in ("-", "?"):
        return None, None
    if "/" in text:
        parts = tuple(float(p) for p in text.split("/"))
        return (parts[-1] if len(parts) == 3 else parts[0]), parts
    return float(text), None


def _attrs(text: str) -> dict[str, str]:
    return dict(item.split("=", 1) for item in text.split())


def _parse(text: str) -> dict[int, ThesisTable]:
    """The tables of the data file's ``text`` (printed cells; reconstructions attached)."""
    tables: dict[int, ThesisTable] = {}
    cur: dict | None = None
    blocks: list[dict] = []
    columns: tuple[tuple[str, ...], tuple[str, ...]] = ((), ())

    def close() -> None:
        if cur is None:
            return
        built = tuple(Block(b["header"], b["columns"][0], b["columns"][1], tuple(b["rows"]),
                            b.get("variation"), b.get("metric"), b.get("section"),
                            float(b.get("scale", 1.0)), b.get("units", "")) for b in blocks)
        t = ThesisTable(cur["number"], cur["kind"], cur["title"], cur["condition"], built,
                        cur.get("traj"), cur.get("mach"), tuple(cur["notes"]),
                        duplicates=tuple(cur["duplicates"]))
        tables[cur["number"]] = _attach(t, cur["recon"])

    for n_line, raw in enumerate(text.strip().splitlines(), start=1):
        line = raw.strip()
        if not line or line.startswith("#"):
            continue
        if line.startswith("@table "):
            close()
            head, title, condition = (p.strip() for p in line[7:].split("|"))
            num, *rest = head.split()
            a = _attrs(" ".join(rest))
            cur = {"number": int(num), "kind": a["kind"], "title": title,
                   "condition": condition, "notes": [], "recon": [], "duplicates": [],
                   "traj": int(a["traj"]) if "traj" in a else None,
                   "mach": float(a["mach"]) if "mach" in a else None}
            blocks = []
            columns = ((), ())
        elif line.startswith("@note "):
            cur["notes"].append(line[6:])
        elif line.startswith("@reconstructed "):
            head, evidence = line[15:].split("|", 1)
            cur["recon"].append((_attrs(head), evidence.strip(), n_line))
        elif line.startswith("@duplicate "):
            head, reason = line[11:].split("|", 1)
            a = _attrs(head)
            cur["duplicates"].append(Duplicate(cur["number"], a["row"], a["column"], a["of"],
                                               reason.strip()))
        elif line.startswith("@block "):
            head, header = line[7:].split("|", 1)
            blocks.append({**_attrs(head), "header": header.strip(), "rows": [],
                           "columns": columns})
        elif line.startswith("@columns "):
            body = line[9:]
            if "=" in body:
                pairs = [p.split("=", 1) for p in body.split(";")]
                columns = (tuple(k.strip() for k, _ in pairs), tuple(v.strip() for _, v in pairs))
            else:
                columns = (tuple(body.split()), tuple(body.split()))
            blocks[-1]["columns"] = columns
        else:
            key, label, units, cells = (p.strip() for p in line.split("|"))
            toks = tuple(cells.split())
            b = blocks[-1]
            if len(toks) != len(b["columns"][0]):
                raise ValueError(f"thesis table {cur['number']}: row {key!r} has {len(toks)} "
                                 f"cells for {len(b['columns'][0])} columns")
            vals, parts = zip(*(_cell(t) for t in toks), strict=True)
            b["rows"].append(Row(key, label, "" if units == "-" else units, toks, vals, parts))
    close()
    return tables


def _attach(t: ThesisTable, recon: list[tuple[dict, str, int]]) -> ThesisTable:
    """``t`` with each ``@reconstructed`` cell set on its row (the printed cell is kept)."""
    if not recon:
        return t
    blocks = list(t.blocks)
    found: list[Reconstruction] = []
    for a, evidence, n_line in recon:
        key, column, variation = a["row"], a["column"], a.get("block")
        hits = [(i, j) for i, b in enumerate(blocks) for j, r in enumerate(b.rows)
                if r.key == key and (variation is None or b.variation == variation)
                and column in b.columns]
        if len(hits) != 1:
            raise ValueError(f"thesis table {t.number}, data line {n_line}: @reconstructed "
                             f"{key!r} {variation!r} {column!r} matches {len(hits)} cells")
        i, j = hits[0]
        b, r = blocks[i], blocks[i].rows[j]
        k = b.columns.index(column)
        rec = list(r.reconstructed or (None,) * len(r.cells))
        rec[k] = float(a["value"])
        rows = list(b.rows)
        rows[j] = dataclasses.replace(r, reconstructed=tuple(rec))
        blocks[i] = dataclasses.replace(b, rows=tuple(rows))
        found.append(Reconstruction(t.number, key, b.variation, column, r.cells[k], r.values[k],
                                    float(a["value"]), evidence))
    return dataclasses.replace(t, blocks=tuple(blocks), reconstructions=tuple(found))


def _view(t: ThesisTable, view: str) -> ThesisTable:
    """``t`` with each row's values in ``view``."""
    if view == "printed" or not t.reconstructions:
        return t
    blocks = tuple(dataclasses.replace(b, rows=tuple(
        dataclasses.replace(r, values=r.value_in(view)) for r in b.rows)) for b in t.blocks)
    return dataclasses.replace(t, blocks=blocks)


def _load() -> dict[int, ThesisTable]:
    text = resources.files(__package__).joinpath(DATA_FILE).read_text(encoding="utf-8")
    return _parse(text)


TABLES: dict[int, ThesisTable] = _load()
#: the tables in each view (``TABLES`` is the printed view)
TABLE_VIEWS: dict[str, dict[int, ThesisTable]] = {
    "printed": TABLES, "reconstructed": {n: _view(t, "reconstructed") for n, t in TABLES.items()}}


def _check_view(view: str) -> None:
    if view not in VIEWS:
        raise ValueError(f"unknown view {view!r} (one of {', '.join(VIEWS)})")


def thesis_table(number: int, view: str = "printed") -> ThesisTable:
    """Thesis Table ``number`` (2-33) in ``view`` ("printed" or "reconstructed")."""
    _check_view(view)
    try:
        return TABLE_VIEWS[view][number]
    except KeyError:
        raise KeyError(f"the thesis has no Table {number} here (2-33)") from None


def thesis_series(number: int, metric: str, variation: str,
                  view: str = "printed") -> tuple[float | None, ...]:
    """The values of ``metric`` under ``variation`` in Table ``number`` (by level)."""
    return thesis_table(number, view).row(metric, variation)[1].values


def thesis_slope(number: int, key: str, column: str, view: str = "printed") -> float | None:
    """A slope of Tables 3-6: row ``key`` (metric or trajectory output), column key."""
    t = thesis_table(number, view)
    for b in t.blocks:
        for r in b.rows:
            if r.key == key:
                return r.values[b.columns.index(column)]
    raise KeyError(f"Table {number}: no slope row {key!r}")


def reconstructions() -> list[Reconstruction]:
    """Every reconstructed cell of Tables 2-33, in table order."""
    return [r for _, t in sorted(TABLES.items()) for r in t.reconstructions]


def duplicate_cells() -> set[tuple[int, str, str]]:
    """(table, row key, column) of the slope cells that repeat another column's cell."""
    return {(d.table, d.key, d.column) for t in TABLES.values() for d in t.duplicates}
