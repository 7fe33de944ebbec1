"""The command-line contract, through ``./agility`` itself.

* Bad input: exit code 2, exactly one line on stderr that names the file / field /
  parameter and the allowed range, no traceback, nothing on stdout.
* ``--help`` of the program and of every subcommand exits 0.
* ``fly --json`` keys and trajectory outputs; ``fly --csv`` columns, one row per step.

Each kind of bad input (a bad aircraft file, a bad maneuver or parameter, a condition
outside the envelope) has a subprocess test; further variants of a kind
run in-process through ``agility_graph.cli.main.main`` (the same code, without the
start-up cost of a process). The subprocesses of a group run concurrently.
"""

from __future__ import annotations

import copy
import csv
import io
import json
import math
import pathlib
import subprocess
from concurrent.futures import ThreadPoolExecutor
from contextlib import redirect_stderr, redirect_stdout

import numpy as np
import pytest
import yaml
from agility_sim.aircraft import BUNDLED_DIR
from agility_sim.maneuvers import MANEUVERS

pytestmark = pytest.mark.slow

AGILITY = pathlib.Path(__file__).resolve().parents[2] / "agility"
F99A = yaml.safe_load((BUNDLED_DIR / "f99a.yaml").read_text())


def _run(args, timeout=120):
    proc = subprocess.run([str(AGILITY), *args], capture_output=True, text=True,
                          timeout=timeout, stdin=subprocess.DEVNULL)
    return proc.returncode, proc.stdout, proc.stderr


def _run_all(cases: dict[str, list[str]]) -> dict[str, tuple[int, str, str]]:
    with ThreadPoolExecutor(max_workers=4) as pool:
        futures = {name: pool.submit(_run, args) for name, args in cases.items()}
        return {name: f.result() for name, f in futures.items()}


def _main(args):
    """The command line in this process: (exit code, stdout, stderr)."""
    from agility_graph.cli.main import main

    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        try:
            rc = main(list(args))
        except SystemExit as exc:
            rc = exc.code
    return rc, out.getvalue(), err.getvalue()


# ---- malformed aircraft files --------------------------------------------------------
def _without(data, path):
    *parents, last = path.split(".")
    node = data
    for key in parents:
        node = node[key]
    del node[last]


def _set(data, path, value):
    *parents, last = path.split(".")
    node = data
    for key in parents:
        node = node[key] if not isinstance(node, list) else node[int(key)]
    if isinstance(node, list):
        node[int(last)] = value
    else:
        node[last] = value


def _swap_first_two_machs(data):
    m = data["aerodynamics"]["mach"]
    m[1], m[2] = m[2], m[1]


# name: (edit, field named in the message, words of the allowed range / expectation)
AIRCRAFT_CASES = {
    "missing_field": (lambda d: _without(d, "configuration.wing_area"),
                      "configuration.wing_area", ["missing", "[0.001, 100000.0]"]),
    "missing_table": (lambda d: _without(d, "aerodynamics.cd0"), "aerodynamics.cd0",
                      ["missing", "[0.0, 5.0]"]),
    "wrong_type": (lambda d: _set(d, "configuration.wing_area.value", "big"),
                   "configuration.wing_area.value", ["number", "[0.001, 100000.0]", "big"]),
    "wrong_type_table": (lambda d: _set(d, "aerodynamics.cl_max.values", "lots"),
                         "aerodynamics.cl_max.values", ["list of numbers"]),
    "non_monotonic_axis": (_swap_first_two_machs, "aerodynamics.mach",
                           ["strictly increasing", "[0.0, 10.0]"]),
    "negative_area": (lambda d: _set(d, "configuration.wing_area.value", -300.0),
                      "configuration.wing_area.value", ["-300.0", "[0.001, 100000.0]"]),
    "nan_scalar": (lambda d: _set(d, "configuration.weight.value", math.nan),
                   "configuration.weight.value", ["nan", "[0.001, 100000000.0]"]),
    "nan_table": (lambda d: _set(d, "aerodynamics.cd0.values.3", math.nan),
                  "aerodynamics.cd0.values", ["NaN", "[0.0, 5.0]"]),
    "unknown_units": (lambda d: _set(d, "configuration.wing_area.units", "acre"),
                      "configuration.wing_area.units", ["acre", "ft2", "m2"]),
    "units_of_another_kind": (lambda d: _set(d, "propulsion.thrust_max.units", "deg"),
                              "propulsion.thrust_max.units", ["deg", "force", "lbf", "N"]),
    "unknown_drag_basis": (lambda d: _set(d, "aerodynamics.induced_drag_basis", "thrust"),
                           "aerodynamics.induced_drag_basis", ["thrust", "lift", "normal_force"]),
    "table_shape": (lambda d: d["propulsion"]["thrust_max"]["values"].pop(),
                    "propulsion.thrust_max.values", ["shape", "(9, 10)"]),
}


