"""Foreign inputs through channel maps: a flight-test bag with its own types, topics, rates
and units; a legacy CSV export in ft/kt/deg/%; a minimal CSV; malformed maps."""

from __future__ import annotations

import json
import math
import subprocess
from pathlib import Path

import pytest
from agility_metrics.reduction import load_channel_map, reduce_inputs
from agility_metrics.reduction.channel_map import parse_channel_map
from agility_metrics.reduction.errors import ChannelMapError
from agility_metrics.reduction.reduce import ReduceOptions
from support import synth

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "ros2_ws/src/agility_metrics/agility_metrics/reduction/examples"
AGILITY = ROOT / "agility"


def _close(a: float, b: float, rel: float) -> bool:
    return abs(a - b) <= rel * max(abs(b), 1e-12)


@pytest.fixture(scope="module")
def combat():
    h, ev, params = synth.flight("combat_cycle", mach=0.8)
    return synth.extend(h, 1.0), synth.live_metrics("combat_cycle", h, ev, params)


@pytest.fixture(scope="module")
def foreign_bag(tmp_path_factory, combat):
    return synth.write_foreign_bag(tmp_path_factory.mktemp("fti") / "fti_bag", combat[0])


def _reduce(path, map_name, **kw):
    cmap = load_channel_map(EXAMPLES / map_name)
    return reduce_inputs([path], ReduceOptions(channel_map=cmap, **kw)).inputs[0]


def test_foreign_bag_through_a_channel_map(foreign_bag, combat):
    inp = _reduce(foreign_bag, "foreign_bag_map.yaml")
    assert inp.error is None
    assert inp.kind == "bag" and inp.time_origin_s > 1e9  # epoch stamps, shown from t = 0
    assert any("vendor_msgs/msg/FrameMeta" in i and "unknown type" in i for i in inp.issues)
    assert [tp.point.maneuver for tp in inp.test_points] == ["combat_cycle"]
    tp = inp.test_points[0]
    live = combat[1]
    # 20-50 Hz topics in English units, wrapped heading, NED position: same numbers
    for name, rel in (("dt_m_s", 0.01), ("turn_time_s", 0.01), ("v_over_vc", 0.005),
                      ("combat_cycle_time_s", 0.01), ("energy_agility_m_s", 0.02)):
        m = tp.metrics[name]
        assert m.valid, (name, m.reason)
        assert _close(m.value, live[name].value, rel), (name, m.value, live[name].value)
    seg = inp.segments[0]
    assert "specific_excess_power_mps" in seg.notes.derived  # P_s from h_e, documented
    assert not seg.notes.smoothed  # clean data is not smoothed


def test_foreign_bag_in_sqlite_storage(tmp_path, combat):
    bag = synth.write_foreign_bag(tmp_path / "db3_bag", combat[0], unknown_topic=False,
                                  storage="sqlite3")
    inp = _reduce(bag, "foreign_bag_map.yaml")
    assert inp.error is None
    assert [tp.point.maneuver for tp in inp.test_points] == ["combat_cycle"]


def test_foreign_csv_through_a_channel_map(tmp_path):
    roll, ev_r, p_r = synth.flight("loaded_roll")
    power, ev_p, p_p = synth.flight("power_transition")
    both = synth.concatenate([synth.extend(roll, 1.0), synth.extend(power, 1.0)], gap_s=5.0)
    path = synth.write_foreign_csv(tmp_path / "legacy.csv", both)
    inp = _reduce(path, "foreign_csv_map.yaml")
    assert inp.error is None, inp.error
    assert [tp.point.maneuver for tp in inp.test_points] == ["loaded_roll", "power_transition"]
    lr, pt = inp.test_points
    live_r = synth.live_metrics("loaded_roll", roll, ev_r, p_r)
    live_p = synth.live_metrics("power_transition", power, ev_p, p_p)
    for name in ("torsional_agility_rad_s2", "roll_capture_time_s", "turn_rate_rad_s"):
        assert _close(lr.metrics[name].value, live_r[name].value, 1e-3), name
    for name in ("axial_agility_mps2", "axial_agility_onset_mps2", "transition_time_s"):
        assert _close(pt.metrics[name].value, live_p[name].value, 0.01), name


def test_minimal_csv_derives_the_rest(tmp_path, combat):
    h = combat[0]
    rows = ["t,alt_ft,tas_kt,trk_deg"]
    for i in range(0, h["time_s"].size, 2):  # 50 Hz
        rows.append(f"{h['time_s'][i]:.3f},{h['altitude_m'][i] / 0.3048:.3f},"
                    f"{h['true_airspeed_mps'][i] / 0.514444:.4f},"
                    f"{math.degrees(h['heading_rad'][i]) % 360:.4f}")
    path = tmp_path / "logger.csv"
    path.write_text("\n".join(rows) + "\n")
    inp = _reduce(path, "minimal_csv_map.yaml")
    assert inp.error is None, inp.error
    seg = inp.segments[0]
    for derived in ("bank_angle_rad", "load_factor", "north_m", "mach", "specific_energy_m"):
        assert derived in seg.notes.derived
    assert "thrust_n" in seg.notes.unavailable
    tp = inp.test_points[0]
    assert tp.point.maneuver == "combat_cycle"
    assert _close(tp.metrics["turn_time_s"].value, combat[1]["turn_time_s"].value, 0.01)


@pytest.mark.parametrize("doc, needle", [
    ({"channels": {"altitude": {"column": "A"}}}, "unknown channel"),
    ({"channels": {"altitude_m": {"column": "A", "units": "furlong"}}}, "unknown unit"),
    ({"channels": {"altitude_m": {"column": "A", "colour": 1}}}, "unknown key"),
    ({"channels": {}}, "non-empty"),
    ({"channels": {"throttle": {"column": "P", "range": [1, 1]}}}, "must differ"),
    ({"time": {"column": "T", "units": "ft"}, "channels": {"altitude_m": "A"}}, "not a time"),
    ([1, 2], "expected a mapping"),
])
def test_malformed_maps_are_one_line_errors(doc, needle):
    with pytest.raises(ChannelMapError) as err:
        parse_channel_map(doc, "map.yaml")
    msg = str(err.value)
    assert needle in msg and "\n" not in msg and msg.startswith("map.yaml")


def test_cli_foreign_bag_report(tmp_path, foreign_bag):
    out = tmp_path / "report"
    r = subprocess.run([str(AGILITY), "reduce", str(foreign_bag), "--channels",
                        str(EXAMPLES / "foreign_bag_map.yaml"), "--report", str(out), "--json"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    tps = doc["inputs"][0]["test_points"]
    assert [t["maneuver"] for t in tps] == ["combat_cycle"]
    assert tps[0]["metrics"]["dt_m_s"]["valid"] is True
    for name in ("index.html", "metrics.csv", "test_points.csv", "reduction.json"):
        assert (out / name).stat().st_size > 0
    assert list((out / "plots").glob("*.png"))
    html = (out / "index.html").read_text()
    assert "TP1" in html and "combat_cycle" in html and "dt_m_s" in html
