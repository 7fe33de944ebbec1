"""The study's outputs from a set of run records: Tables 2-33, the correlation, the charts
and a comparison report (thesis value, ours, difference; slopes by sign and magnitude;
baselines; composite and reconstructed cells). The report's text is :mod:`report_md`.

Targets: the signs of >= 80 % of Tables 3-6's slopes agree; the baseline trajectory
outputs are within 10 %; 85 % of the non-trivial slopes within +-25 % (study.compare).
"""

from __future__ import annotations

import csv
import functools
import json
import math
from collections.abc import Sequence
from pathlib import Path

from agility_metrics.study import compare
from agility_metrics.study.causes import cause_of
from agility_metrics.study.charts import draw_figure, draw_parametric
from agility_metrics.study.compare import BASELINE_TOLERANCE, SIGN_TARGET  # noqa: F401
from agility_metrics.study.correlate import (
    APPLICABLE_DESIGN,
    Bar,
    Figure,
    figure_bars,
    figures,
)
from agility_metrics.study.figure_list import FIGURES as FIGURE_LIST
from agility_metrics.study.figure_list import chart_count
from agility_metrics.study.fit import Fit, fit_series, signs_agree
from agility_metrics.study.layout import (
    SlopeKey,
    slope_tables,
    thesis_series,
    thesis_series_view,
)
from agility_metrics.study.report_md import fmt_value, report_markdown
from agility_metrics.study.results import ResultSet
from agility_metrics.study.settings import TRAJECTORIES
from agility_metrics.study.summary import Summary
from agility_metrics.study.tables import (
    SLOPE_TABLES,
    decimals_of,
    diff_pct,
    part_diffs,
    write_ours_layout,
    write_slope_table,
    write_value_table,
)
from agility_metrics.study.thesis_tables import (
    DESIGN_MODES,
    LEVELS_DESIGN_PCT,
    SLOPE_TABLE_OF_TRAJECTORY,
    TABLES,
    reconstructions,
    thesis_slope,
    thesis_table,
)

#: (table, block variation) of each baseline column compared against the 10 % target
BASELINES = ((23, "tw_w_fixed"), (24, "tw_w_fixed"), (25, "tw_w_fixed"), (26, "g_onset"),
             (27, "roll_rate"), (28, "g_onset"), (28, "power_time"))


# ---- slopes and correlation ------------------------------------------------------------
def design_metric_slopes() -> dict[tuple[str, str], float]:
    """Slopes of the design metrics T/W and W/S under each design mode (same for both)."""
    d = [lv / 100.0 for lv in LEVELS_DESIGN_PCT]
    tw = {"tw_w_fixed": [1 + x for x in d], "tw_thrust_fixed": [1 + x for x in d],
          "ws_w_fixed": [1.0] * 5, "ws_s_fixed": [1 / (1 + x) for x in d]}
    ws = {"tw_w_fixed": [1.0] * 5, "tw_thrust_fixed": [1 / (1 + x) for x in d],
          "ws_w_fixed": [1 + x for x in d], "ws_s_fixed": [1 + x for x in d]}
    out = {}
    for m in DESIGN_MODES:
        out[("tw", m)] = fit_series(LEVELS_DESIGN_PCT, tw[m]).slope
        out[("ws", m)] = fit_series(LEVELS_DESIGN_PCT, ws[m]).slope
    return out


def _corr_key(key: str) -> str:
    return key.removesuffix("_inst").removesuffix("_sust")


def correlation_inputs(slopes: dict[SlopeKey, float], trajectory: int | None):
    """(metric slopes, trajectory slopes) keyed as :func:`figure_bars` wants them."""
    ms: dict[tuple[str, str], float] = {}
    ts: dict[tuple[str, str], float] = {}
    if trajectory is not None:
        n = SLOPE_TABLE_OF_TRAJECTORY[trajectory]
        for b in thesis_table(n).blocks:
            for r in b.rows:
                for c in b.columns:
                    a = slopes.get((n, r.key, c))
                    if a is None:
                        continue
                    (ts if b.section == "trajectory" else ms)[(_corr_key(r.key), c)] = a
        ms.update(design_metric_slopes())
    else:
        for b in thesis_table(6).blocks:
            for r in b.rows:
                for c in b.columns:
                    a = slopes.get((6, r.key, c))
                    if a is not None:
                        (ts if b.section == "trajectory" else ms)[(r.key, c)] = a
    return ms, ts


