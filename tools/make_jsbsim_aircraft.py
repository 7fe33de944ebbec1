"""Regenerate the bundled JSBSim aircraft files (f16, f15, t38) by trimming and flying
JSBSim itself: ``tools/env.sh python tools/make_jsbsim_aircraft.py [f16 ...]``."""

from __future__ import annotations

import sys

from agility_metrics.jsbsim_import.build import import_model, write_aircraft
from agility_sim.aircraft import BUNDLED_DIR

BUNDLED = {"f16": "f16", "f15": "f15", "t38": "T38"}


def main(names: list[str]) -> int:
    for name in names or list(BUNDLED):
        mapping, summary = import_model(BUNDLED[name])
        path = write_aircraft(mapping, BUNDLED_DIR / f"{name}.yaml")
        print(f"{path}: {summary}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
