"""Test-point detection from the time history alone (no maneuver events needed).

Each detector looks for the signature of one kind of test point, in this order, which is
:meth:`Detector.detect`'s (an earlier one claims its time span, so later ones do not reuse
it):

1. ``max_accel`` (thesis trajectory 3): wings level, N_z unloaded from >= 1.3 to <= 0.5 and
   held there, with CAS gaining >= 10 m/s.
2. ``power_transition`` (Eidetics AA): throttle moves of >= 0.3 of its range, grouped
   while the dwells between them are <= 30 s; the dwell before the first and after the
   last bound the test point.
3. Turn episodes: from a roll-in to a roll-out, with |bank| >= 30 deg cores merged across
   reversals. An episode with two or more bank reversals is ``scissors``; one with a roll of
   45-135 deg from a stabilised loaded turn (N_z >= 1.5) is ``loaded_roll`` (TA); a single
   large reversal is ``scissors``; a roll-in from wings level with >= 150 deg of heading
   change is ``combat_cycle`` (DT, V/Vc, CCT, EA; the unload and acceleration after it are
   included); otherwise a steady part of >= 3 s (no roll) is ``level_turn``.
4. Wings-level pulls: ``vertical_loop`` (trajectory 1), a pull (N_z >= 1.5) taking the
   flight path past 60 deg; else ``pitch_capture`` (Eidetics PA), a pull or push that
   changes the pitch attitude by >= 5 deg and then holds it (|q| <= 2 deg/s for 1 s).

Thresholds are in :class:`Thresholds`. Windows get up to ``pre_margin_s`` of the data
before (none for combat cycles and scissors, whose metrics count from the roll-in) and
``post_margin_s`` after (none for the trajectory maneuvers, whose metrics run to the end
of their window), never reaching into another test point or past a segment. Each test point
carries its detected marks (roll-in, 180 deg, unload, transitions, capture ...) for the
plots and for the cross-check against recorded maneuver events.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from agility_sim.channels import TIME
from agility_sim.units import DEG_RAD as D2R
from agility_sim.units import FT_M
from agility_sim.units import KT_MPS as KT

from agility_metrics.reduction.derive import rate

NO_PRE_MARGIN = ("combat_cycle", "scissors")
#: trajectory maneuvers whose metrics run to the end of the data they are given
NO_POST_MARGIN = ("scissors", "vertical_loop", "max_accel")
PITCH_SETTLE_S = 2.0  #: margin after the pitch rate settles [s]
HOLD_SLACK = 0.6  #: detection accepts holds of 60 % of the metric's (which decides validity)


@dataclass(frozen=True)
class Thresholds:
    """Detection thresholds (SI; degrees where the name says so)."""

    bank_turn_deg: float = 30.0
    bank_level_deg: float = 15.0
    roll_rate_deg_s: float = 10.0
    roll_still_deg_s: float = 5.0
    roll_min_deg: float = 30.0
    loaded_nz: float = 1.5
    loaded_roll_min_deg: float = 45.0
    loaded_roll_max_deg: float = 135.0
    reversal_min_deg: float = 135.0
    heading_cycle_deg: float = 150.0
    heading_required_deg: float = 180.0
    level_turn_min_s: float = 3.0
    throttle_step: float = 0.3
    dwell_max_s: float = 30.0
    pull_nz: float = 1.5
    loop_gamma_deg: float = 60.0
    pitch_change_deg: float = 5.0
    pitch_still_deg_s: float = 2.0
    pitch_hold_s: float = 1.0
    unload_from_nz: float = 1.3
    unload_to_nz: float = 0.5
    accel_gain_mps: float = 10.0
    pre_margin_s: float = 1.0  #: steady data kept before a test point (not combat/scissors)
    post_margin_s: float = 0.5
    # checks of a detected test point (flags) and the edges of a turn episode
    altitude_band_m: float = 200 * FT_M  #: altitude held within this of the entry
    load_band_nz: float = 0.5  #: N_z held within +- this (loaded roll; level-turn spread)
    roll_search_s: float = 5.0  #: how far back a roll-in (or a loaded roll's entry) is sought
    roll_in_bank_deg: float = 2.0  #: a roll-in starts where |bank| falls to this
    roll_in_slack_deg: float = 0.5  #: |bank| may grow this much between samples going back
    roll_out_bank_deg: float = 5.0  #: a roll-out ends where |bank| falls to this
    loaded_entry_bank_deg: float = 20.0  #: a loaded roll starts from at least this bank
    bank_capture_deg: float = 5.0  #: a bank angle is captured within this of the target
    capture_margin_s: float = 0.5  #: data kept after a capture
    unload_nz: float = 1.1  #: a combat cycle is unloaded at N_z <= this (and wings level)
    unload_bank_deg: float = 5.0  #: ... with |bank| <= this
    speed_regained_mps: float = KT  #: the entry speed is regained within this


@dataclass
class TestPoint:
    """One detected test point: its kind, window [s] and what was seen in it."""

    maneuver: str
    start_s: float
    end_s: float
    marks: list[tuple[float, str]] = field(default_factory=list)
    flags: list[str] = field(default_factory=list)
    info: dict[str, float] = field(default_factory=dict)
    core: tuple[float, float] = (float("nan"), float("nan"))  #: the maneuver itself, no margins
    i0: int = 0  #: window as indices [i0, i1) of the segment
    i1: int = 0


def runs(mask: np.ndarray, join: int = 0, min_len: int = 1) -> list[tuple[int, int]]:
    """[start, stop) index runs where ``mask`` is True; runs closer than ``join`` merged."""
    m = np.asarray(mask, bool)
    if not m.any():
        return []
    d = np.diff(np.concatenate(([0], m.astype(np.int8), [0])))
    starts, stops = np.flatnonzero(d == 1), np.flatnonzero(d == -1)
    out: list[list[int]] = []
    for a, b in zip(starts, stops, strict=True):
        if out and a - out[-1][1] <= join:
            out[-1][1] = int(b)
        else:
            out.append([int(a), int(b)])
    return [(a, b) for a, b in out if b - a >= min_len]


def _held(cond: np.ndarray, start: int, samples: int) -> int:
    """First index >= start from which ``cond`` holds for ``samples`` sample intervals.

    A run reaching the end of the data counts if it spans ``samples`` intervals.
    """
    for a, b in runs(cond[start:]):
        if b - a - 1 >= samples - 1e-9:
            return start + a
    return -1


class _Features:
    """Detection signals of one segment (degrees where named so)."""

    def __init__(self, h: dict[str, np.ndarray]) -> None:
        self.t = t = h[TIME]
        self.n = t.size
        self.dt = float(np.median(np.diff(t))) if t.size > 1 else 0.01
        self.bank = np.degrees(h["bank_angle_rad"])
        self.p = np.degrees(rate(t, h["bank_angle_rad"], 0.2))  # chatter-free roll rate
        self.nz = h["load_factor"]
        self.psi = np.degrees(h["heading_rad"])
        self.gam = np.degrees(h["flight_path_angle_rad"])
        th = h.get("pitch_angle_rad")
        self.theta = np.degrees(th) if th is not None and np.isfinite(th).all() else self.gam
        self.q = np.degrees(rate(t, np.radians(self.theta), 0.3))
        self.v = h["true_airspeed_mps"]
        self.cas = h["calibrated_airspeed_mps"]
        self.alt = h["altitude_m"]
        thr = h.get("throttle")
        self.throttle_source = "throttle"
        if thr is None or not np.isfinite(thr).all():
            tn = h.get("thrust_n")
            if tn is not None and np.isfinite(tn).all() and np.ptp(tn) > 0:
                thr = (tn - tn.min()) / np.ptp(tn)
                self.throttle_source = "thrust (normalised)"
            else:
                thr = None
                self.throttle_source = ""
        self.throttle = thr
        self.thrust = h.get("thrust_n")
        self.speedbrake = h.get("speedbrake")

    def k(self, seconds: float) -> int:
        """Samples in ``seconds`` (at least 1)."""
        return max(1, int(round(seconds / self.dt)))

    def at(self, i: int) -> float:
        return float(self.t[min(max(i, 0), self.n - 1)])


class Detector:
    """Finds the test points of one contiguous segment."""

    def __init__(self, h: dict[str, np.ndarray], th: Thresholds | None = None) -> None:
        self.h = h
        self.th = th or Thresholds()
        self.f = _Features(h)
        self.claimed = np.zeros(self.f.n, dtype=bool)
        self.points: list[tuple[int, int, int, int, TestPoint]] = []  # core and window indices

    # ---- bookkeeping ----------------------------------------------------------------
    def _free(self, a: int, b: int) -> bool:
        return not self.claimed[a:b].any()

    def _claim(self, a: int, b: int, tp: TestPoint) -> None:
        f = self.f
        b = min(b, f.n)
        self.claimed[a:b] = True
        tp.core = (f.at(a), f.at(b - 1))
        self.points.append((a, b, a, b, tp))

    def _windows(self) -> list[TestPoint]:
        """Extend each core by the margins, up to the neighbouring cores and the segment."""
        f = self.f
        pts = sorted(self.points, key=lambda x: x[0])
        out = []
        for j, (a, b, _, _, tp) in enumerate(pts):
            lo = pts[j - 1][1] if j > 0 else 0
            hi = pts[j + 1][0] if j + 1 < len(pts) else f.n
            pre = 0.0 if tp.maneuver in NO_PRE_MARGIN else self.th.pre_margin_s
            w0 = max(lo, a - (f.k(pre) if pre > 0 else 0))
            post = 0.0 if tp.maneuver in NO_POST_MARGIN else self.th.post_margin_s
            w1 = min(hi, b + (f.k(post) if post > 0 else 0))
            tp.i0, tp.i1 = w0, w1
            tp.start_s, tp.end_s = f.at(w0), f.at(w1 - 1)
            tp.info.update(self._condition(a))
            out.append(tp)
        return out

    def _condition(self, i: int) -> dict[str, float]:
        h = self.h
        return {"mach": float(h["mach"][i]), "altitude_m": float(h["altitude_m"][i]),
                "load_factor": float(h["load_factor"][i]),
                "calibrated_airspeed_mps": float(h["calibrated_airspeed_mps"][i])}

    def detect(self) -> list[TestPoint]:
        """All test points, in time order."""
        if self.f.n < 5:
            return []
        self.max_accel()
        self.power_transitions()
        self.turn_episodes()
        self.wings_level_pulls()
        return self._windows()

    # ---- 1. max_accel ------------------------------------------------------------------
    def max_accel(self) -> None:
        f, th = self.f, self.th
        level = np.abs(f.bank) <= th.bank_level_deg
        low = (f.nz <= th.unload_to_nz) & level
        for a, b in runs(low, join=f.k(0.3), min_len=f.k(1.0)):
            # the unload: back from the low-g run to where N_z was still high
            i = a
            lim = max(0, a - f.k(3.0))
            while i > lim and f.nz[i - 1] > f.nz[i] - 1e-9 and level[i - 1]:
                i -= 1
            if f.nz[i] < th.unload_from_nz or not self._free(i, b):
                continue
            gain = float(np.max(f.cas[a:b]) - f.cas[i])
            if gain < th.accel_gain_mps:
                continue
            tp = TestPoint("max_accel", 0.0, 0.0)
            tp.marks = [(f.at(i), "unload start"), (f.at(a), f"N_z <= {th.unload_to_nz:g}"),
                        (f.at(b - 1), f"CAS +{gain / KT:.0f} kt")]
            tp.info["cas_gain_mps"] = gain
            self._claim(i, b, tp)

    # ---- 2. power transitions ------------------------------------------------------------
    def power_transitions(self) -> None:
        f, th = self.f, self.th
        if f.throttle is None:
            return
        thr = f.throttle
        lag = f.k(0.2)
        moving = np.zeros(f.n, dtype=bool)
        moving[lag:] = np.abs(thr[lag:] - thr[:-lag]) > 0.01
        moving[:-lag] |= moving[lag:]  # the lag puts the mark late; pull it back
        trans = []
        for a, b in runs(moving, join=f.k(0.5)):
            # split where the lever reverses (max -> idle -> max with a short dwell)
            d = np.sign(np.round(np.diff(thr[a:min(b + 1, f.n)]), 9))
            nz = np.flatnonzero(d)
            cuts = [a] + [a + int(nz[i]) + 1 for i in range(1, nz.size)
                          if d[nz[i]] != d[nz[i - 1]]] + [b]
            for u, v in zip(cuts[:-1], cuts[1:], strict=True):
                v = min(v, f.n - 1)
                if abs(thr[v] - thr[u]) >= th.throttle_step and self._free(u, v):
                    trans.append((u, v))
        groups: list[list[tuple[int, int]]] = []
        for tr in trans:
            if groups and f.t[tr[0]] - f.t[groups[-1][-1][1]] <= th.dwell_max_s:
                groups[-1].append(tr)
            else:
                groups.append([tr])
        for g in groups:
            a0, b1 = g[0][0], g[-1][1]
            before = self._dwell_start(a0)
            after = self._dwell_end(b1)
            tp = TestPoint("power_transition", 0.0, 0.0)
            for k, (a, b) in enumerate(g):
                d = "to idle" if thr[b] < thr[a] else "to max"
                tp.marks += [(f.at(a), f"throttle {d}"), (f.at(b), "throttle settled")]
                stop = g[k + 1][0] if k + 1 < len(g) else after
                self._spool_flags(tp, a, b, stop, d)
                start = g[k - 1][1] if k else before
                if f.t[a] - f.t[start] < 1.0:
                    tp.flags.append(f"dwell before the throttle move at {f.at(a):.1f} s is only "
                                    f"{f.t[a] - f.t[start]:.1f} s (< 1 s quasi-steady average)")
            if f.t[after - 1] - f.t[b1] < 1.0:
                tp.flags.append(f"dwell after the last throttle move is only "
                                f"{f.t[after - 1] - f.t[b1]:.1f} s (< 1 s quasi-steady average)")
            tp.info["transitions"] = float(len(g))
            tp.info["throttle_source"] = f.throttle_source  # type: ignore[assignment]
            dh = float(np.max(np.abs(f.alt[before:after] - f.alt[before])))
            if dh > th.altitude_band_m:
                tp.flags.append(f"altitude not held: {dh / FT_M:.0f} ft from the first dwell "
                                f"(> {th.altitude_band_m / FT_M:.0f} ft; the P_s states are not "
                                "at one altitude)")
            self._claim(before, after, tp)

    def _dwell_start(self, a: int) -> int:
        f = self.f
        i = max(0, a - f.k(10.0))
        taken = np.flatnonzero(self.claimed[i:a])
        return i + int(taken[-1]) + 1 if taken.size else i

    def _dwell_end(self, b: int) -> int:
        f = self.f
        j = min(f.n, b + f.k(10.0))
        taken = np.flatnonzero(self.claimed[b:j])
        return b + int(taken[0]) if taken.size else j

    def _spool_flags(self, tp: TestPoint, a: int, b: int, stop: int, direction: str) -> None:
        """Flag a dwell that ends before thrust is within 5 % of its new steady value."""
        f = self.f
        if stop - b < 3:
            tp.flags.append(f"dwell too short for a full spool after the throttle move "
                            f"{direction} at {f.at(a):.1f} s (no dwell before the next move)")
            return
        if f.thrust is None or not np.isfinite(f.thrust[a:stop]).all():
            return
        tr = f.thrust
        tail = tr[max(b, stop - f.k(0.5)):stop]
        final = float(np.mean(tail))
        span = abs(final - float(tr[a]))
        if span <= 0:
            return
        off = np.abs(tr[a:stop] - final) > 0.05 * span
        late = np.flatnonzero(off)
        settle = a + int(late[-1]) + 1 if late.size else a
        still_moving = abs(float(tr[stop - 1]) - float(tr[max(a, stop - 1 - f.k(0.5))])) \
            > 0.02 * span
        if still_moving or settle >= stop - 1:
            tp.flags.append(f"dwell too short for a full spool after the throttle move "
                            f"{direction} at {f.at(a):.1f} s (thrust still changing at "
                            f"{f.at(stop - 1):.1f} s)")
        else:
            tp.marks.append((f.at(settle), "thrust within 5 %"))

    # ---- 3./4. wings-level pulls: loop and pitch capture ---------------------------------
    def wings_level_pulls(self) -> None:
        f, th = self.f, self.th
        level = np.abs(f.bank) <= th.bank_level_deg
        pull = ((f.nz >= th.pull_nz) | (f.nz <= 2.0 - th.pull_nz)) & level
        for a, b in runs(pull, join=f.k(0.5), min_len=f.k(0.3)):
            if not self._free(a, b):
                continue
            s = self._pull_start(a)
            hi = min(f.n, b + f.k(2.0))
            gmax = float(np.max(np.abs(f.gam[s:hi])))
            if gmax >= th.loop_gamma_deg:
                top = s + int(np.argmax(np.abs(f.gam[s:hi])))
                end = max(b, top + 1)
                tp = TestPoint("vertical_loop", 0.0, 0.0)
                tp.marks = [(f.at(s), "pull start"), (f.at(top), f"gamma {f.gam[top]:.0f} deg")]
                self._claim(s, min(end, f.n), tp)
                continue
            self._pitch_capture(s, a, b)

    def _pull_start(self, a: int) -> int:
        """Back from the pull to where the pitch rate was still small."""
        f = self.f
        i = a
        lim = max(0, a - f.k(3.0))
        while i > lim and abs(f.q[i - 1]) > self.th.pitch_still_deg_s and not self.claimed[i - 1]:
            i -= 1
        return i

    def _pitch_capture(self, s: int, a: int, b: int) -> None:
        f, th = self.f, self.th
        i0 = s
        theta0 = float(f.theta[i0])
        still = (np.abs(f.q) <= th.pitch_still_deg_s) & (
            np.abs(f.theta - theta0) >= th.pitch_change_deg)
        cap = _held(still, a, f.k(HOLD_SLACK * th.pitch_hold_s))
        stop = min(f.n, b + f.k(10.0))
        tp = TestPoint("pitch_capture", 0.0, 0.0)
        tp.marks = [(f.at(i0), "pull start")]
        if 0 <= cap < stop:
            # the attitude may still creep in once q is small: keep a settling margin, up to
            # the next test point
            later = np.flatnonzero(self.claimed[cap:])
            limit = cap + int(later[0]) if later.size else f.n
            end = min(limit, cap + f.k(th.pitch_hold_s + PITCH_SETTLE_S))
            dtheta = float(f.theta[end - 1] - theta0)  # the attitude once settled
            tp.marks.append((f.at(cap), f"theta held at {f.theta[cap]:.1f} deg"))
        else:
            dtheta = float(f.theta[stop - 1] - theta0)
            end = stop
            tp.flags.append("capture not reached: pitch attitude never held "
                            f"(|q| <= {th.pitch_still_deg_s:g} deg/s for {th.pitch_hold_s:g} s)")
        if abs(dtheta) < th.pitch_change_deg or not self._free(i0, end):
            return
        tp.info["pitch_change_rad"] = dtheta * D2R
        tp.info["pull_start_s"] = f.at(i0)
        self._claim(i0, end, tp)

    # ---- 5. turn episodes ----------------------------------------------------------------
    def turn_episodes(self) -> None:
        f, th = self.f, self.th
        core = np.abs(f.bank) >= th.bank_turn_deg
        for a, b in runs(core, join=f.k(2.0), min_len=f.k(0.5)):
            s, e = self._roll_in(a), self._roll_out(b)
            if not self._free(s, e):
                free = ~self.claimed[s:e]
                parts = runs(free, min_len=f.k(th.level_turn_min_s))
                for pa, pb in parts:
                    self._level_turn(s + pa, s + pb)
                continue
            self._classify(s, a, b, e)

    def _roll_in(self, a: int) -> int:
        f = self.f
        i = a
        th = self.th
        lim = max(0, a - f.k(th.roll_search_s))
        while (i > lim and abs(f.bank[i - 1]) > th.roll_in_bank_deg
               and abs(f.bank[i - 1]) <= abs(f.bank[i]) + th.roll_in_slack_deg):
            i -= 1
        while i > lim and abs(f.p[i - 1]) > self.th.roll_still_deg_s:
            i -= 1
        return i

    def _roll_out(self, b: int) -> int:
        f = self.f
        j = b
        still = self.th.roll_still_deg_s
        while j < f.n and (abs(f.bank[j - 1]) > self.th.roll_out_bank_deg
                           or abs(f.p[j - 1]) > still):
            j += 1
        return min(j, f.n)

    def _rolls(self, s: int, e: int) -> list[tuple[int, int, float]]:
        f, th = self.f, self.th
        out = []
        pieces = []
        for a, b in runs(np.abs(f.p[s:e]) >= th.roll_rate_deg_s, join=f.k(0.15)):
            sign = np.sign(f.p[s + a:s + b])  # split where the roll changes direction
            cuts = [0, *(np.flatnonzero(np.diff(sign) != 0) + 1), b - a]
            pieces += [(s + a + u, s + a + v) for u, v in zip(cuts[:-1], cuts[1:], strict=True)
                       if v > u]
        for a, b in pieces:
            # stretch to where the roll rate is back under the still limit (same direction)
            sg = np.sign(f.p[a])
            while a > s and sg * f.p[a - 1] > th.roll_still_deg_s:
                a -= 1
            while b < e and sg * f.p[b] > th.roll_still_deg_s:
                b += 1
            b = min(b, f.n - 1)
            d = float(f.bank[b] - f.bank[a])
            if abs(d) >= th.roll_min_deg:
                out.append((a, b, d))
        return out

    def _classify(self, s: int, a: int, b: int, e: int) -> None:
        f, th = self.f, self.th
        rolls = self._rolls(s, e)
        loaded = [r for r in rolls if abs(f.bank[r[0]]) >= th.loaded_entry_bank_deg
                  and float(np.min(f.nz[r[0]:r[1] + 1])) >= th.loaded_nz]
        big_rev = [r for r in loaded if abs(r[2]) > th.reversal_min_deg
                   or (np.sign(f.bank[r[0]]) != np.sign(f.bank[r[1]])
                       and abs(f.bank[r[1]]) >= th.bank_turn_deg
                       and abs(r[2]) > th.loaded_roll_max_deg)]
        core_signs = [np.sign(f.bank[(x + y) // 2]) for x, y in
                      runs(np.abs(f.bank[s:e]) >= th.bank_turn_deg, min_len=f.k(0.3))]
        reversals = sum(1 for u, v in zip(core_signs, core_signs[1:], strict=False) if u != v)
        if reversals >= 2 or len(big_rev) >= 2:
            tp = TestPoint("scissors", 0.0, 0.0)
            tp.marks = [(f.at(r[0]), f"reversal {f.bank[r[0]]:.0f} -> {f.bank[r[1]]:.0f} deg")
                        for r in rolls]
            tp.info["reversals"] = float(max(reversals, len(big_rev)))
            self._claim(s, e, tp)
            return
        cands = [r for r in loaded if th.loaded_roll_min_deg <= abs(r[2]) <= th.loaded_roll_max_deg
                 and self._stable_before(r[0], s)]
        if cands:
            self._loaded_roll(s, cands[0], e)
            return
        if big_rev:
            tp = TestPoint("scissors", 0.0, 0.0)
            tp.marks = [(f.at(r[0]), "reversal") for r in big_rev]
            tp.info["reversals"] = float(len(big_rev))
            self._claim(s, e, tp)
            return
        dpsi = np.abs(f.psi[s:e] - f.psi[s])
        rolled_in = abs(f.bank[s]) < th.bank_level_deg
        if rolled_in and float(dpsi.max()) >= th.heading_cycle_deg:
            self._combat_cycle(s, e, dpsi)
            return
        self._level_turn(s, e)

    def _stable_before(self, i: int, s: int) -> bool:
        f = self.f
        lo = max(s, i - f.k(0.5))
        if i - lo < f.k(0.5) - 1 and lo > 0:
            return False
        return bool(np.all(np.abs(f.p[lo:i]) <= self.th.roll_still_deg_s + 1.0))

    def _loaded_roll(self, s: int, r: tuple[int, int, float], e: int) -> None:
        f, th = self.f, self.th
        a, b, d = r
        target = f.bank[b]
        still = (np.abs(f.p) <= th.roll_still_deg_s) & (np.abs(f.bank - target)
                                                         <= th.bank_capture_deg)
        cap = _held(still, b - 1, f.k(HOLD_SLACK * 0.5))
        tp = TestPoint("loaded_roll", 0.0, 0.0)
        start = max(s, a - f.k(th.roll_search_s))
        tp.marks = [(f.at(a), f"roll start ({f.bank[a]:.0f} deg)")]
        nz0 = float(f.nz[max(a - 1, 0)])
        if cap >= 0:
            end = min(f.n, cap + f.k(th.capture_margin_s))
            tp.marks.append((f.at(cap), f"bank captured ({target:.0f} deg)"))
        else:
            end = e
            tp.flags.append(f"capture not reached: bank not held within "
                            f"{th.bank_capture_deg:g} deg and {th.roll_still_deg_s:g} deg/s "
                            f"for {HOLD_SLACK * 0.5:g} s")
        dn = float(np.max(np.abs(f.nz[a:end] - nz0)))
        if dn > th.load_band_nz:
            tp.flags.append(f"N_z not held: left +-{th.load_band_nz:g} g of {nz0:.2f} g "
                            f"(by {dn:.2f} g)")
        tp.info["roll_angle_rad"] = d * D2R
        tp.info["roll_start_s"] = f.at(a)
        tp.info["entry_load_factor"] = nz0
        self._claim(start, end, tp)

    def _combat_cycle(self, s: int, e: int, dpsi: np.ndarray) -> None:
        f, th = self.f, self.th
        tp = TestPoint("combat_cycle", 0.0, 0.0)
        tp.marks = [(f.at(s), "roll-in")]
        k180 = np.flatnonzero(dpsi >= th.heading_required_deg)
        if k180.size:
            tp.marks.append((f.at(s + int(k180[0])),
                             f"heading change {th.heading_required_deg:g} deg"))
        else:
            tp.flags.append(f"heading change only {dpsi.max():.0f} deg "
                            f"(< {th.heading_required_deg:g} deg)")
        # unload and level acceleration back to the entry speed
        v0 = float(f.v[s])
        t180 = s + int(k180[0]) if k180.size else e
        hi = min(f.n, t180 + f.k(120.0))
        nxt = np.flatnonzero(self.claimed[t180:hi] | (np.abs(f.bank[t180:hi]) >= th.bank_turn_deg)
                             & (np.arange(t180, hi) > e + f.k(1.0)))
        hi = t180 + int(nxt[0]) if nxt.size else hi
        unl = np.flatnonzero((f.nz[t180:hi] <= th.unload_nz)
                             & (np.abs(f.bank[t180:hi]) <= th.unload_bank_deg))
        end = hi
        if unl.size:
            ku = t180 + int(unl[0])
            tp.marks.append((f.at(ku), "unloaded"))
            reg = np.flatnonzero(f.v[t180:hi] >= v0 - th.speed_regained_mps)
            if reg.size:
                kr = t180 + int(reg[0])
                tp.marks.append((f.at(max(kr, ku)), "entry speed regained"))
                end = min(hi, max(kr, ku) + 1)
            else:
                tp.flags.append("speed not regained before the record or the next maneuver")
        else:
            tp.flags.append(f"unload not reached (N_z <= {th.unload_nz:g} and |bank| <= "
                            f"{th.unload_bank_deg:g} deg)")
        dh = float(np.max(np.abs(f.alt[s:end] - f.alt[s])))
        if dh > th.altitude_band_m:
            tp.flags.append(f"altitude not held: {dh / FT_M:.0f} ft from entry "
                            f"(> {th.altitude_band_m / FT_M:.0f} ft)")
        tp.info["heading_change_rad"] = float(dpsi.max()) * D2R
        self._claim(s, max(end, e), tp)

    def _level_turn(self, s: int, e: int) -> None:
        f, th = self.f, self.th
        steady = (np.abs(f.p[s:e]) <= th.roll_still_deg_s) & (
            np.abs(f.bank[s:e]) >= th.bank_turn_deg)
        best = max(runs(steady), key=lambda r: r[1] - r[0], default=None)
        if best is None or f.t[s + best[1] - 1] - f.t[s + best[0]] < th.level_turn_min_s:
            return
        a, b = s + best[0], s + best[1]
        if not self._free(a, b):
            return
        tp = TestPoint("level_turn", 0.0, 0.0)
        tp.marks = [(f.at(a), "steady turn"), (f.at(b - 1), "end of steady turn")]
        nz = f.nz[a:b]
        if float(np.ptp(nz)) > th.load_band_nz:
            tp.flags.append(f"N_z not steady: {nz.min():.2f}..{nz.max():.2f} g")
        dh = float(np.max(np.abs(f.alt[a:b] - f.alt[a])))
        if dh > th.altitude_band_m:
            tp.flags.append(f"altitude not held: {dh / FT_M:.0f} ft "
                            f"(> {th.altitude_band_m / FT_M:.0f} ft)")
        tp.info["heading_change_rad"] = float(abs(f.psi[b - 1] - f.psi[a])) * D2R
        self._claim(a, b, tp)


def detect(h: dict[str, np.ndarray], th: Thresholds | None = None) -> list[TestPoint]:
    """Test points of one contiguous segment of a conditioned time history."""
    return Detector(h, th).detect()
