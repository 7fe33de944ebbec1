"""The trajectory settings of each thesis table: what is flown, and why.

The aircraft is not tuned (it is pinned to Tables 20-22 by tools/make_f99a.py). What is
chosen here is how each trajectory is flown, per table, from the thesis's own numbers:

* **Tables 23-25 (design variations): unlimited g-onset and instant power.** Their
  baselines differ from the control-rate studies' (Table 23: 8.1 s against Table 26's 8.5 s
  at 10 g/s; Table 26's +50 % run, 15 g/s, still takes 8.3 s), so they were flown faster
  than any stated limit. max_accel with max power from the start and a 100 g/s unload
  reproduces Table 25's baseline (3.93 s vs 3.9, gamma -18.7 vs -18.8 deg, 9,713 vs 9,707
  ft, 1,483 vs 1,467.5 ft, E 1.179 vs 1.18). Unlimited = 100 g/s (g_onset_scale 10).
* **Trajectory 1's points (Tables 23, 26).** The columns say "M_final" but "Time_mid",
  "Altitude_mid" and "Ratio of Mid to Initial Energy": the loop is flown to its end
  (gamma = 360 deg), M and the down-range distance are taken there and the rest at the mid
  point, the top (gamma = 180 deg). The thesis's own numbers require it: h_mid 12,940 ft
  with E_mid/E_0 0.7174 is M 0.377 at the top, not 0.4240; at the loop's end the F-99A
  has M 0.419 (Table 23: 0.4240) and 1,250 ft down-range (1,402.6); at the top the
  down-range distance is 838 ft.
* **Table 26 (trajectory 1, g-onset):** the stated 10 g/s limit, scaled by 1 + d.
* **Table 27 (trajectory 2, roll rate):** its baseline equals Table 24's, so the same
  settings, roll rate 80 deg/s scaled by 1 + d.
* **Table 28 (trajectory 3):** its two baselines differ (4.8 s and 6.2 s). The g-onset study
  unloads at -2 g/s x (1 + d) with max power from the start; the power study starts at
  idle, unloads at the stated -2 g/s and spools idle -> max in 4 s x (1 + d). (Both the
  instant-power -2 g/s run, 4.3 s, and the 4-s spool run, 5.5 s, are the closest of the
  candidates to 4.8 s and 6.2 s.)
* **Kalviste and Dorn runs (Tables 14-19): unlimited roll and g onset.** The thesis says
  the metrics other than Eidetics' "do not account for any variations in the roll, pitch
  (G-onset) and power rates" (Ch. IV), so its combat cycles were flown without control-rate
  limits: roll 800 deg/s and 100 g/s (the scales' maximum, 10). With them, DT, V/V_c and
  CCT are within 3 % of Tables 14-19 and EA within 9 %; at the aircraft's own 80 deg/s and
  10 g/s the slower roll-in costs up to 15 % in DT, 7 % in CCT and 22 % in EA
  (tests/test_metrics_thesis.py).
* **Scissors geometry (Fig. 31 is missing).** One roll reversal: Table 27's times grow by
  1.8 s when the roll rate halves (12.2 vs 10.4 s), which is one 150-deg reversal (bank
  +75 -> -75 deg at 3.9 g) at 80 vs 40 deg/s. The turn legs (76 deg of heading each)
  minimise the summed squared relative error of radial distance and time against Table
  24's baseline (grid 60-88 deg: 3,604 ft -0.2 %, 10.33 s -0.7 %; see
  :func:`calibrate_scissors`). Mach, altitude and energy are not fitted and agree too
  (M 0.3452 vs 0.3374, 10,246 vs 10,224 ft, E 0.9616 vs 0.9525), since the F-99A's polar
  is on the normal-force coefficient (docs/f99a.md).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from agility_sim.aircraft import load_aircraft
from agility_sim.maneuvers import build_maneuver, fly
from agility_sim.units import FT_M

from agility_metrics.trajectory import trajectory_outputs

#: 100 g/s: "unlimited" g-onset (the aircraft file's limit is 10 g/s)
UNLIMITED_G_ONSET_SCALE = 10.0
#: the thesis's Kalviste/Dorn combat cycles: no control-rate limits (see above)
KALVISTE_CONTROLS = {"roll_rate_scale": 10.0, "g_onset_scale": UNLIMITED_G_ONSET_SCALE}
SCISSORS_GEOMETRY = {"reversals": 1.0, "leg_heading_deg": 76.0}


@dataclass(frozen=True)
class Trajectory:
    """One of the thesis's trajectories: maneuver, initial condition and tabulated outputs."""

    number: int
    name: str
    maneuver: str
    mach: float
    altitude_ft: float
    #: thesis output key -> trajectory_outputs key (SI)
    outputs: dict[str, str]