@functools.lru_cache(maxsize=1)
def thesis_slopes() -> dict[SlopeKey, float]:
    """Every printed slope of Tables 3-6 (do not modify the returned dict)."""
    out = {}
    for n in SLOPE_TABLES:
        for b in TABLES[n].blocks:
            for r in b.rows:
                for c, v in zip(b.columns, r.values, strict=True):
                    if v is not None:
                        out[(n, r.key, c)] = v
    return out


def figure_pairs(ours: dict[SlopeKey, Fit]) -> list[tuple[Figure, list[Bar], list[Bar]]]:
    th = thesis_slopes()
    mine = {k: f.slope for k, f in ours.items()}
    out = []
    for fig in figures():
        o = figure_bars(fig, *correlation_inputs(mine, fig.trajectory))
        t = figure_bars(fig, *correlation_inputs(th, fig.trajectory))
        out.append((fig, o, t))
    return out


# ---- the comparison -----------------------------------------------------------------------
def compare_signs(ours: dict[SlopeKey, Fit], s: Summary) -> None:
    th = thesis_slopes()
    for (n, key, c), v in th.items():
        f = ours.get((n, key, c))
        section = next(b.section for b in TABLES[n].blocks if any(r.key == key for r in b.rows))
        if f is None:
            s.missing_slopes += 1
            continue
        a = signs_agree(f.slope, v)
        if a is None:
            continue
        s.sign_cells += 1
        s.sign_agree += int(a)
        tot, ok = s.sign_by_table.get(n, (0, 0))
        s.sign_by_table[n] = (tot + 1, ok + int(a))
        tot, ok = s.sign_by_section.get(section, (0, 0))
        s.sign_by_section[section] = (tot + 1, ok + int(a))


def compare_magnitudes(ours: dict[SlopeKey, Fit], s: Summary) -> None:
    """Signs three ways and magnitudes in both views; the far slopes with their causes."""
    s.slopes = compare.comparison(ours)
    far: dict[tuple[int, str, str], dict] = {}
    for view in ("printed", "reconstructed"):
        for c in compare.outside(compare.slope_cells(ours, view)):
            k = (c.table, c.key, c.column)
            if k in far:
                far[k]["views"].append(view)
                continue
            cause = cause_of(*k)
            far[k] = {"table": c.table, "key": c.key, "column": c.column,
                      "family": c.family, "thesis": c.thesis, "ours": c.ours,
                      "ratio": c.ratio, "duplicate": c.duplicate, "views": [view],
                      "cause_kind": cause.kind if cause else None,
                      "cause": cause.text if cause else None}
    s.far_slopes = list(far.values())


def compare_baselines(res: ResultSet, s: Summary) -> None:
    for n, variation in BASELINES:
        t = thesis_table(n)
        block, _ = t.row("time", variation)
        for r in block.rows:
            th = r.values[block.levels_pct.index(0.0)]
            ours = res.value(n, r.key, variation, 0.0)
            d = diff_pct(ours, th)
            ok = d is not None and abs(d) <= 100 * BASELINE_TOLERANCE
            s.baseline_cells += 1
            s.baseline_within += int(ok)
            text = r.cells[block.levels_pct.index(0.0)]
            s.baseline_rows.append({"table": n, "variation": variation, "output": r.key,
                                    "label": r.label, "thesis": th, "thesis_text": text,
                                    "ours": ours, "format": f".{decimals_of(text) + 1}f",
                                    "diff_pct": d, "within": ok})


#: the parts of each composite row, as the thesis prints them
COMPOSITE_PARTS = {"classic_turn_rate_corner": ("TR", "M_corner"),
                   "eidetics_torsional_corner": ("TA", "M_corner"),
                   "eidetics_torsional_max": ("TA_max", "M_max"),
                   "kalviste_v_vc": ("M_end", "M_corner", "V/Vc")}


