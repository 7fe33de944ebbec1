"""The metric registry: one row per metric, the one place that says what a metric is.

Each row gives the result key (the name in every JSON output, bag message and record), its
metric family, its SI unit, the unit a person reads it in (:mod:`agility_metrics.display`
converts), the thesis tables it reproduces, the study row it fills (if any) and the live
metric node that publishes it. The metric nodes, the launcher, the launch file, the study
and the printed tables all read this table; a test checks that every metric the library
computes has a row.

Metric families (the node that publishes them live, ``metric_<node>``):

* ``ta``: Eidetics torsional agility and roll times;
* ``aa``: Eidetics axial agility (power transitions);
* ``kalviste``: Kalviste's combat-cycle metrics (DT, V/V_c, CCT, turn geometry);
* ``dorn``: Dorn's energy agility, inverse DT, A_LAT;
* ``herbst``: Herbst's agility (second derivatives of the path), also instantaneous;
* ``pa``: pitch agility, and the rest (McAtee, T/W, W/S).
"""

from __future__ import annotations

from typing import NamedTuple


class MetricSpec(NamedTuple):
    """What a metric is: key, family, units, where the thesis has it, which node publishes."""

    name: str  #: result key, SI-suffixed
    family: str  #: the metric's author/family (Herbst, Eidetics, Kalviste, Dorn, McAtee, ...)
    units: str  #: SI unit of the value
    display_units: str  #: the unit printed for people (the thesis's)
    label: str  #: display name
    thesis_tables: str = ""  #: tables of Fox (1991) the metric reproduces
    thesis_row: str = ""  #: the study's row key it fills ("" = not a study row)
    thesis_from: tuple[str, ...] = ()  #: maneuvers whose value fills that row
    node: str = "pa"  #: live node family (executable ``metric`` with family=node)


_PITCH = ("max_accel", "pitch_capture", "vertical_loop")

