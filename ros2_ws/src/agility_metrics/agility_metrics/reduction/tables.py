"""The reduction as plain tables and JSON (SI values, plus the thesis's display units)."""

from __future__ import annotations

import math

from agility_metrics.display import display
from agility_metrics.reduction.reduce import InputResult, Reduction, TestPointResult


def metric_rows(red: Reduction) -> list[dict]:
    """One row per (test point, metric)."""
    rows = []
    for inp, tp in red.test_points:
        for m in tp.metrics.values():
            dv, du = display(m.name, m.value, m.units)
            live = tp.live.get(m.name, {})
            rows.append({
                "input": inp.path, "test_point": tp.id, "maneuver": tp.point.maneuver,
                "metric": m.name, "value": m.value, "units": m.units, "valid": bool(m.valid),
                "reason": m.reason, "display_value": dv, "display_units": du,
                "window_start_s": m.window_start_s, "window_end_s": m.window_end_s,
                "mach": m.mach, "altitude_m": m.altitude_m, "load_factor": m.load_factor,
                "live_value": live.get("value", math.nan), "live_agreement":
                    live.get("agreement", ""),
            })
    return rows


def test_point_row(inp: InputResult, tp: TestPointResult) -> dict:
    p = tp.point
    return {"input": inp.path, "test_point": tp.id, "maneuver": p.maneuver,
            "segment": tp.segment, "start_s": p.start_s, "end_s": p.end_s,
            "core_start_s": p.core[0], "core_end_s": p.core[1],
            "time_offset_s": tp.time_offset_s,
            "mach": p.info.get("mach", math.nan), "altitude_m": p.info.get("altitude_m", math.nan),
            "load_factor": p.info.get("load_factor", math.nan),
            "metrics": len(tp.metrics), "valid_metrics": sum(m.valid for m in tp.metrics.values()),
            "flags": " | ".join(tp.flags), "crosscheck": " | ".join(tp.crosscheck)}


def test_point_rows(red: Reduction) -> list[dict]:
    return [test_point_row(i, tp) for i, tp in red.test_points]


def _quality(inp: InputResult) -> dict:
    q = inp.quality
    return {"rate_hz": q.rate_hz, "channel_rate_hz": q.channel_rate_hz,
            "duplicates": q.duplicates, "conflicting_duplicates": q.conflicting_duplicates,
            "out_of_order": q.out_of_order, "nonfinite": q.nonfinite,
            "gaps": [{"start_s": a, "end_s": b} for a, b in q.gaps], "resampled": q.resampled}


def reduction_dict(red: Reduction) -> dict:
    """The whole reduction as a JSON-able dict (no time histories)."""
    from dataclasses import asdict

    cfg = red.options.conditioning
    out = {"conditioning": asdict(cfg), "thresholds": asdict(red.options.thresholds),
           "min_rate_hz": red.options.min_rate_hz, "inputs": []}
    for inp in red.inputs:
        d = {"path": inp.path, "kind": inp.kind, "error": inp.error, "channel_map": inp.map_name,
             "channel_map_origin": inp.map_origin, "aircraft": inp.aircraft,
             "time_origin_s": inp.time_origin_s,
             "issues": inp.issues, "quality": _quality(inp),
             "segments": [{"index": s.index, "start_s": s.start_s, "end_s": s.end_s,
                           "samples": s.samples, "time_offset_s": s.time_offset_s,
                           "smoothed": s.notes.smoothed, "derived": s.notes.derived,
                           "unavailable": s.notes.unavailable} for s in inp.segments],
             "crosscheck": inp.crosscheck, "test_points": []}
        for tp in inp.test_points:
            row = test_point_row(inp, tp)
            row.pop("input")
            row["flags"] = tp.flags
            row["crosscheck"] = tp.crosscheck
            row["marks"] = [{"time_s": t, "label": lab} for t, lab in tp.point.marks]
            row["info"] = tp.point.info
            row["metrics"] = {k: {"value": m.value, "units": m.units, "valid": bool(m.valid),
                                  "reason": m.reason, "window_start_s": m.window_start_s,
                                  "window_end_s": m.window_end_s, "mach": m.mach,
                                  "altitude_m": m.altitude_m, "load_factor": m.load_factor,
                                  "live": tp.live.get(k)} for k, m in tp.metrics.items()}
            d["test_points"].append(row)
        out["inputs"].append(d)
    return out
