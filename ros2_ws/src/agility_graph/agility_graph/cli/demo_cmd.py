"""``agility demo``: fly the standard card on the F-99A and compare with the thesis.

The card: combat_cycle at M 0.2728, 0.4 and 0.8, loaded_roll, power_transition,
pitch_capture and the thesis's three trajectories. Through the node graph by default
(one recorded bag for the whole card under ``bags/demo/``), or ``--headless``. Prints one
table of the metrics and trajectory outputs beside the thesis's values, and draws the
envelope charts into ``--out``.
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import NamedTuple

from agility_metrics.display import label, metric_factor
from agility_metrics.study.settings import KALVISTE_CONTROLS, SCISSORS_GEOMETRY
from agility_sim.card import entry_of
from agility_sim.maneuvers import build_maneuver, fly
from agility_sim.units import DEG_RAD, FT_M

from agility_graph.cli.common import (
    add_aircraft_arg,
    add_domain_arg,
    check_output_path,
    fail,
    get_aircraft,
    graph_domain,
    print_json,
)
from agility_graph.cli.summary import run_summary

FT_S = FT_M  # ft*s -> m*s
PER_FT2S2 = 1.0 / FT_M**2  # 1/(ft*s)^2 -> 1/(m*s)^2


class Ref(NamedTuple):
    """A thesis value to compare with: a metric or trajectory key, its SI value, source."""

    key: str
    value_si: float
    units: str
    source: str


class Entry(NamedTuple):
    name: str
    mach: float
    overrides: dict
    refs: tuple[Ref, ...]


def _kalviste(dt_fts, vvc, cct, ea_fts, alat, table, dorn):
    return (Ref("dt_m_s", dt_fts * FT_S, "m*s", table), Ref("v_over_vc", vvc, "-", table),
            Ref("combat_cycle_time_s", cct, "s", table),
            Ref("energy_agility_m_s", ea_fts * FT_S, "m*s", dorn),
            Ref("a_lat_per_m2_s2", alat * PER_FT2S2, "1/(m^2*s^2)", dorn))


def _traj(dist_key, dist_ft, second_key, second, t_s, h_ft, e_ratio, table, mid=False):
    """Trajectory-output references; ``mid``: time, altitude and energy at the loop's top."""
    units = "rad" if second_key == "flight_path_angle_rad" else "-"
    second_si = second * DEG_RAD if units == "rad" else second
    t_key, h_key, e_key = (("time_mid_s", "altitude_mid_m", "energy_ratio_mid") if mid
                           else ("time_s", "altitude_m", "energy_ratio"))
    return (Ref(dist_key, dist_ft * FT_M, "m", table), Ref(second_key, second_si, units, table),
            Ref(t_key, t_s, "s", table), Ref(h_key, h_ft * FT_M, "m", table),
            Ref(e_key, e_ratio, "-", table))


#: The standard card. Thesis values: Tables 14-19, Tables 26-30 and 32,
#: taken where the thesis flew the same settings (library defaults: 10 g/s onset, 80 deg/s
#: roll, 4 s spool, -2 g/s unload; the combat cycles without control-rate limits, as the
#: thesis's Kalviste runs: study.settings.KALVISTE_CONTROLS).
CARD: tuple[Entry, ...] = (
    Entry("combat_cycle", 0.2728, dict(KALVISTE_CONTROLS),
          _kalviste(28001, 0.5353, 11.5, -5134.4, -6.955e-9, "Table 14", "Table 17")),
    Entry("combat_cycle", 0.4, dict(KALVISTE_CONTROLS),
          _kalviste(25701, 0.5592, 11.3, 5079.1, 7.661e-9, "Table 15", "Table 18")),
    Entry("combat_cycle", 0.8, dict(KALVISTE_CONTROLS),
          _kalviste(24438, 0.7146, 17.0, 75056, 5.452e-10, "Table 16", "Table 19")),
    Entry("loaded_roll", 0.4, {},
          (Ref("torsional_agility_rad_s2", 14.4 * DEG_RAD, "rad/s^2", "Table 30"),
           Ref("roll_capture_time_s", 1.125, "s", "Table 30"))),
    Entry("power_transition", 0.2728, {},
          (Ref("axial_agility_mps2", 146.60 * FT_M, "m/s^2", "Table 32 (4 s)"),)),
    Entry("pitch_capture", 0.4, {}, ()),
    Entry("vertical_loop", 0.8, {},
          (Ref("pitch_agility_proxy_s", 1.017, "s", "Table 29"),
           Ref("pitch_agility_proxy_5s_s", 1.136, "s", "Table 29"),
           *_traj("downrange_m", 1869.4, "mach", 0.4305, 8.5, 13071, 0.7313, "Table 26",
                  mid=True))),
    Entry("scissors", 0.4, dict(SCISSORS_GEOMETRY),
          _traj("radial_distance_m", 3610, "mach", 0.3374, 10.4, 10224, 0.9525, "Table 27")),
    Entry("max_accel", 0.2728, {},
          _traj("downrange_m", 2128.5, "flight_path_angle_rad", -21.3, 6.2, 9656, 1.18,
                "Table 28")),
)


