"""Property-based hunt for relatives of the reviewed bad inputs (hypothesis, bounded).

For every kind of user input (aircraft file, channel map, CSV, bag, command line), a
generated hostile or damaged input is either accepted with physically possible results
or rejected in one line; never a traceback, a hang, or an impossible result passed as
valid (tests/support/bad_inputs.py says how each is judged). ``tools/fuzz.py`` runs the
same generators over hundreds of inputs per kind and counts the outcomes.
"""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from support import bad_inputs as bi


def _settings(n: int):
    return settings(max_examples=n, deadline=None, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                           HealthCheck.filter_too_much,
                                           HealthCheck.function_scoped_fixture])


def _assert_ok(outcome: bi.Outcome, what) -> None:
    assert outcome.ok, f"{outcome.kind} for {what!r:.300}:\n{outcome.detail}"


@_settings(40)
@given(bi.aircraft_texts())
def test_aircraft_files(text):
    _assert_ok(bi.check_aircraft(text), text)


@pytest.fixture(scope="module")
def csv_path(tmp_path_factory):
    p = tmp_path_factory.mktemp("maps") / "base.csv"
    p.write_bytes(bi.base_csv_bytes())
    return p


@_settings(25)
@given(text=bi.channel_map_texts())
def test_channel_maps(text, csv_path):
    _assert_ok(bi.check_channel_map(text, csv_path), text)


@_settings(20)
@given(bi.csv_bytes())
def test_csv_time_histories(data):
    _assert_ok(bi.check_csv(data), data[:200])


@pytest.mark.slow
@_settings(8)
@given(bi.bag_dirs())
def test_bags(bag):
    _assert_ok(bi.check_bag(bag), len(bag[0]))


@pytest.fixture(scope="module")
def paths(tmp_path_factory):
    return bi.cli_paths(tmp_path_factory.mktemp("cli"))


@_settings(60)
@given(data=__import__("hypothesis").strategies.data())
def test_command_lines(data, paths):
    argv = data.draw(bi.command_lines(paths))
    _assert_ok(bi.check_command_line(argv), argv)