#: the kinds of bad aircraft file, each checked through a subprocess
AIRCRAFT_SUBPROCESS = ("missing_field", "wrong_type", "non_monotonic_axis", "negative_area",
                       "nan_table")


@pytest.fixture(scope="module")
def aircraft_files(tmp_path_factory):
    root = tmp_path_factory.mktemp("aircraft")
    files = {}
    for name, (edit, _, _) in AIRCRAFT_CASES.items():
        data = copy.deepcopy(F99A)
        edit(data)
        path = root / f"{name}.yaml"
        path.write_text(yaml.safe_dump(data, sort_keys=False))
        files[name] = str(path)
    (root / "syntax.yaml").write_text("name: [F-99A\nconfiguration: {")
    files["syntax"] = str(root / "syntax.yaml")
    (root / "binary.yaml").write_bytes(b"\xff\xfe\x00garbage")
    files["binary"] = str(root / "binary.yaml")
    return files


@pytest.fixture(scope="module")
def aircraft_results(aircraft_files):
    cases = {name: ["point", "--aircraft", aircraft_files[name], "--json"]
             for name in AIRCRAFT_SUBPROCESS}
    cases["fly_missing_field"] = ["fly", "level_turn", "--headless", "--aircraft",
                                  aircraft_files["missing_field"]]
    return _run_all(cases)


def _assert_one_line_error(rc, out, err, *words):
    assert rc == 2, (rc, out, err)
    assert out == ""
    assert "Traceback" not in err
    lines = err.splitlines()
    assert len(lines) == 1, err
    assert err.endswith("\n")
    for w in words:
        assert w in lines[0], (w, lines[0])


@pytest.mark.parametrize("case", AIRCRAFT_SUBPROCESS)
def test_malformed_aircraft_file(aircraft_files, aircraft_results, case):
    _, field, words = AIRCRAFT_CASES[case]
    _assert_one_line_error(*aircraft_results[case], aircraft_files[case], f"'{field}'", *words)


@pytest.mark.parametrize("case", sorted(set(AIRCRAFT_CASES) - set(AIRCRAFT_SUBPROCESS)))
def test_malformed_aircraft_file_variants(aircraft_files, case):
    _, field, words = AIRCRAFT_CASES[case]
    result = _main(["point", "--aircraft", aircraft_files[case]])
    _assert_one_line_error(*result, aircraft_files[case], f"'{field}'", *words)


@pytest.mark.parametrize("case, words", [("syntax", ["YAML", "line"]),
                                         ("binary", ["UTF-8"])])
def test_aircraft_file_not_yaml(aircraft_files, case, words):
    _assert_one_line_error(*_main(["point", "--aircraft", aircraft_files[case]]),
                           aircraft_files[case], *words)


def test_malformed_aircraft_file_fly(aircraft_files, aircraft_results):
    _assert_one_line_error(*aircraft_results["fly_missing_field"],
                           aircraft_files["missing_field"], "'configuration.wing_area'", "missing")


def test_bundled_file_is_valid_and_roundtrips(tmp_path):
    """The unedited copy loads (so the cases above fail for their edit alone)."""
    path = tmp_path / "copy.yaml"
    path.write_text(yaml.safe_dump(F99A, sort_keys=False))
    rc, out, err = _main(["point", "--aircraft", str(path), "--json"])
    assert rc == 0, err
    assert json.loads(out)["aircraft"] == "F-99A"


