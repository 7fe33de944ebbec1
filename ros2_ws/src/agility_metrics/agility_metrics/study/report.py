"""The study's outputs from a set of run records: Tables 2-33, the correlation, the charts
and a comparison report (thesis value, ours, difference; slope-sign agreement; baselines).

Targets [issue 5]: the signs of >= 80 % of Tables 3-6's slopes agree; the baseline
trajectory outputs are within 10 %.
"""

from __future__ import annotations

import csv
import functools
import json
import math
from dataclasses import dataclass, field
from pathlib import Path

from agility_metrics.study import compare
from agility_metrics.study.causes import cause_of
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
from agility_metrics.study.results import ResultSet
from agility_metrics.study.settings import ALL_SETTINGS, TRAJECTORIES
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
    CONTROL_COLUMNS,
    DESIGN_MODES,
    LEVELS_DESIGN_PCT,
    SLOPE_TABLE_OF_TRAJECTORY,
    TABLES,
    reconstructions,
    thesis_slope,
    thesis_table,
)

SIGN_TARGET = 0.80
BASELINE_TOLERANCE = 0.10
#: (table, block variation) of each baseline column compared against the 10 % target
BASELINES = ((23, "tw_w_fixed"), (24, "tw_w_fixed"), (25, "tw_w_fixed"), (26, "g_onset"),
             (27, "roll_rate"), (28, "g_onset"), (28, "power_time"))


