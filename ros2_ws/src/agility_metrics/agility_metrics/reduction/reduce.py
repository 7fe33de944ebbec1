"""The reduction pipeline: inputs -> SI history -> segments -> test points -> metrics.

For each input: extract the mapped channels (:mod:`extract`), clean and grid them
(:mod:`timeseries`), split into contiguous records, then per record smooth noisy channels
and derive missing ones (:mod:`derive`), detect test points (:mod:`detect`), compute their
metrics (:mod:`mapping`) and cross-check them against recorded maneuver events and live
metrics (:mod:`crosscheck`). An input that cannot be read gets an error entry; only when
no input is readable does :func:`reduce_inputs` raise (one line, exit code 2 in the CLI).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from agility_sim.aircraft import aircraft_from_text, load_aircraft
from agility_sim.channels import CHANNELS, TIME

from agility_metrics.maneuver_metrics import MetricResult
from agility_metrics.reduction import crosscheck, mapping
from agility_metrics.reduction.channel_map import ChannelMap
from agility_metrics.reduction.derive import Conditioning, Notes, derive, smooth_noisy
from agility_metrics.reduction.detect import TestPoint, Thresholds, detect
from agility_metrics.reduction.errors import ChannelMapError, ReductionError, UnreadableError
from agility_metrics.reduction.extract import Extracted, extract
from agility_metrics.reduction.plausibility import limits_text
from agility_metrics.reduction.timeseries import (
    Quality,
    Series,
    assemble,
    clean_series,
    make_uniform,
    segments,
    split_limit,
)

#: The channels every reduction needs, directly or derivable (any one of each group).
REQUIRED: tuple[tuple[str, ...], ...] = (
    ("altitude_m",),
    ("true_airspeed_mps", "mach", "calibrated_airspeed_mps"),
    ("heading_rad", "north_m"),
)


RECORD_TIME = "_record_time"
EPOCH_LIKE_S = 1e6  #: first stamps beyond this are epoch times; shown relative to the input
#: channels whose rate matters for event timing (flagged if any is below min_rate_hz)
TIMING_CHANNELS = ("bank_angle_rad", "roll_rate_rad_s", "heading_rad", "load_factor",
                   "pitch_angle_rad", "throttle", "true_airspeed_mps", "altitude_m")


@dataclass(frozen=True)
class ReduceOptions:
    """Everything that steers a reduction."""

    channel_map: ChannelMap | None = None
    aircraft: str | None = None  #: overrides the map's aircraft; default f99a
    conditioning: Conditioning = Conditioning()
    thresholds: Thresholds = Thresholds()
    min_rate_hz: float = 19.5  #: docs/metrics.md §0 asks >= 20 Hz; a little jitter is allowed
    keep_history: bool = True  #: keep the conditioned histories (plots)


@dataclass
class TestPointResult:
    """A test point and its metrics, flags and cross-check."""

    id: str
    point: TestPoint
    segment: int
    metrics: dict[str, MetricResult]
    flags: list[str] = field(default_factory=list)
    time_offset_s: float = 0.0  #: add to the test point's times to get the input's time base
    events: list[dict] = field(default_factory=list)  #: recorded events inside it
    crosscheck: list[str] = field(default_factory=list)
    live: dict[str, dict] = field(default_factory=dict)  #: metric -> live value comparison


@dataclass
class SegmentInfo:
    """One contiguous record of an input."""

    index: int
    start_s: float  #: input time base
    end_s: float
    samples: int
    notes: Notes
    history: dict[str, np.ndarray] | None = None
    time_offset_s: float = 0.0


@dataclass
class InputResult:
    """The reduction of one input file."""

    path: str
    kind: str = ""
    map_name: str = ""
    map_origin: str = ""
    aircraft: str = ""
    quality: Quality = field(default_factory=Quality)
    issues: list[str] = field(default_factory=list)
    segments: list[SegmentInfo] = field(default_factory=list)
    test_points: list[TestPointResult] = field(default_factory=list)
    events: list[dict] = field(default_factory=list)
    live_metrics: list[dict] = field(default_factory=list)
    crosscheck: list[dict] = field(default_factory=list)
    metadata: dict = field(default_factory=dict)
    time_origin_s: float = 0.0  #: epoch time of t = 0 when the input had epoch stamps
    error: str | None = None


@dataclass
class Reduction:
    """The reduction of every input."""

    inputs: list[InputResult]
    options: ReduceOptions

    @property
    def test_points(self) -> list[tuple[InputResult, TestPointResult]]:
        return [(i, tp) for i in self.inputs for tp in i.test_points]


def _aircraft(name: str):
    return load_aircraft(name)


def _recorded_aircraft(ex: Extracted, res: InputResult):
    """The aircraft model recorded in a project bag's run description (file content)."""
    a = ex.run_info.get("aircraft") if ex.run_info else None
    if not isinstance(a, dict) or not isinstance(a.get("text"), str):
        return None
    try:
        ac = aircraft_from_text(a["text"], str(a.get("source", "<run info>")))
    except Exception as exc:  # noqa: BLE001 - a bad recorded model falls back to the default
        res.issues.append(f"recorded aircraft model unusable ({type(exc).__name__}); "
                          "using f99a")
        return None
    res.aircraft = f"{ac.name} (recorded in the bag)"
    return ac


