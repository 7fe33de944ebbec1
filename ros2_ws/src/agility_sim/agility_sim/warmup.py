"""Compile every kernel of the core into the on-disk cache (agility_sim.jit).

``make setup`` runs it once after the install, so that no later command, test or graph node
pays for the compilation (a minute or more; every process loads the cache in a fraction of
a second instead). Run by hand: ``python -m agility_sim.warmup``.
"""

from __future__ import annotations

import sys
import time

import numpy as np

from agility_sim import aerodynamics, atmosphere, eom, propulsion
from agility_sim.aircraft import load_aircraft
from agility_sim.jit import CACHE_DIR
from agility_sim.maneuvers import build_maneuver, fly
from agility_sim.maneuvers.runner import PARALLEL_MIN_FLIGHTS, ManeuverRunner
from agility_sim.sim import PARALLEL_MIN_AIRCRAFT, Outputs, Simulation
from agility_sim.state import make_commands


def warm() -> float:
    """Call every kernel once, for one aircraft and a batch; return the wall time [s]."""
    t0 = time.perf_counter()
    ac = load_aircraft("f99a")
    man = build_maneuver("combat_cycle", {"max_time_s": 0.1})
    fly(man, ac)
    fly(man, ac, mach=np.array([0.4, 0.5]), altitude_ft=np.array([1e4, 1e4]))
    many = np.full(PARALLEL_MIN_FLIGHTS, 0.4)  # a batch flown on all cores
    fly(man, ac, mach=many, altitude_ft=many * 25000.0)
    sim = Simulation(ac)
    for shape in ((), (2,), (PARALLEL_MIN_AIRCRAFT,)):
        state = sim.initial_state(np.full(shape, 3000.0), np.full(shape, 0.5))
        sim.outputs(sim.step(state, make_commands(shape)))
    h, m = np.array([3000.0]), np.array([0.5])
    atmosphere.atmosphere(h)
    atmosphere.calibrated_airspeed(m, atmosphere.static_pressure_pa(h))
    t, _, _ = propulsion.thrust(ac, h, m, 1.0)
    aerodynamics.trim_normal(ac, h, 1e4, m, 2.0, ac.weight_n, 0.0, ac.wing_area_m2, t)
    aerodynamics.state_limits(ac, 5.0, t, ac.weight_n, 1e6)
    eom.derivatives(200.0, 0.0, 0.0, 1e5, 0.0, 1.0, 1e4, 1e4, 0.05, 1.0)
    ac.roll_rate_max_rad_s(1.0, m)
    return time.perf_counter() - t0


def warm_pilot(maneuver, dt_s: float) -> None:
    """Load the compiled pilot of one aircraft (ManeuverRunner.start and update) into this
    process, on made-up outputs (a process that flies maneuvers calls it before its first
    one, so that the first step does not pay for the loading)."""
    out = Outputs(*(np.float64(1.0) for _ in Outputs._fields[:-1]), flags=np.uint32(0))
    runner = ManeuverRunner(maneuver, dt_s)
    runner.start(out)
    runner.update(out)


def main() -> int:
    print(f"agility: kernels ready in {warm():.1f} s ({CACHE_DIR})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
