"""The core's reference outputs: every Outputs field of all eight library maneuvers, flown
one aircraft at a time and as one batch, recorded to ``data/core_reference.npz`` here.

``python tests/support/core_reference.py`` records the file again (only when the core's
numbers change on purpose); ``tests/core/test_core_reference.py`` compares today's core
against it.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

FIXTURE = Path(__file__).resolve().parent / "data" / "core_reference.npz"
#: the batch: one aircraft per (Mach, altitude), each maneuver's own entry point first
BATCH_MACHS = (None, 0.35, 0.5, 0.75)
BATCH_ALTS_FT = (None, 5000.0, 15000.0, 25000.0)
MAX_TIME_S = 60.0  #: keeps the file small; every maneuver but the long ones ends earlier
STRIDE = 16  #: every 16th row is stored, and every aircraft's last two rows


def flights():
    """{key: (history, end_step, event rows)} for every maneuver, single and batched."""
    from agility_sim.aircraft import load_aircraft
    from agility_sim.maneuvers import build_maneuver, fly, maneuver_names

    ac = load_aircraft("f99a")
    result = {}
    for name in maneuver_names():
        man = build_maneuver(name, {"max_time_s": MAX_TIME_S})
        run = fly(man, ac)
        result[f"{name}/single"] = run
        machs = np.array([man.mach if m is None else m for m in BATCH_MACHS])
        alts = np.array([man.altitude_ft if a is None else a for a in BATCH_ALTS_FT])
        result[f"{name}/batch"] = fly(man, ac, mach=machs, altitude_ft=alts)
    return result


def rows(run) -> np.ndarray:
    """The stored row indices: every STRIDE-th up to the longest end, and the last two of
    every aircraft (an ended run holds its last valid state twice)."""
    ends = np.atleast_1d(np.asarray(run.end_step))
    last = [max(e - 1, 0) for e in ends] + list(ends)
    return np.unique(np.concatenate([np.arange(0, int(ends.max()) + 1, STRIDE), last]))


def arrays(run) -> dict[str, np.ndarray]:
    """The run's history at :func:`rows`, end steps and events, as arrays."""
    k = rows(run)
    out = {f"h.{f}": np.asarray(v)[k] for f, v in run.history.items()}
    out["rows"] = k
    out["end_step"] = np.atleast_1d(np.asarray(run.end_step))
    out["events"] = np.array([(e.step, e.index, e.event) for e in run.events], dtype=np.int64)
    out["event_text"] = np.array([f"{e.phase}|{e.reason}" for e in run.events])
    return out


def main() -> None:
    data = {}
    for key, run in flights().items():
        data.update({f"{key}/{k}": v for k, v in arrays(run).items()})
    FIXTURE.parent.mkdir(exist_ok=True)
    np.savez_compressed(FIXTURE, **data)
    print(f"{FIXTURE}: {FIXTURE.stat().st_size / 1e6:.2f} MB, {len(data)} arrays")


if __name__ == "__main__":
    main()
