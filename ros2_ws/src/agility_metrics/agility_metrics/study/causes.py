"""Why a slope of ours is far (outside +-50 %) from the thesis's: a stated cause per cell.

Three kinds of cause (:data:`KINDS`):

* ``model``: data the thesis does not give and the reconstructed F-99A or trajectory had to
  assume (its thrust, drag and speed-brake curves, Figs. 12-18 and 21, and the scissors
  geometry, Fig. 31, are missing from the text);
* ``thesis``: the thesis's own tables disagree with each other there, or a row with itself;
* ``ours``: a choice or limitation of this reproduction.

A cause names a slope table, a row key and a column, each an ``fnmatch`` pattern.
"""

from __future__ import annotations

from dataclasses import dataclass
from fnmatch import fnmatchcase

KINDS = ("model", "thesis", "ours")


@dataclass(frozen=True)
class Cause:
    table: int
    key: str  #: row-key pattern
    column: str  #: column pattern
    kind: str
    text: str

    def matches(self, table: int, key: str, column: str) -> bool:
        return table == self.table and fnmatchcase(key, self.key) and \
            fnmatchcase(column, self.column)


_T2_GEOMETRY = ("the scissors geometry (Fig. 31) is missing; ours is one roll reversal "
                "calibrated on Table 24's baseline distance and time only, so how its Mach, "
                "time, altitude and energy respond to T/W and W/S is not pinned (the "
                "baselines agree within 2.3 %; our altitude, energy and some Mach slopes "
                "come out 0.2-0.3 of the thesis's, some time slopes 2-4 times)")
_T23_BASELINE = ("Table 23's baseline column is not the continuation of its own variation "
                 "runs: each of the four distance rows has its minimum at the baseline "
                 "(1402.6 ft; the T/W row with W fixed is symmetric, 1439.7/1424.5 | "
                 "1424.0/1439.4, though more thrust acts one way), and in each of the four "
                 "modes a quadratic through the four variation runs' M_final puts the "
                 "baseline at .4276-.4291, 0.0036-0.0051 above the printed .4240; a slope "
                 "through the baseline is then the small odd remainder of a V (ours are "
                 "monotonic in W/S with the weight fixed: -0.25 for the distance)")
_T26_MACH = ("not found: the top of the loop answers the g onset as the thesis's does "
             "(time, altitude and energy at gamma = 180 deg within 25 % of its slopes, and "
             "their values within 0.5 %), but from the top our lift-limited pull forgets "
             "the entry: M_final moves 0.8 % over -50..+50 % against the thesis's 4 %; the "
             "induced-drag basis does not explain it (on C_L: 0.7 %)")
_EA = ("Dorn's EA is a small difference of large numbers (energy lost and regained in the "
       "turn) and A = (1/DT)/EA amplifies it; it turns on the thrust and drag curves the "
       "thesis does not give (Figs. 12-18)")
_KALVISTE_S = ("with the weight fixed, a larger wing area changes the turn's end speed "
               "through the induced drag and T sin(alpha), which the thesis's missing drag "
               "polar and thrust curves fix; the thesis's M_end rises with W/S almost as "
               "fast as the corner Mach (Table 15: V/Vc -0.073), ours less")

CAUSES: tuple[Cause, ...] = (
    Cause(3, "eidetics_axial", "ws_w_fixed", "model",
          "with the weight fixed the wing area scales only the speed-brake drag in Delta "
          "P_s; the speed-brake drag coefficient against Mach (the thesis's C_D,SB(M)) is "
          "not given, and ours is a larger share of Delta P_s at M 0.8 (at M 0.4, "
          "Table 4, the same slope is within 13 %)"),
    Cause(3, "kalviste_dt", "ws_s_fixed", "model",
          "Table 16's DT is V-shaped in W/S (25344, 24325, 24438, 25117, 26463): the slope "
          "through the origin is the small remainder of two opposing effects (turn radius "
          "and turn time) that the missing M 0.8 thrust and drag curves set"),
    Cause(3, "distance", "ws_*", "thesis", _T23_BASELINE),
    Cause(3, "mach", "ws_s_fixed", "thesis", _T23_BASELINE),
    Cause(3, "energy", "ws_w_fixed", "model",
          "the energy at the top of the loop hardly moves with wing area (thesis +0.053, "
          "ours -0.013: both within 0.07 of zero); the split of the drag polar into C_D0 "
          "and induced drag that decides its sign is not given"),
    Cause(4, "mach", "*", "model", _T2_GEOMETRY),
    Cause(4, "time", "*", "model", _T2_GEOMETRY),
    Cause(4, "altitude", "*", "model", _T2_GEOMETRY),
    Cause(4, "energy", "*", "model", _T2_GEOMETRY),
    Cause(4, "kalviste_v_vc", "ws_w_fixed", "model", _KALVISTE_S),
    Cause(4, "kalviste_cct", "ws_w_fixed", "model", _KALVISTE_S),
    Cause(4, "dorn_alat", "ws_w_fixed", "model",
          _EA + "; Table 18's W/S (WT fixed) row is not monotonic (7.277, 7.310, 7.661, "
          "8.217, 8.891)"),
    Cause(5, "herbst_axial", "ws_w_fixed", "model",
          "Herbst axial agility is V'' = (d(T cos a - D)/dV) V' g/W: with the weight fixed "
          "the wing area acts through the drag's Mach slope, from the drag curves the "
          "thesis does not give (turn and pitch agility, which follow psi'' = -psi' V'/V, "
          "agree)"),
    Cause(5, "kalviste_v_vc", "ws_w_fixed", "model", _KALVISTE_S),
    Cause(5, "dorn_alat", "tw_w_fixed", "model", _EA),
    Cause(5, "mcatee_accel_rate", "ws_w_fixed", "model",
          "the 1-g acceleration moves with wing area only through the zero-lift drag "
          "(thesis -0.058, ours -0.113: 19.71 to 19.48 kt/s in Table 20); the C_D0 share "
          "of the drag at M 0.2728 is not given"),
    Cause(6, "mach_gamma", "t1_g_onset", "ours", _T26_MACH),
    Cause(6, "pitch_agility_1s", "t3_*", "thesis",
          "the thesis's trajectory-3 1-s and 5-s pitch rows are swapped (Table 31's 1-s "
          "row fits to -2.263); against the reconstructed -2.263 ours (-1.67) is within "
          "50 %"),
    Cause(6, "pitch_agility_5s", "t3_*", "thesis",
          "the thesis's trajectory-3 1-s and 5-s pitch rows are swapped; trajectory 3 ends "
          "before 5 s (the thesis's baseline too, at 4.8 s), so a 5-s mean is undefined"),
)


def cause_of(table: int, key: str, column: str) -> Cause | None:
    """The stated cause of a far slope, or None."""
    return next((c for c in CAUSES if c.matches(table, key, column)), None)
