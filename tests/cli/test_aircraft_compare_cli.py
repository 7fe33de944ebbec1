"""``aircraft list``, ``aircraft import-jsbsim`` / ``validate-jsbsim`` errors and ``compare``,
in process through agility_graph.cli.main."""

from __future__ import annotations

import csv
import io
from contextlib import redirect_stderr, redirect_stdout

import pytest


def _main(args):
    from agility_graph.cli.main import main

    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        try:
            rc = main(list(args))
        except SystemExit as exc:
            rc = exc.code
    return rc, out.getvalue(), err.getvalue()


def test_aircraft_list_names_bundled_and_importable():
    rc, out, _ = _main(["aircraft", "list"])
    assert rc == 0
    lines = {ln.split()[0]: ln for ln in out.splitlines()}
    for name in ("f99a", "f16", "f15", "t38", "f4n", "a4"):
        assert "bundled" in lines[name]
    assert "T38" not in lines and "F4N" not in lines  # bundled as t38, f4n


@pytest.mark.parametrize("args, needle", [
    (["aircraft", "import-jsbsim", "f99", "--out", "/tmp/x.yaml"], "known: "),
    (["aircraft", "import-jsbsim", "/nonexistent/f16", "--out", "/tmp/x.yaml"],
     "not a JSBSim aircraft"),
    (["aircraft", "validate-jsbsim", "f99a"], "no 'jsbsim' provenance"),
    (["aircraft", "validate-jsbsim", "f16", "--mach", "7"], "--mach"),
    (["compare", "f99a", "nope", "--out", "/tmp/x"], "nope"),
])
def test_bad_input_is_one_line_exit_2(args, needle):
    rc, out, err = _main(args)
    assert rc == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and needle in err


def test_a_model_jsbsim_cannot_load_is_one_line_exit_2(tmp_path):
    """An aircraft directory whose XML JSBSim refuses: the import ends with one line naming
    the model and why, exit 2, and writes nothing."""
    bad = tmp_path / "broken"
    bad.mkdir()
    (bad / "broken.xml").write_text("<fdm_config name='broken'><nonsense/></fdm_config>\n")
    out_file = tmp_path / "x.yaml"
    rc, out, err = _main(["aircraft", "import-jsbsim", str(bad), "--out", str(out_file)])
    assert rc == 2 and out == "" and not out_file.exists()
    assert len(err.strip().splitlines()) == 1 and "'broken'" in err


def test_compare_overlays_and_tabulates(tmp_path):
    rc, out, _ = _main(["compare", "f99a", "f16", "t38", "--out", str(tmp_path),
                        "--no-trajectories"])
    assert rc == 0
    assert (tmp_path / "compare.png").stat().st_size > 10000
    rows = list(csv.reader(open(tmp_path / "compare_table.csv")))
    assert rows[0][1:] == ["F-99A", "F-16 (JSBSim f16)", "T-38 (JSBSim T38)"]
    table = {r[0]: r[1:] for r in rows[1:]}
    # the table is the point command's numbers
    from agility_metrics.point import point_performance
    from agility_sim.aircraft import load_aircraft

    pp = point_performance(load_aircraft("f16"), 3048.0, 0.6)
    assert float(table["load factor sustained [g]"][1]) == pytest.approx(
        float(pp.load_factor_sustained), rel=1e-5)
    series = list(csv.DictReader(open(tmp_path / "compare.csv")))
    assert {r["aircraft"] for r in series} == set(rows[0][1:])