# ---- bad names, parameters and conditions --------------------------------------------
FLY = ["fly", "level_turn", "--headless"]
BAD_INPUT = {
    "unknown_maneuver": (["fly", "no_such_maneuver", "--headless"],
                         ["maneuver", "'no_such_maneuver'", "combat_cycle", "vertical_loop"]),
    "unknown_parameter": ([*FLY, "--set", "foo=1"], ["parameter", "'foo'", "load_factor"]),
    "parameter_out_of_range": ([*FLY, "--set", "load_factor=50"],
                               ["load_factor", "50", "1..20"]),
    "parameter_not_a_number": ([*FLY, "--set", "duration_s=soon"],
                               ["duration_s", "soon", "a number"]),
    "parameter_nan": ([*FLY, "--set", "duration_s=nan"], ["duration_s", "nan", "0.1..600"]),
    "set_syntax": ([*FLY, "--set", "load_factor"], ["--set", "load_factor", "NAME=VALUE"]),
    "set_syntax_empty_name": ([*FLY, "--set", "=3"], ["parameter", "''"]),
    "fly_mach_high": ([*FLY, "--mach", "3.0"], ["--mach", "3.0", "0.05..2.5"]),
    "fly_mach_low": ([*FLY, "--mach", "0.01"], ["--mach", "0.01", "0.05..2.5"]),
    "fly_mach_nan": ([*FLY, "--mach", "nan"], ["--mach", "nan", "0.05..2.5"]),
    "fly_alt_high": ([*FLY, "--alt-ft", "70000"], ["--alt-ft", "70000", "0..60000 ft"]),
    "fly_alt_negative": ([*FLY, "--alt-ft", "-10"], ["--alt-ft", "-10", "0..60000 ft"]),
    "fly_dt": ([*FLY, "--dt", "1.0"], ["--dt", "1.0", "0.0001..0.1 s"]),
    "point_mach_high": (["point", "--mach", "2.5"], ["--mach", "2.5", "0.05..2.5"]),
    "point_mach_inf": (["point", "--mach", "inf"], ["--mach", "inf", "0.05..2.5"]),
    "point_alt_high": (["point", "--alt-ft", "60001"], ["--alt-ft", "60001", "0..60000 ft"]),
    "point_mach_not_a_number": (["point", "--mach", "fast"], ["--mach", "fast"]),
    "unknown_aircraft": (["point", "--aircraft", "f98z"], ["aircraft", "'f98z'", "f99a"]),
    "missing_aircraft_file": (["point", "--aircraft", "/nonexistent/plane.yaml"],
                              ["/nonexistent/plane.yaml", "cannot read"]),
    "unknown_subcommand": (["hover"], ["hover", "choose from"]),
}


#: the kinds of bad command line, each checked through a subprocess
BAD_SUBPROCESS = ("unknown_maneuver", "unknown_parameter", "parameter_out_of_range",
                  "set_syntax", "fly_mach_high", "fly_alt_high", "point_mach_high",
                  "point_alt_high")


@pytest.fixture(scope="module")
def bad_input_results():
    return _run_all({name: BAD_INPUT[name][0] for name in BAD_SUBPROCESS})


@pytest.mark.parametrize("case", BAD_SUBPROCESS)
def test_bad_input(bad_input_results, case):
    _assert_one_line_error(*bad_input_results[case], *BAD_INPUT[case][1])


@pytest.mark.parametrize("case", sorted(set(BAD_INPUT) - set(BAD_SUBPROCESS)))
def test_bad_input_variants(case):
    args, words = BAD_INPUT[case]
    _assert_one_line_error(*_main(args), *words)


# ---- help ------------------------------------------------------------------------------
def _subcommands():
    from agility_graph.cli.main import build_parser

    parser = build_parser()
    sub = next(a for a in parser._actions if a.__class__.__name__ == "_SubParsersAction")
    return sorted(sub.choices)


def test_help_of_program_and_every_subcommand():
    """The program's and fly's help through ./agility, every subcommand's in-process."""
    names = _subcommands()
    assert {"point", "fly"} <= set(names)
    results = _run_all({"": ["--help"], "fly": ["fly", "--help"]})
    results.update({n: _main([n, "--help"]) for n in names if n not in results})
    for name, (rc, out, err) in results.items():
        assert rc == 0, (name, err)
        assert "usage:" in out and "Traceback" not in err, name
    assert all(n in results[""][1] for n in names)
    fly_help = results["fly"][1]
    assert all(m in fly_help for m in MANEUVERS)  # the maneuvers and their parameters


