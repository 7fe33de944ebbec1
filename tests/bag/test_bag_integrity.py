"""Bags that survive: the run description round-trips whatever the aircraft file holds, a
cut bag reads back to the cut wherever the cut falls (and says where), and a flipped bit is
found by the CRCs. The salvage reader under ``replay`` and ``reduce`` is one, so both see
the same messages."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest

REFERENCE = Path(__file__).resolve().parents[2] / "bags" / "reference" / "loaded_roll"
F99A = Path(__file__).resolve().parents[2] / "ros2_ws/src/agility_sim/agility_sim/aircraft" \
    / "f99a.yaml"


def _variants() -> dict[str, str]:
    """Valid aircraft files: f99a.yaml under comments of every length 0..79 (the writer of
    old folded long strings after an escaped backslash), and a few odd but valid texts."""
    text = F99A.read_text()
    out = {f"comment{k:02d}": f"#{'x' * k}\n{text}" for k in range(80)}
    out["backslashes"] = "# a \\ b \\\\ c \\n not a newline \"quoted\" 'single'\n" + text
    out["anchors"] = "# anchors\n_defs: &a {v: 1}\n_use: *a\n" + text
    out["unicode"] = "# Mach number \u2013 M\u221e, \u03b1 \u00b0\n" + text
    out["long_line"] = "#" + "y\\" * 3000 + "\n" + text
    return out


VARIANTS = _variants()


def _info_bag(path: Path, info: dict) -> Path:
    from agility_metrics.bag import BagWriter
    from agility_metrics.bag.typestore import typestore

    store = typestore()
    text = json.dumps(info, sort_keys=True)
    w = BagWriter(path)
    w.add_topic("/agility/run_info", "std_msgs/msg/String")
    w.write("/agility/run_info", 0, store.serialize_cdr(store.types["std_msgs/msg/String"](
        data=text), "std_msgs/msg/String"))
    w.set_custom_data("agility.run_info", text)
    w.close()
    return path


@pytest.mark.parametrize("name", list(VARIANTS), ids=list(VARIANTS))
def test_run_description_round_trips(tmp_path, name):
    """metadata.yaml's copy reads back exactly (the run description holds the file's text)."""
    import yaml
    from agility_metrics.bag import open_bag
    from agility_sim.aircraft import parse_aircraft
    from agility_sim.card import CardEntry, run_info

    text = VARIANTS[name]
    ac = parse_aircraft(yaml.safe_load(text), "variant.yaml", text)
    info = run_info(ac, [CardEntry("loaded_roll")], 0.01, "lockstep")
    bag = _info_bag(tmp_path / "b", info)
    meta = yaml.safe_load((bag / "metadata.yaml").read_text())
    stored = meta["rosbag2_bagfile_information"]["custom_data"]["agility.run_info"]
    assert json.loads(stored) == info  # the metadata copy itself, not the fallback
    assert open_bag(bag).run_info() == info


def test_run_description_falls_back_to_the_copy_in_the_mcap(tmp_path):
    """A metadata.yaml whose entry was damaged (as an old writer folded it): the run
    description comes from the /agility/run_info message in the MCAP file."""
    import yaml
    from agility_metrics.bag import open_bag

    info = {"aircraft": {"text": "a \\ b"}, "maneuvers": [{"name": "loaded_roll"}]}
    bag = _info_bag(tmp_path / "b", info)
    meta = bag / "metadata.yaml"
    doc = yaml.safe_load(meta.read_text())
    good = doc["rosbag2_bagfile_information"]["custom_data"]["agility.run_info"]
    doc["rosbag2_bagfile_information"]["custom_data"]["agility.run_info"] = \
        good.replace("\\\\", "\\ ")
    meta.write_text(yaml.safe_dump(doc))
    assert open_bag(bag).run_info() == info


# ---- cuts ---------------------------------------------------------------------------------
def _layout(path: Path) -> dict[str, int]:
    """Byte offsets of the first top-level record of each kind (walked by opcode and
    length, as the MCAP format defines them)."""
    import struct

    kinds = {0x03: "schema", 0x04: "channel", 0x06: "chunk", 0x07: "index",
             0x0F: "data_end", 0x02: "footer"}
    data = path.read_bytes()
    out: dict[str, int] = {}
    pos = 8
    while pos < len(data) - 8:
        op, length = data[pos], struct.unpack_from("<Q", data, pos + 1)[0]
        if kinds.get(op) and kinds[op] not in out:
            out[kinds[op]] = pos
        pos += 9 + length
    return out


def _cuts(size: int, layout: dict[str, int]) -> dict[str, int]:
    return {"in header": 20, "in first schema": layout["schema"] + 12,
            "in first channel": layout["channel"] + 12, "in first chunk": layout["chunk"] + 300,
            "in first message index": layout["index"] + 5, "10%": size // 10,
            "50%": size // 2, "90%": size * 9 // 10, "in data end": layout["data_end"] + 4,
            "in summary": (layout["data_end"] + size) // 2, "in footer": size - 30,
            "closing magic": size - 4}


@pytest.fixture(scope="module")
def reference_states():
    from agility_metrics.bag import open_bag, read_run

    b = open_bag(REFERENCE)
    return read_run(b)[0], len(b.messages)


def test_cut_anywhere_reads_to_the_cut(tmp_path, reference_states):
    """Every cut position: no exception but a one-line refusal without --recover; with it,
    the states read are the recorded ones up to the cut, the reader names the cut byte, and
    reduce's reader (the same salvage reader) sees the same states."""
    from agility_metrics.bag import NotABagError, TruncatedBagError, open_bag, read_bag, read_run

    full, n_all = reference_states
    full_bag = open_bag(REFERENCE)
    mcap = next(REFERENCE.glob("*.mcap"))
    data = mcap.read_bytes()
    cuts = _cuts(len(data), _layout(mcap))
    tried = passed = 0
    for where, at in cuts.items():
        tried += 1
        bag = tmp_path / where.replace(" ", "_").replace("%", "pct")
        shutil.copytree(REFERENCE, bag)
        (bag / mcap.name).write_bytes(data[:at])
        if at >= _layout(mcap)["data_end"] + 13:  # only the index is cut: all data is there
            b = open_bag(bag)
            assert [m.raw for m in b.messages] == [m.raw for m in full_bag.messages], where
            assert any("summary" in i for i in read_bag(bag).issues), where
            passed += 1
            continue
        with pytest.raises((TruncatedBagError, NotABagError)) as exc:
            open_bag(bag)
        assert "\n" not in str(exc.value)
        try:
            b = open_bag(bag, recover=True)
        except NotABagError as e:  # nothing before the cut: only the header survives
            assert at < _layout(mcap)["chunk"], (where, e)
            passed += 1
            continue
        assert b.recovered and f"of {at}" in b.cut, (where, b.cut)
        runs = read_run(b)
        got = runs[0].history if runs else {"time_s": np.zeros(0)}
        k = len(got["time_s"])
        for f, v in got.items():
            assert np.array_equal(v, full.history[f][:k]), (where, f)
        if at >= _layout(mcap)["data_end"]:  # the whole data section is there
            assert len(b.messages) == n_all and runs[0].end_step == full.end_step, where
        states = read_bag(bag, {"/agility/state"}).topics.get("/agility/state")
        assert (states.count if states else 0) == len(b.of("/agility/state")), where
        passed += 1
    assert (tried, passed) == (len(cuts), len(cuts))


