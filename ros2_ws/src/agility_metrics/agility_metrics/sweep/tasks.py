"""One sweep task: a batch of designs of one aircraft flown and measured, as an Arrow table.

A task is one *piece* of a partition: one maneuver of the spec, flown for the whole
batch as one batch of the vectorised core (:func:`agility_sim.maneuvers.fly` over
per-aircraft Mach, altitude, weight and :class:`~agility_sim.state.Design` scales, C_Lmax
and n_max among them). A batch the core refuses is flown design by design, so one bad
design costs only its own row's values. Or the partition's point metrics, vectorised
over every scale likewise. The metrics come from the
metric library (``maneuver_metrics``, ``trajectory``, ``point_metrics``); nothing is
computed here. Columns (SI, units in the names):

* ``design_id`` (the design's other columns are the run's: :mod:`agility_metrics.sweep.run`);
* per maneuver label L: ``L.completed``, ``L.reason``, ``L.error``, every trajectory output
  ``L.out.KEY`` and every maneuver metric ``L.KEY``, each with ``... .valid``;
* ``point.KEY`` and ``point.KEY.valid`` for the point metrics at the condition.

A value that does not exist is null. No timing goes into the table, so the same batch
gives the same bytes anywhere.
"""

from __future__ import annotations

import functools
import math

import numpy as np
import pyarrow as pa
from agility_sim.aircraft import Aircraft, load_aircraft
from agility_sim.errors import AgilityError
from agility_sim.maneuvers import build_maneuver, fly
from agility_sim.state import Design
from agility_sim.units import FT_M, LBF_N

from agility_metrics import point_metrics as pm
from agility_metrics.maneuver_metrics import compute_maneuver_metrics, metric_context
from agility_metrics.study.headless import event_dict
from agility_metrics.sweep.spec import ManeuverSpec, SweepSpec
from agility_metrics.trajectory import trajectory_outputs

#: keys of agility_metrics.trajectory.trajectory_outputs (loop-top ones only for loops)
TRAJECTORY_KEYS = ("time_s", "mach", "altitude_m", "true_airspeed_mps", "flight_path_angle_rad",
                   "heading_change_rad", "turn_rate_rad_s", "downrange_m", "radial_distance_m",
                   "energy_ratio", "altitude_change_max_m", "time_mid_s", "altitude_mid_m",
                   "mach_mid", "downrange_mid_m", "energy_ratio_mid")
DESIGN_SCALES = ("thrust_scale", "wing_area_scale", "roll_rate_scale", "g_onset_scale",
                 "spool_time_scale", "cl_max_scale", "n_max_scale")


def _condition(spec: SweepSpec, m: ManeuverSpec | None, f: dict, n: int):
    mach = f["mach"] if "mach" in f else np.full(n, m.mach if m and m.mach else spec.mach)
    alt = (f["altitude_ft"] if "altitude_ft" in f
           else np.full(n, m.altitude_ft if m and m.altitude_ft is not None
                        else spec.altitude_ft))
    return np.asarray(mach, float), np.asarray(alt, float)


def _fly(m: ManeuverSpec, ac: Aircraft, f: dict, mach, alt, dt_s: float):
    """The maneuver flown by ``ac`` for designs ``f`` (batch arrays): a FlightRun. A scale
    the maneuver has as a parameter too (thrust, roll rate, ...) is the product of both."""
    man = build_maneuver(m.name, m.params)
    design = Design(**{k: man.params.get(k, 1.0) * np.asarray(f[k], float)
                       for k in DESIGN_SCALES})
    weight_lb = ac.weight_n / LBF_N * np.asarray(f["weight_scale"], float)
    return man, fly(man, ac, dt_s, mach=mach, altitude_ft=alt, design=design,
                    weight_lb=weight_lb)