TRAJECTORIES: dict[int, Trajectory] = {
    1: Trajectory(1, "Vertical loop", "vertical_loop", 0.8, 10000.0,
                  {"distance": "downrange_m", "mach": "mach", "time": "time_mid_s",
                   "altitude": "altitude_mid_m", "energy": "energy_ratio_mid"}),
    2: Trajectory(2, "Scissors", "scissors", 0.4, 10000.0,
                  {"distance": "radial_distance_m", "mach": "mach", "time": "time_s",
                   "altitude": "altitude_m", "energy": "energy_ratio"}),
    3: Trajectory(3, "Max effort acceleration", "max_accel", 0.2728, 10000.0,
                  {"distance": "downrange_m", "gamma": "flight_path_angle_rad",
                   "time": "time_s", "altitude": "altitude_m", "energy": "energy_ratio"}),
}


@dataclass(frozen=True)
class Setting:
    """Maneuver parameters of one study, and (control studies) how a level d applies."""

    name: str
    params: dict[str, float]
    vary: Callable[[float], dict[str, float]] = field(default=lambda d: {})
    doc: str = ""


_FAST = {"g_onset_scale": UNLIMITED_G_ONSET_SCALE}

DESIGN_SETTINGS: dict[int, Setting] = {
    1: Setting("t1_design", dict(_FAST), doc="Table 23: unlimited g-onset"),
    2: Setting("t2_design", {**_FAST, **SCISSORS_GEOMETRY},
               doc="Table 24: unlimited g-onset, roll 80 deg/s, calibrated geometry"),
    3: Setting("t3_design", {**_FAST, "initial_throttle": 1.0, "unload_onset_g_s": 100.0},
               doc="Table 25: instant unload (100 g/s), max power from the start"),
}

CONTROL_SETTINGS: dict[tuple[int, str], Setting] = {
    (1, "g_onset"): Setting("t1_g_onset", {}, lambda d: {"g_onset_scale": 1.0 + d},
                            "Table 26: g-onset limit 10 g/s x (1 + d)"),
    (2, "roll_rate"): Setting("t2_roll_rate", {**_FAST, **SCISSORS_GEOMETRY},
                              lambda d: {"roll_rate_scale": 1.0 + d},
                              "Table 27: roll rate 80 deg/s x (1 + d), as Table 24"),
    (3, "g_onset"): Setting("t3_g_onset", {"initial_throttle": 1.0},
                            lambda d: {"unload_onset_g_s": 2.0 * (1.0 + d)},
                            "Table 28: unload -2 g/s x (1 + d), max power from the start"),
    (3, "power_time"): Setting("t3_power_time", {"initial_throttle": 0.0,
                                                 "unload_onset_g_s": 2.0},
                               lambda d: {"spool_time_scale": 1.0 + d},
                               "Table 28: idle -> max in 4 s x (1 + d), unload -2 g/s"),
}

#: metrics runs: the 180-deg combat cycle at the trajectory's initial condition
METRICS_MANEUVER = "combat_cycle"
METRICS_SETTINGS = Setting("metrics", dict(KALVISTE_CONTROLS),
                           doc="combat_cycle, 180 deg, max power, unlimited roll and g onset")

ALL_SETTINGS: dict[str, Setting] = {s.name: s for s in (
    *DESIGN_SETTINGS.values(), *CONTROL_SETTINGS.values(), METRICS_SETTINGS)}


def calibrate_scissors(legs_deg=range(71, 78), reversals: float = 1.0,
                       target_distance_ft: float = 3610.0, target_time_s: float = 10.4,
                       aircraft: str = "f99a") -> list[tuple[float, float, float, float]]:
    """Fly the scissors for each leg heading; (leg, distance ft, time s, score) per leg,
    score = (d/d* - 1)^2 + (t/t* - 1)^2 against Table 24's baseline. Headless, ~1 s a leg."""
    ac = load_aircraft(aircraft)
    rows = []
    for leg in legs_deg:
        man = build_maneuver("scissors", {**_FAST, "reversals": reversals,
                                          "leg_heading_deg": float(leg)})
        out = trajectory_outputs(fly(man, ac).single())
        d, t = out["radial_distance_m"] / FT_M, out["time_s"]
        rows.append((float(leg), d, t, (d / target_distance_ft - 1) ** 2
                     + (t / target_time_s - 1) ** 2))
    return rows