def compare_composite(res: ResultSet, s: Summary) -> None:
    """Every part of every composite cell against the thesis's: per (table, row, part) the
    count, mean, smallest and largest difference in %."""
    acc: dict[tuple[int, str, int], list[float]] = {}
    for n, t in sorted(TABLES.items()):
        if n in SLOPE_TABLES:
            continue
        for b in t.blocks:
            for r in b.rows:
                for lv, th in zip(b.levels_pct, r.parts, strict=True):
                    if not th:
                        continue
                    d = part_diffs(res.parts(n, r.key, b.variation, lv), th)
                    for i, x in enumerate(d):
                        acc.setdefault((n, r.key, i), [])
                        if x is not None:
                            acc[(n, r.key, i)].append(x)
    s.composite = []
    for (n, key, i), ds in acc.items():
        names = COMPOSITE_PARTS.get(key, ())
        s.composite.append({"table": n, "key": key, "part": i,
                            "name": names[i] if i < len(names) else str(i), "cells": len(ds),
                            "mean_diff_pct": sum(ds) / len(ds) if ds else None,
                            "min_diff_pct": min(ds) if ds else None,
                            "max_diff_pct": max(ds) if ds else None})


def compare_reconstructed(res: ResultSet, slopes: dict[SlopeKey, Fit], s: Summary) -> None:
    """Our value (or slope) of each reconstructed cell against the printed and the
    reconstructed one."""
    s.reconstructed_cells = []
    for rc in reconstructions():
        t = TABLES[rc.table]
        if rc.table in SLOPE_TABLES:
            f = slopes.get((rc.table, rc.key, rc.column))
            ours = None if f is None else f.slope
        else:
            b, _ = t.row(rc.key, rc.variation)
            ours = res.value(rc.table, rc.key, rc.variation, float(rc.column))
            ours = None if ours is None else ours / b.scale
        s.reconstructed_cells.append({
            "table": rc.table, "key": rc.key, "variation": rc.variation, "column": rc.column,
            "printed": rc.printed_text, "reconstructed": rc.value, "evidence": rc.evidence,
            "ours": ours, "diff_printed_pct": diff_pct(ours, rc.printed),
            "diff_reconstructed_pct": diff_pct(ours, rc.value)})


def thesis_consistency(view: str = "printed") -> list[dict]:
    """Slopes of Tables 3-6 that do not recompute from the thesis's own Appendix B (2 %),
    both read in ``view``."""
    rec = slope_tables(thesis_series_view(view))
    out = []
    for (n, key, c), f in rec.items():
        v = thesis_slope(n, key, c, view)
        if v is None:
            continue
        if abs(f.slope - v) > max(0.006, 0.02 * abs(v)):
            out.append({"table": n, "key": key, "column": c, "printed": v,
                        "recomputed": round(f.slope, 4)})
    return out


def thesis_slope_value(n: int, key: str, c: str) -> float | None:
    return thesis_slopes().get((n, key, c))


# ---- writing ----------------------------------------------------------------------------
#: Appendix C's first figure (Figs. 55-85: every metric on one plot per trajectory output)
FIRST_APPENDIX_C_FIGURE = 55


def _applies(fig: Figure, metric: str) -> bool:
    if fig.mode is None:
        return True
    return metric in APPLICABLE_DESIGN[fig.trajectory]


