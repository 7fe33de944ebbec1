"""The report page of a sweep: ``report/report.md`` with its PNG charts and CSV tables."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np
import pyarrow as pa

from agility_metrics.sweep import charts
from agility_metrics.sweep.analysis import PREDICTS_R, _values, analyse
from agility_metrics.sweep.spec import SweepSpec

#: metrics shown in the sensitivity heat map (the most sensitive; all are in the CSVs)
MAX_HEATMAP_METRICS = 40


def _f(v, fmt: str = "{:.3g}") -> str:
    return fmt.format(v) if isinstance(v, (int, float)) and math.isfinite(v) else "-"


def _write_csv(path: Path, rows: list[dict]) -> None:
    if not rows:
        path.write_text("")
        return
    with path.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


def _sens(res: dict) -> tuple[str, str, list[dict]]:
    """(value key, its label, rows) of the design's sensitivity measure."""
    if "sobol" in res:
        return "ST", "total Sobol index S_T", res["sobol"]
    if "slopes" in res:
        return "slope", "slope (% per %)", res["slopes"]
    return "standardized", "standardised coefficient", res["linear"]


def write_report(spec: SweepSpec, table: pa.Table, out: str | Path) -> Path:
    """Analyse ``table`` and write the report under ``out/report``; its markdown path."""
    rdir = Path(out) / "report"
    rdir.mkdir(parents=True, exist_ok=True)
    res = analyse(spec, table)
    labels = [m.label for m in spec.maneuvers]
    params = [p.label for p in spec.parameters]
    key, key_label, rows = _sens(res)
    for name in ("slopes", "linear", "sobol"):
        if name in res:
            _write_csv(rdir / f"{name}.csv", res[name])
    _write_csv(rdir / "predicts.csv", res["predicts"])
    md = [f"# Sweep `{spec.name}`", "",
          f"{table.num_rows} designs: {', '.join(spec.aircraft)}; design {spec.method} over "
          f"{', '.join(params)}; maneuvers {', '.join(labels)}; "
          f"{len(spec.point_metrics)} point metrics. Values are SI (units in the names).", ""]
    for lb in labels:
        done = table.column(f"{lb}.completed").to_numpy(zero_copy_only=False)
        md.append(f"* `{lb}`: {int(done.sum())} of {done.size} flights completed")
    md.append("")
    aircraft0 = spec.aircraft[0]
    sel = [r for r in rows if r["aircraft"] == aircraft0]
    varying = {r["response"] for r in sel if math.isfinite(r[key])}
    outs = [o for o in charts.key_outputs(table.column_names, labels) if o in varying]
    # sensitivity heat map: key outputs and the metrics (rows) x parameters, the metrics
    # ranked by their largest sensitivity; colours clipped at the 95th percentile of |value|
    resp = outs + sorted({r["response"] for r in sel if r["kind"] == "metric"})
    if sel and resp:
        mat = np.full((len(resp), len(params)), np.nan)
        for r in sel:
            if r["response"] in resp:
                mat[resp.index(r["response"]), params.index(r["parameter"])] = r[key]
        big = np.nan_to_num(np.nanmax(np.abs(np.where(np.isfinite(mat), mat, 0.0)), axis=1))
        keep = [i for i in range(len(resp)) if i < len(outs) or big[i] > 0]
        mets_ranked = sorted((i for i in keep if i >= len(outs)), key=lambda i: -big[i])
        rows_shown = [i for i in keep if i < len(outs)] + mets_ranked[:MAX_HEATMAP_METRICS]
        mat = mat[rows_shown]
        finite = np.abs(mat[np.isfinite(mat)])
        lim = float(np.percentile(finite, 95)) if finite.size else 1.0
        lim = lim if lim > 0 else 1.0
        charts.heatmap(mat, [resp[i] for i in rows_shown], params,
                       f"{key_label} ({aircraft0})", rdir / "sensitivity_heatmap.png",
                       -lim, lim, key_label)
        md += ["## Sensitivities", "", "![sensitivities](sensitivity_heatmap.png)", ""]
    if sel and outs:
        tv = {o: {r["parameter"]: r[key] for r in sel if r["response"] == o} for o in outs}
        charts.tornado(tv, f"{key_label}: trajectory outputs ({aircraft0})", key_label,
                       rdir / "tornado.png")
        md += ["![tornado](tornado.png)", "",
               "| output | " + " | ".join(params) + " | lowest fit R^2 |",
               "|---|" + "---|" * (len(params) + 1)]
        for o in outs:
            got = {r["parameter"]: r for r in sel if r["response"] == o}
            r2 = [got[p].get("r2", math.nan) for p in params if p in got]
            r2s = _f(min(r2)) if r2 and "sobol" not in res else "-"
            md.append(f"| `{o}` | " + " | ".join(_f(got[p][key]) if p in got else "-"
                                                 for p in params) + f" | {r2s} |")
        md.append("")
    mets, outs_c, r = (res["correlation"][k] for k in ("metrics", "outputs", "r"))
    if mets and outs_c:
        charts.heatmap(r, mets, outs_c, "Pearson r: metric x trajectory output",
                       rdir / "correlation_heatmap.png", label="r")
        md += ["## Do the metrics predict the trajectory outcomes?", "",
               f"Over these designs, a metric predicts a trajectory output when "
               f"|r| >= {PREDICTS_R} (Pearson, valid designs only).", "",
               "![correlation](correlation_heatmap.png)", "",
               "| metric | predicts? | best output | r | outputs predicted |",
               "|---|---|---|---|---|"]
        for p in res["predicts"]:
            md.append(f"| `{p['metric']}` | {'yes' if p['predicts'] else 'no'} | "
                      f"`{p['best_output']}` | {_f(p['r'], '{:+.2f}')} | "
                      f"{p['outputs_predicted']} |")
        md.append("")
    ys = outs[:4]
    if ys:
        rows_a = np.flatnonzero(np.asarray(table.column("aircraft").to_pylist()) == aircraft0)
        x = {p: table.column(p).to_numpy()[rows_a] for p in params}
        y = {o: _values(table, o, rows_a) for o in ys}
        charts.scatter_matrix(x, y, f"designs ({aircraft0})", rdir / "scatter_matrix.png")
        md += ["## Designs", "", "![scatter matrix](scatter_matrix.png)", ""]
    md += ["Tables: " + ", ".join(f"[{n}.csv]({n}.csv)" for n in
                                  ("slopes", "linear", "sobol", "predicts") if n in res
                                  or n == "predicts"), ""]
    path = rdir / "report.md"
    path.write_text("\n".join(md))
    return path
