"""The maneuver library, as data. Parameters are user-facing (units in their names) and
are converted to SI here; every one can be overridden (``--set name=value``).

Parameters common to all maneuvers (design and control-rate overrides, used by studies):
``thrust_scale``, ``wing_area_scale``, ``weight_lb``, ``roll_rate_scale``,
``g_onset_scale``, ``spool_time_scale`` and ``max_time_s``.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

from agility_sim.errors import InputRangeError, UnknownNameError
from agility_sim.maneuvers import laws as L
from agility_sim.units import DEG_RAD, G0_MPS2, KT_MPS

INF = math.inf
PITCH_HOLD_MARGIN_S = 0.5  #: pitch_capture flies on this long after its capture [s]

COMMON_PARAMS: dict[str, tuple[float, float, float]] = {
    # name: (default, low, high)
    "thrust_scale": (1.0, 0.1, 5.0),
    "wing_area_scale": (1.0, 0.1, 5.0),
    "weight_lb": (0.0, 0.0, 1e6),  # 0 = the aircraft file's weight
    "roll_rate_scale": (1.0, 0.05, 10.0),
    "g_onset_scale": (1.0, 0.05, 10.0),
    "spool_time_scale": (1.0, 0.05, 10.0),
    "max_time_s": (120.0, 0.1, 3600.0),
}


@dataclass(frozen=True)
class Initial:
    """Initial condition beyond (altitude, Mach): inf load factor = max available."""

    load_factor: float = 1.0
    level_bank: bool = False  #: bank for a level turn at that load factor
    bank_side: float = 1.0  #: side of that bank: +1 right, -1 left
    throttle: float = 1.0
    flight_path_angle_rad: float = 0.0


@dataclass(frozen=True)
class Maneuver:
    """A built maneuver: its segments, initial condition and the parameters used."""

    name: str
    segments: tuple[L.Segment, ...]
    initial: Initial
    params: dict[str, float]
    mach: float
    altitude_ft: float
    outputs: tuple[str, ...]  #: trajectory outputs the thesis tabulates for it


@dataclass(frozen=True)
class Spec:
    """A maneuver in the library: defaults and a builder from SI-ready parameters."""

    name: str
    summary: str
    mach: float
    altitude_ft: float
    params: dict[str, tuple[float, float, float]]
    build: Callable[[dict[str, float]], tuple[tuple[L.Segment, ...], Initial]]
    outputs: tuple[str, ...] = ()
    tags: tuple[str, ...] = field(default_factory=tuple)


def _level_turn(p):
    n = p["load_factor"]
    seg = L.Segment("turn", L.LevelBank(int(p["direction"])), L.LoadFactor(n),
                    L.Power(p["throttle"]), 0.0, L.After(p["duration_s"]))
    return (seg,), Initial(load_factor=n, level_bank=True, throttle=p["throttle"],
                           bank_side=float(p["direction"]))


def _combat_cycle(p):
    d = int(p["direction"])
    segs = (
        L.Segment("turn", L.LevelBank(d), L.LoadFactor(INF), L.Power(p["throttle"]), 0.0,
                  L.HeadingChange(p["heading_change_deg"] * DEG_RAD), capture=True),
        L.Segment("unload", L.Bank(0.0), L.HoldLevel(), L.Power(p["throttle"]), 0.0,
                  L.Unloaded(p["unload_load_factor"], p["unload_bank_deg"] * DEG_RAD)),
        L.Segment("accelerate", L.Bank(0.0), L.HoldLevel(), L.Power(p["throttle"]), 0.0,
                  L.SpeedRegained(p["speed_tolerance_kt"] * KT_MPS)),
    )
    return segs, Initial(throttle=p["throttle"])


def _loaded_roll(p):
    n = p["load_factor"]
    segs = (
        L.Segment("stabilize", L.LevelBank(1), L.LoadFactor(n), L.Power(p["throttle"]), 0.0,
                  L.After(p["stabilize_s"])),
        L.Segment("roll", L.Bank(-p["roll_angle_deg"] * DEG_RAD, relative=True),
                  L.LoadFactor(n), L.Power(p["throttle"]), 0.0,
                  L.BankCaptured(p["capture_tolerance_deg"] * DEG_RAD, p["hold_s"]),
                  capture=True),
    )
    return segs, Initial(load_factor=n, level_bank=True, throttle=p["throttle"])


def _power_transition(p):
    n = p["load_factor"]
    roll = L.LevelBank(1)
    normal = L.LoadFactor(n) if n > 1.0 else L.HoldLevel()
    dwell = p["dwell_s"]
    segs = (
        L.Segment("dwell_max", roll, normal, L.Power(1.0), 0.0, L.After(dwell)),
        L.Segment("to_idle", roll, normal, L.Power(0.0), p["speedbrake"],
                  L.InputsSettled(0.0, p["speedbrake"]), capture=True),
        L.Segment("dwell_idle", roll, normal, L.Power(0.0), p["speedbrake"], L.After(dwell)),
        L.Segment("to_max", roll, normal, L.Power(1.0), 0.0, L.InputsSettled(1.0, 0.0),
                  capture=True),
        L.Segment("dwell_max_2", roll, normal, L.Power(1.0), 0.0, L.After(dwell)),
    )
    return segs, Initial(load_factor=n, level_bank=n > 1.0, throttle=1.0)


def _pitch_capture(p):
    dth = p["pitch_change_deg"] * DEG_RAD
    tol = max(1.0 * DEG_RAD, 0.05 * abs(dth))
    segs = (
        L.Segment("trim", L.Bank(0.0), L.HoldLevel(), L.Power(p["throttle"]), 0.0,
                  L.After(p["trim_s"])),
        L.Segment("capture", L.Bank(0.0), L.PitchTo(dth, p["gain_per_s"]),
                  L.Power(p["throttle"]), 0.0, L.PitchCaptured(dth, tol, hold_s=p["hold_s"]),
                  capture=True),
        # held a little longer, so that a reduction from the data alone sees the whole hold
        L.Segment("hold", L.Bank(0.0), L.PitchTo(dth, p["gain_per_s"]),
                  L.Power(p["throttle"]), 0.0, L.After(PITCH_HOLD_MARGIN_S)),
    )
    return segs, Initial(throttle=p["throttle"])


def _vertical_loop(p):
    segs = (
        L.Segment("pull", L.Bank(0.0), L.LoadFactor(p["load_factor"]), L.Power(p["throttle"]),
                  0.0, L.GammaAtLeast(p["stop_gamma_deg"] * DEG_RAD)),
    )
    return segs, Initial(throttle=p["throttle"])


def _scissors(p):
    leg = p["leg_heading_deg"] * DEG_RAD
    segs = [L.Segment("turn_1", L.LevelBank(1), L.LoadFactor(INF), L.Power(p["throttle"]), 0.0,
                      L.HeadingChange(leg, from_segment=True))]
    for i in range(int(p["reversals"])):
        segs.append(L.Segment(f"reverse_{i + 1}", L.MirrorBank(), L.LoadFactor(INF),
                              L.Power(p["throttle"]), 0.0, L.BankCaptured(5 * DEG_RAD, 0.0)))
        segs.append(L.Segment(f"turn_{i + 2}", L.LevelBank(0), L.LoadFactor(INF),
                              L.Power(p["throttle"]), 0.0,
                              L.HeadingChange(leg, from_segment=True)))
    return tuple(segs), Initial(load_factor=INF, level_bank=True, throttle=p["throttle"])


def _max_accel(p):
    segs = (
        L.Segment("unload_accelerate", L.Bank(0.0),
                  L.GOnset(-p["unload_onset_g_s"], p["unload_load_factor"]), L.Power(1.0), 0.0,
                  L.CasGain(p["cas_gain_kt"] * KT_MPS)),
    )
    return segs, Initial(load_factor=INF, throttle=p["initial_throttle"])


_TURN = {"throttle": (1.0, 0.0, 1.0), "direction": (1.0, -1.0, 1.0)}

MANEUVERS: dict[str, Spec] = {s.name: s for s in [
    Spec("level_turn", "constant-load-factor level turn", 0.6, 10000.0,
         {"load_factor": (4.0, 1.0, 20.0), "duration_s": (20.0, 0.1, 600.0), **_TURN},
         _level_turn, ("time_s", "mach", "altitude_ft", "turn_rate_deg_s")),
    Spec("combat_cycle", "max-performance 180 deg level turn, unload, accelerate back "
         "(Kalviste DT, V/Vc, CCT; Dorn EA)", 0.4, 10000.0,
         {"heading_change_deg": (180.0, 1.0, 720.0), "unload_load_factor": (1.1, 1.0, 3.0),
          "unload_bank_deg": (5.0, 0.1, 45.0), "speed_tolerance_kt": (1.0, 0.0, 50.0), **_TURN},
         _combat_cycle, ("turn_time_s", "time_s", "mach", "altitude_ft", "energy_ratio")),
    Spec("loaded_roll", "level turn, then roll 90 deg and capture holding load factor "
         "(Eidetics TA)", 0.4, 10000.0,
         {"load_factor": (INF, 1.0, INF), "roll_angle_deg": (90.0, 1.0, 360.0),
          "stabilize_s": (2.0, 0.0, 60.0), "capture_tolerance_deg": (5.0, 0.1, 30.0),
          "hold_s": (0.5, 0.0, 10.0), "throttle": (1.0, 0.0, 1.0)},
         _loaded_roll, ("time_s", "mach", "altitude_ft")),
    Spec("power_transition", "max A/B to idle plus speed brake and back, with dwells "
         "(Eidetics AA)", 0.2728, 10000.0,
         {"load_factor": (1.0, 1.0, 20.0), "speedbrake": (1.0, 0.0, 1.0),
          "dwell_s": (3.0, 0.5, 60.0)},
         _power_transition, ("time_s", "mach", "altitude_ft")),
    Spec("pitch_capture", "wings-level pull to capture and hold a pitch attitude "
         "(Eidetics PA)", 0.4, 10000.0,
         {"pitch_change_deg": (30.0, -60.0, 80.0), "gain_per_s": (3.0, 0.1, 20.0),
          "trim_s": (1.0, 0.0, 60.0), "hold_s": (1.0, 0.0, 10.0), "throttle": (1.0, 0.0, 1.0)},
         _pitch_capture, ("time_s", "mach", "altitude_ft")),
    Spec("vertical_loop", "thesis trajectory #1: wings-level max-g loop (its mid point is "
         "the top)", 0.8, 10000.0,
         {"load_factor": (INF, 1.0, INF), "stop_gamma_deg": (360.0, 1.0, 360.0),
          "throttle": (1.0, 0.0, 1.0)},
         _vertical_loop, ("downrange_ft", "mach", "time_s", "altitude_ft", "energy_ratio")),
    Spec("scissors", "thesis trajectory #2: max-g level turns with roll reversals", 0.4, 10000.0,
         {"leg_heading_deg": (30.0, 1.0, 360.0), "reversals": (2.0, 0.0, 20.0),
          "throttle": (1.0, 0.0, 1.0)},
         _scissors, ("radial_distance_ft", "mach", "time_s", "altitude_ft", "energy_ratio")),
    Spec("max_accel", "thesis trajectory #3: unload from max g at -2 g/s, idle to max power, "
         "+100 KCAS", 0.2728, 10000.0,
         {"unload_onset_g_s": (2.0, 0.01, 100.0), "unload_load_factor": (0.0, -3.0, 1.0),
          "cas_gain_kt": (100.0, 1.0, 1000.0), "initial_throttle": (0.0, 0.0, 1.0)},
         _max_accel, ("downrange_ft", "flight_path_angle_deg", "time_s", "altitude_ft",
                      "energy_ratio")),
]}


def maneuver_names() -> list[str]:
    return list(MANEUVERS)


#: Parameters that take one of a few values: name -> {spelling on the command line: value}
CHOICE_PARAMS: dict[str, dict[str, float]] = {
    "direction": {"-1": -1.0, "1": 1.0, "+1": 1.0, "left": -1.0, "right": 1.0},
}
#: Parameters that count something: whole numbers only
INTEGER_PARAMS = frozenset({"reversals"})


def _choices_text(name: str) -> str:
    by_value: dict[float, list[str]] = {}
    for spelling, v in CHOICE_PARAMS[name].items():
        by_value.setdefault(v, []).append(spelling)
    return ", ".join(f"{v:g} ({'/'.join(x for x in sp if x != f'{v:g}')})"
                     for v, sp in sorted(by_value.items()))


def parse_value(name: str, text: str) -> float:
    """A parameter value from the command line: a number, or 'max' (= inf); a choice
    parameter (CHOICE_PARAMS) takes one of its spellings."""
    if name in CHOICE_PARAMS:
        choices = CHOICE_PARAMS[name]
        key = text.strip().lower()
        if key not in choices:
            raise InputRangeError(name, text, _choices_text(name))
        return choices[key]
    if text.strip().lower() in ("max", "inf"):
        return INF
    try:
        return float(text)
    except ValueError:
        raise InputRangeError(name, text, "a number or 'max'") from None


def build_maneuver(name: str, overrides: dict[str, float] | None = None,
                   mach: float | None = None, altitude_ft: float | None = None) -> Maneuver:
    """Build a maneuver with parameter overrides (range-checked)."""
    if name not in MANEUVERS:
        raise UnknownNameError("maneuver", name, list(MANEUVERS))
    spec = MANEUVERS[name]
    allowed = {**spec.params, **COMMON_PARAMS}
    params = {k: v[0] for k, v in allowed.items()}
    for key, value in (overrides or {}).items():
        if key not in allowed:
            raise UnknownNameError(f"parameter of {name}", key, list(allowed))
        _, lo, hi = allowed[key]
        if not (isinstance(value, (int, float)) and not math.isnan(value) and lo <= value <= hi):
            raise InputRangeError(key, value, f"{lo:g}..{hi:g}")
        if key in CHOICE_PARAMS and value not in CHOICE_PARAMS[key].values():
            raise InputRangeError(key, value, _choices_text(key))
        if key in INTEGER_PARAMS and value != int(value):
            raise InputRangeError(key, value, f"a whole number {lo:g}..{hi:g}")
        params[key] = float(value)
    segments, initial = spec.build(params)
    return Maneuver(name, segments, initial, params,
                    spec.mach if mach is None else mach,
                    spec.altitude_ft if altitude_ft is None else altitude_ft, spec.outputs)


__all__ = ["G0_MPS2", "MANEUVERS", "Maneuver", "Spec", "build_maneuver", "maneuver_names"]
