"""From raw channel samples to one uniform SI time history, with its data quality.

Steps, per channel: drop non-finite samples, stable-sort by time (counting out-of-order
samples), drop repeated time stamps (keeping the first; counting them), unwrap angles that
the map marks ``unwrap``. Then all channels go onto one grid:

- if every channel shares one set of stamps (a single topic, or a CSV) the grid *is* those
  stamps and no value changes; each contiguous record that is not uniformly spaced (short
  gaps, jitter) is later resampled on its own (:func:`make_uniform`);
- otherwise the grid is uniform at the median spacing of the most densely sampled channel,
  over the span that the required channels cover, and channels are interpolated linearly
  (flag words: previous sample).

Gaps longer than ``max(3 samples, 0.1 s)`` are kept as intervals so test points and
metrics that touch them can be flagged; gaps longer than ``max(50 samples, 2 s)`` and
physically impossible jumps of the state (a new record, e.g. the next maneuver of a card)
split the history into separate segments.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from agility_sim.channels import CHANNELS, TIME
from agility_sim.units import G0_MPS2 as _G

from agility_metrics.reduction.plausibility import LIMITS, plausible

GAP_MIN_S = 0.1
GAP_MIN_SAMPLES = 3.0
SPLIT_MIN_S = 2.0
SPLIT_MIN_SAMPLES = 50.0


@dataclass
class Series:
    """Samples of one channel: times [s] and SI values, plus where they came from."""

    t: np.ndarray
    v: np.ndarray
    label: str
    unwrap: bool = False


@dataclass
class Quality:
    """Data-quality bookkeeping of one input."""

    duplicates: int = 0
    conflicting_duplicates: int = 0
    out_of_order: int = 0
    nonfinite: int = 0
    #: channel -> samples excluded as physically impossible (plausibility.LIMITS)
    implausible: dict[str, int] = field(default_factory=dict)
    gaps: list[tuple[float, float]] = field(default_factory=list)  #: [start, end] s
    rate_hz: float = float("nan")  #: rate of the grid
    channel_rate_hz: dict[str, float] = field(default_factory=dict)
    resampled: bool = False
    issues: list[str] = field(default_factory=list)


def _median_dt(t: np.ndarray) -> float:
    d = np.diff(t)
    d = d[d > 0]
    return float(np.median(d)) if d.size else float("nan")


def clean_series(s: Series, q: Quality, name: str = "") -> Series:
    """Finite, physically possible, time-ordered, de-duplicated samples of channel ``name``
    (bookkeeping in ``q``)."""
    t = np.asarray(s.t, float)
    v = np.asarray(s.v, float)
    ok = np.isfinite(t) & np.isfinite(v)
    q.nonfinite += int((~ok).sum())
    t, v = t[ok], v[ok]
    if name in LIMITS:
        possible = plausible(name, v)
        if not possible.all():
            q.implausible[name] = q.implausible.get(name, 0) + int((~possible).sum())
            t, v = t[possible], v[possible]
    back = int((np.diff(t) < 0).sum())
    if back:
        q.out_of_order += back
        order = np.argsort(t, kind="stable")
        t, v = t[order], v[order]
    if t.size > 1:
        same = np.diff(t) <= 1e-9 + 4.0 * np.spacing(np.abs(t[1:]))
        if same.any():
            q.duplicates += int(same.sum())
            keep = np.concatenate(([True], ~same))
            # a repeated stamp with another value is worth telling apart
            q.conflicting_duplicates += int((same & (np.diff(v) != 0)).sum())
            t, v = t[keep], v[keep]
    if s.unwrap and v.size:
        v = np.unwrap(v)
    return Series(t, v, s.label, s.unwrap)


def find_gaps(t: np.ndarray) -> list[tuple[float, float]]:
    """Intervals between samples longer than max(3 samples, 0.1 s)."""
    if t.size < 3:
        return []
    dt = _median_dt(t)
    lim = max(GAP_MIN_SAMPLES * dt, GAP_MIN_S)
    d = np.diff(t)
    idx = np.flatnonzero(d > lim)
    return [(float(t[i]), float(t[i + 1])) for i in idx]


def _merge(intervals: list[tuple[float, float]]) -> list[tuple[float, float]]:
    out: list[tuple[float, float]] = []
    for a, b in sorted(intervals):
        if out and a <= out[-1][1]:
            out[-1] = (out[-1][0], max(out[-1][1], b))
        else:
            out.append((a, b))
    return out


def assemble(series: dict[str, Series], required: list[str], q: Quality,
             constants: dict[str, float] | None = None) -> dict[str, np.ndarray]:
    """Put cleaned channels on one time grid; returns the history (``time_s`` + channels)."""
    series = {k: s for k, s in series.items() if s.t.size >= 2}
    if not series:
        return {}
    for k, s in series.items():
        q.channel_rate_hz[k] = 1.0 / _median_dt(s.t) if s.t.size > 1 else float("nan")
    master = max(series, key=lambda k: series[k].t.size)
    tm = series[master].t
    same = all(s.t.size == tm.size and np.array_equal(s.t, tm) for s in series.values())
    dtm = _median_dt(tm)
    gaps: list[tuple[float, float]] = []
    for s in series.values():
        gaps += find_gaps(s.t)
    q.gaps = _merge(gaps)
    if same:  # one set of stamps: keep them (segments are made uniform one by one)
        grid = tm
        out = {TIME: grid.copy()}
        for k, s in series.items():
            out[k] = s.v.copy()
    else:
        req = [k for k in required if k in series] or [master]
        t0 = max(series[k].t[0] for k in req)
        t1 = min(series[k].t[-1] for k in req)
        if not (t1 > t0):
            return {}
        dtm = _grid_step(dtm, t1 - t0, tm.size)
        n = int(np.floor((t1 - t0) / dtm + 1e-6)) + 1
        grid = t0 + dtm * np.arange(n)
        out = {TIME: grid}
        for k, s in series.items():
            if CHANNELS.get(k) is not None and CHANNELS[k].kind == "bits":
                i = np.clip(np.searchsorted(s.t, grid, side="right") - 1, 0, s.t.size - 1)
                out[k] = s.v[i]
            else:
                out[k] = np.interp(grid, s.t, s.v)
        q.resampled = True
    for k, v in (constants or {}).items():
        out.setdefault(k, np.full(grid.size, float(v)))
    q.rate_hz = 1.0 / _median_dt(grid) if grid.size > 1 else float("nan")
    return out


def _grid_step(dt: float, span: float, samples: int) -> float:
    """The grid step: the median step, but never more than 4 grid points per sample."""
    return max(dt, span / (4.0 * max(samples, 2))) if np.isfinite(dt) and dt > 0 else \
        span / (4.0 * max(samples, 2))


def is_uniform(t: np.ndarray) -> bool:
    """Equally spaced within half a step (jitter allowed, no gaps)."""
    d = np.diff(t)
    if not d.size:
        return True
    dt = float(np.median(d))
    return float(d.max()) <= 1.5 * dt and float(d.min()) >= 0.5 * dt


def make_uniform(h: dict[str, np.ndarray]) -> bool:
    """Resample a segment onto a uniform grid at its median step, in place (True if done)."""
    t = h[TIME]
    if t.size < 3 or is_uniform(t):
        return False
    dt = _grid_step(_median_dt(t), float(t[-1] - t[0]), t.size)
    n = int(np.floor((t[-1] - t[0]) / dt + 1e-6)) + 1
    grid = t[0] + dt * np.arange(n)
    for k, v in list(h.items()):
        if k == TIME:
            continue
        if CHANNELS.get(k) is not None and CHANNELS[k].kind == "bits":
            i = np.clip(np.searchsorted(t, grid, side="right") - 1, 0, t.size - 1)
            h[k] = v[i]
        else:
            h[k] = np.interp(grid, t, v)
    h[TIME] = grid
    return True


def split_limit(t: np.ndarray) -> float:
    """Gaps longer than this split a history into separate records [s]."""
    return max(SPLIT_MIN_SAMPLES * _median_dt(t), SPLIT_MIN_S) if t.size > 1 else SPLIT_MIN_S


def gap_mask(t: np.ndarray, gaps: list[tuple[float, float]]) -> np.ndarray:
    """True at grid times strictly inside a gap."""
    m = np.zeros(t.size, dtype=bool)
    for a, b in gaps:
        m |= (t > a) & (t < b)
    return m


def segments(h: dict[str, np.ndarray], gaps: list[tuple[float, float]],
             record_time: np.ndarray | None = None) -> list[tuple[int, int]]:
    """Index ranges [i0, i1) of contiguous records: split at long gaps and state jumps.

    ``record_time`` is an elapsed-time channel of the record (AircraftState ``time_s``), if
    any; where it restarts relative to the stamps a new record begins.
    """
    t = h[TIME]
    n = t.size
    if n < 2:
        return [(0, n)] if n else []
    cut = np.zeros(n - 1, dtype=bool)
    lim = split_limit(t)
    for a, b in gaps:
        if b - a > lim:
            i = int(np.searchsorted(t, a, side="right"))
            j = int(np.searchsorted(t, b, side="left"))
            if 0 <= i - 1 < n - 1:
                cut[max(i - 1, 0):max(j - 1, i)] = True
    step = np.maximum(np.diff(t), 1e-9)
    v = h.get("true_airspeed_mps")
    vmax = np.maximum(v[:-1], v[1:]) if v is not None else np.full(n - 1, 400.0)
    if v is not None:
        cut |= np.abs(np.diff(v)) > 30.0 * _G * step + 5.0  # > 30 g along the path
    if "altitude_m" in h:
        cut |= np.abs(np.diff(h["altitude_m"])) > 1.5 * vmax * step + 20.0
    if "north_m" in h and "east_m" in h:
        jump = np.hypot(np.diff(h["north_m"]), np.diff(h["east_m"]))
        cut |= jump > 1.5 * vmax * step + 20.0
    if "heading_rad" in h:
        cut |= np.abs(np.diff(h["heading_rad"])) > np.maximum(np.radians(30.0),
                                                              np.radians(120.0) * step)
    if record_time is not None and record_time.size == n:
        # the record's own clock restarted (a new record, e.g. the next maneuver of a card)
        cut |= np.abs(np.diff(t - record_time)) > 1e-6
    idx = np.flatnonzero(cut)
    bounds = [0, *(int(i) + 1 for i in idx), n]
    out = [(a, b) for a, b in zip(bounds[:-1], bounds[1:], strict=True) if b - a >= 2]
    return out
