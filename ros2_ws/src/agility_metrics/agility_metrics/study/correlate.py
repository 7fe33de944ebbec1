"""The thesis's correlation (eq. 14) and which metrics apply to which trajectory (Figs. 52-89).

Eq. 14: the % change in a metric that buys a desired % change in a trajectory parameter,
through their common design parameter (or control rate):

    required %Δmetric = (a_metric / a_traj) x desired %Δtraj

e.g. (-1.49 / -0.17) x (-1 %) = -8.8 %: Herbst axial agility must change by -8.8 % for a
1 % cut in trajectory 1's mid-point time (T/W, W fixed).

Applicability follows the thesis's Chapter III text for trajectory 1 (Herbst axial and
pitch, McAtee bleed rate, T/W, W/S - Fig. 53) and its Conclusions (torsional agility only
for level-turn maneuvers; Kalviste's metrics only for the 180-deg level turn). For
trajectories 2 and 3 the thesis names no list; the sets below are this tool's choice [R],
by the same reasoning: trajectory 2 is max-g level turning with a loaded roll reversal,
trajectory 3 an unload and a power-limited acceleration.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

#: metrics of the design-parameter correlation (legend 1a-5c of Appendix C) and the design
#: metrics T/W and W/S
METRIC_LEGEND = {
    "herbst_axial": "1a Herbst Axial", "herbst_turn": "1b Herbst Turn",
    "herbst_pitch": "1c Herbst Pitch", "eidetics_torsional": "2a Eidetics Torsional",
    "eidetics_axial": "2b Eidetics Axial", "kalviste_dt": "3a Kalviste's DT",
    "kalviste_v_vc": "3b Kalviste's V/Vc", "kalviste_cct": "3c Kalviste's CCT",
    "dorn_alat": "4 Dorn's A_L.A.T.", "mcatee_turn_rate": "5a McAtee's Turn Rate",
    "mcatee_bleed_rate": "5b McAtee's Bleed Rate", "mcatee_accel_rate": "5c McAtee's Accel Rate",
    "tw": "T/W", "ws": "W/S",
    # control-rate metrics (legend Ep1, Ep5, Et, Ea)
    "pitch_agility_1s": "Ep1 Eidetics Pitch (1 sec avg)",
    "pitch_agility_5s": "Ep5 Eidetics Pitch (5 sec avg)",
}
DESIGN_METRICS = tuple(k for k in METRIC_LEGEND if not k.startswith("pitch_agility"))
#: the legend codes of the control-rate figures (Appendix C): metrics and control rates
CONTROL_METRIC_CODES = {"pitch_agility_1s": "Ep1", "pitch_agility_5s": "Ep5",
                        "eidetics_torsional": "Et", "eidetics_axial": "Ea"}
CONTROL_RATE_CODES = {"g_onset": "Gon", "roll_rate": "Roll", "power_time": "Pow"}
#: Table 6 column -> (trajectory, control rate)
_CONTROL_COLUMN = {"t1_g_onset": (1, "g_onset"), "t2_roll_rate": (2, "roll_rate"),
                   "t3_g_onset": (3, "g_onset"), "t3_power_time": (3, "power_time")}


def control_label(metric: str, column: str) -> str:
    """A control-figure bar in the thesis's legend codes, e.g. ``Ep1 Gon (Traj #1)``."""
    traj, rate = _CONTROL_COLUMN[column]
    return f"{CONTROL_METRIC_CODES[metric]} {CONTROL_RATE_CODES[rate]} (Traj #{traj})"

#: design-variation correlation: the metrics that apply to each trajectory
APPLICABLE_DESIGN: dict[int, tuple[str, ...]] = {
    1: ("herbst_axial", "herbst_pitch", "mcatee_bleed_rate", "tw", "ws"),  # [T] Fig. 53
    2: ("herbst_turn", "eidetics_torsional", "mcatee_turn_rate", "mcatee_bleed_rate",
        "tw", "ws"),  # [R]
    3: ("herbst_axial", "eidetics_axial", "mcatee_accel_rate", "tw", "ws"),  # [R]
}
#: control-rate correlation (Fig. 54, 86-89): the Eidetics metric(s) of each column
APPLICABLE_CONTROL: dict[str, tuple[str, ...]] = {
    "t1_g_onset": ("pitch_agility_1s", "pitch_agility_5s"),
    "t2_roll_rate": ("eidetics_torsional",),
    "t3_g_onset": ("pitch_agility_1s", "pitch_agility_5s"),
    "t3_power_time": ("eidetics_axial",),
}


def required_change(a_metric: float | None, a_traj: float | None,
                    desired_pct: float = -1.0) -> float:
    """Eq. 14: (a_metric / a_traj) x desired; nan when either slope is missing or a_traj = 0."""
    if a_metric is None or a_traj is None:
        return math.nan
    a_m, a_t = float(a_metric), float(a_traj)
    if not (math.isfinite(a_m) and math.isfinite(a_t)) or a_t == 0.0:
        return math.nan
    return a_m / a_t * desired_pct


