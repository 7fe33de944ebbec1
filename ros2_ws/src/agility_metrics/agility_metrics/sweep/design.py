"""The designs of a sweep: one row per (aircraft, point of the design of experiments).

* ``one_at_a_time`` (the thesis's): one baseline, then each parameter alone at each of its
  non-zero ``levels_pct`` about nominal: value = nominal (1 + d), or nominal / (1 + d) with
  ``inverse`` (the thesis's T/W by weight, W/S by wing area).
* ``full_factorial``: ``levels`` evenly spaced values per parameter, every combination.
* ``latin_hypercube``: ``samples`` points, ``scipy.stats.qmc.LatinHypercube(rng=seed)``.
* ``sobol``: Saltelli's scheme on a scrambled Sobol' sequence of dimension 2k: blocks A,
  B (N rows each) and AB_j (A with column j from B), N (k + 2) rows, for
  :func:`agility_metrics.sweep.analysis.sobol_indices`.

Every aircraft flies the same points; ``design_id`` numbers the rows.
"""

from __future__ import annotations

import itertools

import numpy as np

from agility_metrics.sweep.spec import (  # noqa: F401 - the counts are read from here too
    SCALE_FACTORS,
    SweepSpec,
    design_count,
    points_count,
)


def _unit_points(spec: SweepSpec) -> tuple[np.ndarray, dict[str, list]]:
    """Points in [0, 1]^k (not used by one_at_a_time) and the method's extra columns."""
    from scipy.stats import qmc

    k = len(spec.parameters)
    if spec.method == "full_factorial":
        axis = np.linspace(0.0, 1.0, spec.levels)
        return np.array(list(itertools.product(axis, repeat=k)), dtype=float), {}
    if spec.method == "latin_hypercube":
        return qmc.LatinHypercube(d=k, rng=np.random.default_rng(spec.seed)).random(
            spec.samples), {}
    n = spec.samples
    ab = qmc.Sobol(d=2 * k, scramble=True, rng=np.random.default_rng(spec.seed)).random(n)
    a, b = ab[:, :k], ab[:, k:]
    blocks, names = [a, b], ["A", "B"]
    for j, p in enumerate(spec.parameters):
        m = a.copy()
        m[:, j] = b[:, j]
        blocks.append(m)
        names.append(f"AB:{p.label}")
    extra = {"sobol_block": [nm for nm in names for _ in range(n)],
             "sobol_sample": [i for _ in names for i in range(n)]}
    return np.vstack(blocks), extra


def _one_at_a_time(spec: SweepSpec) -> tuple[dict[str, np.ndarray], dict[str, list]]:
    labels = [p.label for p in spec.parameters]
    rows = [{lb: spec.nominal(p) for lb, p in zip(labels, spec.parameters, strict=True)}]
    varied, level = ["baseline"], [0.0]
    for p in spec.parameters:
        for lv in p.levels_pct:
            if lv == 0.0:
                continue
            d = lv / 100.0
            r = dict(rows[0])
            r[p.label] = spec.nominal(p) / (1.0 + d) if p.inverse else spec.nominal(p) * (1 + d)
            rows.append(r)
            varied.append(p.label)
            level.append(float(lv))
    cols = {lb: np.array([r[lb] for r in rows], dtype=float) for lb in labels}
    return cols, {"oat_parameter": varied, "oat_level_pct": level}


def build_designs(spec: SweepSpec) -> dict[str, list | np.ndarray]:
    """The design table: ``design_id``, ``aircraft``, one column per parameter label (its
    value) and the method's columns (``oat_parameter``/``oat_level_pct`` or
    ``sobol_block``/``sobol_sample``), as columns of equal length."""
    if spec.method == "one_at_a_time":
        cols, extra = _one_at_a_time(spec)
    else:
        u, extra = _unit_points(spec)
        cols = {p.label: p.low + (p.high - p.low) * u[:, j]
                for j, p in enumerate(spec.parameters)}
    n = len(next(iter(cols.values())))
    na = len(spec.aircraft)
    out: dict[str, list | np.ndarray] = {
        "design_id": np.arange(n * na, dtype=np.int64),
        "aircraft": [a for a in spec.aircraft for _ in range(n)],
    }
    out.update({k: np.tile(v, na) for k, v in cols.items()})
    out.update({k: list(v) * na for k, v in extra.items()})
    return out


def factors_of(spec: SweepSpec, designs: dict, idx) -> dict[str, np.ndarray]:
    """The effective factors (every scale factor, and mach/altitude_ft where swept) of the
    design rows ``idx``: nominal except the swept ones (in one-at-a-time, the one varied)."""
    idx = np.asarray(idx)
    out = {f: np.ones(idx.size) for f in SCALE_FACTORS}
    if spec.method == "one_at_a_time":
        varied = np.asarray(designs["oat_parameter"], dtype=object)[idx]
        for p in spec.parameters:
            if p.name not in out:
                out[p.name] = np.full(idx.size, spec.nominal(p))
            sel = varied == p.label
            out[p.name] = np.where(sel, np.asarray(designs[p.label], float)[idx], out[p.name])
        return out
    for p in spec.parameters:
        out[p.name] = np.asarray(designs[p.label], dtype=float)[idx]
    return out
