"""The thesis's variation matrix as run specifications.

Design variations (Tables 3-5, 7-25): ΔT/W and ΔW/S of -10, -5, 0, +5, +10 % in four modes,
mapped onto the maneuver library's common overrides [docs/metrics.md §8]:

==================  =========================================================
``tw_w_fixed``      thrust_scale = 1 + d
``tw_thrust_fixed`` weight = W0 / (1 + d)  (W/S moves too; -10 % -> 22,222 lb)
``ws_w_fixed``      wing_area_scale = 1 / (1 + d)
``ws_s_fixed``      weight = W0 (1 + d)    (T/W moves too)
==================  =========================================================

Control-rate variations (Tables 6, 26-32): -50, -25, 0, +25, +50 % of the g-onset
(trajectories 1 and 3), the roll rate (trajectory 2) and the power-transition time
(trajectory 3).

Every variation of every trajectory is one *trajectory run*. Every design variation also
gets a *metrics run* at that trajectory's initial condition: the 180-deg combat cycle
(Kalviste, Dorn) flown there plus the point metrics (Herbst, Eidetics, McAtee) of the same
design. Identical runs (the level-0 baselines of the four design modes) are one run.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Sequence
from dataclasses import dataclass, field

from agility_sim.maneuvers.library import COMMON_PARAMS, MANEUVERS

from agility_metrics.study.settings import (
    CONTROL_SETTINGS,
    DESIGN_SETTINGS,
    METRICS_MANEUVER,
    METRICS_SETTINGS,
    TRAJECTORIES,
)
from agility_metrics.study.thesis_tables import (
    DESIGN_MODES,
    LEVELS_CONTROL_PCT,
    LEVELS_DESIGN_PCT,
)

#: trajectory -> the control-rate variations it is flown with (Table 6's columns)
CONTROL_OF_TRAJECTORY: dict[int, tuple[str, ...]] = {1: ("g_onset",), 2: ("roll_rate",),
                                                     3: ("g_onset", "power_time")}


@dataclass(frozen=True)
class Variation:
    """One cell of the matrix: a mode (design or control) at a level in %."""

    mode: str
    level_pct: float

    @property
    def tag(self) -> str:
        return f"{self.mode}{self.level_pct:+03.0f}"


@dataclass(frozen=True)
class RunSpec:
    """One run: a maneuver flown with parameter overrides at a condition.

    ``params`` are the maneuver library's parameters (design scales, weight, control-rate
    scales and the trajectory settings); ``variations`` every matrix cell the run stands for.
    """

    run_id: str
    kind: str  #: "trajectory" or "metrics"
    trajectory: int
    family: str  #: "design" or "control"
    maneuver: str
    mach: float
    altitude_ft: float
    params: dict[str, float]
    variations: tuple[Variation, ...]
    settings: str  #: which trajectory settings (DESIGN_SETTINGS / CONTROL_SETTINGS key)
    note: str = ""
    extra: dict[str, str] = field(default_factory=dict)

    def content_key(self) -> str:
        """A hash of what is flown (maneuver, condition, parameters): equal runs share it."""
        blob = json.dumps([self.kind, self.maneuver, self.mach, self.altitude_ft,
                           sorted(self.params.items())], sort_keys=True)
        return hashlib.sha1(blob.encode()).hexdigest()[:12]

    def to_json(self) -> dict:
        return {"run_id": self.run_id, "kind": self.kind, "trajectory": self.trajectory,
                "family": self.family, "maneuver": self.maneuver, "mach": self.mach,
                "altitude_ft": self.altitude_ft, "params": dict(self.params),
                "variations": [[v.mode, v.level_pct] for v in self.variations],
                "settings": self.settings, "note": self.note, "content_key": self.content_key()}

    @staticmethod
    def from_json(d: dict) -> RunSpec:
        return RunSpec(d["run_id"], d["kind"], int(d["trajectory"]), d["family"], d["maneuver"],
                       float(d["mach"]), float(d["altitude_ft"]),
                       {k: float(v) for k, v in d["params"].items()},
                       tuple(Variation(m, float(lv)) for m, lv in d["variations"]),
                       d["settings"], d.get("note", ""))


def design_overrides(mode: str, level_pct: float, weight0_lb: float) -> dict[str, float]:
    """The common-parameter overrides of a design variation (empty at level 0)."""
    d = level_pct / 100.0
    if d == 0.0:
        return {}
    if mode == "tw_w_fixed":
        return {"thrust_scale": 1.0 + d}
    if mode == "tw_thrust_fixed":
        return {"weight_lb": weight0_lb / (1.0 + d)}
    if mode == "ws_w_fixed":
        return {"wing_area_scale": 1.0 / (1.0 + d)}
    if mode == "ws_s_fixed":
        return {"weight_lb": weight0_lb * (1.0 + d)}
    raise ValueError(f"unknown design mode {mode!r}")


def normalize_params(maneuver: str, params: dict[str, float]) -> dict[str, float]:
    """The parameters without those equal to the maneuver library's defaults."""
    defaults = {k: v[0] for k, v in {**MANEUVERS[maneuver].params, **COMMON_PARAMS}.items()}
    return {k: float(v) for k, v in sorted(params.items()) if defaults.get(k) != float(v)}


