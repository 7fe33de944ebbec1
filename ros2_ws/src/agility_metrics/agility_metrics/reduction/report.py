"""The test-point report: ``index.html`` (one section per test point, with time-history
plots and event marks, its metrics and flags), ``metrics.csv``, ``test_points.csv`` and
``reduction.json``, all in one directory.

Plots are in the thesis's units (ft, KCAS, deg, g); solid lines mark what detection found,
dashed grey lines the recorded maneuver events (cross-check only), and the shaded band is
the maneuver itself (the window without its margins).
"""

from __future__ import annotations

import csv
import html
import json
import math
from pathlib import Path

import numpy as np
from agility_sim.units import FT_M as FT
from agility_sim.units import KT_MPS as KT

from agility_metrics.display import display
from agility_metrics.jsonio import to_jsonable
from agility_metrics.reduction import derive, detect, mapping
from agility_metrics.reduction.errors import ReductionError
from agility_metrics.reduction.reduce import InputResult, Reduction, TestPointResult
from agility_metrics.reduction.tables import metric_rows, reduction_dict, test_point_rows

MAX_POINTS = 1500  #: per plotted series

_CSS = """body{font-family:sans-serif;margin:2em;max-width:75em;color:#222}
table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #bbb;padding:2px 6px;
font-size:90%;text-align:left}th{background:#eee}.bad{color:#b00}.ok{color:#070}
.flag{color:#a50}section{border-top:2px solid #444;margin-top:2em}img{max-width:100%}
code{background:#f4f4f4}"""


def write_tables(red: Reduction, out: Path) -> None:
    """metrics.csv, test_points.csv and reduction.json."""
    tables = (("metrics.csv", metric_rows(red)), ("test_points.csv", test_point_rows(red)))
    for name, rows in tables:
        with open(out / name, "w", newline="") as f:
            cols = list(rows[0]) if rows else ["input", "test_point"]
            w = csv.DictWriter(f, cols)
            w.writeheader()
            for r in rows:
                w.writerow({k: ("" if isinstance(v, float) and not math.isfinite(v) else v)
                            for k, v in r.items()})
    (out / "reduction.json").write_text(json.dumps(to_jsonable(reduction_dict(red)), indent=1,
                                                   allow_nan=False) + "\n")