#: why the reproduction differs where it does (mechanisms; the numbers are in the tables)
KNOWN_DIFFERENCES = (
    ("Trajectory 1 points (Tables 23, 26)",
     "M_final and the down-range distance are at the end of the loop (gamma = 360 deg), "
     "time, altitude and energy at its mid point, the top, as the thesis's column names say "
     "(its h_mid and E_mid give M 0.377 at the top, not the tabulated M_final 0.4240). The "
     "down-range distance at the loop's end is the most sensitive output: it is what is "
     "left of two nearly cancelling halves of the loop."),
    ("Trajectory 2 geometry (Tables 24, 27)",
     "Fig. 31 is missing; one roll reversal with 76-deg legs fits Table 24's distance and "
     "time (study.settings). Mach, altitude and energy are not fitted and agree within "
     "2.3 %, because the F-99A's polar is on the normal-force coefficient: the thesis's "
     "max-g turns lose energy at M 0.4 although Table 21's point bleed rate is +1.19 kt/s."),
    ("Trajectory 3 control-rate studies (Table 28)",
     "Table 25 (instant unload and power) reproduces to 1.3 %, so the aircraft's acceleration "
     "is right. Table 28's baselines take longer than our -2 g/s unload to 0 g (4.5 s for "
     "4.8, 5.5 s for 6.2) and the g-onset one dives less (-13.1 vs -11.4 deg): the thesis's "
     "unload behaves like ours at about -1.5 g/s: flown at 0.7 to 0.8 of the stated rate, "
     "all ten baseline outputs of Table 28 are within 10 % (tests/test_study_unload.py), "
     "and Table 25 is unchanged. But Table 31's 1-s mean pitch rates, from the same runs, "
     "agree with the stated rate (ours 22.7 against 20.7 deg/s at -2 g/s; 16.0 at -1.5 "
     "g/s), so the thesis's unload is not simply a slower onset; what it was is not "
     "known. An unload target of 0.1 g would also bring both baselines within 10 % "
     "but moves Table 25's flight-path angle 11.5 % off. We fly the stated rate and target "
     "(-2 g/s of the normal load factor, to 0 g): the difference is in how the thesis "
     "flew the unload, which we do not tune."),
    ("Herbst axial agility (Tables 7, 9)",
     "Turn and pitch agility reproduce to 0.5 % (they follow psi'' = -psi' V'/V); axial "
     "agility depends on the rate of change of thrust minus drag along the path (thrust "
     "lapse and drag rise with Mach), which the reconstructed model does not pin: the "
     "thesis's thrust and drag curves (Figs. 12-18) are missing."),
    ("Kalviste and Dorn (Tables 14-19)",
     "Flown as the thesis did, without control-rate limits (its Kalviste metrics do not "
     "vary with roll, pitch or power rates); at the aircraft's own 80 deg/s roll and 10 g/s "
     "the roll-in makes the cycle up to 7 % longer and EA up to 22 % lower. EA is a small "
     "difference of large numbers and changes sign where the turn gains energy."),
    ("Eidetics axial agility: which transition time (Tables 10-12, 32)",
     "The thesis used two. Tables 10-12 take the P_s-state change time at a point (its "
     "Fig. 21 model input): our Delta P_s of 381 ft/s at M 0.2728, 1 g over 2.0 s gives "
     "Table 10's 190.7 ft/s^2 (point_metrics transition 'point'). Table 32 takes Eq. 3's "
     "larger of the spool and speed-brake times, 4 s x (1 + d) = 2-6 s (transition "
     "'eq3'); with it the same Delta P_s gives 95.4 ft/s^2 at 4 s, 35 % under the "
     "thesis's 146.6, because Table 32's Delta P_s = 586.4 ft/s is not the M 0.2728 state "
     "pair its title names but the M 0.4 one: Table 11's 293.292 ft/s^2 x 2.0 s = 586.6 "
     "ft/s (the model gives 586.6 there too, tests/metrics/test_metrics_thesis.py). So "
     "the thesis took Table 32's states at trajectory 2's Mach and Eq. 3's times; we "
     "evaluate it at the M 0.2728 it is labelled with. The slope (-1.280) is the same. "
     "The metrics runs carry both transitions (eidetics_axial: 'point', "
     "eidetics_axial_eq3: 'eq3')."),
    ("Eidetics pitch agility (Tables 29, 31)",
     "The 1-s mean pitch rate depends on how angle of attack builds during the g-onset: "
     "trajectory 1's is 26.7 deg/s against Table 29's 29.5 (the 5-s mean 25.9 against "
     "26.4), with the F-99A's one lift-curve slope for all subsonic Machs. "
     "Trajectory 3 ends before 5 s (the thesis's baseline too, at 4.8 s), so the 5-s mean "
     "is undefined for it here; the thesis printed one anyway."),
    ("Table 6, trajectory 3 pitch rows",
     "The thesis's 1-s and 5-s rows are swapped (Table 31's 1-s values fit to -2.263), and "
     "its power-rate column repeats the g-onset column; we follow its layout, compare "
     "against the printed and the reconstructed (unswapped) cells, and count the repeated "
     "cells once where the counts say 'without duplicates'."),
)


@dataclass
class Summary:
    """Headline numbers of a comparison."""

    sign_cells: int = 0
    sign_agree: int = 0
    sign_by_table: dict[int, tuple[int, int]] = field(default_factory=dict)
    sign_by_section: dict[str, tuple[int, int]] = field(default_factory=dict)
    baseline_cells: int = 0
    baseline_within: int = 0
    baseline_rows: list[dict] = field(default_factory=list)
    runs: int = 0
    failed: list[str] = field(default_factory=list)
    missing_slopes: int = 0
    thesis_inconsistent: list[dict] = field(default_factory=list)
    #: signs (strict, dead band) and magnitudes (+-25 %, +-50 %) per view (study.compare)
    slopes: dict = field(default_factory=dict)
    #: non-trivial slopes outside +-50 % of the thesis's, with their stated cause
    far_slopes: list[dict] = field(default_factory=list)
    #: composite cells (Table 13 TR/M, TA/M; Tables 14-16 M_end/M_corner V/Vc), by part
    composite: list[dict] = field(default_factory=list)
    reconstructed_cells: list[dict] = field(default_factory=list)
    mitchell: list[dict] = field(default_factory=list)  #: T_steer, T_roll per trajectory
    figures: dict = field(default_factory=dict)  #: the thesis's chart formats we draw

    @property
    def sign_fraction(self) -> float:
        return self.sign_agree / self.sign_cells if self.sign_cells else math.nan

    def to_json(self) -> dict:
        return {"sign_cells": self.sign_cells, "sign_agree": self.sign_agree,
                "sign_fraction": self.sign_fraction, "sign_target": SIGN_TARGET,
                "sign_by_table": {str(k): v for k, v in self.sign_by_table.items()},
                "sign_by_section": self.sign_by_section,
                "baseline_cells": self.baseline_cells, "baseline_within": self.baseline_within,
                "baseline_tolerance": BASELINE_TOLERANCE, "baselines": self.baseline_rows,
                "runs": self.runs, "failed": self.failed,
                "missing_slopes": self.missing_slopes,
                "thesis_inconsistent": self.thesis_inconsistent,
                "slopes": self.slopes, "far_slopes": self.far_slopes,
                "composite": self.composite, "reconstructed_cells": self.reconstructed_cells,
                "mitchell": self.mitchell, "figures": self.figures}


