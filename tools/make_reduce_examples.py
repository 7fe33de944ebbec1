"""Write example foreign inputs for the reduction's example channel maps
(``agility_metrics/reduction/examples/``), from the test fixtures' synthetic flights.

    tools/env.sh python tools/make_reduce_examples.py OUT_DIR
    ./agility reduce OUT_DIR/fti_bag --channels .../foreign_bag_map.yaml --report OUT_DIR/r1
    ./agility reduce OUT_DIR/legacy.csv --channels .../foreign_csv_map.yaml --report OUT_DIR/r2

The bag holds a combat cycle (M 0.8) flown on the F-99A model, recorded as a foreign flight-test
system would (fti_msgs types, English units, 20-50 Hz topics, one topic of unknown type);
the CSV holds a loaded roll and a power transition as a legacy simulator would export them.
"""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))
from support import synth  # noqa: E402 - the test fixtures' synthetic flights

HERE = ROOT / "ros2_ws/src/agility_metrics/agility_metrics/reduction/examples"


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    out = Path(args[0] if args else "examples_out")
    out.mkdir(parents=True, exist_ok=True)
    # each run gets 1 s of steady flight after it, as a real record would have
    h, _, _ = synth.flight("combat_cycle", mach=0.8)
    bag = out / "fti_bag"
    if not bag.exists():
        synth.write_foreign_bag(bag, synth.extend(h, 1.0))
    roll, _, _ = synth.flight("loaded_roll")
    power, _, _ = synth.flight("power_transition")
    # one legacy export holding two test points, 5 s apart
    both = synth.concatenate([synth.extend(roll, 1.0), synth.extend(power, 1.0)], gap_s=5.0)
    synth.write_foreign_csv(out / "legacy.csv", both)
    print(f"{bag}  (map: {HERE / 'foreign_bag_map.yaml'})")
    print(f"{out / 'legacy.csv'}  (map: {HERE / 'foreign_csv_map.yaml'})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
