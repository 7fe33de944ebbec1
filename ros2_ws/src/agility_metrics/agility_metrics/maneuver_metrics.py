"""The metrics of a flown maneuver, from its time history: one entry point for every user.

:func:`compute_maneuver_metrics` is what the headless run (``agility fly --json``), the
live metric nodes and the offline bag reduction call. It is a pure, deterministic
function of its inputs: the time history (``agility_sim.sim.Outputs`` field names, SI),
the optional maneuver-script events (used only as hints for where to search) and a
:class:`MetricContext`, which carries the few model-derived constants (corner speed at
the entry condition, T/W, W/S) and every tolerance of docs/metrics.md, so that the metric core
needs no simulator. :func:`metric_context` builds the context from an aircraft model.

Which metrics each maneuver yields (keys are unit-suffixed; values SI):

* combat_cycle: ``dt_m_s``, ``turn_diameter_m``, ``turn_time_s``, ``v_over_vc`` (at the
  full heading change), ``v_over_vc_90`` (at half of it), ``two_turn_pass`` (1/0),
  ``combat_cycle_time_s``, ``energy_agility_m_s``, ``inverse_dt_per_m_s``,
  ``a_lat_per_m2_s2`` (= (1/DT)/EA exactly);
* loaded_roll: ``torsional_agility_rad_s2``, ``roll_capture_time_s``, ``turn_rate_rad_s``;
* power_transition: ``axial_agility_mps2`` (power loss, P_s max -> min),
  ``axial_agility_onset_mps2``, ``transition_time_s``, ``delta_ps_mps``;
* pitch_capture: ``pitch_agility_s``, ``pitch_overshoot_rad``, ``pitch_agility_proxy_s``
  (30 deg / mean pitch rate over 1 s), ``pitch_agility_proxy_5s_s``;
* vertical_loop (trajectory 1): pitch-agility proxies, ``mcatee_bleed_rate_mps2``,
  ``thrust_to_weight``, ``wing_loading_pa``;
* scissors (trajectory 2): ``torsional_agility_rad_s2`` and ``roll_time_90_s`` from the
  first reversal (Table 30 form: 90 deg over the mean roll rate), ``dt_m_s`` and
  ``radial_distance_m`` (DT extended with the radial distance, thesis Ch. III);
* max_accel (trajectory 3): pitch-agility proxies (Table 31 form),
  ``axial_agility_onset_mps2`` (flagged: N_z is not constant during the unload);
* every maneuver: ``herbst_axial_mps3``, ``herbst_turn_rad_s2``, ``herbst_pitch_rad_s2``:
  the signed value of largest magnitude along the maneuver (central differences; the first
  ``herbst_settle_s`` are skipped), with the time of that peak as the window. For a
  continuous, causal stream use :func:`herbst_point`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, fields, replace

import numpy as np
from agility_sim.maneuvers.library import MANEUVERS
from agility_sim.units import DEG_RAD as DEG
from agility_sim.units import FT_M, KT_MPS

from agility_metrics.metrics import dorn, eidetics, herbst, kalviste, mcatee
from agility_metrics.metrics import events as ev
from agility_metrics.metrics.result import MetricResult, invalid, result
from agility_metrics.point import corner, level_forces

NAN = math.nan

herbst_point = herbst.herbst_at  #: (history, k) -> (axial, turn, pitch), causal, for live use
herbst_series = herbst.herbst_series

__all__ = ["MetricContext", "MetricResult", "compute_maneuver_metrics", "herbst_point",
           "herbst_series", "metric_context"]


@dataclass(frozen=True)
class MetricContext:
    """Model-derived constants and the detection tolerances (defaults: docs/metrics.md)."""

    corner_speed_mps: float = NAN  #: V_c at the entry altitude and weight
    corner_mach: float = NAN
    thrust_to_weight: float = NAN  #: max-A/B thrust at the entry condition / weight
    wing_loading_pa: float = NAN
    # Kalviste / Dorn (§4, §5)
    heading_change_rad: float = math.pi
    altitude_tolerance_m: float = 200.0 * FT_M
    unload_load_factor: float = 1.1
    unload_bank_rad: float = 5.0 * DEG
    speed_tolerance_mps: float = 1.0 * KT_MPS
    energy_tolerance_m: float = 10.0 * FT_M
    # torsional agility (§3.1)
    roll_angle_rad: float = 90.0 * DEG
    roll_start_rate_rad_s: float = 5.0 * DEG
    roll_capture_tolerance_rad: float = 5.0 * DEG
    roll_still_rate_rad_s: float = 5.0 * DEG
    roll_hold_s: float = 0.5
    load_factor_tolerance: float = 0.5
    turn_rate_window_s: float = 0.5
    # axial agility (§3.2)
    throttle_step: float = 0.02
    spool_settle_fraction: float = 0.05
    ps_average_s: float = 1.0
    # pitch agility (§3.3)
    pitch_change_rad: float = 30.0 * DEG
    pitch_start_rate_rad_s: float = 2.0 * DEG
    pitch_tolerance_min_rad: float = 1.0 * DEG
    pitch_tolerance_fraction: float = 0.05
    pitch_still_rate_rad_s: float = 2.0 * DEG
    pitch_hold_s: float = 1.0
    pitch_proxy_angle_rad: float = 30.0 * DEG
    # derivatives: Savitzky-Golay window in samples (0 = plain central differences)
    smoothing_window: int = 0
    #: Herbst peaks ignore the record's first seconds (an untrimmed initial state settles)
    herbst_settle_s: float = 0.05

    def with_(self, **changes) -> MetricContext:
        """A copy with some fields changed."""
        return replace(self, **changes)


#: maneuver parameter -> (context field, factor to SI)
_PARAM_FIELDS = {
    "heading_change_deg": ("heading_change_rad", DEG),
    "unload_load_factor": ("unload_load_factor", 1.0),
    "unload_bank_deg": ("unload_bank_rad", DEG),
    "speed_tolerance_kt": ("speed_tolerance_mps", KT_MPS),
    "roll_angle_deg": ("roll_angle_rad", DEG),
    "capture_tolerance_deg": ("roll_capture_tolerance_rad", DEG),
    "pitch_change_deg": ("pitch_change_rad", DEG),
}


def metric_context(aircraft, maneuver_name: str, history: Mapping[str, np.ndarray],
                   params: Mapping[str, float] | None = None, **overrides) -> MetricContext:
    """The context of a maneuver flown by ``aircraft`` (uses the simulator's model).

    The corner speed, T/W and W/S are taken at the entry condition (first sample: altitude,
    Mach, weight). ``params`` are the maneuver's parameters (defaults: the library's; a
    design's ``cl_max_scale`` and ``n_max_scale`` may be among them, as the corner takes
    them); those
    that set a tolerance (heading change, capture tolerance, pitch change, ...) go into the
    context. ``overrides`` set context fields directly.
    """
    p = {k: v[0] for k, v in MANEUVERS[maneuver_name].params.items()} \
        if maneuver_name in MANEUVERS else {}
    p.update(params or {})
    h0 = float(np.asarray(history["altitude_m"])[0])
    m0 = float(np.asarray(history["mach"])[0])
    w0 = float(np.asarray(history["weight_n"])[0])
    s_scale = float(p.get("wing_area_scale", 1.0))
    t_scale = float(p.get("thrust_scale", 1.0))
    cm, cv = corner(aircraft, h0, w0, s_scale, float(p.get("cl_max_scale", 1.0)),
                    float(p.get("n_max_scale", 1.0)))
    lf = level_forces(aircraft, h0, m0, 1.0, 1.0, weight_n=w0, thrust_scale=t_scale,
                      wing_area_scale=s_scale)
    values: dict[str, float] = {
        "corner_speed_mps": float(cv), "corner_mach": float(cm),
        "thrust_to_weight": float(lf.thrust_n) / w0,
        "wing_loading_pa": w0 / (aircraft.wing_area_m2 * s_scale),
    }
    for key, (name, factor) in _PARAM_FIELDS.items():
        if key in p and math.isfinite(float(p[key])):
            values[name] = float(p[key]) * factor
    if maneuver_name == "loaded_roll" and "hold_s" in p:
        values["roll_hold_s"] = float(p["hold_s"])
    if maneuver_name == "pitch_capture" and "hold_s" in p:
        values["pitch_hold_s"] = float(p["hold_s"])
    known = {f.name for f in fields(MetricContext)}
    values.update({k: v for k, v in overrides.items() if k in known})
    return MetricContext(**values)


# ---- helpers ----------------------------------------------------------------------------
def _condition(h: Mapping[str, np.ndarray], when: float) -> dict[str, float]:
    t = np.asarray(h["time_s"], dtype=float)
    return {"mach": ev.interp_at(t, h["mach"], when),
            "altitude_m": ev.interp_at(t, h["altitude_m"], when),
            "load_factor": ev.interp_at(t, h["load_factor"], when)}


def _window(h, t0: float, t1: float) -> dict[str, float]:
    return {"window_start_s": float(t0), "window_end_s": float(t1), **_condition(h, t0)}


def _put(out: dict[str, MetricResult], r: MetricResult) -> None:
    out[r.name] = r


def _start_index(h, events) -> int:
    starts = ev.event_times(events, "START")
    if not starts:
        return 0
    return int(np.clip(np.searchsorted(np.asarray(h["time_s"]), starts[0] - 1e-9), 0,
                       len(h["time_s"]) - 1))


def _phase_time(events, phase: str) -> float:
    times = ev.event_times(events, "PHASE", phase)
    return times[0] if times else -math.inf


# ---- Herbst -----------------------------------------------------------------------------
def _herbst(h, ctx: MetricContext, out) -> None:
    t = np.asarray(h["time_s"], dtype=float)
    if t.size < 5:
        for name, units in (("herbst_axial_mps3", "m/s^3"), ("herbst_turn_rad_s2", "rad/s^2"),
                            ("herbst_pitch_rad_s2", "rad/s^2")):
            _put(out, invalid(name, units, "time history too short"))
        return
    s = herbst.herbst_series(h, causal=False, smoothing_window=ctx.smoothing_window)
    for name, units, series in (("herbst_axial_mps3", "m/s^3", s.axial_mps3),
                                ("herbst_turn_rad_s2", "rad/s^2", s.turn_rad_s2),
                                ("herbst_pitch_rad_s2", "rad/s^2", s.pitch_rad_s2)):
        inner = np.asarray(series[1:-1], dtype=float)
        finite = np.isfinite(inner) & (t[1:-1] >= t[0] + ctx.herbst_settle_s - 1e-9)
        if not np.any(finite):
            _put(out, invalid(name, units, "undefined along the maneuver (gamma = +-90 deg)",
                              **_window(h, t[0], t[-1])))
            continue
        k = int(np.argmax(np.where(finite, np.abs(inner), -1.0))) + 1
        _put(out, result(name, float(series[k]), units, "",
                         window_start_s=float(t[k]), window_end_s=float(t[k]),
                         **_condition(h, float(t[k]))))


# ---- per maneuver -----------------------------------------------------------------------
def _combat_cycle(h, events, ctx: MetricContext, out) -> None:
    t = np.asarray(h["time_s"], dtype=float)
    k0 = _start_index(h, events)
    t0 = float(t[k0])
    pas = kalviste.point_and_shoot(t, h["north_m"], h["east_m"], h["heading_rad"],
                                   ctx.heading_change_rad, k0)
    if not math.isfinite(pas.time_s):
        why = f"heading change of {ctx.heading_change_rad / DEG:g} deg not reached"
        for name, units in (("dt_m_s", "m*s"), ("turn_diameter_m", "m"), ("turn_time_s", "s"),
                            ("v_over_vc", "-"), ("v_over_vc_90", "-"), ("two_turn_pass", "-"),
                            ("combat_cycle_time_s", "s"), ("energy_agility_m_s", "m*s"),
                            ("inverse_dt_per_m_s", "1/(m*s)"), ("a_lat_per_m2_s2", "1/(m^2*s^2)")):
            _put(out, invalid(name, units, why, **_window(h, t0, t[-1])))
        return
    t_turn = t0 + pas.time_s
    k_turn = int(np.searchsorted(t, t_turn))
    excursion = kalviste.altitude_excursion_m(h, k0, min(k_turn, t.size - 1))
    level_ok = excursion <= ctx.altitude_tolerance_m
    alt_reason = "" if level_ok else (f"altitude not held (|h - h0| reached {excursion:.0f} m > "
                                      f"{ctx.altitude_tolerance_m:.0f} m)")
    w = _window(h, t0, t_turn)
    _put(out, result("dt_m_s", pas.dt_m_s, "m*s", alt_reason, level_ok, **w))
    _put(out, result("turn_diameter_m", pas.diameter_m, "m", alt_reason, level_ok, **w))
    _put(out, result("turn_time_s", pas.time_s, "s", alt_reason, level_ok, **w))
    if math.isfinite(ctx.corner_speed_mps):
        re = kalviste.relative_energy(t, h["true_airspeed_mps"], h["heading_rad"],
                                      ctx.corner_speed_mps, ctx.heading_change_rad, k0)
        _put(out, result("v_over_vc", re.at_end, "-", alt_reason, level_ok, **w))
        _put(out, result("v_over_vc_90", re.at_half, "-", alt_reason, level_ok, **w))
        if re.two_turn_pass:
            why = "V >= V_c through the heading change"
        elif math.isfinite(re.heading_below_rad) and re.heading_below_rad <= 1e-9:
            why = "entry speed below corner speed"
        else:
            why = f"V fell below V_c after {re.heading_below_rad / DEG:.1f} deg"
        _put(out, result("two_turn_pass", 1.0 if re.two_turn_pass else 0.0, "-", why, True, **w))
    else:
        for name in ("v_over_vc", "v_over_vc_90", "two_turn_pass"):
            _put(out, invalid(name, "-", "corner speed not in the context", **w))
    cc = kalviste.combat_cycle_time(h, ctx.heading_change_rad, ctx.unload_load_factor,
                                    ctx.unload_bank_rad, ctx.speed_tolerance_mps, k0)
    wc = _window(h, t0, cc.end_time_s if math.isfinite(cc.end_time_s) else t[-1])
    cc_reason = cc.reason or alt_reason
    _put(out, result("combat_cycle_time_s", cc.time_s, "s", cc_reason,
                     not cc.reason and level_ok, **wc))
    ea = dorn.energy_agility(t, h["specific_energy_m"], t_turn, k0, ctx.energy_tolerance_m,
                             cc.end_time_s)
    we = _window(h, t0, ea.end_time_s)
    ea_reason = "" if ea.recovered else "initial energy not recovered by the end of the record"
    if ea.recovered and ea.value_m_s < 0:
        ea_reason = "energy gained (EA < 0): negative agility (pathological)"
    elif ea.recovered and ea.value_m_s == 0:
        ea_reason = "energy held (EA = 0): infinite agility (pathological)"
    _put(out, result("energy_agility_m_s", ea.value_m_s, "m*s", ea_reason, ea.recovered, **we))
    _put(out, result("inverse_dt_per_m_s", 1.0 / pas.dt_m_s, "1/(m*s)", alt_reason, level_ok,
                     **w))
    al = dorn.a_lat(pas.dt_m_s, ea.value_m_s)
    ok = ea.recovered and level_ok and not al.reason.startswith("energy held")
    _put(out, result("a_lat_per_m2_s2", al.value, "1/(m^2*s^2)", al.reason or alt_reason, ok,
                     **we))


def _loaded_roll(h, events, ctx: MetricContext, out) -> None:
    lr = eidetics.loaded_roll(h, ctx.roll_angle_rad, ctx.roll_start_rate_rad_s,
                              ctx.roll_capture_tolerance_rad, ctx.roll_still_rate_rad_s,
                              ctx.roll_hold_s, ctx.load_factor_tolerance, ctx.turn_rate_window_s,
                              _phase_time(events, "roll"))
    w = _window(h, lr.start_s, lr.capture_s) if math.isfinite(lr.start_s) else {}
    _put(out, result("torsional_agility_rad_s2", lr.torsional_agility_rad_s2, "rad/s^2",
                     lr.reason, not lr.reason, **w))
    _put(out, result("roll_capture_time_s", lr.capture_time_s, "s", lr.reason,
                     math.isfinite(lr.capture_time_s), **w))
    _put(out, result("turn_rate_rad_s", lr.turn_rate_rad_s, "rad/s",
                     "mean heading rate before the roll", None, **w))


def _scissors(h, events, ctx: MetricContext, out) -> None:
    t = np.asarray(h["time_s"], dtype=float)
    rev = eidetics.first_reversal(h, ctx.roll_start_rate_rad_s, ctx.turn_rate_window_s)
    w = _window(h, rev.start_s, rev.end_s) if math.isfinite(rev.start_s) else {}
    ta = rev.turn_rate_rad_s / rev.roll_time_90_s if not rev.reason else NAN
    why = rev.reason or "turn rate over 90 deg / mean reversal roll rate (Table 30 form)"
    _put(out, result("torsional_agility_rad_s2", ta, "rad/s^2", why, not rev.reason, **w))
    _put(out, result("roll_time_90_s", rev.roll_time_90_s, "s", why, not rev.reason, **w))
    k0 = _start_index(h, events)
    rp = kalviste.radial_point_and_shoot(t, h["north_m"], h["east_m"], k0, -1)
    wr = _window(h, t[k0], t[-1])
    why = "radial distance x time (DT extended to any maneuver, thesis Ch. III)"
    _put(out, result("dt_m_s", rp.dt_m_s, "m*s", why, None, **wr))
    _put(out, result("radial_distance_m", rp.diameter_m, "m", why, None, **wr))


def _transitions(h, ctx: MetricContext):
    return eidetics.power_transitions(h, ctx.throttle_step, ctx.spool_settle_fraction,
                                      ctx.ps_average_s, ctx.smoothing_window)


def _aa_entry(name: str, tr, h, extra_reason: str = "") -> MetricResult:
    if tr is None:
        return invalid(name, "m/s^2", "no power transition in this direction")
    reason = tr.reason or extra_reason
    w = _window(h, tr.start_s, tr.start_s + tr.transition_time_s)
    return result(name, tr.axial_agility_mps2, "m/s^2", reason, not reason, **w)


def _power_transition(h, events, ctx: MetricContext, out) -> None:
    trs = _transitions(h, ctx)
    loss = next((x for x in trs if x.delta_ps_mps < 0 or (x.reason and x.start_s >= 0
                                                            and _lever_down(h, x))), None)
    onset = next((x for x in trs if x is not loss and (x.delta_ps_mps > 0 or x.reason)), None)
    _put(out, _aa_entry("axial_agility_mps2", loss, h))
    _put(out, _aa_entry("axial_agility_onset_mps2", onset, h))
    if loss is not None:
        w = _window(h, loss.start_s, loss.start_s + loss.transition_time_s)
        _put(out, result("transition_time_s", loss.transition_time_s, "s", loss.reason,
                         not loss.reason, **w))
        _put(out, result("delta_ps_mps", -loss.delta_ps_mps, "m/s", loss.reason,
                         not loss.reason, **w))
    else:
        _put(out, invalid("transition_time_s", "s", "no power loss found"))
        _put(out, invalid("delta_ps_mps", "m/s", "no power loss found"))


def _lever_down(h, tr) -> bool:
    t = np.asarray(h["time_s"], dtype=float)
    thr = np.asarray(h["throttle"], dtype=float)
    k = int(np.searchsorted(t, tr.start_s))
    return bool(thr[min(k + 5, thr.size - 1)] < thr[k])


def _pitch_proxies(h, ctx: MetricContext, out, search_from: float, direction: float) -> None:
    t0 = eidetics.pitch_start(h, ctx.pitch_start_rate_rad_s, search_from, direction)
    if not math.isfinite(t0):
        for name in ("pitch_agility_proxy_s", "pitch_agility_proxy_5s_s"):
            _put(out, invalid(name, "s", "no pitch motion found"))
        return
    r1, r5 = eidetics.mean_pitch_rates(h, t0, (1.0, 5.0))
    for name, rate, span in (("pitch_agility_proxy_s", r1, 1.0),
                             ("pitch_agility_proxy_5s_s", r5, 5.0)):
        value = float(eidetics.pitch_agility_proxy(rate, ctx.pitch_proxy_angle_rad))
        why = (f"30 deg / |mean pitch rate over {span:g} s| ({rate / DEG:.2f} deg/s)"
               if math.isfinite(rate) else f"record shorter than {span:g} s after the start")
        _put(out, result(name, value, "s", why, None, **_window(h, t0, t0 + span)))


def _pitch_capture(h, events, ctx: MetricContext, out) -> None:
    pc = eidetics.pitch_capture(h, ctx.pitch_change_rad, ctx.pitch_start_rate_rad_s,
                                ctx.pitch_tolerance_min_rad, ctx.pitch_tolerance_fraction,
                                ctx.pitch_still_rate_rad_s, ctx.pitch_hold_s,
                                ctx.pitch_proxy_angle_rad, _phase_time(events, "capture"))
    w = _window(h, pc.start_s, pc.capture_s) if math.isfinite(pc.start_s) else {}
    _put(out, result("pitch_agility_s", pc.pitch_agility_s, "s", pc.reason, not pc.reason, **w))
    _put(out, result("pitch_overshoot_rad", pc.overshoot_rad, "rad", pc.reason, None, **w))
    _pitch_proxies(h, ctx, out, _phase_time(events, "capture"), ctx.pitch_change_rad)


def _vertical_loop(h, events, ctx: MetricContext, out) -> None:
    t = np.asarray(h["time_s"], dtype=float)
    _pitch_proxies(h, ctx, out, -math.inf, 1.0)
    nz = np.asarray(h["load_factor"], dtype=float)
    k = ev.first_index(nz >= 0.99 * float(np.max(nz)))
    t1 = min(float(t[k]) + 1.0, float(t[-1]))
    rate = mcatee.cas_rate_from_history(h, float(t[k]), t1)
    _put(out, result("mcatee_bleed_rate_mps2", rate, "m/s^2",
                     "mean dV_CAS/dt over 1 s once at maximum g", None, **_window(h, t[k], t1)))
    w0 = _window(h, t[0], t[0])
    _put(out, result("thrust_to_weight", ctx.thrust_to_weight, "-", "max A/B at entry", None,
                     **w0))
    _put(out, result("wing_loading_pa", ctx.wing_loading_pa, "Pa", "", None, **w0))


def _max_accel(h, events, ctx: MetricContext, out) -> None:
    _pitch_proxies(h, ctx, out, -math.inf, -1.0)
    onset = next((x for x in _transitions(h, ctx) if not _lever_down(h, x)), None)
    _put(out, _aa_entry("axial_agility_onset_mps2", onset, h,
                        "load factor not constant during the transition (unload)"))


_BY_MANEUVER = {
    "combat_cycle": _combat_cycle,
    "loaded_roll": _loaded_roll,
    "scissors": _scissors,
    "power_transition": _power_transition,
    "pitch_capture": _pitch_capture,
    "vertical_loop": _vertical_loop,
    "max_accel": _max_accel,
}


def compute_maneuver_metrics(maneuver_name: str, history: Mapping[str, np.ndarray],
                             events: list[dict] | None, context: MetricContext
                             ) -> dict[str, MetricResult]:
    """Every metric of ``maneuver_name`` from its time history (see the module docstring).

    ``events`` (maneuver-script events, dicts with time_s/phase/event/reason) only narrow
    where the detection searches; without them the metrics come from the data alone.
    """
    h = {k: np.asarray(v) for k, v in history.items()}
    out: dict[str, MetricResult] = {}
    if np.asarray(h["time_s"]).size < 2:
        _herbst(h, context, out)
        return out
    handler = _BY_MANEUVER.get(maneuver_name)
    if handler is not None:
        handler(h, events, context, out)
    _herbst(h, context, out)
    return out


def metrics_to_json(results: Mapping[str, MetricResult]) -> dict[str, dict]:
    """The ``metrics`` object of the JSON outputs (headless, graph and replay alike):
    name -> {value, units, valid, reason, window_start_s, window_end_s, condition}."""
    return {name: {k: v for k, v in r._asdict().items() if k != "name"}
            for name, r in sorted(results.items())}