#: what the Mach of Table 13's TA maximum shows (tests/test_study_compare.py computes it)
TA_MAX_MACH_NOTE = (
    "Table 13's M_max (the Mach of the TA maximum) is 7.3 % high in every cell (ours at the "
    "corner, M 0.639; the thesis's 0.5958, where the available load factor is 8.68 g). "
    "The roll-capture time explains it: along the lift limit TA = psi'/t_c90(n) is nearly "
    "flat between 8.68 and 10 g, so the maximum sits at one end or the other depending on "
    "t_c90(10 g). The thesis's own cells imply 6.35 s at 8.68 g and 6.85 s at 10 g at "
    "M 0.64 (Table 13's corner TA), but 6.74 s at 10 g at M 0.8 (Table 12): its capture "
    "time depends on Mach as well as load factor. The F-99A's table is in load factor "
    "only and takes 6.80 s at 10 g; with 6.85 s the maximum moves to M 0.596 (TA_max and "
    "the corner TA then within 0.2 % of the thesis's) but Table 12's M 0.8 cell moves from "
    "-1.1 % to -1.9 %. A capture time in (n, M) would carry both; the aircraft file's "
    "roll-capture table has no Mach axis, so the model is left as it is.")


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


def compare_reconstructed(res: ResultSet, s: Summary) -> None:
    """Our value of each reconstructed cell against the printed and the reconstructed one."""
    s.reconstructed_cells = []
    for rc in reconstructions():
        t = TABLES[rc.table]
        ours = None
        if rc.table not in SLOPE_TABLES:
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
def _fmt(v, spec=".1f") -> str:
    return "—" if v is None or (isinstance(v, float) and not math.isfinite(v)) else format(v, spec)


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
            from agility_metrics.study.charts import draw_figure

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
            md.append(f"| {b.label}{na} | {b.column} | {_fmt(b.a_metric, '.3f')} | "
                      f"{_fmt(b.a_traj, '.3f')} | {_fmt(b.required_pct)} | "
                      f"{_fmt(tt.required_pct if tt else None)} |")
        if charts:
            md += ["", f"![Figure {fig.number}](charts/figure_{fig.number:02d}.png)"]
            if fig.all_metrics and fig.number >= FIRST_APPENDIX_C_FIGURE:
                md += ["", f"Ours, applicable metrics only: "
                       f"![Figure {fig.number}, applicable](charts/figure_{fig.number:02d}"
                       "_applicable.png)"]
        md.append("")
    (out / "correlation.md").write_text("\n".join(md))
    return pngs


