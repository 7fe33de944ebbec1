"""Bad input never crashes, hangs or lies: each case a black-box review found, reproduced.

Crashes and hangs must become one line on stderr with exit code 2 (no traceback); wrong
answers that looked valid must become errors, or be flagged and excluded. Cases that need
a real process (FIFOs, devices, a full stdout, the environment) run ``./agility``; the rest
run the same ``main`` in-process.
"""

from __future__ import annotations

import contextlib
import csv
import io
import json
import os
import re
import shutil
import subprocess
import sys

import numpy as np
import pytest
from agility_graph.cli.main import main
from agility_sim.aircraft import BUNDLED_DIR
from conftest import AGILITY

F99A = BUNDLED_DIR / "f99a.yaml"


def inproc(*args: str) -> tuple[int, str, str]:
    """(exit code, stdout, stderr) of ``agility ARGS`` run in this process."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = main(list(args))
        except SystemExit as exc:
            code = exc.code if isinstance(exc.code, int) else 1
    return code, out.getvalue(), err.getvalue()


def sub(*args: str, timeout: float = 120, stdout=subprocess.PIPE,
        env: dict | None = None) -> tuple[int, str, str]:
    """(exit code, stdout, stderr) of ``./agility ARGS`` in a process of its own."""
    p = subprocess.run([str(AGILITY), *args], stdout=stdout, stderr=subprocess.PIPE,
                       stdin=subprocess.DEVNULL, text=True, timeout=timeout, env=env)
    return p.returncode, p.stdout or "", p.stderr


def one_line_error(result, *needles: str) -> str:
    """Assert exit 2 with exactly one stderr line (naming every needle); returns it."""
    code, _, err = result
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert code == 2, err
    assert "Traceback" not in err
    assert len(lines) == 1, err
    for n in needles:
        assert n in lines[0], lines[0]
    return lines[0]


def _csv_rows(path):
    with open(path, newline="") as f:
        return list(csv.reader(f))


def _write_rows(path, rows):
    with open(path, "w", newline="") as f:
        csv.writer(f).writerows(rows)
    return path


@pytest.fixture(scope="module")
def flight_csv(tmp_path_factory):
    """A headless combat cycle's time history (the project's SI CSV)."""
    p = tmp_path_factory.mktemp("csv") / "cc.csv"
    code, _, err = inproc("fly", "combat_cycle", "--headless", "--csv", str(p), "--json")
    assert code == 0, err
    return p


def _mutated(src, dst, column, fn, rows=None):
    data = _csv_rows(src)
    i = data[0].index(column)
    for k, r in enumerate(data[1:]):
        if rows is None or k in rows:
            r[i] = repr(fn(float(r[i])))
    return _write_rows(dst, data)


def _reduce_json(*args):
    code, out, err = inproc("reduce", *args, "--json")
    return code, (json.loads(out) if code == 0 else None), err


# ---- W5: duplicated YAML keys -----------------------------------------------------------
def test_duplicate_key_in_an_aircraft_file_names_both_lines(tmp_path):
    lines = F99A.read_text().splitlines(keepends=True)
    k = next(i for i, ln in enumerate(lines) if ln.startswith("  weight:"))
    dup = tmp_path / "dup.yaml"
    dup.write_text("".join(lines[:k + 1] + [lines[k].replace("20000.0", "99999.0")]
                           + lines[k + 1:]))
    line = one_line_error(inproc("point", "--aircraft", str(dup), "--json"),
                          "duplicate key 'weight'", f"lines {k + 1} and {k + 2}")
    assert str(dup) in line


def test_duplicate_key_in_a_channel_map(tmp_path):
    m = tmp_path / "m.yaml"
    m.write_text("channels:\n  altitude_m: {column: ALT}\n  altitude_m: {column: H}\n")
    one_line_error(inproc("reduce", str(m), "--channels", str(m)),
                   "duplicate key 'altitude_m'", "lines 2 and 3")


# ---- W6, W7: physically impossible samples ------------------------------------------------
def test_impossible_altitude_everywhere_is_not_reduced(flight_csv, tmp_path):
    bad = _mutated(flight_csv, tmp_path / "huge.csv", "altitude_m", lambda v: 1e308)
    one_line_error(inproc("reduce", str(bad)), "physically impossible", "altitude_m")


def test_impossible_altitude_in_some_rows_is_excluded_and_flagged(flight_csv, tmp_path):
    bad = _mutated(flight_csv, tmp_path / "some.csv", "altitude_m", lambda v: 1e308,
                   rows=set(range(300, 340)))
    code, red, err = _reduce_json(str(bad))
    assert code == 0, err
    inp = red["inputs"][0]
    assert any("40 samples of altitude_m are physically impossible" in i
               for i in inp["issues"]), inp["issues"]
    for tp in inp["test_points"]:
        assert tp["altitude_m"] < 40000.0
        assert tp["metrics"] and all(m["value"] is None or abs(m["value"]) < 1e12
                                     for m in tp["metrics"].values())
    # the excluded samples leave a gap: the test point across it is flagged
    assert any(tp["flags"] for tp in inp["test_points"])


def test_negative_true_airspeed_is_excluded_not_reported_valid(flight_csv, tmp_path):
    bad = _mutated(flight_csv, tmp_path / "neg.csv", "true_airspeed_mps", lambda v: -v)
    code, red, err = _reduce_json(str(bad))
    _, clean, _ = _reduce_json(str(flight_csv))
    assert code == 0, err
    inp = red["inputs"][0]
    assert any("true_airspeed_mps are physically impossible" in i for i in inp["issues"])
    vvc = [tp["metrics"]["v_over_vc"] for tp in inp["test_points"] if "v_over_vc" in
           tp["metrics"]]
    assert vvc and all(m["value"] > 0 for m in vvc if m["valid"])
    # excluded, the speed is derived from Mach: the same answer as the clean record
    ref = [tp["metrics"]["v_over_vc"]["value"] for tp in clean["inputs"][0]["test_points"]
           if "v_over_vc" in tp["metrics"]]
    assert [m["value"] for m in vvc] == pytest.approx(ref, rel=1e-6)


# ---- W8, W9: channel-map units and scale ---------------------------------------------------
@pytest.mark.parametrize("spec, needles", [
    ("{column: ALT, units: kt}", ("'kt' measures m/s", "altitude_m is in m", "ft")),
    ("{column: ALT, units: ft, scale: 0}", ("scale", "must not be 0")),
], ids=["speed unit for an altitude", "zero scale"])
def test_channel_map_units_and_scale(tmp_path, flight_csv, spec, needles):
    m = tmp_path / "m.yaml"
    m.write_text(f"time: {{column: time_s, units: s}}\nchannels:\n  altitude_m: {spec}\n"
                 "  true_airspeed_mps: {column: true_airspeed_mps, units: m/s}\n")
    one_line_error(inproc("reduce", str(flight_csv), "--channels", str(m)), *needles)


def test_channel_map_constant_must_be_plausible(tmp_path, flight_csv):
    m = tmp_path / "m.yaml"
    m.write_text("time: time_s\nchannels:\n  altitude_m: altitude_m\n"
                 "constants:\n  weight_n: {value: -5, units: lbf}\n")
    one_line_error(inproc("reduce", str(flight_csv), "--channels", str(m)),
                   "constants.weight_n", "physically impossible")


# ---- W10: --set direction ----------------------------------------------------------------
@pytest.mark.parametrize("value", ["0", "0.5", "up", "nan"])
def test_direction_is_left_or_right_only(value):
    one_line_error(inproc("fly", "combat_cycle", "--headless", "--set", f"direction={value}"),
                   "direction", "-1 (left)", "1 (+1/right)")


def test_direction_left_mirrors_right():
    runs = {}
    for d in ("left", "right", "-1", "1"):
        code, out, err = inproc("fly", "level_turn", "--headless", "--set", "duration_s=2",
                                "--set", f"direction={d}", "--json")
        assert code == 0, err
        runs[d] = json.loads(out)["trajectory"]
    assert runs["left"] == runs["-1"] and runs["right"] == runs["1"]
    assert runs["left"]["heading_change_rad"] == pytest.approx(
        -runs["right"]["heading_change_rad"])
    assert runs["right"]["heading_change_rad"] > 0.0


def test_counts_are_whole_numbers():
    one_line_error(inproc("fly", "scissors", "--headless", "--set", "reversals=1.5"),
                   "reversals", "whole number")


# ---- W11: an output never overwrites an input ------------------------------------------
def test_csv_output_refuses_to_overwrite_the_aircraft_file(tmp_path):
    ac = tmp_path / "j.yaml"
    shutil.copy(F99A, ac)
    before = ac.read_bytes()
    one_line_error(inproc("fly", "combat_cycle", "--headless", "--aircraft", str(ac),
                          "--csv", str(ac)), "--csv", "input file", "refusing")
    os.link(ac, tmp_path / "hard.yaml")  # the same file under another name
    one_line_error(inproc("fly", "combat_cycle", "--headless", "--aircraft", str(ac),
                          "--csv", str(tmp_path / "hard.yaml")), "refusing")
    assert ac.read_bytes() == before


def test_reduce_report_refuses_an_input(flight_csv):
    before = flight_csv.read_bytes()
    one_line_error(inproc("reduce", str(flight_csv), "--report", str(flight_csv)), "refusing")
    assert flight_csv.read_bytes() == before


# ---- W12: correlate with a run missing ---------------------------------------------------
@pytest.mark.slow
def test_correlate_names_missing_runs_and_tables_say_so(tmp_path):
    from agility_metrics.study.driver import run_matrix
    from agility_metrics.study.matrix import reduced_matrix

    specs = [s for s in reduced_matrix(trajectories=(3,), metrics=False)
             if s.family == "design"]
    bags = tmp_path / "bags"
    run_matrix(specs, bags, jobs=1, write_bags=False)
    shutil.rmtree(bags / "t3-baseline")
    code, out, err = inproc("correlate", str(bags), "--out", str(tmp_path / "r"),
                            "--no-charts")
    assert code == 0, err
    assert re.search(r"warning: 1 runs of the study are missing.*t3-baseline", err), err
    assert "1 missing" in out
    summary = json.loads((tmp_path / "r" / "summary.json").read_text())
    assert summary["missing_runs"] == ["t3-baseline"]
    assert "t3-baseline" in (tmp_path / "r" / "report.md").read_text()
    notes = [p.read_text() for p in (tmp_path / "r" / "tables").glob("table_*.md")]
    assert any("Not computed (—)" in t and "t3-baseline" in t for t in notes)


# ---- F6: study --jobs ------------------------------------------------------------------
def test_jobs_are_bounded_by_the_work_and_the_machine():
    from agility_metrics.study.driver import JOBS_PER_CPU, bound_jobs

    cpus = os.cpu_count() or 1
    assert bound_jobs(100000, 1) == 1
    assert bound_jobs(100000, 10**6) == JOBS_PER_CPU * cpus
    assert bound_jobs(100000, 10**6, headless=False) <= 100
    assert bound_jobs(None, 3) == min(3, cpus)


@pytest.mark.slow
def test_study_jobs_100000_flies_one_worker(tmp_path):
    code, _, err = sub("study", "--out", str(tmp_path / "s"), "--headless", "--runs",
                       "m3-baseline", "--jobs", "100000", "--no-report", timeout=300)
    assert code == 0, err
    assert "--jobs 100000 reduced to 1" in err and "(headless, 1 jobs)" in err


# ---- F7: pathological aircraft files -----------------------------------------------------
@pytest.fixture(scope="module")
def deep_yaml(tmp_path_factory):
    p = tmp_path_factory.mktemp("deep") / "deep.yaml"
    p.write_text("name: " + "[" * 20000 + "]" * 20000 + "\n")
    return p


@pytest.mark.parametrize("cmd", [
    ("point",), ("fly", "combat_cycle", "--headless"), ("envelope", "--out", "{tmp}/e"),
    ("demo", "--headless"), ("study", "--out", "{tmp}/s", "--headless"),
    ("reduce", "{csv}"),
], ids=lambda c: c[0])
def test_deeply_nested_yaml_is_one_line(deep_yaml, flight_csv, tmp_path, cmd):
    args = [a.format(tmp=tmp_path, csv=flight_csv) for a in cmd]
    one_line_error(inproc(*args, "--aircraft", str(deep_yaml)), "nested deeper than")


def test_alias_cycles_and_floods_are_one_line(tmp_path):
    cyc = tmp_path / "cyc.yaml"
    cyc.write_text("name: &a [*a]\n")
    one_line_error(inproc("point", "--aircraft", str(cyc)), "inside its own anchor")
    bomb = tmp_path / "bomb.yaml"
    bomb.write_text("a: &a [x,x,x,x,x,x,x,x,x]\n" + "".join(
        f"{c}: &{c} [{', '.join([f'*{p}'] * 9)}]\n" for p, c in zip("abcdefgh", "bcdefghi",
                                                                   strict=True)))
    one_line_error(inproc("point", "--aircraft", str(bomb)), "expands to more than")


@pytest.mark.slow
@pytest.mark.parametrize("device", ["/dev/zero", "/dev/urandom"])
def test_a_device_as_aircraft_file_is_refused_unread(tmp_path, device):
    link = tmp_path / "z.yaml"
    link.symlink_to(device)
    one_line_error(sub("point", "--aircraft", str(link), timeout=60), "character device")


@pytest.mark.slow
def test_fifo_inputs_never_block(tmp_path, flight_csv):
    fifo_yaml, fifo_csv = tmp_path / "x.yaml", tmp_path / "x.csv"
    os.mkfifo(fifo_yaml)
    os.mkfifo(fifo_csv)
    one_line_error(sub("point", "--aircraft", str(fifo_yaml), timeout=60), "FIFO")
    one_line_error(sub("reduce", str(fifo_csv), timeout=60), "FIFO")
    m = tmp_path / "m.yaml"
    os.mkfifo(m)
    one_line_error(sub("reduce", str(flight_csv), "--channels", str(m), timeout=60), "FIFO")
    bag = tmp_path / "bag"
    bag.mkdir()
    os.mkfifo(bag / "b.mcap")
    one_line_error(sub("replay", str(bag), timeout=60), "FIFO")
    one_line_error(sub("reduce", str(bag), timeout=60), "FIFO")


def test_a_huge_aircraft_file_is_refused_by_size(tmp_path):
    """The review's 40 MB aircraft file (valid YAML) stalled graph mode; files past the
    aircraft-file limit are refused before they are read, in every mode."""
    from agility_sim.input_files import MAX_YAML_BYTES

    big = tmp_path / "big.yaml"
    with open(big, "w") as f:
        f.write(F99A.read_text())
        f.write("# " + "x" * 1000 + "\n")
        f.seek(40 * 1024 * 1024)
        f.write("\n")
    assert big.stat().st_size > MAX_YAML_BYTES
    for cmd in (("point",), ("fly", "combat_cycle")):
        one_line_error(inproc(*cmd, "--aircraft", str(big)), "larger than the 1 MiB limit")


# ---- F8: outputs -------------------------------------------------------------------------
def test_bag_under_a_file_or_unwritable_place(tmp_path):
    f = tmp_path / "f"
    f.write_text("x")
    one_line_error(inproc("fly", "combat_cycle", "--bag", str(f / "sub")), "not a directory")
    one_line_error(inproc("fly", "combat_cycle", "--bag", "/proc/x"), "cannot create")
    one_line_error(inproc("demo", "--bag", str(f / "sub")), "not a directory")


@pytest.mark.slow
@pytest.mark.parametrize("cmd", [("point", "--json"), ("point",),
                                 ("fly", "combat_cycle", "--headless", "--json")],
                         ids=["point --json", "point", "fly --json"])
def test_full_stdout_device_is_one_line(cmd):
    with open("/dev/full", "w") as full:
        one_line_error(sub(*cmd, stdout=full), "No space left on device")


# ---- F13, F14: foreign bag, odd run records, ROS environment ---------------------------
def _string_bag(path, topics):
    from rosbags.rosbag2 import StoragePlugin, Writer
    from rosbags.typesys import Stores, get_typestore

    store = get_typestore(Stores.ROS2_JAZZY)
    msg = store.types["std_msgs/msg/String"]
    with Writer(path, version=9, storage_plugin=StoragePlugin.MCAP) as w:
        for k, topic in enumerate(topics):
            c = w.add_connection(topic, "std_msgs/msg/String", typestore=store)
            for i in range(3):
                w.write(c, (k * 10 + i + 1) * 1000,
                        store.serialize_cdr(msg(data="{}"), "std_msgs/msg/String"))
    return path


def test_foreign_bag_reusing_agility_topics_is_rejected_by_reduce(tmp_path):
    bag = _string_bag(tmp_path / "f", ["/agility/state", "/agility/run_info"])
    one_line_error(inproc("reduce", str(bag)))


@pytest.mark.slow
def test_run_record_holding_a_list_is_skipped(tmp_path):
    from agility_metrics.study.driver import run_matrix
    from agility_metrics.study.matrix import reduced_matrix

    specs = [s for s in reduced_matrix(trajectories=(3,), metrics=False)
             if s.family == "design"][:2]
    bags = tmp_path / "bags"
    run_matrix(specs, bags, jobs=1, write_bags=False)
    bad = bags / specs[0].run_id / "study_run.json"
    for text in ("[1, 2, 3]", '{"spec": [1]}', '"text"', "{}"):
        bad.write_text(text)
        code, out, err = inproc("correlate", str(bags), "--out", str(tmp_path / "r"),
                                "--no-charts")
        assert code == 0 and "Traceback" not in err, err
        assert re.search(rf"{specs[0].run_id}.*unreadable run record.*skipped", err), err
        # a resumed study flies that run again rather than trusting the record
        from agility_metrics.study.records import is_finished

        assert not is_finished(bags, specs[0])


# ---- F15: argparse values --------------------------------------------------------------
def test_envelope_names_the_bad_grid_value(tmp_path):
    out = str(tmp_path / "e")
    one_line_error(inproc("envelope", "--out", out, "--alt-ft", "nan", "10000", "--mach",
                          "0.4", "0.5"), "--alt-ft=nan")
    one_line_error(inproc("envelope", "--out", out, "--mach", "0", "0.4"), "--mach=0.0")
    one_line_error(inproc("envelope", "--out", out, "--alt-ft", "0", "70000", "-5",
                          "--mach", "0.4", "0.5"), "--alt-ft=70000.0")


@pytest.mark.parametrize("args, needle", [
    (("fly", "combat_cycle", "--headless", "--alt-ft", "-1e6"), "--alt-ft=-1000000.0"),
    (("fly", "combat_cycle", "--headless", "--mach", "-.5"), "--mach=-0.5"),
    (("point", "--alt-ft", "-inf"), "--alt-ft=-inf"),
    (("point", "--mach", "-1E-3"), "--mach=-0.001"),
    (("envelope", "--out", "x", "--alt-ft", "-1e3", "0"), "--alt-ft=-1000.0"),
])
def test_negative_numbers_are_values_then_range_checked(args, needle):
    one_line_error(inproc(*args), needle, "out of range")


def test_negative_number_pattern():
    from agility_graph.cli.common import NEGATIVE_NUMBER

    for s in ("-1", "-1.", "-.5", "-1e6", "-2.5E-3", "-inf", "-NaN", "-infinity"):
        assert NEGATIVE_NUMBER.match(s), s
    for s in ("-x", "--mach", "-1e", "-e5", "-", "-1.2.3"):
        assert not NEGATIVE_NUMBER.match(s), s


def test_plain_good_runs_still_work(flight_csv):
    code, out, err = inproc("point", "--json")
    assert code == 0 and json.loads(out)["wing_loading_pa"] == pytest.approx(3192.0, rel=1e-3)
    code, red, err = _reduce_json(str(flight_csv))
    assert code == 0 and not red["inputs"][0]["issues"], red["inputs"][0]["issues"]
    assert np.isfinite([tp["mach"] for tp in red["inputs"][0]["test_points"]]).all()
    assert sys.executable
@pytest.mark.slow
@pytest.mark.graph
@pytest.mark.parametrize("value", ["abc", "300", "-1"])
def test_bad_ros_domain_id_is_one_line(value, tmp_path):
    env = {**os.environ, "ROS_DOMAIN_ID": value}
    code, out, err = sub("fly", "combat_cycle", "--bag", str(tmp_path / "b"), env=env,
                         timeout=120)
    one_line_error((code, out, err), "ROS_DOMAIN_ID", "0..232")
    assert not (tmp_path / "b").exists() and not out



def test_foreign_bag_reusing_agility_topics_is_rejected_by_replay(tmp_path):
    bag = _string_bag(tmp_path / "f", ["/agility/state", "/agility/run_info"])
    code, out, err = inproc("replay", str(bag))
    one_line_error((code, out, err))
    assert "/agility/state" in err or "/agility/run_info" in err, err  # names a reused topic