def _measure(m: ManeuverSpec, man, ac: Aircraft, f1: dict, h: dict, events: list,
             cols: dict, i: int) -> None:
    out = trajectory_outputs(h)
    ok = bool(cols[f"{m.label}.completed"][i])
    for k in TRAJECTORY_KEYS:
        v = float(out.get(k, math.nan))
        cols[f"{m.label}.out.{k}"][i] = v
        cols[f"{m.label}.out.{k}.valid"][i] = ok and math.isfinite(v)
    params = {**man.params, "thrust_scale": man.params["thrust_scale"] * f1["thrust_scale"],
              "wing_area_scale": man.params["wing_area_scale"] * f1["wing_area_scale"],
              "cl_max_scale": f1["cl_max_scale"], "n_max_scale": f1["n_max_scale"]}
    ctx = metric_context(ac, m.name, h, params=params)
    for key, r in compute_maneuver_metrics(m.name, h, events, ctx).items():
        v = float(r.value) if r.value is not None else math.nan
        valid = bool(r.valid) and math.isfinite(v)
        cols.setdefault(f"{m.label}.{key}", [math.nan] * len(cols["design_id"]))[i] = v
        cols.setdefault(f"{m.label}.{key}.valid", [False] * len(cols["design_id"]))[i] = valid


def fly_maneuver(spec: SweepSpec, m: ManeuverSpec, ac: Aircraft, f: dict, cols: dict) -> None:
    """Fly ``m`` for every design of the batch and put its columns into ``cols``."""
    n = len(cols["design_id"])
    mach, alt = _condition(spec, m, f, n)
    cols[f"{m.label}.completed"] = [False] * n
    cols[f"{m.label}.reason"] = [""] * n
    cols[f"{m.label}.error"] = [""] * n
    for k in TRAJECTORY_KEYS:
        cols[f"{m.label}.out.{k}"] = [math.nan] * n
        cols[f"{m.label}.out.{k}.valid"] = [False] * n
    runs: list = [None] * n
    try:
        _, run = _fly(m, ac, f, mach, alt, spec.dt_s)
        runs = [(run, i) for i in range(n)]
    except (AgilityError, ValueError, FloatingPointError):
        for i in range(n):  # the batch refused: each design alone, only the bad ones fail
            fi = {k: np.asarray(v)[i:i + 1] for k, v in f.items()}
            try:
                _, r = _fly(m, ac, fi, mach[i:i + 1], alt[i:i + 1], spec.dt_s)
                runs[i] = (r, 0)
            except (AgilityError, ValueError, FloatingPointError) as exc:
                runs[i] = (None, f"{type(exc).__name__}: {exc}")
    for i, (r, j) in enumerate(runs):
        if r is None:
            cols[f"{m.label}.error"][i] = j
            continue
        cols[f"{m.label}.completed"][i] = bool(np.ravel(r.completed)[j])
        cols[f"{m.label}.reason"][i] = r.reason[j]
        h = r.single(j)
        events = [event_dict(e._replace(index=0)) for e in r.events_of(j)]
        f1 = {k: float(np.asarray(v)[i]) for k, v in f.items()}
        try:
            _measure(m, r.maneuver, ac, f1, h, events, cols, i)
        except (AgilityError, ValueError, FloatingPointError, IndexError) as exc:
            cols[f"{m.label}.error"][i] = f"metrics: {type(exc).__name__}: {exc}"


#: point-metric keys of the axial agility -> its transition choice (point_metrics), which
#: are evaluated again with the designs' spool-time scale
AXIAL_KEYS = {"axial_agility": "point", "axial_agility_eq3": "eq3"}


