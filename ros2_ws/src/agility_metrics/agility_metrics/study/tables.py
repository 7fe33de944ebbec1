"""Markdown and CSV writers of Tables 2-33 with the thesis's rows and columns.

Each table is written three ways beside each other: ours in the thesis's layout, the
thesis's (as printed), and the difference in % of the thesis's value. Tables 3-6 (slopes)
carry R^2 and the residuals beside each slope.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

from agility_metrics.study.fit import Fit, signs_agree
from agility_metrics.study.layout import SlopeKey
from agility_metrics.study.results import ResultSet
from agility_metrics.study.thesis_tables import Block, Row, ThesisTable

SLOPE_TABLES = (3, 4, 5, 6)


def decimals_of(text: str) -> int:
    """Digits after the point of a printed cell (composite: of its last part)."""
    last = text.split("/")[-1]
    return len(last.split(".")[1]) if "." in last else 0


def fmt(v: float | None, decimals: int) -> str:
    if v is None or not math.isfinite(v):
        return "—"
    return f"{v:.{decimals}f}"


def fmt_parts(parts: tuple[float, ...] | None, like: str) -> str:
    """A composite cell printed like the thesis's (``a/b`` or ``a/b c``)."""
    if not parts:
        return "—"
    texts = like.split("/")
    out = [f"{p:.{decimals_of(t)}f}" for p, t in zip(parts, texts, strict=False)]
    return "/".join(out) if len(out) == 2 else f"{out[0]}/{out[1]} {out[2]}"


def thesis_text(cell: str) -> str:
    """A transcribed cell as the thesis prints it (``a/b/c`` -> ``a/b c``)."""
    parts = cell.split("/")
    return f"{parts[0]}/{parts[1]} {parts[2]}" if len(parts) == 3 else cell


def diff_pct(ours: float | None, thesis: float | None) -> float | None:
    if ours is None or thesis is None or thesis == 0.0:
        return None
    return 100.0 * (ours / thesis - 1.0)


def part_diffs(ours: tuple[float, ...] | None,
               thesis: tuple[float, ...] | None) -> list[float | None]:
    """The % difference of each part of a composite cell (None where one is missing)."""
    if not thesis:
        return []
    ours = ours or (None,) * len(thesis)
    return [diff_pct(o, t) for o, t in zip(ours, thesis, strict=True)]


# ---- value tables (2, 7-33) ------------------------------------------------------------
def our_cells(res: ResultSet, t: ThesisTable, b: Block, r: Row) -> list[tuple[float | None, str]]:
    """Our (value in printed units, printed text) of each cell of a thesis row."""
    out = []
    for lv, like in zip(b.levels_pct, r.cells, strict=True):
        metric, variation = (b.metric, r.key) if b.metric else (r.key, b.variation)
        v = res.value(t.number, metric, variation, lv)
        v = None if v is None else v / b.scale
        if "/" in like:
            out.append((v, fmt_parts(res.parts(t.number, metric, variation, lv), like)))
        else:
            dec = decimals_of(like) if like not in ("?", "-") else 3
            out.append((v, fmt(v, dec)))
    return out