def build_report(res: ResultSet, out: str | Path, charts: bool = True) -> Summary:
    """Write tables/, correlation.{md,csv}, charts/, report.md and summary.json under ``out``."""
    out = Path(out)
    tdir = out / "tables"
    ours = slope_tables(res.series)
    recomputed = slope_tables(thesis_series)
    for n, t in sorted(TABLES.items()):
        if n in SLOPE_TABLES:
            write_slope_table(t, ours, recomputed, tdir)
        else:
            write_value_table(res, t, tdir)
            write_ours_layout(res, t, tdir)
    s = Summary(runs=len(res.records), failed=[f"{r.spec.run_id}: {r.reason}"
                                               for r in res.failed()])
    compare_signs(ours, s)
    compare_magnitudes(ours, s)
    compare_baselines(res, s)
    compare_composite(res, s)
    compare_reconstructed(res, s)
    for r in s.reconstructed_cells:  # slope cells: ours from the fits
        if r["table"] in SLOPE_TABLES:
            f = ours.get((r["table"], r["key"], r["column"]))
            r["ours"] = None if f is None else f.slope
            r["diff_printed_pct"] = diff_pct(r["ours"], thesis_slope_value(
                r["table"], r["key"], r["column"]))
            r["diff_reconstructed_pct"] = diff_pct(r["ours"], r["reconstructed"])
    s.thesis_inconsistent = thesis_consistency()
    s.mitchell = mitchell_rows(res)
    s.figures = figure_summary()
    write_correlation(figure_pairs(ours), out, charts)
    if charts:
        from agility_metrics.study.charts import draw_parametric

        draw_parametric(res.series, thesis_series, out / "charts" / "figure_50.png",
                        out / "charts" / "figure_51.png")
    (out / "summary.json").write_text(json.dumps(s.to_json(), indent=1, default=str))
    (out / "report.md").write_text(report_markdown(res, s))
    return s


def _pct(t: dict, name: str) -> str:
    f = t[f"{name}_fraction"]
    den = t["nontrivial"] if name.startswith("within") else t["cells"]
    return f"{t[name]}/{den} ({100 * f:.0f} %)" if den else "—"


def _magnitude_targets(s: Summary) -> list[str]:
    if not s.slopes:
        return []
    p, r = s.slopes["printed"]["all"], s.slopes["reconstructed"]["all"]
    nd = s.slopes["printed"]["without_duplicates"]
    ok = p["within_25_fraction"] >= compare.MAGNITUDE_TARGET
    return [f"- Slope magnitudes: **{_pct(p, 'within_25')} within ±25 %**, {_pct(p, 'within_50')}"
            f" within ±50 % (goal >= {100 * compare.MAGNITUDE_TARGET:.0f} % within ±25 %: "
            f"{'met' if ok else 'NOT met'}); against the reconstructed thesis "
            f"{_pct(r, 'within_25')} and {_pct(r, 'within_50')}.",
            f"- Slope signs three ways: strict {_pct(p, 'sign_strict')}, 0.02 dead band "
            f"{_pct(p, 'sign_band')}, dead band without Table 6's duplicated cells "
            f"{_pct(nd, 'sign_band')}."]


