"""The noise test: measurement noise on a simulated run, resampled at 20 Hz, reduced.

Noise (1 sigma, white, synth.NOISE_SIGMA): position 1 m, altitude 1 m, TAS/CAS 0.3 m/s,
Mach 0.001, gamma/heading/alpha/theta 0.1 deg, bank 0.2 deg, roll rate 0.5 deg/s, N_z
0.01 g, thrust 500 N. Only measured channels are kept (h_e, P_s, lift, drag, available
N_z, ... are derived by the reduction). The reduction smooths the record (Savitzky-Golay,
0.5 s, order 3; 1 s for pitch and flight-path angle) because the altitude and speeds are
noisy; the clean record is the headless 100 Hz run with its script events.

Stated tolerances (relative to the clean values, every seed):

=========================  ==========  ================================================
metric                     tolerance   why
=========================  ==========  ================================================
DT, turn time, V/V_c       1 %         crossings of heading, smooth signals
combat cycle time          1 %         crossing of V0 - 1 kt on smoothed TAS
energy agility, A_LAT      5 %         integral of a noisy h_e deficit
TA, roll capture time      3 %         roll rate and bank are clean enough raw
loaded-roll turn rate      3 %
AA (loss, onset)           20 %        P_s from differentiated h_e, fitted against Mach
transition time            5 %         thrust settling, 20 Hz steps
pitch agility (PA)         20 %        |q| < 2 deg/s from theta smoothed over 1 s, against
                                       a 1/3-s attitude response (PA 1.3 s): ~0.2 s
PA proxy (1 s)             10 %
loop: PA proxy, bleed      5 %
scissors radial DT         3 %
=========================  ==========  ================================================

Not claimed: Herbst peaks (second derivatives: the smoother lowers the peak), and the
scissors' reversal TA (its end is a sub-sample |p| < 5 deg/s instant at 20 Hz).
"""

from __future__ import annotations

import pytest
from agility_metrics.reduction import reduce_inputs
from support import synth

pytestmark = pytest.mark.slow

TOLERANCES = {
    "combat_cycle": {"dt_m_s": 0.01, "turn_time_s": 0.01, "v_over_vc": 0.01,
                     "combat_cycle_time_s": 0.01, "energy_agility_m_s": 0.05,
                     "a_lat_per_m2_s2": 0.05},
    "loaded_roll": {"torsional_agility_rad_s2": 0.03, "roll_capture_time_s": 0.03,
                    "turn_rate_rad_s": 0.03},
    "power_transition": {"axial_agility_mps2": 0.20, "axial_agility_onset_mps2": 0.20,
                         "transition_time_s": 0.05},
    "pitch_capture": {"pitch_agility_s": 0.20, "pitch_agility_proxy_s": 0.10},
    "vertical_loop": {"pitch_agility_proxy_s": 0.05, "mcatee_bleed_rate_mps2": 0.05},
    "scissors": {"dt_m_s": 0.03, "radial_distance_m": 0.03},
}
#: runs that end at a capture or a dwell get 1 s of their final state appended, as steady
#: flight after the test point would give (a simulated run stops at its trigger)
EXTEND = ("combat_cycle", "loaded_roll", "pitch_capture", "power_transition")
SEEDS = (1, 2)


@pytest.mark.parametrize("name", list(TOLERANCES))
def test_noisy_20hz_metrics_within_tolerance(tmp_path, name):
    kw = {"mach": 0.8} if name == "combat_cycle" else {}
    h, ev, params = synth.flight(name, **kw)
    clean = synth.live_metrics(name, h, ev, params)
    base = synth.extend(h, 1.0) if name in EXTEND else h
    for seed in SEEDS:
        noisy = synth.add_noise(synth.resample(base, 20.0), seed=seed)
        path = synth.write_project_csv(tmp_path / f"{name}_{seed}.csv", noisy)
        inp = reduce_inputs([path]).inputs[0]
        assert inp.error is None, inp.error
        assert [tp.point.maneuver for tp in inp.test_points] == [name]
        seg = inp.segments[0]
        assert "altitude_m" in seg.notes.smoothed  # the record was recognised as noisy
        assert abs(inp.quality.rate_hz - 20.0) < 1e-6
        tp = inp.test_points[0]
        for metric, tol in TOLERANCES[name].items():
            m, c = tp.metrics[metric], clean[metric]
            assert c.valid, (metric, c.reason)
            assert m.valid, (seed, metric, m.reason)
            rel = abs(m.value - c.value) / abs(c.value)
            assert rel <= tol, (seed, metric, m.value, c.value, rel)


def test_clean_record_is_not_smoothed(tmp_path):
    h, _, _ = synth.flight("loaded_roll")
    path = synth.write_project_csv(tmp_path / "clean.csv", synth.resample(h, 20.0))
    seg = reduce_inputs([path]).inputs[0].segments[0]
    assert seg.notes.smoothed == {}