# ---- bit flips ----------------------------------------------------------------------------
def _flip_state_altitude(src: Path, dst: Path) -> int:
    """Copy ``src`` to ``dst`` with one bit flipped in the altitude of a state in the middle
    of the file (found by its bytes); the flipped byte's offset."""
    from agility_metrics.bag import open_bag

    shutil.copytree(src, dst)
    b = open_bag(src)
    states = b.of("/agility/state")
    raw = states[len(states) // 2].raw
    mcap = next(dst.glob("*.mcap"))
    data = bytearray(mcap.read_bytes())
    at = data.find(raw)
    assert at > 0
    alt = at + 4 + 4 + 8 + len("ned") + 1  # header stamp, frame_id length + text (padded)
    data[alt + 6] ^= 0x01  # a mantissa bit of a float64 near the start of the state
    mcap.write_bytes(bytes(data))
    return alt + 6


def test_bit_flip_is_found_and_named(tmp_path):
    from agility_metrics.bag import DamagedBagError, open_bag, read_bag
    from mcap.reader import make_reader
    from mcap.stream_reader import CRCValidationError

    bag = tmp_path / "flipped"
    at = _flip_state_altitude(REFERENCE, bag)
    with pytest.raises(DamagedBagError) as exc:
        open_bag(bag)
    msg = str(exc.value)
    assert "bytes" in msg and "--recover" in msg and "\n" not in msg
    lo, hi = (int(x) for x in msg.split("bytes ")[1].split(" ")[0].split(".."))
    assert lo <= at < hi  # the damaged range holds the flipped byte
    full = open_bag(REFERENCE)
    b = open_bag(bag, recover=True)
    assert 0 < len(b.messages) < len(full.messages)  # everything but the damaged chunk
    assert any("CRC mismatch" in i for i in read_bag(bag).issues)  # reduce sees it too
    with next(bag.glob("*.mcap")).open("rb") as f, pytest.raises(CRCValidationError):
        for _ in make_reader(f, validate_crcs=True).iter_messages():
            pass  # and so does an independent reader


def test_damaged_header_record_is_skipped(tmp_path):
    """The first record's length byte corrupted: the scanner finds the next record that
    checks out and reads every message."""
    from agility_metrics.bag import open_bag, read_bag

    bag = tmp_path / "header"
    shutil.copytree(REFERENCE, bag)
    mcap = next(bag.glob("*.mcap"))
    data = bytearray(mcap.read_bytes())
    data[16] = 0x7F
    mcap.write_bytes(bytes(data))
    full = open_bag(REFERENCE)
    b = open_bag(bag, recover=True)
    assert [m.raw for m in b.messages] == [m.raw for m in full.messages]
    assert any("damaged at bytes 8.." in i for i in read_bag(bag).issues)


def test_summary_damage_is_reported(tmp_path):
    from agility_metrics.bag import open_bag, read_bag

    bag = tmp_path / "summary"
    shutil.copytree(REFERENCE, bag)
    mcap = next(bag.glob("*.mcap"))
    data = bytearray(mcap.read_bytes())
    data[len(data) - 100] ^= 0x10
    mcap.write_bytes(bytes(data))
    assert any("summary CRC mismatch" in i for i in read_bag(bag).issues)
    assert len(open_bag(bag).messages) == len(open_bag(REFERENCE).messages)


def test_written_bags_carry_crcs_and_jazzy_metadata():
    """The reference bag (recorded by the graph): CRCs non-zero, Jazzy's metadata fields."""
    import yaml
    from mcap.reader import make_reader

    with next(REFERENCE.glob("*.mcap")).open("rb") as f:
        reader = make_reader(f, validate_crcs=True)
        summary = reader.get_summary()
        assert sum(1 for _ in reader.iter_messages()) == summary.statistics.message_count
    assert all(c.metadata["topic_type_hash"].startswith("RIHS01_")
               for c in summary.channels.values())
    qos = {c.topic: yaml.safe_load(c.metadata["offered_qos_profiles"])
           for c in summary.channels.values()}
    assert qos["/agility/run_info"][0]["durability"] == "transient_local"
    assert qos["/agility/state"][0]["reliability"] == "reliable"
    assert "/rosout" in qos
    assert all(ci.message_index_length > 0 for ci in summary.chunk_indexes)
    meta = yaml.safe_load((REFERENCE / "metadata.yaml").read_text())
    info = meta["rosbag2_bagfile_information"]
    assert info["ros_distro"] == "jazzy"
    assert all(t["topic_metadata"]["offered_qos_profiles"]
               for t in info["topics_with_message_count"])
    assert summary.metadata_indexes and reader.get_summary() is not None


def test_log_time_is_sim_time():
    """Log times of the reference bag are the states' sim times: 10 ms apart, from 0."""
    from agility_metrics.bag import open_bag

    b = open_bag(REFERENCE)
    t = np.array([m.log_time_ns for m in b.of("/agility/state")])
    assert t[0] == 0 and np.all(np.diff(t) == 10_000_000)
    stamps = [s.header.stamp.sec * 10**9 + s.header.stamp.nanosec
              for s in b.decoded("/agility/state")]
    assert t.tolist() == stamps
