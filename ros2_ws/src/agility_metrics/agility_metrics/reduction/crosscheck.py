"""Cross-check of the detected test points against recorded maneuver events and live metrics.

The events never steer the reduction; they are compared with it afterwards. Each recorded
maneuver (START to its closing END, ABORT or LIMIT) is matched to the detected test point
that overlaps it most; the report says whether the kinds agree and how far the detected
start and end are from the recorded ones. Live AgilityMetric values of that maneuver are
set beside the reduced ones: ``equal`` (to 1e-9 relative), ``close`` (1e-3) or ``differs``.
"""

from __future__ import annotations

import math

from agility_sim.events import CLOSING_NAMES

EQUAL_REL = 1e-9
CLOSE_REL = 1e-3


def event_groups(events: list[dict]) -> list[dict]:
    """Recorded maneuvers: one group per START (or per maneuver index), with its events."""
    groups: list[dict] = []
    cur: dict | None = None
    for e in sorted(events, key=lambda x: x["time_s"]):
        new_index = cur is not None and e.get("maneuver_index") != cur["maneuver_index"]
        if e["event"] == "START" or cur is None or new_index:
            cur = {"maneuver": e.get("maneuver", ""), "maneuver_index": e.get("maneuver_index", 0),
                   "start_s": e["time_s"], "end_s": e["time_s"], "events": [], "outcome": ""}
            groups.append(cur)
        cur["events"].append(e)
        cur["end_s"] = e["time_s"]
        if e["event"] in CLOSING_NAMES:
            cur["outcome"] = e["event"]
    return groups


def _overlap(a0, a1, b0, b1) -> float:
    return max(0.0, min(a1, b1) - max(a0, b0))


def compare(reduced, live: dict) -> str:
    """Agreement of one reduced MetricResult with one live metric dict."""
    a, b = reduced.value, live.get("value", math.nan)
    fa, fb = math.isfinite(a), math.isfinite(b)
    if not fa and not fb:
        return "equal" if bool(reduced.valid) == bool(live.get("valid")) else "differs (validity)"
    if fa != fb:
        return "differs (one is invalid)"
    rel = abs(a - b) / max(abs(b), 1e-300) if b != 0 else abs(a)
    if rel <= EQUAL_REL:
        return "equal"
    if rel <= CLOSE_REL:
        return f"close ({rel:.1e} relative)"
    return f"differs ({rel:.1e} relative)"


def cross_check(res) -> list[dict]:
    """Match recorded maneuvers to test points (fills their events, crosscheck and live)."""
    rows: list[dict] = []
    groups = event_groups(res.events)
    used: set[str] = set()
    for g in groups:
        best, score = None, 0.0
        for tp in res.test_points:
            p = tp.point
            a0, a1 = p.start_s + tp.time_offset_s, p.end_s + tp.time_offset_s
            s = _overlap(a0, a1, g["start_s"], g["end_s"])
            instant = g["start_s"] == g["end_s"] and a0 <= g["start_s"] <= a1
            if s > score or (best is None and instant):
                best, score = tp, s
        row = {"maneuver": g["maneuver"], "maneuver_index": g["maneuver_index"],
               "start_s": g["start_s"], "end_s": g["end_s"], "outcome": g["outcome"],
               "test_point": best.id if best else None,
               "detected": best.point.maneuver if best else None}
        if best is None:
            row["verdict"] = "missed: no test point detected during this recorded maneuver"
        else:
            used.add(best.id)
            c0 = best.point.core[0] + best.time_offset_s
            c1 = best.point.core[1] + best.time_offset_s
            row["start_offset_s"] = c0 - g["start_s"]
            row["end_offset_s"] = c1 - g["end_s"]
            agree = best.point.maneuver == g["maneuver"]
            row["verdict"] = "agrees" if agree else (
                f"kind differs: detected {best.point.maneuver}, events say {g['maneuver']}")
            best.events.extend(g["events"])
            best.crosscheck.append(
                f"recorded {g['maneuver']} #{g['maneuver_index']} ({g['outcome'] or 'no end'}) "
                f"{g['start_s']:.2f}-{g['end_s']:.2f} s: {row['verdict']}; detected start "
                f"{row['start_offset_s']:+.2f} s, end {row['end_offset_s']:+.2f} s")
            if not agree:
                best.flags.append(row["verdict"])
            _live(best, g, res.live_metrics)
        rows.append(row)
    for tp in res.test_points:
        if groups and tp.id not in used:
            tp.crosscheck.append("no recorded maneuver event during this test point")
    if not groups and res.live_metrics:
        for tp in res.test_points:  # no events: match live metrics by time and kind
            p = tp.point
            g = {"maneuver": p.maneuver, "maneuver_index": None,
                 "start_s": p.start_s + tp.time_offset_s, "end_s": p.end_s + tp.time_offset_s}
            _live(tp, g, res.live_metrics)
    return rows


def _live(tp, g: dict, live: list[dict]) -> None:
    for m in live:
        if m.get("maneuver") != g["maneuver"]:
            continue
        if g["maneuver_index"] is not None:
            if m.get("maneuver_index") != g["maneuver_index"]:
                continue
        elif not (g["start_s"] - 0.5 <= m.get("stamp_s", math.nan) <= g["end_s"] + 0.5):
            continue
        red = tp.metrics.get(m["name"])
        entry = {"value": m["value"], "valid": m["valid"], "reason": m["reason"],
                 "units": m["units"]}
        entry["agreement"] = compare(red, m) if red is not None else "not reduced"
        tp.live[m["name"]] = entry
