"""Trajectory 3's unload (Tables 25 and 28): what the thesis's -2 g/s behaves as.

The study flies the stated -2 g/s (study.settings). Table 28's two baselines then miss by
up to 15 % in the flight-path angle and 11 % in the time, while Table 25 (instant unload)
holds to 1.3 %. The study report says what the thesis's unload behaves as: flown at 0.7 to
0.8 of the stated rate (about -1.5 g/s), all ten baseline outputs of Table 28 come within
10 %. Table 31's 1-s pitch rates of the same runs agree with the stated rate instead, so
what the thesis's unload was is not known. These tests keep the report's statement true:
they fail if the model or the settings move away from it.
"""

from __future__ import annotations

import math

import pytest
from agility_metrics.study.settings import CONTROL_SETTINGS
from agility_metrics.trajectory import trajectory_outputs
from agility_sim.aircraft import load_aircraft
from agility_sim.maneuvers import build_maneuver, fly
from agility_sim.units import FT_M as FT

pytestmark = pytest.mark.slow

#: Table 28's baselines: down-range [ft], gamma_final [deg], time [s], altitude [ft], E ratio
TABLE_28 = {"g_onset": (1809.0, -11.4, 4.8, 9916.0, 1.20),
            "power_time": (2128.5, -21.3, 6.2, 9656.0, 1.18)}


def _baseline(study: str, onset_factor: float) -> tuple[float, ...]:
    setting = CONTROL_SETTINGS[(3, study)]
    params = {**setting.params, **setting.vary(0.0)}
    params["unload_onset_g_s"] = params.get("unload_onset_g_s", 2.0) * onset_factor
    man = build_maneuver("max_accel", params, mach=0.2728, altitude_ft=10000.0)
    run = fly(man, load_aircraft("f99a"), 0.01)
    assert bool(run.completed)
    o = trajectory_outputs(run.single())
    return (o["downrange_m"] / FT, math.degrees(o["flight_path_angle_rad"]), o["time_s"],
            o["altitude_m"] / FT, o["energy_ratio"])


def _errors(study: str, onset_factor: float) -> list[float]:
    return [abs(o / t - 1.0) for o, t in zip(_baseline(study, onset_factor), TABLE_28[study],
                                             strict=True)]


@pytest.mark.parametrize("factor", [0.7, 0.75, 0.8])
@pytest.mark.parametrize("study", sorted(TABLE_28))
def test_at_about_minus_1_5_g_s_table_28_is_within_10_percent(study, factor):
    assert max(_errors(study, factor)) < 0.10


def test_at_the_stated_minus_2_g_s_the_documented_cells_miss():
    """The two misses the report names (gamma of the g-onset study, time of the power
    study); every other baseline output within 10 %."""
    g, p = _errors("g_onset", 1.0), _errors("power_time", 1.0)
    assert g[1] > 0.10 and p[2] > 0.10
    assert max(g[:1] + g[2:] + p[:2] + p[3:]) < 0.10