# ---- fly --json and --csv --------------------------------------------------------------
SI_COLUMNS = ["time_s", "north_m", "east_m", "altitude_m", "true_airspeed_mps", "mach",
              "flight_path_angle_rad", "heading_rad", "bank_angle_rad", "angle_of_attack_rad",
              "load_factor", "lift_n", "drag_n", "thrust_n", "weight_n", "specific_energy_m",
              "specific_excess_power_mps", "throttle", "speedbrake"]


def _si_name(name: str) -> str:
    """A thesis-unit output name of the maneuver library as the JSON's SI key."""
    for old, new in (("_deg_s", "_rad_s"), ("_ft", "_m"), ("_deg", "_rad")):
        if name.endswith(old):
            return name[: -len(old)] + new
    return name


#: maneuvers whose --json is checked through a subprocess (the rest in-process)
FLY_SUBPROCESS = ("combat_cycle", "scissors", "max_accel")


@pytest.fixture(scope="module")
def fly_results(tmp_path_factory):
    root = tmp_path_factory.mktemp("fly")
    cases = {name: ["fly", name, "--headless", "--json"] for name in FLY_SUBPROCESS}
    cases["vertical_loop"] = ["fly", "vertical_loop", "--headless", "--json", "--csv",
                              str(root / "loop.csv")]
    return root, _run_all(cases)


@pytest.mark.parametrize("name", sorted(MANEUVERS))
def test_fly_json_contract(fly_results, name):
    _, results = fly_results
    rc, out, err = results.get(name) or _main(["fly", name, "--headless", "--json"])
    assert rc == 0, err
    d = json.loads(out)
    for key in ("maneuver", "aircraft", "initial", "params", "dt_s", "completed", "end_reason",
                "events", "trajectory"):
        assert key in d, key
    assert d["maneuver"] == name and d["completed"] is True and d["end_reason"]
    assert d["events"][0]["event"] == "START" and d["events"][-1]["event"] == "END"
    spec = MANEUVERS[name]
    assert d["initial"]["mach"] == spec.mach
    assert d["initial"]["altitude_m"] == pytest.approx(spec.altitude_ft * 0.3048, rel=1e-12)
    outputs = {**d["trajectory"], **d.get("metrics", {})}
    for out_name in spec.outputs:
        assert _si_name(out_name) in outputs, out_name
    for key in ("time_s", "mach", "altitude_m", "downrange_m", "radial_distance_m",
                "flight_path_angle_rad", "energy_ratio"):
        assert isinstance(d["trajectory"][key], float), key


def test_fly_csv_columns_one_row_per_step(fly_results):
    root, results = fly_results
    rc, out, err = results["vertical_loop"]
    assert rc == 0, err
    summary = json.loads(out)
    with open(root / "loop.csv", newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    assert set(SI_COLUMNS) <= set(header)
    table = {c: np.array([float(r[i]) for r in body]) for i, c in enumerate(header)}
    t = table["time_s"]
    dt = summary["dt_s"]
    assert t[0] == 0.0
    np.testing.assert_allclose(np.diff(t), dt, rtol=1e-9)  # one row per step, none missed
    end = next(e for e in summary["events"] if e["event"] == "END")
    assert len(body) == end["step"] + 1  # the initial state and one row per step
    assert t[-1] == pytest.approx(summary["trajectory"]["time_s"], rel=1e-12)
    assert table["mach"][-1] == pytest.approx(summary["trajectory"]["mach"], rel=1e-12)
    # SI, not feet: 10,000 ft is 3048 m; the weight is 20,000 lbf in newtons
    assert table["altitude_m"][0] == pytest.approx(3048.0, rel=1e-12)
    assert table["weight_n"][0] == pytest.approx(20000.0 * 4.4482216152605, rel=1e-12)
    assert np.all(np.isfinite(np.column_stack([table[c] for c in SI_COLUMNS])))


def test_fly_text_summary():
    rc, out, err = _main(["fly", "vertical_loop", "--headless"])
    assert rc == 0 and err == ""
    assert "vertical_loop" in out and "completed" in out and "ft" in out
