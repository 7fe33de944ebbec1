"""The readers on their own: columnar CDR against rosbags, MCAP variants, CSV dialects,
units of the channel maps."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from agility_metrics.bag.columns import decode_columns, field_kinds
from agility_metrics.bag.scan import scan_mcap
from agility_metrics.bag.storage import read_bag
from agility_metrics.reduction.channel_map import parse_channel_map
from agility_metrics.reduction.csv_reader import read_csv
from agility_metrics.reduction.errors import ChannelMapError
from agility_metrics.reduction.extract import extract
from agility_metrics.reduction.units import unit
from support import synth


@pytest.fixture(scope="module")
def foreign(tmp_path_factory):
    h, _, _ = synth.flight("loaded_roll")
    return synth.write_foreign_bag(tmp_path_factory.mktemp("f") / "bag", h)


def _get(obj, path):
    for part in path.split("."):
        name, _, idx = part.partition("[")
        obj = getattr(obj, name)
        if idx:
            obj = obj[int(idx[:-1])]
    if hasattr(obj, "sec"):
        return obj.sec + obj.nanosec * 1e-9
    return obj


def test_columnar_cdr_equals_rosbags(foreign):
    bag = read_bag(foreign)
    store = synth.foreign_typestore()
    for topic in ("/fti/air_data", "/fti/ins", "/fti/loads", "/fti/engine"):
        t = bag.topics[topic]
        kinds = field_kinds(bag.fielddefs, t.msgtype)
        numbers = [p for p, k in kinds.items() if k != "string" and "[]" not in p]
        numbers += ["header.stamp"]
        strings = [p for p, k in kinds.items() if k == "string"]
        cols = decode_columns(bag.fielddefs, t.msgtype, t.raws, numbers, strings)
        assert cols.failed == 0 and not cols.missing
        for i in (0, 7, len(t.raws) - 1):
            msg = store.deserialize_cdr(t.raws[i], t.msgtype)
            for p in numbers:
                assert cols.numbers[p][i] == pytest.approx(float(_get(msg, p)), rel=1e-12), p
            for p in strings:
                assert cols.strings[p][i] == _get(msg, p)


def test_sequence_indices_and_missing_fields(foreign):
    bag = read_bag(foreign)
    t = bag.topics["/fti/ins"]
    cols = decode_columns(bag.fielddefs, t.msgtype, t.raws,
                          ["status_words[1]", "no_such_field", "position_ned_ft.z"])
    assert cols.missing == ["no_such_field"]
    sw = cols.numbers["status_words[1]"]
    # status_words has 0, 1 or 2 elements (i % 3): index 1 exists only in every third message
    assert np.isnan(sw[0]) and np.isnan(sw[1]) and sw[2] == 1.0
    assert np.all(cols.numbers["position_ned_ft.z"] < 0)  # down is negative altitude


def test_complete_and_compressed_mcap(tmp_path):
    from rosbags.rosbag2 import CompressionFormat, CompressionMode, StoragePlugin, Writer

    store = synth.project_typestore()
    msgs = synth.project_messages([("loaded_roll", *synth.flight("loaded_roll"))])
    bag = tmp_path / "zstd"
    w = Writer(bag, version=9, storage_plugin=StoragePlugin.MCAP)
    w.set_compression(CompressionMode.STORAGE, CompressionFormat.ZSTD)
    with w:
        conns = {t: w.add_connection(t, ty, typestore=store)
                 for t, ty in synth.PROJECT_TOPICS.items()}
        for topic, ns, raw in msgs:
            w.write(conns[topic], ns, raw)
    content = scan_mcap(next(bag.glob("*.mcap")))
    assert content.complete and not content.issues
    ex = extract(bag)
    assert ex.series["bank_angle_rad"].t.size == len(synth.flight("loaded_roll")[0]["time_s"])
    assert ex.events and ex.live_metrics


def test_json_encoded_mcap_channel(tmp_path):
    """Any MCAP, not only ROS: a JSON channel written with the mcap library."""
    from agility_metrics.reduction import reduce_inputs
    from agility_metrics.reduction.reduce import ReduceOptions
    from mcap.writer import Writer

    h, _, _ = synth.flight("loaded_roll")
    path = tmp_path / "log.mcap"
    with open(path, "wb") as f:
        w = Writer(f)
        w.start(profile="", library="test")
        sid = w.register_schema("State", "jsonschema", b"{}")
        cid = w.register_channel("/state", "json", sid)
        for i in range(h["time_s"].size):
            air = {"alt_ft": h["altitude_m"][i] / 0.3048,
                   "tas_kt": h["true_airspeed_mps"][i] / 0.514444}
            doc = {"t": float(h["time_s"][i]), "air": air,
                   "att": {"phi": math.degrees(h["bank_angle_rad"][i]),
                           "psi": math.degrees(h["heading_rad"][i])}, "nz": h["load_factor"][i]}
            ns = int(h["time_s"][i] * 1e9)
            w.add_message(cid, ns, json.dumps(doc).encode(), ns)
        w.finish()
    cmap = parse_channel_map({"time": {"field": "t", "units": "s"}, "channels": {
        "altitude_m": {"topic": "/state", "field": "air.alt_ft", "units": "ft"},
        "true_airspeed_mps": {"topic": "/state", "field": "air.tas_kt", "units": "kt"},
        "bank_angle_rad": {"topic": "/state", "field": "att.phi", "units": "deg"},
        "heading_rad": {"topic": "/state", "field": "att.psi", "units": "deg"},
        "load_factor": {"topic": "/state", "field": "nz"}}}, "json-map")
    inp = reduce_inputs([path], ReduceOptions(channel_map=cmap)).inputs[0]
    assert inp.error is None, inp.error
    assert [tp.point.maneuver for tp in inp.test_points] == ["loaded_roll"]


@pytest.mark.parametrize("delim", [",", ";", "\t"])
def test_csv_dialects(tmp_path, delim):
    text = ("\ufeff# exported by a tool\n"
            f"Time{delim}ALT{delim}V\n"
            f"s{delim}ft{delim}kt\n"
            + "".join(f"{i * 0.05:.2f}{delim}{10000 + i}{delim}{300 + i * 0.1}\n"
                      for i in range(50)))
    p = tmp_path / "d.csv"
    p.write_text(text, encoding="utf-8")
    t = read_csv(p)
    assert list(t.columns) == ["Time", "ALT", "V"]
    assert t.units == {"Time": "s", "ALT": "ft", "V": "kt"}
    assert t.rows == 50 and t.columns["ALT"][3] == 10003


def test_units_row_is_used_when_the_map_gives_none(tmp_path):
    p = tmp_path / "u.csv"
    rows = ["T,ALT,KTAS,HDG", "s,ft,kt,deg"]
    h, _, _ = synth.flight("loaded_roll")
    for i in range(h["time_s"].size):
        rows.append(f"{h['time_s'][i]},{h['altitude_m'][i] / 0.3048},"
                    f"{h['true_airspeed_mps'][i] / 0.514444},{math.degrees(h['heading_rad'][i])}")
    p.write_text("\n".join(rows))
    cmap = parse_channel_map({"time": {"column": "T"}, "channels": {
        "altitude_m": "ALT", "true_airspeed_mps": "KTAS", "heading_rad": "HDG"}}, "m")
    ex = extract(p, cmap)
    assert ex.series["altitude_m"].v[0] == pytest.approx(3048.0, rel=1e-9)
    assert ex.series["heading_rad"].v[-1] == pytest.approx(h["heading_rad"][-1], rel=1e-9)


@pytest.mark.parametrize("name, raw, si", [
    ("ft", 1000.0, 304.8), ("kt", 100.0, 51.4444444), ("deg", 180.0, math.pi),
    ("deg/s", 90.0, math.pi / 2), ("%", 50.0, 0.5), ("lbf", 1.0, 4.4482216), ("g", 3.0, 3.0),
    ("degF", 32.0, 273.15), ("psf", 1.0, 47.880259), ("ft/min", 600.0, 3.048), ("ms", 20, 0.02),
])
def test_units(name, raw, si):
    u = unit(name)
    assert raw * u.scale + u.offset == pytest.approx(si, rel=1e-6)


def test_unknown_unit_names_the_place():
    with pytest.raises(ChannelMapError, match="m.yaml: channels.altitude_m.units: unknown unit"):
        parse_channel_map({"channels": {"altitude_m": {"column": "A", "units": "cubits"}}},
                          "m.yaml")
