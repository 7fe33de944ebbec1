"""Regenerate the bundled JSBSim aircraft files (f16, f15, t38, f4n, a4) by solving and
flying JSBSim itself: ``tools/env.sh python tools/make_jsbsim_aircraft.py [f16 ...]``.

Reproducible: a second run writes the same tables (only ``jsbsim.import_seconds``
differs)."""

from __future__ import annotations

import sys
import time

from agility_metrics.jsbsim_import.build import import_model, write_aircraft
from agility_sim.aircraft import BUNDLED_DIR

BUNDLED = {"f16": "f16", "f15": "f15", "t38": "T38", "f4n": "F4N", "a4": "A4"}


def main(names: list[str]) -> int:
    for name in names or list(BUNDLED):
        cpu = time.process_time()
        mapping, summary = import_model(BUNDLED[name])
        path = write_aircraft(mapping, BUNDLED_DIR / f"{name}.yaml")
        print(f"{path}: {summary}; CPU {time.process_time() - cpu:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