METRICS: tuple[MetricSpec, ...] = (
    # Eidetics torsional agility
    MetricSpec("torsional_agility_rad_s2", "eidetics", "rad/s^2", "deg/s^2",
               "torsional agility TA", "10-12, 30", "eidetics_torsional_flown", ("scissors",),
               "ta"),
    MetricSpec("roll_capture_time_s", "eidetics", "s", "s", "roll capture time (90 deg)",
               "10-12", node="ta"),
    MetricSpec("roll_time_90_s", "eidetics", "s", "s", "time to roll 90 deg", "30",
               "roll_time_90_flown", ("scissors",), "ta"),
    MetricSpec("turn_rate_rad_s", "eidetics", "rad/s", "deg/s", "turn rate (TA's)", "10-12",
               node="ta"),
    # Eidetics axial agility
    MetricSpec("axial_agility_mps2", "eidetics", "m/s^2", "ft/s^2", "axial agility AA",
               "10-12, 32", node="aa"),
    MetricSpec("axial_agility_onset_mps2", "eidetics", "m/s^2", "ft/s^2",
               "axial agility (onset)", node="aa"),
    MetricSpec("delta_ps_mps", "eidetics", "m/s", "ft/s", "Delta P_s", "32", node="aa"),
    MetricSpec("transition_time_s", "eidetics", "s", "s", "P_s transition time", "32",
               node="aa"),
    # Kalviste
    MetricSpec("dt_m_s", "kalviste", "m*s", "ft*s", "DT", "14-16", "kalviste_dt",
               ("combat_cycle",), "kalviste"),
    MetricSpec("turn_diameter_m", "kalviste", "m", "ft", "turn diameter", "14-16",
               node="kalviste"),
    MetricSpec("turn_time_s", "kalviste", "s", "s", "180-deg turn time (T_steer)", "14-16",
               "mitchell_t_steer", ("combat_cycle",), "kalviste"),
    MetricSpec("v_over_vc", "kalviste", "-", "-", "V/V_c", "14-16", "kalviste_v_vc",
               ("combat_cycle",), "kalviste"),
    MetricSpec("v_over_vc_90", "kalviste", "-", "-", "V/V_c at 90 deg", node="kalviste"),
    MetricSpec("two_turn_pass", "kalviste", "-", "-", "two-turn pass", node="kalviste"),
    MetricSpec("combat_cycle_time_s", "kalviste", "s", "s", "combat cycle time CCT", "14-16",
               "kalviste_cct", ("combat_cycle",), "kalviste"),
    MetricSpec("radial_distance_m", "kalviste", "m", "ft", "radial distance", "33",
               node="kalviste"),
    # Dorn
    MetricSpec("energy_agility_m_s", "dorn", "m*s", "ft*s", "energy agility EA", "17-19",
               "dorn_ea", ("combat_cycle",), "dorn"),
    MetricSpec("inverse_dt_per_m_s", "dorn", "1/(m*s)", "1/(ft*s)", "1/DT", "17-19",
               "dorn_inv_dt", ("combat_cycle",), "dorn"),
    MetricSpec("a_lat_per_m2_s2", "dorn", "1/(m^2*s^2)", "1/(ft*s)^2", "A_LAT", "17-19",
               "dorn_alat", ("combat_cycle",), "dorn"),
    # Herbst
    MetricSpec("herbst_axial_mps3", "herbst", "m/s^3", "ft/s^3", "Herbst axial agility",
               "7-9", node="herbst"),
    MetricSpec("herbst_turn_rad_s2", "herbst", "rad/s^2", "deg/s^2", "Herbst turn agility",
               "7-9", node="herbst"),
    MetricSpec("herbst_pitch_rad_s2", "herbst", "rad/s^2", "deg/s^2", "Herbst pitch agility",
               "7-9", node="herbst"),
    MetricSpec("herbst_axial_instant_mps3", "herbst", "m/s^3", "ft/s^3",
               "Herbst axial (instantaneous)", node="herbst"),
    MetricSpec("herbst_turn_instant_rad_s2", "herbst", "rad/s^2", "deg/s^2",
               "Herbst turn (instantaneous)", node="herbst"),
    MetricSpec("herbst_pitch_instant_rad_s2", "herbst", "rad/s^2", "deg/s^2",
               "Herbst pitch (instantaneous)", node="herbst"),
    # pitch agility
    MetricSpec("pitch_agility_s", "pitch", "s", "s", "pitch agility PA (capture time)",
               node="pa"),
    MetricSpec("pitch_agility_proxy_s", "pitch", "s", "s", "pitch agility (1-s proxy)", "29",
               "pitch_agility_1s", _PITCH, "pa"),
    MetricSpec("pitch_agility_proxy_5s_s", "pitch", "s", "s", "pitch agility (5-s proxy)",
               "29, 31", "pitch_agility_5s", _PITCH, "pa"),
    MetricSpec("pitch_overshoot_rad", "pitch", "rad", "deg", "pitch overshoot", node="pa"),
    # McAtee and the classic ratios
    MetricSpec("mcatee_bleed_rate_mps2", "mcatee", "m/s^2", "kt/s", "McAtee bleed rate "
               "(dV_CAS/dt)", "20-22", node="pa"),
    MetricSpec("thrust_to_weight", "classic", "-", "-", "T/W", "1", node="pa"),
    MetricSpec("wing_loading_pa", "classic", "Pa", "lb/ft^2", "W/S", "1", node="pa"),
)

REGISTRY: dict[str, MetricSpec] = {m.name: m for m in METRICS}
#: the live metric nodes, in launch order
NODE_FAMILIES: tuple[str, ...] = ("ta", "aa", "kalviste", "dorn", "herbst", "pa")
#: the node that also publishes any metric without a row (a new metric is never lost)
CATCH_ALL = "pa"


def node_family(name: str) -> str:
    """The live node that publishes metric ``name``."""
    spec = REGISTRY.get(name)
    return spec.node if spec is not None else CATCH_ALL


def thesis_keys(maneuver: str) -> dict[str, str]:
    """{result key: study row} of the metrics whose study row comes from ``maneuver``."""
    return {m.name: m.thesis_row for m in METRICS if maneuver in m.thesis_from}