def _merge(runs: list[RunSpec]) -> list[RunSpec]:
    """Runs with equal content become one, standing for all their variations."""
    by_key: dict[str, RunSpec] = {}
    order: list[str] = []
    for r in runs:
        k = r.content_key()
        if k in by_key:
            old = by_key[k]
            by_key[k] = RunSpec(old.run_id, old.kind, old.trajectory, old.family, old.maneuver,
                                old.mach, old.altitude_ft, old.params,
                                old.variations + r.variations, old.settings, old.note)
        else:
            by_key[k] = r
            order.append(k)
    return [by_key[k] for k in order]


def build_matrix(weight0_lb: float = 20000.0, design_levels=LEVELS_DESIGN_PCT,
                 control_levels=LEVELS_CONTROL_PCT, trajectories=(1, 2, 3),
                 metrics: bool = True, control: bool = True) -> list[RunSpec]:
    """Every run of the thesis's matrix (or a reduced one: pass fewer levels/trajectories).

    Run ids: ``t{n}-{mode}{level:+03}`` for trajectory runs (``t{n}-baseline`` for the shared
    design baseline), ``m{n}-...`` for metrics runs at trajectory n's initial condition.
    """
    runs: list[RunSpec] = []
    for n in trajectories:
        traj = TRAJECTORIES[n]
        for prefix, kind, maneuver, base in (
                ("t", "trajectory", traj.maneuver, DESIGN_SETTINGS[n]),
                ("m", "metrics", METRICS_MANEUVER, METRICS_SETTINGS)):
            if kind == "metrics" and not metrics:
                continue
            for mode in DESIGN_MODES:
                for lv in design_levels:
                    v = Variation(mode, float(lv))
                    rid = f"{prefix}{n}-baseline" if lv == 0 else f"{prefix}{n}-{v.tag}"
                    params = normalize_params(maneuver, {**base.params,
                                                         **design_overrides(mode, lv, weight0_lb)})
                    runs.append(RunSpec(rid, kind, n, "design", maneuver, traj.mach,
                                        traj.altitude_ft, params, (v,), base.name))
        if not control:
            continue
        for mode in CONTROL_OF_TRAJECTORY[n]:
            st = CONTROL_SETTINGS[(n, mode)]
            for lv in control_levels:
                v = Variation(mode, float(lv))
                params = normalize_params(traj.maneuver,
                                          {**st.params, **st.vary(float(lv) / 100.0)})
                runs.append(RunSpec(f"t{n}-{v.tag}", "trajectory", n, "control", traj.maneuver,
                                    traj.mach, traj.altitude_ft, params, (v,), st.name))
    return _merge(runs)


def reduced_matrix(weight0_lb: float = 20000.0, trajectories=(1, 2, 3),
                   metrics: bool = True) -> list[RunSpec]:
    """The ±5 % matrix (and ±25 % control rates) used by the end-to-end tests."""
    return build_matrix(weight0_lb, (-5.0, 0.0, 5.0), (-25.0, 0.0, 25.0), trajectories, metrics)


def expected_run_ids(present: Sequence[RunSpec]) -> list[str]:
    """The run ids of the matrix that ``present`` runs were drawn from: every trajectory,
    kind and level seen among them (a study's baselines always belong to it)."""
    if not present:
        return []
    cells = [v for s in present for v in s.variations]
    design = sorted({v.level_pct for v in cells if v.mode in DESIGN_MODES} | {0.0})
    control = sorted({v.level_pct for v in cells if v.mode not in DESIGN_MODES})
    runs = build_matrix(trajectories=sorted({s.trajectory for s in present}),
                        design_levels=design, control_levels=control or [0.0],
                        metrics=any(s.kind == "metrics" for s in present),
                        control=bool(control))
    return [r.run_id for r in runs]