def _history(ex: Extracted, q: Quality) -> dict[str, np.ndarray]:
    cleaned = {k: clean_series(s, q, k) for k, s in ex.series.items()}
    if ex.record_time is not None:
        cleaned[RECORD_TIME] = clean_series(ex.record_time, Quality())
    required = [g[0] for g in REQUIRED if g[0] in cleaned]
    h = assemble(cleaned, required, q, ex.cmap.constants)
    missing = [g for g in REQUIRED if not any(k in h for k in g)]
    if not h or missing:
        what = " or ".join(missing[0]) if missing else "any channel"
        have = ", ".join(sorted(k for k in ex.series)) or "none"
        bad = [f"{k}: {n} samples outside {limits_text(k)}" for k, n in
               sorted(q.implausible.items()) if not missing or k in missing[0]]
        why = f"; physically impossible samples excluded ({'; '.join(bad)})" if bad else ""
        raise UnreadableError(f"{ex.path}: cannot reduce: no usable {what} "
                              f"(channels read: {have}){why}")
    return h


def _segment_time(h: dict[str, np.ndarray]) -> tuple[np.ndarray, float]:
    """The record's own elapsed time if it runs with the stamps (project bags), else stamps."""
    t = h[TIME]
    rt = h.pop(RECORD_TIME, None)
    if rt is None or rt.size < 2 or not np.isfinite(rt).all():
        return t, 0.0
    off = t - rt
    if float(np.ptp(off)) <= 1e-6:
        return rt, float(np.median(off))
    return t, 0.0


def _smoothing_window(notes: Notes, t: np.ndarray, cfg: Conditioning) -> int:
    if not notes.smoothed or t.size < 3:
        return 0
    dt = float(np.median(np.diff(t)))
    return max(5, int(round(cfg.derivative_window_s / dt)) | 1)


def reduce_input(path: str | Path, options: ReduceOptions) -> InputResult:
    """Reduce one input; errors become ``error`` (never raised)."""
    res = InputResult(str(path))
    try:
        with np.errstate(all="ignore"), warnings.catch_warnings():
            warnings.simplefilter("ignore")  # damaged data overflows; results say so
            _reduce_into(res, options)
    except ReductionError as exc:
        res.error = str(exc)
    except Exception as exc:  # noqa: BLE001 - never a traceback for one bad input
        res.error = f"{path}: cannot reduce ({type(exc).__name__}: {exc})"
    return res


