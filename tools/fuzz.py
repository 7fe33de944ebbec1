"""Fuzz pass over every kind of user input: count what the code does with each.

    tools/env.sh python tools/fuzz.py [--examples 500] [--kinds aircraft,csv,...] [--out DIR]

For each kind (aircraft file, channel map, CSV, bag, command line) it feeds ``--examples``
generated inputs (the generators of tests/support/bad_inputs.py, derandomized: the same
inputs every run) to the real code and counts the outcomes: accepted, rejected (one line),
traceback, hang, impossible (accepted with a physically impossible result). Every input
that is neither accepted nor rejected is saved under ``--out`` for reproduction. Exit 1 if
there is any traceback, hang or impossible result.
"""

from __future__ import annotations

import argparse
import collections
import json
import os
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))
os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")

from hypothesis import HealthCheck, Phase, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402
from support import bad_inputs as bi  # noqa: E402

BAD = ("traceback", "hang", "impossible")


def _save(out: Path, kind: str, i: int, value, outcome: bi.Outcome) -> None:
    out.mkdir(parents=True, exist_ok=True)
    stem = out / f"{kind}-{i:04d}-{outcome.kind}"
    if isinstance(value, tuple):  # a bag: (mcap bytes, metadata text)
        stem.mkdir(exist_ok=True)
        (stem / "loaded_roll.mcap").write_bytes(value[0])
        (stem / "metadata.yaml").write_text(value[1], errors="surrogateescape")
    elif isinstance(value, bytes):
        stem.with_suffix(".csv").write_bytes(value)
    elif isinstance(value, list):
        stem.with_suffix(".argv.json").write_text(json.dumps(value))
    else:
        stem.with_suffix(".yaml").write_text(value, errors="surrogateescape")
    stem.with_suffix(".outcome.txt").write_text(outcome.detail)


def run_kind(kind: str, n: int, work: Path, out: Path) -> collections.Counter:
    counts: collections.Counter = collections.Counter()
    work.mkdir(parents=True, exist_ok=True)
    csv_path = work / "base.csv"
    csv_path.write_bytes(bi.base_csv_bytes())
    paths = bi.cli_paths(work / "cli")
    strategy, check = {
        "aircraft": (bi.aircraft_texts(), bi.check_aircraft),
        "channel_map": (bi.channel_map_texts(), lambda t: bi.check_channel_map(t, csv_path)),
        "csv": (bi.csv_bytes(), bi.check_csv),
        "bag": (bi.bag_dirs(), bi.check_bag),
        "cli": (bi.command_lines(paths), bi.check_command_line),
    }[kind]
    seen = [0]
    t0 = time.monotonic()

    @settings(max_examples=n, deadline=None, derandomize=True, database=None,
              phases=[Phase.generate], suppress_health_check=list(HealthCheck))
    @given(st.data())
    def one(data):
        value = data.draw(strategy)
        outcome = check(value)
        counts[outcome.kind] += 1
        seen[0] += 1
        if outcome.kind in BAD:
            _save(out, kind, seen[0], value, outcome)
        if seen[0] % 50 == 0:
            sys.stderr.write(f"  {kind}: {seen[0]}/{n} ({time.monotonic() - t0:.0f} s)\n")

    one()
    counts["seconds"] = round(time.monotonic() - t0)
    return counts


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--examples", type=int, default=500, help="inputs per kind (default 500)")
    ap.add_argument("--kinds", default=",".join(bi.KINDS),
                    help=f"comma-separated subset of {', '.join(bi.KINDS)}")
    ap.add_argument("--out", default="fuzz-findings", help="where bad cases are saved")
    ap.add_argument("--json", action="store_true", help="print the counts as JSON")
    args = ap.parse_args()
    kinds = [k.strip() for k in args.kinds.split(",") if k.strip()]
    unknown = set(kinds) - set(bi.KINDS)
    if unknown or args.examples < 1:
        ap.error(f"--kinds: unknown {sorted(unknown)}" if unknown else "--examples >= 1")
    results = {}
    with tempfile.TemporaryDirectory(prefix="agility-fuzz-") as d:
        for kind in kinds:
            sys.stderr.write(f"fuzz: {kind}, {args.examples} inputs\n")
            results[kind] = dict(run_kind(kind, args.examples, Path(d) / kind, Path(args.out)))
    cols = ("accepted", "rejected", "traceback", "hang", "impossible", "seconds")
    if args.json:
        print(json.dumps(results, indent=1))
    else:
        print(f"{'kind':<12}" + "".join(f"{c:>11}" for c in ("inputs", *cols)))
        for kind, c in results.items():
            total = sum(c.get(k, 0) for k in cols[:-1])
            print(f"{kind:<12}{total:>11}" + "".join(f"{c.get(k, 0):>11}" for k in cols))
    bad = sum(c.get(k, 0) for c in results.values() for k in BAD)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