def _md_table(header: list[str], rows: list[list[str]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(lines)


def _value_sections(res: ResultSet, t: ThesisTable):
    """(block header, columns, rows of (label, ours cells, thesis cells, diff cells))."""
    for b in t.blocks:
        rows = []
        for r in b.rows:
            ours = our_cells(res, t, b, r)
            diffs = [fmt(diff_pct(o[0], th), 1) for o, th in zip(ours, r.values, strict=True)]
            if any(p is not None for p in r.parts):
                # a composite cell: every part compared (e.g. Table 13's TR and its Mach)
                metric, variation = (b.metric, r.key) if b.metric else (r.key, b.variation)
                diffs = ["/".join(fmt(d, 1) for d in part_diffs(
                    res.parts(t.number, metric, variation, lv), th))
                    for lv, th in zip(b.levels_pct, r.parts, strict=True)]
            th_txt = [thesis_text(c) for c in r.cells]
            for k, rv in enumerate(r.reconstructed):
                if rv is not None:  # a reconstructed cell: printed, reconstructed; both diffs
                    th_txt[k] += f" (reconstructed {rv:g})"
                    diffs[k] += f" ({fmt(diff_pct(ours[k][0], rv), 1)})"
            label = f"{r.label}" + (f" [{r.units}]" if r.units and r.units not in r.label else "")
            rows.append((label, [o[1] for o in ours], th_txt, diffs, ours, r))
        yield b, rows


def _notes_md(t: ThesisTable) -> list[str]:
    """The table's notes, reconstructed cells (with their evidence) and duplicated cells."""
    md = [f"> Thesis note: {n}" for n in t.notes]
    for rc in t.reconstructions:
        where = f"{rc.key} / {rc.variation + ' / ' if rc.variation else ''}{rc.column}"
        md.append(f"> Reconstructed cell {where}: printed {rc.printed_text}, reconstructed "
                  f"{rc.value:g}. Evidence: {rc.evidence}")
    for d in t.duplicates:
        md.append(f"> Duplicated cell {d.key} / {d.column} (repeats {d.of}): {d.reason}")
    return md


def _write_md_csv(out_dir: Path, number: int, md: list[str], header: list[str],
                  rows: list[list]) -> tuple[Path, Path]:
    """Write ``table_NN.md`` and ``table_NN.csv`` into ``out_dir``; return both paths."""
    out_dir.mkdir(parents=True, exist_ok=True)
    p_md = out_dir / f"table_{number:02d}.md"
    p_md.write_text("\n".join(md) + "\n")
    p_csv = out_dir / f"table_{number:02d}.csv"
    with p_csv.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    return p_md, p_csv


def _not_computed(missing: int, cells: int, note: str) -> list[str]:
    """The table's line on what it could not compute (empty when it computed everything)."""
    if not missing:
        return []
    return ["", f"Not computed (—): {missing} of our {cells} cells that the thesis prints"
                + (f"; {note}" if note else "") + "."]


def write_value_table(res: ResultSet, t: ThesisTable, out_dir: Path,
                      note: str = "") -> tuple[Path, Path]:
    """table_NN.md (ours | thesis | Δ%) and table_NN.csv (long format) for a value table;
    ``note`` says why cells may be missing (e.g. runs absent from the study)."""
    md = [f"# Table {t.number}. {t.title}", "", f"{t.condition}", ""]
    md += _notes_md(t)
    csv_rows = []
    cells = missing = 0
    for b, rows in _value_sections(res, t):
        header = ["Metric", *b.column_labels]
        scale = f" (printed x {b.scale:g} {b.units})" if b.scale != 1.0 else ""
        md += ["", f"## {b.header}{scale}", "", "**Ours**", "",
               _md_table(header, [[lab, *o] for lab, o, _, _, _, _ in rows]), "",
               "**Thesis**", "", _md_table(header, [[lab, *th] for lab, _, th, _, _, _ in rows]),
               "", "**Difference, % of the thesis**", "",
               _md_table(header, [[lab, *d] for lab, _, _, d, _, _ in rows])]
        for lab, o_txt, th_txt, _, ours, r in rows:
            metric, variation = (b.metric, r.key) if b.metric else (r.key, b.variation)
            for lv, ot, tt, (ov, _), tv in zip(b.levels_pct, o_txt, th_txt, ours, r.values,
                                               strict=True):
                d = diff_pct(ov, tv)
                cells += tv is not None
                missing += tv is not None and ov is None
                k = b.levels_pct.index(lv)
                pd = part_diffs(res.parts(t.number, metric, variation, lv), r.parts[k]) \
                    if r.parts[k] else []
                csv_rows.append([t.number, b.header, lab, metric, variation, lv, tt,
                                 "" if tv is None else tv, ot, "" if ov is None else ov,
                                 "" if d is None else round(d, 3),
                                 " ".join("" if x is None else f"{x:.3f}" for x in pd),
                                 "" if r.value_in("reconstructed")[k] == tv
                                 else r.value_in("reconstructed")[k]])
    md += _not_computed(missing, cells, note)
    return _write_md_csv(out_dir, t.number, md,
                         ["table", "block", "row", "metric", "variation", "level_pct",
                          "thesis_text", "thesis", "ours_text", "ours", "diff_pct",
                          "diff_parts_pct", "thesis_reconstructed"], csv_rows)


# ---- slope tables (3-6) ----------------------------------------------------------------
def write_slope_table(t: ThesisTable, ours: dict[SlopeKey, Fit], recomputed: dict[SlopeKey, Fit],
                      out_dir: Path, note: str = "") -> tuple[Path, Path]:
    """table_NN.md and .csv: our slope (R^2, residuals), the thesis's, and the thesis's
    recomputed from its own Appendix B, per cell; ``note`` as in write_value_table."""
    md = [f"# Table {t.number}. {t.title}", ""]
    md += _notes_md(t)
    csv_rows = []
    cells = missing = 0
    for b in t.blocks:
        header = ["Row", *b.column_labels]

        def cell(key: str, c: str, th: float | None, which: dict) -> str:
            f = which.get((t.number, key, c))
            if f is None:
                return "—"
            return f"{f.slope:.3f} (R² {f.r2:.2f})" if math.isfinite(f.r2) else f"{f.slope:.3f}"

        rows_o, rows_t, rows_s = [], [], []
        for r in b.rows:
            rows_o.append([r.label, *(cell(r.key, c, v, ours)
                                      for c, v in zip(b.columns, r.values, strict=True))])
            rows_t.append([r.label, *(c if rv is None else f"{c} (reconstructed {rv:g})"
                                      for c, rv in zip(r.cells, r.reconstructed or
                                                       (None,) * len(r.cells), strict=True))])
            signs = []
            for c, v in zip(b.columns, r.values, strict=True):
                f = ours.get((t.number, r.key, c))
                cells += v is not None
                missing += v is not None and f is None
                a = signs_agree(None if f is None else f.slope, v)
                signs.append("—" if a is None else ("yes" if a else "**no**"))
                rf = recomputed.get((t.number, r.key, c))
                csv_rows.append([t.number, b.section, r.key, r.label, c, "" if v is None else v,
                                 "" if rf is None else round(rf.slope, 4),
                                 "" if f is None else round(f.slope, 4),
                                 "" if f is None else round(f.r2, 4),
                                 "" if f is None else " ".join(f"{x:.3g}" for x in f.residuals),
                                 "" if a is None else int(a)])
            rows_s.append([r.label, *signs])
        md += ["", f"## {b.header}", "", "**Ours** (slope, R² of the fit through the origin)", "",
               _md_table(header, rows_o), "", "**Thesis**", "", _md_table(header, rows_t), "",
               "**Signs agree**", "", _md_table(header, rows_s)]
        res_lines = []
        for r in b.rows:
            for c in b.columns:
                f = ours.get((t.number, r.key, c))
                if f is not None:
                    pts = ", ".join(f"{x:+g}%: {e:+.3g}" for x, e in zip(f.x, f.residuals,
                                                                          strict=True))
                    res_lines.append(f"- {r.label}, {c}: {pts}")
        if res_lines:
            md += ["", "Residuals (% points) of our fits:", "", *res_lines]
    md += _not_computed(missing, cells, note)
    return _write_md_csv(out_dir, t.number, md,
                         ["table", "section", "key", "row", "column", "thesis",
                          "thesis_recomputed", "ours", "ours_r2", "ours_residuals",
                          "sign_agrees"], csv_rows)


def write_ours_layout(res: ResultSet, t: ThesisTable, out_dir: Path) -> Path:
    """table_NN_ours.csv: our values alone, in the thesis's rows and columns."""
    p = out_dir / f"table_{t.number:02d}_ours.csv"
    with p.open("w", newline="") as f:
        w = csv.writer(f)
        for b in t.blocks:
            w.writerow([b.header, *b.column_labels])
            for r in b.rows:
                w.writerow([r.label, *(txt for _, txt in our_cells(res, t, b, r))])
    return p

