"""The aircraft-file documentation (aircraft/README.md) matches the loader: its example
file loads and flies, and every field and unit the loader knows is documented."""

from __future__ import annotations

import re

import numpy as np
import yaml
from agility_sim.aircraft import (
    AERO_FIELDS,
    BUNDLED_DIR,
    FIELD_KINDS,
    THRUST_FIELDS,
    parse_aircraft,
)
from agility_sim.maneuvers import build_maneuver, fly
from agility_sim.units import TO_SI, UNIT_KINDS
from conftest import ROOT

README = (BUNDLED_DIR / "README.md").read_text()


def test_readme_example_loads_and_flies():
    text = re.search(r"```yaml\n(.*?)```", README, re.S).group(1)
    ac = parse_aircraft(yaml.safe_load(text), "README example", text)
    assert ac.name == "Example"
    assert ac.wing_area_m2 == 28.0 and ac.weight_n == 90000.0
    assert ac.thrust_n(0.0, 0.0)[0][2] == 120000.0
    run = fly(build_maneuver("combat_cycle", {"max_time_s": 60.0}), ac)
    assert run.completed
    assert np.all(np.isfinite(run.single()["specific_energy_m"]))


def test_every_field_and_unit_is_documented():
    for path in FIELD_KINDS:
        assert f"`{path.split('.')[-1]}`" in README, path
    for name in (*AERO_FIELDS, *THRUST_FIELDS):
        assert f"`{name}`" in README, name
    for unit in TO_SI:
        if unit in ("kg_s", "lb_h"):  # mass-flow units: no field uses them yet
            continue
        assert f"`{unit}`" in README or f"'{unit}'" in README, unit
    assert set(TO_SI) == set(UNIT_KINDS)
    for kind in set(FIELD_KINDS.values()):
        assert f"| {kind} |" in README, kind


def test_f99a_note_exists_in_the_docs():
    note = (ROOT / "docs" / "f99a.md").read_text()
    for key in ("n_max", "C_Lmax", "McAtee", "Tables 20-22", "Table 13", "T sin α", "[R]"):
        assert key in note, key