def magnitude_markdown(s: Summary) -> list[str]:
    """The sign (strict, dead band) and magnitude (+-25 %, +-50 %) counts, and the far
    slopes with their causes."""
    if not s.slopes:
        return []
    head = ["| | Signs, strict | Signs, 0.02 dead band | Within ±25 % | Within ±50 % |",
            "|---|---|---|---|---|"]

    def row(name: str, t: dict) -> str:
        return (f"| {name} | {_pct(t, 'sign_strict')} | {_pct(t, 'sign_band')} | "
                f"{_pct(t, 'within_25')} | {_pct(t, 'within_50')} |")

    p, r = s.slopes["printed"], s.slopes["reconstructed"]
    lines = ["", "## Slopes by magnitude (Tables 3-6)", "",
             f"Magnitudes over the non-trivial thesis slopes (|a| >= {compare.ZERO_SLOPE}); "
             f"goal: {100 * compare.MAGNITUDE_TARGET:.0f} % within ±25 %. 'Reconstructed': "
             "against the thesis with its misprinted or lost cells reconstructed (below); "
             "'without duplicates': Table 6's trajectory-3 cells that repeat another column "
             "counted once.", "", *head,
             row("all, printed", p["all"]),
             row("without duplicates, printed", p["without_duplicates"]),
             row("all, reconstructed", r["all"]),
             row("without duplicates, reconstructed", r["without_duplicates"]),
             "", "By table and by metric family (against the thesis as printed):", "", *head]
    lines += [row(f"Table {n}", t) for n, t in p["by_table"].items()]
    lines += [row(f"{f} rows", t) for f, t in p["by_family"].items() if t["cells"]]
    lines += ["", f"Slopes outside ±50 % of the thesis's ({len(s.far_slopes)}), each with its "
              "cause (model: data the thesis does not give; thesis: its own tables disagree; "
              "ours: a choice or limitation of this reproduction):", "",
              "| Table | Row | Column | Thesis | Ours | Ours / thesis | Cause |",
              "|---|---|---|---|---|---|---|"]
    for f in s.far_slopes:
        views = "" if len(f["views"]) == 2 else f" ({f['views'][0]} only)"
        cause = f"{f['cause_kind']}: {f['cause']}" if f["cause"] else "**not explained**"
        lines.append(f"| {f['table']} | {f['key']} | {f['column']}{views} | {f['thesis']} | "
                     f"{_fmt(f['ours'], '.3f')} | {_fmt(f['ratio'], '.2f')} | {cause} |")
    return lines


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


def composite_markdown(s: Summary) -> list[str]:
    """Composite cells part by part, and the reconstructed cells against both values."""
    lines = []
    if s.composite:
        lines += ["", "## Composite cells, every part", "",
                  "| Table | Row | Part | Cells | Mean Δ % | Range Δ % |",
                  "|---|---|---|---|---|---|"]
        for c in s.composite:
            lines.append(f"| {c['table']} | {c['key']} | {c['name']} | {c['cells']} | "
                         f"{_fmt(c['mean_diff_pct'], '+.1f')} | "
                         f"{_fmt(c['min_diff_pct'], '+.1f')} to "
                         f"{_fmt(c['max_diff_pct'], '+.1f')} |")
        lines += ["", TA_MAX_MACH_NOTE]
    if s.reconstructed_cells:
        lines += ["", "## Reconstructed thesis cells, ours against both values", "",
                  "| Table | Cell | Printed | Reconstructed | Ours | Δ % printed | "
                  "Δ % reconstructed | Evidence |", "|---|---|---|---|---|---|---|---|"]
        for r in s.reconstructed_cells:
            where = " / ".join(x for x in (r["key"], r["variation"], r["column"]) if x)
            lines.append(f"| {r['table']} | {where} | {r['printed']} | {r['reconstructed']:g} | "
                         f"{_fmt(r['ours'], '.4g')} | {_fmt(r['diff_printed_pct'])} | "
                         f"{_fmt(r['diff_reconstructed_pct'])} | {r['evidence']} |")
    return lines