def write_correlation(pairs, out: Path, charts: bool = True) -> list[Path]:
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    pngs = []
    for fig, o, t in pairs:
        tb = {(b.metric, b.column): b for b in t}
        for b in o:
            tt = tb.get((b.metric, b.column))
            rows.append([fig.number, fig.title, b.column, b.metric, b.label,
                         int(_applies(fig, b.metric)), b.a_metric,
                         b.a_traj, b.required_pct, tt.a_metric if tt else "",
                         tt.a_traj if tt else "", tt.required_pct if tt else ""])
        if charts:
            pngs.append(draw_figure(fig, o, t, out / "charts" / f"figure_{fig.number:02d}.png"))
            if fig.all_metrics and fig.number >= FIRST_APPENDIX_C_FIGURE:
                # our subset view beside the thesis's all-metrics plot
                keep = set(APPLICABLE_DESIGN[fig.trajectory])
                pngs.append(draw_figure(
                    fig, [b for b in o if b.metric in keep], [b for b in t if b.metric in keep],
                    out / "charts" / f"figure_{fig.number:02d}_applicable.png",
                    "\n(ours: only the metrics that apply to the trajectory)"))
    with (out / "correlation.csv").open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["figure", "title", "column", "metric", "label", "applicable", "a_metric",
                    "a_traj",
                    "required_pct", "thesis_a_metric", "thesis_a_traj", "thesis_required_pct"])
        for r in rows:
            w.writerow(["" if isinstance(x, float) and not math.isfinite(x) else x for x in r])
    md = ["# Correlation (eq. 14): required % change in each metric", "",
          "required %Δmetric = (a_metric / a_traj) x desired %Δtraj. 'undefined' where a "
          "slope is missing or the trajectory slope is 0.", ""]
    for fig, o, t in pairs:
        tb = {(b.metric, b.column): b for b in t}
        md += [f"## Figure {fig.number}. {fig.title}", "",
               "| Metric | Column | a_metric | a_traj | required % (ours) | required % (thesis) |",
               "|---|---|---|---|---|---|"]
        for b in o:
            tt = tb.get((b.metric, b.column))
            na = "" if _applies(fig, b.metric) else " (does not apply)"
            md.append(f"| {b.label}{na} | {b.column} | {fmt_value(b.a_metric, '.3f')} | "
                      f"{fmt_value(b.a_traj, '.3f')} | {fmt_value(b.required_pct)} | "
                      f"{fmt_value(tt.required_pct if tt else None)} |")
        if charts:
            md += ["", f"![Figure {fig.number}](charts/figure_{fig.number:02d}.png)"]
            if fig.all_metrics and fig.number >= FIRST_APPENDIX_C_FIGURE:
                md += ["", f"Ours, applicable metrics only: "
                       f"![Figure {fig.number}, applicable](charts/figure_{fig.number:02d}"
                       "_applicable.png)"]
        md.append("")
    (out / "correlation.md").write_text("\n".join(md))
    return pngs


def build_report(res: ResultSet, out: str | Path, charts: bool = True,
                 missing_runs: Sequence[str] = ()) -> Summary:
    """Write tables/, correlation.{md,csv}, charts/, report.md and summary.json under ``out``;
    ``missing_runs`` are the study's runs absent from ``res`` (named in every table that
    misses cells, and in the report)."""
    out = Path(out)
    tdir = out / "tables"
    ours = slope_tables(res.series)
    recomputed = slope_tables(thesis_series)
    note = (f"{len(missing_runs)} runs of the study are missing: {', '.join(missing_runs)}"
            if missing_runs else "")
    for n, t in sorted(TABLES.items()):
        if n in SLOPE_TABLES:
            write_slope_table(t, ours, recomputed, tdir, note)
        else:
            write_value_table(res, t, tdir, note)
            write_ours_layout(res, t, tdir)
    s = Summary(runs=len(res.records), failed=[f"{r.spec.run_id}: {r.reason}"
                                               for r in res.failed()],
                missing_runs=list(missing_runs))
    compare_signs(ours, s)
    compare_magnitudes(ours, s)
    compare_baselines(res, s)
    compare_composite(res, s)
    compare_reconstructed(res, ours, s)
    s.thesis_inconsistent = thesis_consistency()
    s.thesis_inconsistent_reconstructed = thesis_consistency("reconstructed")
    s.mitchell = mitchell_rows(res)
    s.figures = figure_summary()
    write_correlation(figure_pairs(ours), out, charts)
    if charts:
        draw_parametric(res.series, thesis_series, out / "charts" / "figure_50.png",
                        out / "charts" / "figure_51.png")
    (out / "summary.json").write_text(json.dumps(s.to_json(), indent=1, default=str))
    (out / "report.md").write_text(report_markdown(res, s))
    return s


def figure_summary() -> dict:
    """The thesis's list of figures against the charts drawn (study.figure_list)."""
    drawn, charts = chart_count()
    return {"drawn": drawn, "charts": charts,
            "diagrams": sum(f.kind == "diagram" for f in FIGURE_LIST),
            "not_drawn": [f.number for f in FIGURE_LIST if f.kind == "chart" and not f.ours]}


def mitchell_rows(res: ResultSet) -> list[dict]:
    """Mitchell's T_steer and T_roll at each trajectory's initial condition (baseline
    design): named outputs, which the thesis defines (Ch. I) but does not tabulate."""
    rows = []
    for traj, t in sorted(TRAJECTORIES.items()):
        rec = res.record("metrics", traj, DESIGN_MODES[0], 0.0)
        if rec is None:
            continue
        rows.append({"trajectory": traj, "mach": t.mach,
                     "t_steer_s": res.metric_si(rec, "mitchell_t_steer"),
                     "t_roll_s": res.metric_si(rec, "mitchell_t_roll")})
    return rows
