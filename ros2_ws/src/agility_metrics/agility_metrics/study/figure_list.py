"""The thesis's list of figures (Figs. 1-89) against the charts this workbench draws.

Each figure has a kind: ``chart`` (a chart of results or of model data, a format that can
be drawn from an aircraft or a study) or ``diagram`` (a flowchart, a definition sketch, an
algorithm, a maneuver drawing: nothing to compute). ``ours`` names the files that draw it:
``envelope:STEM`` (``agility envelope --out DIR``: ``DIR/STEM.png``) or ``study:NAME``
(``agility correlate --out DIR``: ``DIR/charts/NAME.png``).
"""

from __future__ import annotations

from dataclasses import dataclass

KINDS = ("chart", "diagram")


@dataclass(frozen=True)
class ThesisFigure:
    number: int
    title: str
    kind: str
    ours: tuple[str, ...] = ()
    note: str = ""  #: why a chart is not drawn, or how ours differs


def _corr(first: int, last: int) -> list[ThesisFigure]:
    return [ThesisFigure(n, "correlation bar chart (eq. 14)", "chart", (f"study:figure_{n:02d}",))
            for n in range(first, last + 1)]


FIGURES: tuple[ThesisFigure, ...] = (
    ThesisFigure(1, "A view of the current metrics research effort", "diagram"),
    ThesisFigure(2, "Definition of problem geometry", "diagram"),
    ThesisFigure(3, "Definition of the point and shoot parameter", "diagram"),
    ThesisFigure(4, "Suggested format for the point and shoot parameter", "chart",
                 ("envelope:dt_heading",), "DT against the required heading change"),
    ThesisFigure(5, "Suggested format for the global DT parameter", "chart",
                 ("envelope:dt_alt_mach",)),
    ThesisFigure(6, "Relative energy state through a 180-deg level turn", "chart",
                 ("envelope:v_over_vc_heading",)),
    ThesisFigure(7, "Description/definition of the combat cycle time", "diagram"),
    ThesisFigure(8, "Suggested format for the combat cycle time", "chart",
                 ("envelope:cct_alt_mach",)),
    ThesisFigure(9, "Dorn's energy agility illustrated", "diagram"),
    ThesisFigure(10, "Definition of dynamic speed turn plots", "chart",
                 ("envelope:mcatee_dst",)),
    ThesisFigure(11, "Overall approach of the study", "diagram"),
    ThesisFigure(12, "F-99A trimmed C_L vs alpha", "chart", ("envelope:model_cl_alpha",)),
    ThesisFigure(13, "F-99A trimmed drag due to lift", "chart",
                 ("envelope:model_drag_due_to_lift",)),
    ThesisFigure(14, "F-99A trimmed zero-lift drag vs Mach", "chart",
                 ("envelope:model_cd0_mach",)),
    ThesisFigure(15, "Speed brake drag vs Mach", "chart", ("envelope:model_speedbrake_cd_mach",)),
    ThesisFigure(16, "F-99A trimmed C_Lmax vs Mach", "chart", ("envelope:model_cl_max_mach",)),
    ThesisFigure(17, "Available thrust vs altitude", "chart",
                 ("envelope:model_thrust_altitude",)),
    ThesisFigure(18, "Flight idle thrust vs altitude", "chart",
                 ("envelope:model_idle_thrust_altitude",)),
    ThesisFigure(19, "Time to capture 90-deg bank angle change", "chart",
                 ("envelope:model_roll_capture",)),
    ThesisFigure(20, "Time to pitch and capture desired pitch attitude", "chart", (),
                 "not drawn: the simulator's pitch response follows from the g-onset limit; "
                 "the aircraft file has no pitch-capture table"),
    ThesisFigure(21, "Time to change P_s states", "chart", ("envelope:model_ps_transition",)),
    ThesisFigure(22, "Herbst's agility quantification maneuvers", "diagram"),
    ThesisFigure(23, "Algorithm for quantifying Herbst's metrics", "diagram"),
    ThesisFigure(24, "Rolling scissors maneuver", "diagram"),
    ThesisFigure(25, "Algorithm for Eidetics' torsional agility", "diagram"),
    ThesisFigure(26, "Algorithm for Eidetics' axial agility", "diagram"),
    ThesisFigure(27, "Algorithm for Kalviste's metrics", "diagram"),
    ThesisFigure(28, "Algorithm modification for Dorn's metrics", "diagram"),
    ThesisFigure(29, "Algorithm for McAtee's metrics", "diagram"),
    ThesisFigure(30, "Trajectory #1: vertical loop", "diagram"),
    ThesisFigure(31, "Trajectory #2: scissors maneuver", "diagram"),
    ThesisFigure(32, "Trajectory #3: maximum effort acceleration", "diagram"),
    ThesisFigure(33, "Linear curve fit method for the parametric results", "diagram"),
    ThesisFigure(34, "Correlation of parametric analysis results", "diagram"),
    ThesisFigure(35, "Objectives and approach of the results", "diagram"),
    ThesisFigure(36, "Herbst's axial agility (level turn)", "chart", ("envelope:herbst_mach",)),
    ThesisFigure(37, "Herbst's turn agility (level turn)", "chart", ("envelope:herbst_mach",)),
    ThesisFigure(38, "Herbst's pitch agility (level flight)", "chart", ("envelope:herbst_mach",)),
    ThesisFigure(39, "Eidetics' torsional agility (N_z contours)", "chart",
                 ("envelope:torsional_agility_mach",)),
    ThesisFigure(40, "Eidetics' torsional agility contours (P_s vs Mach)", "chart",
                 ("envelope:ps_torsional_agility",)),
    ThesisFigure(41, "Eidetics' instantaneous torsional agility (altitude vs Mach)", "chart",
                 ("envelope:torsional_agility_alt_mach",)),
    ThesisFigure(42, "Eidetics' sustained torsional agility (altitude vs Mach)", "chart",
                 ("envelope:torsional_agility_alt_mach",)),
    ThesisFigure(43, "Eidetics' axial agility (altitude vs Mach)", "chart",
                 ("envelope:axial_agility_alt_mach",)),
    ThesisFigure(44, "Eidetics' axial agility (altitude contours)", "chart",
                 ("envelope:axial_agility_mach",)),
    ThesisFigure(45, "Eidetics' axial agility (N_z contours)", "chart",
                 ("envelope:axial_agility_mach",)),
    ThesisFigure(46, "Kalviste's global DT parameter (altitude vs Mach)", "chart",
                 ("envelope:dt_alt_mach",)),
    ThesisFigure(47, "Kalviste's DT parameter (N_z contours)", "chart", ("envelope:dt_mach",)),
    ThesisFigure(48, "McAtee's 1-g acceleration contours (altitude vs Mach)", "chart",
                 ("envelope:mcatee_accel_alt_mach",)),
    ThesisFigure(49, "McAtee's turn rate (bleed-rate contours)", "chart",
                 ("envelope:doghouse",)),
    ThesisFigure(50, "Herbst's axial agility (M 0.2728)", "chart", ("study:figure_50",)),
    ThesisFigure(51, "Herbst's axial agility % change (M 0.2728)", "chart",
                 ("study:figure_51",)),
    *_corr(52, 89),
)


def chart_count() -> tuple[int, int]:
    """(charts drawn, charts in the thesis's list of figures)."""
    charts = [f for f in FIGURES if f.kind == "chart"]
    return sum(bool(f.ours) for f in charts), len(charts)
