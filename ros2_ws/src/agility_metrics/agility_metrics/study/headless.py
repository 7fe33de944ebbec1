"""Headless study runs: the core flown directly, in numpy batches.

Runs that differ only in Mach, weight and the per-aircraft design scales of
:class:`agility_sim.state.Design` (thrust, wing area, roll rate, g-onset, spool time) fly as
one batch; the other maneuver parameters are per batch.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from agility_sim.aircraft import Aircraft
from agility_sim.events import event_dict
from agility_sim.maneuvers import build_maneuver, fly
from agility_sim.state import Design

from agility_metrics.study.matrix import RunSpec

DESIGN_FIELDS = Design._fields
#: parameters that may differ between the aircraft of one batch
PER_AIRCRAFT = (*DESIGN_FIELDS, "weight_lb")
DT_S = 0.01


@dataclass
class Flown:
    """One run's flight: time history (SI Outputs channels), events and outcome."""

    spec: RunSpec
    history: dict[str, np.ndarray]
    events: list[dict]
    completed: bool
    reason: str
    wall_s: float


def batch_key(spec: RunSpec) -> tuple:
    """Runs with equal keys can fly in one batch."""
    common = tuple(sorted((k, v) for k, v in spec.params.items() if k not in PER_AIRCRAFT))
    return (spec.maneuver, spec.altitude_ft, common)


def group_runs(specs: Sequence[RunSpec], max_batch: int = 64) -> list[list[RunSpec]]:
    """Batches of runs (order kept within a batch), at most ``max_batch`` each."""
    groups: dict[tuple, list[RunSpec]] = {}
    for s in specs:
        groups.setdefault(batch_key(s), []).append(s)
    out: list[list[RunSpec]] = []
    for g in groups.values():
        out.extend(g[i:i + max_batch] for i in range(0, len(g), max_batch))
    return out


def fly_batch(specs: Sequence[RunSpec], aircraft: Aircraft, dt_s: float = DT_S) -> list[Flown]:
    """Fly runs of one batch key together; one :class:`Flown` per run, in order."""
    first = specs[0]
    key = batch_key(first)
    if any(batch_key(s) != key for s in specs):
        raise ValueError("fly_batch: runs of different batch keys")
    common = {k: v for k, v in first.params.items() if k not in PER_AIRCRAFT}
    man = build_maneuver(first.maneuver, common, mach=first.mach, altitude_ft=first.altitude_ft)
    for s in specs:  # range-check every run's own parameters as a single run would
        build_maneuver(s.maneuver, s.params, mach=s.mach, altitude_ft=s.altitude_ft)
    d0 = Design()
    design = Design(**{f: np.array([float(s.params.get(f, getattr(d0, f))) for s in specs])
                       for f in DESIGN_FIELDS})
    mach = np.array([s.mach for s in specs])
    weight_lb = np.array([float(s.params.get("weight_lb", 0.0)) for s in specs])
    t0 = time.perf_counter()
    run = fly(man, aircraft, dt_s=dt_s, mach=mach, design=design, weight_lb=weight_lb)
    wall = (time.perf_counter() - t0) / len(specs)
    out = []
    for i, s in enumerate(specs):
        events = [event_dict(e._replace(index=0)) for e in run.events_of(i)]
        out.append(Flown(s, run.single(i), events, bool(np.ravel(run.completed)[i]),
                         run.reason[i], wall))
    return out


def fly_one(spec: RunSpec, aircraft: Aircraft, dt_s: float = DT_S) -> Flown:
    """Fly one run alone (the reference the batches must equal)."""
    man = build_maneuver(spec.maneuver, spec.params, mach=spec.mach,
                         altitude_ft=spec.altitude_ft)
    t0 = time.perf_counter()
    run = fly(man, aircraft, dt_s=dt_s)
    wall = time.perf_counter() - t0
    return Flown(spec, run.single(0), [event_dict(e) for e in run.events_of(0)],
                 bool(np.ravel(run.completed)[0]), run.reason[0], wall)