def _plot(inp: InputResult, tp: TestPointResult, path: Path) -> bool:
    seg = next((s for s in inp.segments if s.index == tp.segment), None)
    if seg is None or seg.history is None:
        return False
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    nan = np.full(seg.history["time_s"].size, np.nan)
    h = {k: seg.history.get(k, nan) for k in (
        "time_s", "altitude_m", "calibrated_airspeed_mps", "bank_angle_rad", "roll_rate_rad_s",
        "load_factor", "load_factor_available", "heading_rad", "flight_path_angle_rad",
        "pitch_angle_rad", "throttle", "speedbrake", "specific_excess_power_mps")}
    p = tp.point
    t = h["time_s"]
    step = max(1, (p.i1 - p.i0) // MAX_POINTS)  # plotting more points shows nothing more
    sel = slice(p.i0, p.i1, step)
    tt = t[sel]
    deg = np.degrees
    panels = [
        ("altitude [ft]", [(h["altitude_m"][sel] / FT, "h")],
         "CAS [kt]", [(h["calibrated_airspeed_mps"][sel] / KT, "V_CAS")]),
        ("bank [deg]", [(deg(h["bank_angle_rad"][sel]), "bank")],
         "roll rate [deg/s]", [(deg(h["roll_rate_rad_s"][sel]), "p")]),
        ("load factor [g]", [(h["load_factor"][sel], "N_z"),
                             (h["load_factor_available"][sel], "N_z avail")], None, []),
        ("angle [deg]", [(deg(h["heading_rad"][sel] - h["heading_rad"][p.i0]), "heading change"),
                         (deg(h["flight_path_angle_rad"][sel]), "gamma"),
                         (deg(h["pitch_angle_rad"][sel]), "theta")], None, []),
        ("throttle, speed brake [-]", [(h["throttle"][sel], "throttle"),
                                       (h["speedbrake"][sel], "speed brake")],
         "P_s [ft/s]", [(h["specific_excess_power_mps"][sel] / FT, "P_s")]),
    ]
    fig, axes = plt.subplots(len(panels), 1, figsize=(9, 10), sharex=True, dpi=72)
    for ax, (lab, series, lab2, series2) in zip(axes, panels, strict=True):
        for y, name in series:
            if np.isfinite(y).any():
                ax.plot(tt, y, lw=1.2, label=name)
        ax.set_ylabel(lab)
        ax.grid(alpha=0.3)
        if series2:
            ax2 = ax.twinx()
            for y, name in series2:
                if np.isfinite(y).any():
                    ax2.plot(tt, y, lw=1.0, color="tab:red", label=name)
            ax2.set_ylabel(lab2, color="tab:red")
        ax.axvspan(p.core[0], p.core[1], color="tab:blue", alpha=0.06)
        trans = ax.get_xaxis_transform()  # x in data, y in axes fraction
        if p.marks:
            ax.vlines([m[0] for m in p.marks], 0, 1, transform=trans, colors="k", lw=0.8)
        if tp.events:
            ax.vlines([e["time_s"] - tp.time_offset_s for e in tp.events], 0, 1,
                      transform=trans, colors="0.5", lw=0.8, linestyles="--")
        if len(series) > 1:
            ax.legend(fontsize=7, loc="best")
    top = axes[0]
    for when, label in p.marks:
        top.annotate(label, (when, 1.0), xycoords=("data", "axes fraction"), rotation=90,
                     fontsize=6, va="top", ha="right")
    axes[-1].set_xlabel("time [s]")
    fig.suptitle(f"{tp.id} {p.maneuver} ({Path(inp.path).name})", fontsize=10)
    fig.subplots_adjust(left=0.09, right=0.9, top=0.95, bottom=0.06, hspace=0.12)
    fig.savefig(path)
    plt.close(fig)
    return True


def _e(x) -> str:
    return html.escape(str(x))


def _fmt(v: float) -> str:
    return "" if not math.isfinite(v) else f"{v:.6g}"


def _section(inp: InputResult, tp: TestPointResult, img: str | None) -> str:
    p = tp.point
    info = p.info
    cond = (f"M {info.get('mach', math.nan):.3f}, "
            f"{info.get('altitude_m', math.nan) / FT:,.0f} ft, "
            f"N_z {info.get('load_factor', math.nan):.2f} g")
    out = [f"<section id='{tp.id}'><h2>{tp.id}: {_e(p.maneuver)}</h2>",
           f"<p>{_e(Path(inp.path).name)}, record {tp.segment}; window "
           f"{p.start_s:.2f}-{p.end_s:.2f} s (maneuver {p.core[0]:.2f}-{p.core[1]:.2f} s); "
           f"entry {_e(cond)}</p>"]
    if img:
        out.append(f"<img src='{_e(img)}' alt='time histories of {tp.id}'>")
    out.append("<h3>Flags</h3><ul>" + ("".join(f"<li class='flag'>{_e(f)}</li>" for f in tp.flags)
                                         or "<li class='ok'>none</li>") + "</ul>")
    out.append("<h3>Metrics</h3><table><tr><th>metric</th><th>value</th><th>units</th>"
               "<th>value (thesis units)</th><th>valid</th><th>reason</th><th>window [s]</th>"
               "<th>live</th></tr>")
    for m in tp.metrics.values():
        dv, du = display(m.name, m.value, m.units)
        live = tp.live.get(m.name)
        lv = f"{_fmt(live['value'])} ({_e(live['agreement'])})" if live else ""
        cls = "ok" if m.valid else "bad"
        out.append(f"<tr><td>{_e(m.name)}</td><td>{_fmt(m.value)}</td><td>{_e(m.units)}</td>"
                   f"<td>{_fmt(dv)} {_e(du)}</td><td class='{cls}'>{'yes' if m.valid else 'no'}"
                   f"</td><td>{_e(m.reason)}</td><td>{_fmt(m.window_start_s)}-"
                   f"{_fmt(m.window_end_s)}</td><td>{lv}</td></tr>")
    out.append("</table>")
    marks = "".join(f"<li>{t:.2f} s: {_e(lab)}</li>" for t, lab in p.marks)
    out.append(f"<h3>Detected marks</h3><ul>{marks or '<li>none</li>'}</ul>")
    cc = "".join(f"<li>{_e(c)}</li>" for c in tp.crosscheck)
    none = "<li>no events recorded</li>"
    out.append(f"<h3>Cross-check with recorded events</h3><ul>{cc or none}"
               "</ul></section>")
    return "\n".join(out)


def _input_block(inp: InputResult) -> str:
    if inp.error:
        return f"<h2>{_e(inp.path)}</h2><p class='bad'>not reduced: {_e(inp.error)}</p>"
    q = inp.quality
    rows = [("kind", inp.kind), ("channel map", f"{inp.map_name} ({inp.map_origin})"),
            ("aircraft model", inp.aircraft), ("grid rate", f"{q.rate_hz:.2f} Hz"),
            ("records", len(inp.segments)), ("test points", len(inp.test_points))]
    out = [f"<h2>{_e(inp.path)}</h2><table>"]
    out += [f"<tr><th>{_e(k)}</th><td>{_e(v)}</td></tr>" for k, v in rows]
    out.append("</table>")
    out.append("<h3>Data quality and issues</h3><ul>" + ("".join(
        f"<li class='flag'>{_e(i)}</li>" for i in inp.issues) or "<li class='ok'>none</li>")
        + "</ul>")
    for s in inp.segments:
        sm = ", ".join(f"{k} (sigma {v:.3g})" for k, v in s.notes.smoothed.items()) or "none"
        dv = "; ".join(f"{k}: {v}" for k, v in s.notes.derived.items()) or "none"
        un = ", ".join(s.notes.unavailable) or "none"
        out.append(f"<p>record {s.index}: {s.start_s:.2f}-{s.end_s:.2f} s, {s.samples} samples. "
                   f"Smoothed: {_e(sm)}. Derived: {_e(dv)}. Unavailable: {_e(un)}.</p>")
    if inp.crosscheck:
        out.append("<h3>Recorded maneuvers (cross-check)</h3><table><tr><th>#</th>"
                   "<th>maneuver</th><th>recorded [s]</th><th>test point</th>"
                   "<th>verdict</th></tr>")
        for r in inp.crosscheck:
            out.append(f"<tr><td>{_e(r['maneuver_index'])}</td><td>{_e(r['maneuver'])}</td>"
                       f"<td>{r['start_s']:.2f}-{r['end_s']:.2f}</td><td>{_e(r['test_point'])}"
                       f"</td><td>{_e(r['verdict'])}</td></tr>")
        out.append("</table>")
    return "\n".join(out)


def write_report(red: Reduction, out: str | Path, plots: bool = True) -> Path:
    """Write the report into ``out`` (created); returns the path of index.html."""
    out = Path(out)
    try:
        (out / "plots").mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ReductionError(f"--report {out}: cannot create: {exc.strerror}") from None
    write_tables(red, out)
    parts = ["<!doctype html><html><head><meta charset='utf-8'><title>agility reduction</title>",
             f"<style>{_CSS}</style></head><body><h1>Test-point reduction</h1>"]
    summary = ["<table><tr><th>test point</th><th>input</th><th>maneuver</th><th>window [s]</th>"
               "<th>valid metrics</th><th>flags</th></tr>"]
    for inp, tp in red.test_points:
        ok = sum(m.valid for m in tp.metrics.values())
        summary.append(f"<tr><td><a href='#{tp.id}'>{tp.id}</a></td><td>{_e(Path(inp.path).name)}"
                       f"</td><td>{_e(tp.point.maneuver)}</td><td>{tp.point.start_s:.2f}-"
                       f"{tp.point.end_s:.2f}</td><td>{ok}/{len(tp.metrics)}</td>"
                       f"<td>{len(tp.flags)}</td></tr>")
    summary.append("</table>")
    parts += summary
    parts.append("<p>Tables: <a href='metrics.csv'>metrics.csv</a>, "
                 "<a href='test_points.csv'>test_points.csv</a>, "
                 "<a href='reduction.json'>reduction.json</a>. Values are SI; the thesis's units "
                 "are given beside them.</p>")
    for inp in red.inputs:
        parts.append(_input_block(inp))
        for tp in inp.test_points:
            img = None
            if plots:
                name = f"plots/{Path(inp.path).name}_{tp.id}.png".replace(" ", "_")
                if _plot(inp, tp, out / name):
                    img = name
            parts.append(_section(inp, tp, img))
    doc = "\n\n".join(html.escape(m.__doc__ or "") for m in (detect, mapping, derive))
    parts.append(f"<section><h2>Method</h2><pre>{doc}</pre></section></body></html>")
    index = out / "index.html"
    index.write_text("\n".join(parts))
    return index