def register(sub) -> None:
    p = sub.add_parser("demo", help="fly the standard card and compare with the thesis",
                       description=__doc__)
    add_aircraft_arg(p)
    p.add_argument("--headless", action="store_true", help="fly with the core alone, no ROS")
    p.add_argument("--bag", metavar="DIR", help="bag directory (default bags/demo/<UTC>/)")
    p.add_argument("--out", metavar="DIR", default="out",
                   help="directory of the envelope charts (default: out)")
    p.add_argument("--no-charts", action="store_true", help="skip the envelope charts")
    p.add_argument("--json", action="store_true", help="print the comparison as JSON")
    add_domain_arg(p)
    p.set_defaults(func=run)


def _fly_headless(ac, entries) -> list[dict]:
    out = []
    for e in entries:
        man = _build(e)
        r = fly(man, ac)
        out.append(run_summary(r, r.single()))
    return out


def _build(e: Entry):
    return build_maneuver(e.name, e.overrides, mach=e.mach)


def _fly_graph(args, entries) -> tuple[list[dict], Path]:
    from agility_graph.cli.graph_runs import run_graph, summaries_from_bag
    from agility_graph.launcher import project_root, run_card, utc_stamp

    domain = graph_domain(args)
    bag = Path(args.bag) if args.bag else (project_root() / "bags" / "demo"
                                           / f"{utc_stamp()}-{os.getpid()}")
    if bag.exists():
        fail(f"--bag {bag}: exists already; give a new bag directory")
    bag.parent.mkdir(parents=True, exist_ok=True)
    if not args.json:
        print(f"flying the standard card ({len(entries)} maneuvers) through the node graph; "
              f"recording to {bag}", flush=True)
    result = run_graph(lambda: run_card([entry_of(_build(e)) for e in entries], args.aircraft,
                                        bag, domain_id=domain))
    return summaries_from_bag(bag, result, recover=not result.ok), bag


def comparison_rows(entries, summaries) -> list[dict]:
    """One row per compared value: ours (live or headless), the thesis's, the difference."""
    rows = []
    for e, s in zip(entries, summaries, strict=False):
        label = f"{e.name} M {e.mach:g}"
        metrics = s.get("metrics", {})
        shown = set()
        for ref in e.refs:
            if ref.key in metrics:
                m = metrics[ref.key]
                ours, valid, reason = m["value"], m["valid"], m["reason"]
            else:
                ours, valid, reason = s["trajectory"].get(ref.key), True, ""
            shown.add(ref.key)
            diff = (100.0 * (ours / ref.value_si - 1.0)
                    if ours is not None and ref.value_si and math.isfinite(ours) else None)
            rows.append({"maneuver": label, "key": ref.key, "units": ref.units, "ours": ours,
                         "thesis": ref.value_si, "source": ref.source, "diff_pct": diff,
                         "valid": valid, "reason": reason})
        for key, m in metrics.items():
            if key not in shown and not key.startswith("herbst_"):
                rows.append({"maneuver": label, "key": key, "units": m["units"],
                             "ours": m["value"], "thesis": None, "source": "", "diff_pct": None,
                             "valid": m["valid"], "reason": m["reason"]})
    return rows


def print_table(rows: list[dict]) -> None:
    head = (f"{'maneuver':<26} {'quantity':<34} {'ours':>12} {'thesis':>12} {'diff':>8}  "
            "source")
    print(head)
    print("-" * len(head))
    for r in rows:
        factor, shown = metric_factor(r["key"], r["units"])

        def fmt(v, factor=factor):
            return "n/a" if v is None or not math.isfinite(v) else f"{v * factor:.5g}"

        diff = "" if r["diff_pct"] is None else f"{r['diff_pct']:+.1f}%"
        flag = "" if r["valid"] else f"  INVALID: {r['reason']}"
        quantity = f"{label(r['key'])} [{shown}]"
        print(f"{r['maneuver']:<26} {quantity:<34} {fmt(r['ours']):>12} {fmt(r['thesis']):>12} "
              f"{diff:>8}  {r['source']}{flag}")


def run(args) -> int:
    ac = get_aircraft(args.aircraft)
    entries = list(CARD)
    if args.bag and not args.headless:
        check_output_path(args.bag, "--bag", [args.aircraft])
    if not args.no_charts:
        check_output_path(args.out, "--out", [args.aircraft])
    if args.headless:
        summaries, bag = _fly_headless(ac, entries), None
    else:
        summaries, bag = _fly_graph(args, entries)
    rows = comparison_rows(entries, summaries)
    charts: list[str] = []
    if not args.no_charts:
        from agility_metrics.envelope import make_envelope

        charts = [str(p) for p in make_envelope(ac, args.out, progress=not args.json)]
    if args.json:
        print_json({"bag": str(bag) if bag else None, "rows": rows, "charts": charts,
                    "completed": [s.get("completed", False) for s in summaries]})
    else:
        print_table(rows)
        if bag:
            print(f"\nbag: {bag}")
        if charts:
            print(f"charts: {len(charts)} PNG + CSV in {args.out}/")
    done = len(summaries) == len(entries) and all(s.get("completed") for s in summaries)
    return 0 if done else 1