@dataclass(frozen=True)
class Figure:
    """One bar chart of Figs. 52-89: a trajectory parameter and its desired % change."""

    number: int
    title: str
    output: str  #: trajectory-output key (distance, mach, gamma, time, altitude, energy)
    desired_pct: float
    trajectory: int | None = None  #: design figures
    mode: str | None = None  #: design mode; None for the control-rate figures
    columns: tuple[str, ...] = ()  #: control figures: Table 6 columns
    all_metrics: bool = False  #: every metric, applicable or not (Fig. 52, Figs. 55-85)

    def applicable_only(self) -> Figure:
        """The same figure with only the metrics that apply to its trajectory (our view of
        Figs. 55-85; the thesis's Fig. 53 is this view of Fig. 52)."""
        return dataclasses.replace(self, all_metrics=False)


_MODE_TXT = {"tw_w_fixed": "T/W, WT = 20000 lbs", "tw_thrust_fixed": "T/W, Fn = const",
             "ws_w_fixed": "W/S, WT = 20000 lbs", "ws_s_fixed": "W/S, S = 300 ft^2"}
_MODES = tuple(_MODE_TXT)


def _design(first: int, traj: int, text: str, output: str, desired: float,
            modes: tuple[str, ...] = _MODES) -> list[Figure]:
    sign = "" if desired > 0 else "-"
    return [Figure(first + i, f"[Traj #{traj}] {sign}1% Change in {text} ({_MODE_TXT[m]})",
                   output, desired, traj, m, all_metrics=True) for i, m in enumerate(modes)]


def figures() -> list[Figure]:
    """Figs. 52-89 as the thesis captions them (Fig. 85 onwards: W/S WT-fixed has no time
    figure for trajectory 3, whose time slope is 0 there). Figs. 55-85 carry every metric
    on one plot, as the thesis's text says of its design-parameter plots."""
    figs = [Figure(52, "[Traj # 1] -1% Change in Midpoint Time (ΔT/W%, Wt = 20000 lbs)",
                   "time", -1.0, 1, "tw_w_fixed", all_metrics=True),
            Figure(53, "[Traj # 1] -1% Change in Midpoint Time (ΔT/W%, Wt = 20000 lbs)",
                   "time", -1.0, 1, "tw_w_fixed"),
            Figure(54, "[Traj #1-3] -1% Change in Maneuver Time", "time", -1.0,
                   columns=tuple(APPLICABLE_CONTROL))]
    figs += _design(55, 1, "Midpoint Time", "time", -1.0)
    figs += _design(59, 1, "Midpoint Altitude", "altitude", -1.0)
    figs += _design(63, 1, "Midpoint Energy Ratio", "energy", -1.0)
    figs += _design(67, 2, "Radial Distance", "distance", -1.0)
    figs += _design(71, 2, "Maneuver Time", "time", -1.0)
    figs += _design(75, 2, "Energy Ratio", "energy", 1.0)
    figs += _design(79, 3, "Down Range Distance", "distance", -1.0)
    figs += _design(83, 3, "Maneuver Time", "time", -1.0,
                    ("tw_w_fixed", "tw_thrust_fixed", "ws_s_fixed"))
    cols = tuple(APPLICABLE_CONTROL)
    figs += [Figure(86, "[Traj #1-3] -1% Change in Maneuver Distance", "distance", -1.0,
                    columns=cols),
             Figure(87, "[Traj #1-3] -1% Change in Maneuver Time", "time", -1.0, columns=cols),
             Figure(88, "[Traj #1] -1% Change in Delta Altitude", "altitude", -1.0,
                    columns=("t1_g_onset",)),
             Figure(89, "[Traj #1-2] 1% Change in Ratio of Final to Initial Energy", "energy",
                    1.0, columns=("t1_g_onset", "t2_roll_rate"))]
    return figs


@dataclass(frozen=True)
class Bar:
    """One bar: the % change of ``metric`` required for the figure's trajectory change."""

    metric: str
    label: str
    column: str  #: design mode or Table 6 column
    required_pct: float  #: nan when undefined (a zero or missing slope)
    a_metric: float
    a_traj: float


def figure_bars(fig: Figure, metric_slopes: dict[tuple[str, str], float],
                traj_slopes: dict[tuple[str, str], float]) -> list[Bar]:
    """The bars of ``fig`` from slopes keyed (metric, column) and (output, column).

    For design figures the column is the figure's mode and the metrics are those that apply
    to its trajectory (all of them for Fig. 52); for control figures, one group per Table 6
    column with that column's Eidetics metrics.
    """
    bars: list[Bar] = []
    if fig.mode is not None:
        keys = DESIGN_METRICS if fig.all_metrics else APPLICABLE_DESIGN[fig.trajectory]
        groups = [(fig.mode, keys)]
    else:
        groups = [(c, APPLICABLE_CONTROL[c]) for c in fig.columns]
    for column, keys in groups:
        out_key = fig.output
        a_t = traj_slopes.get((out_key, column))
        if a_t is None and out_key in ("mach", "gamma"):
            a_t = traj_slopes.get(("mach_gamma", column))
        for k in keys:
            a_m = metric_slopes.get((k, column))
            label = METRIC_LEGEND.get(k, k) if fig.mode is not None else control_label(k, column)
            bars.append(Bar(k, label, column,
                            required_change(a_m, a_t, fig.desired_pct),
                            math.nan if a_m is None else a_m, math.nan if a_t is None else a_t))
    return bars