def point_columns(spec: SweepSpec, ac: Aircraft, f: dict, cols: dict) -> None:
    """The point metrics of every design at the condition (one vectorised call); an
    error leaves them null and says why in ``point.error``."""
    if not spec.point_metrics:
        return

    n = len(cols["design_id"])
    mach, alt = _condition(spec, None, f, n)
    kw = {"weight_n": ac.weight_n * np.asarray(f["weight_scale"], float),
          "thrust_scale": np.asarray(f["thrust_scale"], float),
          "wing_area_scale": np.asarray(f["wing_area_scale"], float)}
    lim = {"cl_max_scale": np.asarray(f["cl_max_scale"], float),
           "n_max_scale": np.asarray(f["n_max_scale"], float)}
    cols["point.error"] = [""] * n
    for k in spec.point_metrics:
        cols[f"point.{k}"] = np.full(n, np.nan)
    rr = np.asarray(f["roll_rate_scale"], float)
    spool = np.asarray(f["spool_time_scale"], float)
    h_m = alt * FT_M

    def at(rows) -> dict:
        sub = {k: v[rows] for k, v in {**kw, **lim}.items()}
        with np.errstate(all="ignore"):
            got = pm.point_metrics(ac, h_m[rows], mach[rows], **sub,
                                   roll_rate_limit_scale=rr[rows])
            for prefix, transition in AXIAL_KEYS.items():
                if np.any(spool[rows] != 1.0) and f"{prefix}_mps2" in got:
                    aa = pm.axial_agility_point(
                        ac, h_m[rows], mach[rows], spool_time_scale=spool[rows],
                        transition=transition, **{k: sub[k] for k in kw})
                    got[f"{prefix}_mps2"] = aa.value_mps2
                    got[f"{prefix}_transition_time_s"] = aa.transition_time_s
        return got

    errors = (AgilityError, ValueError, TypeError, FloatingPointError)
    try:
        batches = [(np.arange(n), at(np.arange(n)))]
    except errors:  # the batch refused: each design alone, only the bad ones fail
        batches = []
        for i in range(n):
            try:
                batches.append((np.array([i]), at(np.array([i]))))
            except errors as exc:
                cols["point.error"][i] = f"{type(exc).__name__}: {exc}"
    for rows, got in batches:
        for k in spec.point_metrics:
            v = np.asarray(got.get(k, np.nan), dtype=float)
            cols[f"point.{k}"][rows] = np.broadcast_to(v, (rows.size,))
    for k in spec.point_metrics:
        cols[f"point.{k}.valid"] = np.isfinite(cols[f"point.{k}"])


@functools.lru_cache(maxsize=16)
def _aircraft(name: str) -> Aircraft:
    """Aircraft by name, parsed once per worker process (they are immutable)."""
    return load_aircraft(name)


#: the piece of a partition that holds the point metrics
POINT = "point"


def pieces(spec: SweepSpec) -> list[str]:
    """The pieces of every partition, each one task: the maneuver labels, then ``point``
    (when the spec asks for point metrics)."""
    return [m.label for m in spec.maneuvers] + ([POINT] if spec.point_metrics else [])


def _fill(name: str, n: int):
    if name.endswith((".valid", ".completed")):
        return np.zeros(n, dtype=bool)
    if name.endswith((".reason", ".error")):
        return [""] * n
    return np.full(n, np.nan)


def fly_piece(spec: SweepSpec, piece: str, aircraft: str, design_id, factors: dict,
              mask=None) -> pa.Table:
    """One piece of a partition (designs of one aircraft): one maneuver flown as a batch
    and measured, or the point metrics; its Arrow table (``design_id`` and its columns).
    ``mask`` selects the designs a maneuver is flown for (``only``); the others are null,
    not valid, with ``L.error`` saying why."""
    ac = _aircraft(aircraft)
    ids = np.asarray(design_id, dtype=np.int64)
    cols: dict = {"design_id": ids}
    if piece == POINT:
        point_columns(spec, ac, factors, cols)
    else:
        m = next(m for m in spec.maneuvers if m.label == piece)
        sel = np.ones(ids.size, bool) if mask is None else np.asarray(mask, bool)
        sub: dict = {"design_id": ids[sel]}
        f_sub = {k: np.asarray(v)[sel] for k, v in factors.items()}
        if sel.any():
            fly_maneuver(spec, m, ac, f_sub, sub)
        else:  # the columns every flight has, for none of them
            sub.update({f"{m.label}.{k}": _fill(f"{m.label}.{k}", 0)
                        for k in ("completed", "reason", "error")})
        idx = np.flatnonzero(sel)
        for name, v in sub.items():
            if name == "design_id":
                continue
            full = _fill(name, ids.size)
            for j, i in enumerate(idx):
                full[i] = v[j]
            cols[name] = full
        if not sel.all():
            err = cols[f"{m.label}.error"]
            for i in np.flatnonzero(~sel):
                err[i] = f"not flown: only for {', '.join(m.only)}"
    # NaN (no value: a loop-top output of a flight without a loop top) is stored as null
    return pa.table({k: pa.array(v, from_pandas=True) for k, v in cols.items()})
