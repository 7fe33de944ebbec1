"""Fuzzing the readers with hypothesis (bounded examples): mutated bags, CSVs, CDR messages
and channel maps never raise anything but the one-line errors of the reduction."""

from __future__ import annotations

import functools
import tempfile
from pathlib import Path

import numpy as np
import pytest
from agility_metrics.bag.columns import decode_columns
from agility_metrics.bag.storage import read_bag
from agility_metrics.reduction import reduce_input
from agility_metrics.reduction.channel_map import parse_channel_map
from agility_metrics.reduction.errors import ChannelMapError
from agility_metrics.reduction.reduce import ReduceOptions
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from support import synth

pytestmark = pytest.mark.slow

SETTINGS = settings(max_examples=40, deadline=None, derandomize=True,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
OPTIONS = ReduceOptions(keep_history=False)


@functools.lru_cache(maxsize=1)
def _bag_bytes() -> bytes:
    h, ev, params = synth.flight("loaded_roll")
    short = {k: v[::4] for k, v in h.items()}  # 25 Hz, ~90 states
    with tempfile.TemporaryDirectory() as d:
        bag = synth.write_project_bag(Path(d) / "b", [("loaded_roll", short, ev, params)],
                                      chunk_bytes=4096)
        return next(bag.glob("*.mcap")).read_bytes()


@functools.lru_cache(maxsize=1)
def _csv_bytes() -> bytes:
    h, _, _ = synth.flight("loaded_roll")
    short = {k: v[::5] for k, v in h.items()}
    with tempfile.TemporaryDirectory() as d:
        return synth.write_foreign_csv(Path(d) / "c.csv", short, delimiter=",").read_bytes()


def _mutate(data: bytes, cut: float, flips: list[tuple[float, int]],
            spans: list[tuple[float, bytes]]) -> bytes:
    b = bytearray(data[: max(1, int(len(data) * cut))])
    for pos, val in flips:
        if b:
            b[int(pos * (len(b) - 1))] = val
    for pos, ins in spans:
        i = int(pos * len(b))
        b[i:i] = ins
    return bytes(b)


MUTATIONS = dict(
    cut=st.floats(0.0, 1.0),
    flips=st.lists(st.tuples(st.floats(0.0, 1.0), st.integers(0, 255)), max_size=12),
    spans=st.lists(st.tuples(st.floats(0.0, 1.0), st.binary(max_size=24)), max_size=3),
)


def _reduce_never_raises(path: Path) -> None:
    res = reduce_input(path, OPTIONS)  # errors become res.error (one line)
    if res.error is not None:
        assert "\n" not in res.error
    else:
        for tp in res.test_points:
            for m in tp.metrics.values():
                assert isinstance(m.valid, (bool, np.bool_))


@SETTINGS
@given(**MUTATIONS)
def test_mutated_mcap_bags(tmp_path_factory, cut, flips, spans):
    d = tmp_path_factory.mktemp("m")
    f = d / "bag.mcap"
    f.write_bytes(_mutate(_bag_bytes(), cut, flips, spans))
    bag = read_bag(f)  # never raises on content
    assert isinstance(bag.issues, list)
    _reduce_never_raises(f)


@SETTINGS
@given(**MUTATIONS, drop=st.lists(st.integers(0, 200), max_size=10))
def test_mutated_csvs(tmp_path_factory, cut, flips, spans, drop):
    d = tmp_path_factory.mktemp("c")
    lines = _mutate(_csv_bytes(), cut, flips, spans).split(b"\n")
    for k in sorted(set(drop), reverse=True):
        if k < len(lines):
            del lines[k]
    f = d / "data.csv"
    f.write_bytes(b"\n".join(lines))
    from agility_metrics.reduction import load_channel_map
    from agility_metrics.reduction.reduce import ReduceOptions as RO

    cmap = load_channel_map(Path(__file__).resolve().parents[2] / "ros2_ws/src/agility_metrics"
                            "/agility_metrics/reduction/examples/foreign_csv_map.yaml")
    res = reduce_input(f, RO(channel_map=cmap, keep_history=False))
    assert res.error is None or "\n" not in res.error


@SETTINGS
@given(st.lists(st.binary(min_size=0, max_size=400), min_size=1, max_size=20))
def test_random_cdr_messages(raws):
    store = synth.project_typestore()
    cols = decode_columns(store.fielddefs, "agility_msgs/msg/AircraftState", raws,
                          ["time_s", "header.stamp", "mach", "flags"], ["header.frame_id"])
    assert cols.numbers["time_s"].shape == (len(raws),)
    assert 0 <= cols.failed <= len(raws)


_scalar = st.one_of(st.none(), st.booleans(), st.integers(-5, 5), st.floats(allow_nan=True),
                    st.text(max_size=8))
_doc = st.recursive(_scalar, lambda inner: st.one_of(
    st.lists(inner, max_size=3),
    st.dictionaries(st.sampled_from(["channels", "time", "units", "column", "field", "topic",
                                     "altitude_m", "range", "scale", "constants", "value",
                                     "aircraft", "name", "heading_rad", "events"]),
                    inner, max_size=4)), max_leaves=12)


@SETTINGS
@given(_doc)
def test_random_channel_maps(doc):
    try:
        parse_channel_map(doc, "fuzz.yaml")
    except ChannelMapError as exc:
        assert "\n" not in str(exc) and str(exc).startswith("fuzz.yaml")
