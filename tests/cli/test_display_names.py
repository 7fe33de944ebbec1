"""Human tables name every quantity by its display name, never by its SI key."""

from __future__ import annotations

import numpy as np
from agility_graph.cli.demo_cmd import CARD
from agility_metrics.display import label
from agility_metrics.trajectory import OUTPUT_LABELS, trajectory_outputs


def test_every_trajectory_output_has_a_display_name() -> None:
    t = np.linspace(0.0, 10.0, 101)
    h = {"time_s": t, "north_m": 100.0 * t, "east_m": 5.0 * t, "altitude_m": 3000.0 + t,
         "true_airspeed_mps": 200.0 + 0 * t, "mach": 0.6 + 0 * t, "heading_rad": 0.1 * t,
         "flight_path_angle_rad": np.linspace(0.0, 4.0, t.size),  # over the top of a loop
         "specific_energy_m": 5000.0 - t}
    assert set(trajectory_outputs(h)) == set(OUTPUT_LABELS)


def test_the_demo_card_shows_no_si_key() -> None:
    keys = [ref.key for entry in CARD for ref in entry.refs]
    assert keys
    unnamed = [k for k in keys if label(k) == k]
    assert not unnamed, unnamed
