"""Sensitivities of a sweep's table.

* one-at-a-time: the thesis's slopes through the origin (% response per % change, its
  eq. 14), with the study's own fit (:func:`agility_metrics.study.fit.fit_series`);
* every other design: linear sensitivities, a least-squares fit of each response on the
  parameters with an intercept; coefficients standardised (beta_j = b_j sd(x_j)/sd(y))
  and the fit's R^2;
* sobol designs: first-order and total Sobol indices from the A, B and AB_j blocks
  (Saltelli 2010's S_j and Jansen's S_Tj estimators);
* all designs: the Pearson correlation of every metric with every trajectory output of
  the other maneuvers (a maneuver's metric against its own outputs predicts nothing) over
  the designs, and per metric the thesis's question, does it predict the trajectory
  outcome: yes when |r| >= ``PREDICTS_R`` for some output.

Only rows whose valid flag is set enter a response's numbers.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pyarrow as pa

from agility_metrics.study.fit import fit_series
from agility_metrics.sweep.spec import SweepSpec

#: |r| from which a metric is said to predict a trajectory output
PREDICTS_R = 0.8
#: responses with fewer valid designs than this are left out
MIN_POINTS = 3


@dataclass(frozen=True)
class Response:
    column: str
    kind: str  #: "metric" or "trajectory"


def responses(spec: SweepSpec, table: pa.Table) -> list[Response]:
    """Numeric response columns that have a valid flag: maneuver metrics, point metrics
    (kind metric) and trajectory outputs ``L.out.*`` (kind trajectory)."""
    names = set(table.column_names)
    out = []
    for c in table.column_names:
        if c.endswith(".valid") or f"{c}.valid" not in names:
            continue
        if not pa.types.is_floating(table.schema.field(c).type):
            continue
        out.append(Response(c, "trajectory" if ".out." in c else "metric"))
    return out


def _values(table: pa.Table, col: str, rows=None) -> np.ndarray:
    """The column as floats, NaN where the value is missing or not valid."""
    v = table.column(col).to_numpy(zero_copy_only=False).astype(float)
    ok = table.column(f"{col}.valid").to_numpy(zero_copy_only=False).astype(bool)
    v = np.where(ok, v, np.nan)
    return v if rows is None else v[rows]


def _aircraft_rows(table: pa.Table) -> dict[str, np.ndarray]:
    a = np.asarray(table.column("aircraft").to_pylist(), dtype=object)
    return {name: np.flatnonzero(a == name) for name in dict.fromkeys(a)}


def slopes(spec: SweepSpec, table: pa.Table) -> list[dict]:
    """One-at-a-time: per aircraft, parameter and response, the slope through the origin
    of % response against % change (the baseline is the level-0 design)."""
    out = []
    varied = np.asarray(table.column("oat_parameter").to_pylist(), dtype=object)
    level = table.column("oat_level_pct").to_numpy()
    for ac, rows in _aircraft_rows(table).items():
        base = rows[varied[rows] == "baseline"]
        for p in spec.parameters:
            sel = rows[varied[rows] == p.label]
            levels = [0.0, *level[sel].tolist()]
            for r in responses(spec, table):
                v = _values(table, r.column)
                vals = [v[base[0]], *v[sel].tolist()]
                fit = fit_series(levels, [None if not math.isfinite(x) else x for x in vals])
                out.append({"aircraft": ac, "parameter": p.label, "response": r.column,
                            "kind": r.kind, "slope": fit.slope, "r2": fit.r2, "n": fit.n,
                            "baseline": vals[0]})
    return out


def linear_sensitivities(spec: SweepSpec, table: pa.Table) -> list[dict]:
    """Per aircraft and response: standardised coefficients of a linear fit on the
    parameters (with intercept) and its R^2."""
    out = []
    labels = [p.label for p in spec.parameters]
    for ac, rows in _aircraft_rows(table).items():
        x = np.column_stack([table.column(lb).to_numpy()[rows] for lb in labels])
        for r in responses(spec, table):
            y = _values(table, r.column, rows)
            ok = np.isfinite(y)
            if ok.sum() < max(MIN_POINTS, len(labels) + 2):
                continue
            xs, ys = x[ok], y[ok]
            sx, sy = xs.std(axis=0), ys.std()
            a = np.column_stack([np.ones(len(ys)), xs])
            coef, *_ = np.linalg.lstsq(a, ys, rcond=None)
            res = ys - a @ coef
            ss_tot = float(((ys - ys.mean()) ** 2).sum())
            r2 = 1.0 - float(res @ res) / ss_tot if ss_tot > 0 else math.nan
            for j, lb in enumerate(labels):
                beta = coef[j + 1] * sx[j] / sy if sy > 0 else math.nan
                out.append({"aircraft": ac, "parameter": lb, "response": r.column,
                            "kind": r.kind, "coefficient": float(coef[j + 1]),
                            "standardized": float(beta), "r2": r2, "n": int(ok.sum())})
    return out


def sobol_estimates(f_a: np.ndarray, f_b: np.ndarray, f_ab: np.ndarray
                    ) -> tuple[np.ndarray, np.ndarray]:
    """(S_j, S_Tj) from model values on A (N), B (N) and AB_j (k, N):
    S_j = mean(f_B (f_ABj - f_A)) / V (Saltelli 2010), S_Tj = mean((f_A - f_ABj)^2) / 2V
    (Jansen 1999), V the variance of f over A and B together."""
    var = np.var(np.concatenate([f_a, f_b]))
    s1 = np.mean(f_b * (f_ab - f_a), axis=1) / var
    st = 0.5 * np.mean((f_a - f_ab) ** 2, axis=1) / var
    return s1, st


def sobol_indices(spec: SweepSpec, table: pa.Table) -> list[dict]:
    """Per aircraft and response, the Sobol indices of every parameter (samples where any
    block's value is invalid are dropped)."""
    out = []
    block = np.asarray(table.column("sobol_block").to_pylist(), dtype=object)
    sample = table.column("sobol_sample").to_numpy()
    labels = [p.label for p in spec.parameters]
    for ac, rows in _aircraft_rows(table).items():
        def idx(name: str, rows=rows) -> np.ndarray:
            sel = rows[block[rows] == name]
            return sel[np.argsort(sample[sel], kind="stable")]

        ia, ib = idx("A"), idx("B")
        iab = [idx(f"AB:{lb}") for lb in labels]
        for r in responses(spec, table):
            v = _values(table, r.column)
            fa, fb = v[ia], v[ib]
            fab = np.vstack([v[i] for i in iab])
            ok = np.isfinite(fa) & np.isfinite(fb) & np.all(np.isfinite(fab), axis=0)
            if ok.sum() < MIN_POINTS or np.var(np.concatenate([fa[ok], fb[ok]])) == 0:
                continue
            s1, st = sobol_estimates(fa[ok], fb[ok], fab[:, ok])
            for j, lb in enumerate(labels):
                out.append({"aircraft": ac, "parameter": lb, "response": r.column,
                            "kind": r.kind, "S1": float(s1[j]), "ST": float(st[j]),
                            "n": int(ok.sum())})
    return out


def correlations(spec: SweepSpec, table: pa.Table
                 ) -> tuple[list[str], list[str], np.ndarray]:
    """(metrics, trajectory outputs, r[metric, output]): Pearson r over the designs where
    both are valid; NaN where fewer than MIN_POINTS or either is constant."""
    rs = responses(spec, table)
    mets = [r.column for r in rs if r.kind == "metric"]
    outs = [r.column for r in rs if r.kind == "trajectory"]
    vals = {c: _values(table, c) for c in mets + outs}

    def varies(c: str) -> bool:
        v = vals[c][np.isfinite(vals[c])]
        return v.size >= MIN_POINTS and float(np.ptp(v)) > 0.0

    mets = [c for c in mets if varies(c)]
    outs = [c for c in outs if varies(c)]
    r = np.full((len(mets), len(outs)), np.nan)
    for i, m in enumerate(mets):
        for j, o in enumerate(outs):
            if o.split(".", 1)[0] == m.split(".", 1)[0]:
                continue  # a maneuver's own metric and output: not a prediction
            ok = np.isfinite(vals[m]) & np.isfinite(vals[o])
            if ok.sum() < MIN_POINTS:
                continue
            a, b = vals[m][ok], vals[o][ok]
            if np.ptp(a) == 0 or np.ptp(b) == 0:
                continue
            r[i, j] = float(np.corrcoef(a, b)[0, 1])
    return mets, outs, r


def predicts(mets: list[str], outs: list[str], r: np.ndarray,
             threshold: float = PREDICTS_R) -> list[dict]:
    """Per metric: the trajectory output it tracks best, its r, and whether |r| reaches
    ``threshold`` (the metric predicts that trajectory outcome over this design space)."""
    out = []
    for i, m in enumerate(mets):
        row = np.abs(r[i])
        if not outs or np.all(~np.isfinite(row)):
            out.append({"metric": m, "best_output": "", "r": math.nan, "predicts": False,
                        "outputs_predicted": 0})
            continue
        j = int(np.nanargmax(row))
        out.append({"metric": m, "best_output": outs[j], "r": float(r[i, j]),
                    "predicts": bool(row[j] >= threshold),
                    "outputs_predicted": int(np.sum(row >= threshold))})
    return out


def analyse(spec: SweepSpec, table: pa.Table) -> dict:
    """Every analysis that applies to the spec's design."""
    res: dict = {"method": spec.method}
    if spec.method == "one_at_a_time":
        res["slopes"] = slopes(spec, table)
    else:
        res["linear"] = linear_sensitivities(spec, table)
    if spec.method == "sobol":
        res["sobol"] = sobol_indices(spec, table)
    mets, outs, r = correlations(spec, table)
    res["correlation"] = {"metrics": mets, "outputs": outs, "r": r}
    res["predicts"] = predicts(mets, outs, r)
    return res