def report_markdown(res: ResultSet, s: Summary) -> str:
    ok_sign = s.sign_cells and s.sign_fraction >= SIGN_TARGET
    lines = ["# Study report: the thesis's Tables 2-33 reproduced", "",
             f"Runs: {s.runs} ({len(s.failed)} failed). Tables: `tables/table_NN.md` "
             "(ours, thesis, difference) and `.csv`; correlation: `correlation.md`, "
             "`charts/`.", "",
             "## Targets", "",
             f"- Slope signs (Tables 3-6): **{s.sign_agree}/{s.sign_cells} agree = "
             f"{100 * s.sign_fraction:.0f} %** (target >= {100 * SIGN_TARGET:.0f} %: "
             f"{'met' if ok_sign else 'NOT met'}). Slopes we could not compute: "
             f"{s.missing_slopes}.",
             *_magnitude_targets(s),
             f"- Baseline trajectory outputs within {100 * BASELINE_TOLERANCE:.0f} %: "
             f"**{s.baseline_within}/{s.baseline_cells}**.",
             f"- Chart formats of the thesis's list of figures drawn: "
             f"**{s.figures['drawn']}/{s.figures['charts']}** (this report's Figs. 50-89 and "
             f"`agility envelope`; not drawn: "
             f"{', '.join(f'Fig. {n}' for n in s.figures['not_drawn']) or 'none'}; the other "
             f"{s.figures['diagrams']} figures are diagrams).", "",
             "| Table | Slopes compared | Signs agree |", "|---|---|---|"]
    for n, (tot, ok) in sorted(s.sign_by_table.items()):
        lines.append(f"| {n} | {tot} | {ok} ({100 * ok / tot:.0f} %) |")
    for sec, (tot, ok) in sorted(s.sign_by_section.items()):
        lines.append(f"| {sec} rows | {tot} | {ok} ({100 * ok / tot:.0f} %) |")
    lines += magnitude_markdown(s)
    lines += composite_markdown(s)
    lines += ["", "## Baseline trajectory outputs", "",
              "| Table | Study | Output | Thesis | Ours | Δ % | within 10 % |",
              "|---|---|---|---|---|---|---|"]
    for b in s.baseline_rows:
        lines.append(f"| {b['table']} | {b['variation']} | {b['label']} | {b['thesis_text']} | "
                     f"{_fmt(b['ours'], b['format'])} | {_fmt(b['diff_pct'])} | "
                     f"{'yes' if b['within'] else '**no**'} |")
    mitchell = mitchell_rows(res)
    if mitchell:
        lines += ["", "## Mitchell's T_steer and T_roll", "",
                  "Defined by the thesis (Ch. I: the least time for a 180-deg level turn; the "
                  "least time to bank 90 deg about the velocity vector) but not tabulated. "
                  "T_steer: the metrics run's 180-deg max-performance level turn; T_roll: 90 "
                  "deg over the roll-rate limit at the available load factor.", "",
                  "| Trajectory | Mach | T_steer (s) | T_roll (s) |", "|---|---|---|---|"]
        lines += [f"| {r['trajectory']} | {r['mach']} | {_fmt(r['t_steer_s'], '.2f')} | "
                  f"{_fmt(r['t_roll_s'], '.3f')} |" for r in mitchell]
    lines += ["", "## Trajectory settings (what was flown for each table)", ""]
    for st in ALL_SETTINGS.values():
        lines.append(f"- `{st.name}`: {st.doc}; parameters {st.params}")
    lines += ["", "Trajectories: " + "; ".join(
        f"#{t.number} {t.name} = `{t.maneuver}` at M {t.mach}, {t.altitude_ft:,.0f} ft"
        for t in TRAJECTORIES.values()), ""]
    lines += ["## Why the reproduction differs where it does", ""]
    for title, text in KNOWN_DIFFERENCES:
        lines += [f"- **{title}.** {text}"]
    lines += ["", "## The thesis's own consistency", "",
              "Tables 3-6 recomputed from the thesis's Appendix B with the same fit: "
              f"{len(s.thesis_inconsistent)} printed slopes differ by more than 2 %:", ""]
    for d in s.thesis_inconsistent:
        lines.append(f"- Table {d['table']}, {d['key']} / {d['column']}: printed "
                     f"{d['printed']}, recomputed {d['recomputed']}")
    left = thesis_consistency("reconstructed")
    lines += ["", f"With the reconstructed cells (both the slopes and their tables), "
              f"{len(left)} differ: " + "; ".join(
                  f"Table {d['table']} {d['key']} / {d['column']} ({d['printed']} vs "
                  f"{d['recomputed']})" for d in left) + "."]
    if s.failed:
        lines += ["", "## Failed runs", "", *[f"- {f}" for f in s.failed]]
    lines += ["", "## Columns of Table 6", "",
              ", ".join(f"`{k}` = trajectory {v[0]} {v[1]}" for k, v in CONTROL_COLUMNS.items()),
              ""]
    return "\n".join(lines)