def _reduce_into(res: InputResult, options: ReduceOptions) -> None:
    ex = extract(res.path, options.channel_map)
    res.kind, res.map_name, res.map_origin = ex.kind, ex.cmap.name, ex.cmap.origin
    res.issues, res.events, res.live_metrics = ex.issues, ex.events, ex.live_metrics
    res.metadata = ex.metadata
    res.aircraft = options.aircraft or ex.cmap.aircraft or "f99a"
    recorded = None if (options.aircraft or ex.cmap.aircraft) else _recorded_aircraft(ex, res)
    try:
        ac = recorded or _aircraft(res.aircraft)
    except ReductionError:
        raise
    except Exception as exc:  # AircraftFileError etc. are AgilityErrors with one line
        raise ChannelMapError(f"aircraft {res.aircraft!r}: {exc}") from None
    q = res.quality
    h = _history(ex, q)
    if h[TIME][0] > EPOCH_LIKE_S:  # epoch stamps: count from the first second of the input
        origin = float(np.floor(h[TIME][0]))
        res.time_origin_s = origin
        h[TIME] = h[TIME] - origin
        q.gaps = [(a - origin, b - origin) for a, b in q.gaps]
        for e in res.events:
            e["time_s"] -= origin
        for m in res.live_metrics:
            m["stamp_s"] -= origin
    _quality_issues(q, res.issues, split_limit(h[TIME]))
    cfg = options.conditioning
    slow = sorted(k for k in TIMING_CHANNELS if q.channel_rate_hz.get(k, math.inf)
                  < options.min_rate_hz and k in ex.series)
    n_tp = 0
    for k, (i0, i1) in enumerate(segments(h, q.gaps, h.get(RECORD_TIME))):
        seg = {name: v[i0:i1].copy() for name, v in h.items()}
        if make_uniform(seg):
            res.issues.append(f"record {k}: resampled onto a uniform "
                              f"{1.0 / float(np.median(np.diff(seg[TIME]))):.1f} Hz grid "
                              "(linear) across its gaps or jitter")
        stamps = seg[TIME].copy()
        seg[TIME], offset = _segment_time(seg)
        notes = Notes()
        smooth_noisy(seg, cfg, notes)
        derive(seg, ac.weight_n, ac, cfg, notes)
        info = SegmentInfo(k, float(stamps[0]), float(stamps[-1]), i1 - i0, notes,
                           seg if options.keep_history else None, offset)
        res.segments.append(info)
        window = _smoothing_window(notes, seg[TIME], cfg)
        seg_gaps = [(a - offset, b - offset) for a, b in q.gaps]
        try:
            points = detect(seg, options.thresholds)
        except KeyError as exc:
            res.issues.append(f"record {k}: no test-point detection: channel {exc.args[0]!r} "
                              "unavailable")
            points = []
        for tp in points:
            n_tp += 1
            metrics, cflags = mapping.compute_safe(tp, seg, ac, window)
            tp.flags += cflags
            rate = 1.0 / float(np.median(np.diff(seg[TIME][tp.i0:tp.i1]))) \
                if tp.i1 - tp.i0 > 1 else math.nan
            metrics, dflags = mapping.apply_data_flags(metrics, tp, seg_gaps, rate, slow,
                                                       options.min_rate_hz)
            res.test_points.append(TestPointResult(
                f"TP{n_tp}", tp, k, metrics, [*tp.flags, *dflags], offset))
    if not res.segments:
        raise UnreadableError(f"{res.path}: no contiguous record of two or more samples")
    res.crosscheck = crosscheck.cross_check(res)


def _quality_issues(q: Quality, issues: list[str], limit: float) -> None:
    if q.out_of_order:
        issues.append(f"{q.out_of_order} samples out of time order (sorted)")
    if q.duplicates:
        extra = f", {q.conflicting_duplicates} with different values" \
            if q.conflicting_duplicates else ""
        issues.append(f"{q.duplicates} duplicated time stamps (first kept{extra})")
    if q.nonfinite:
        issues.append(f"{q.nonfinite} non-finite samples dropped")
    for name, n in sorted(q.implausible.items()):
        issues.append(f"{n} samples of {name} are physically impossible (outside "
                      f"{limits_text(name)}); excluded")
    for a, b in q.gaps:
        kind = "record break" if b - a > limit else "data gap"
        issues.append(f"{kind}: no data {a:.3f}-{b:.3f} s ({b - a:.3f} s)")
    if q.resampled:
        issues.append(f"channels merged onto a uniform {q.rate_hz:.1f} Hz grid (linear)")


def reduce_inputs(paths: list[str | Path], options: ReduceOptions | None = None) -> Reduction:
    """Reduce every input. UnreadableError if none of them could be read."""
    options = options or ReduceOptions()
    results = [reduce_input(p, options) for p in paths]
    if results and all(r.error for r in results):
        if len(results) == 1:
            raise UnreadableError(results[0].error)
        raise UnreadableError(f"none of the {len(results)} inputs could be read; first: "
                              f"{results[0].error}")
    return Reduction(results, options)


__all__ = ["CHANNELS", "InputResult", "ReduceOptions", "Reduction", "Series", "TestPointResult",
           "reduce_input", "reduce_inputs"]
