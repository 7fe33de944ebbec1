"""Robustness: truncated bags (writer killed), gaps, duplicated and out-of-order messages,
unknown types, files that are not bags, low sample rates. Read what can be read and flag
the rest; when nothing can be read: one line on stderr, exit code 2, no traceback."""

from __future__ import annotations

import pickle
import random
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from agility_metrics.bag import topics
from agility_metrics.reduction import reduce_inputs
from agility_metrics.reduction.errors import UnreadableError
from support import synth

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parents[2]
AGILITY = ROOT / "agility"
CARD = ("combat_cycle", "loaded_roll", "pitch_capture")


@pytest.fixture(scope="module")
def runs():
    return [(n, *synth.flight(n)) for n in CARD]


@pytest.fixture(scope="module")
def clean(runs, tmp_path_factory):
    bag = synth.write_project_bag(tmp_path_factory.mktemp("clean") / "bag", runs)
    return reduce_inputs([bag]).inputs[0]


def _values(tp) -> dict[str, float]:
    return {k: m.value for k, m in tp.metrics.items()}


def _cli(*args: str, timeout: float = 120.0) -> subprocess.CompletedProcess:
    """The real command line, in its own process."""
    return subprocess.run([str(AGILITY), "reduce", *args], capture_output=True, text=True,
                          timeout=timeout)


@pytest.fixture
def cli(capsys):
    """The command line in this process (the same main() and error handling, faster)."""
    from agility_graph.cli.main import main

    def run(*args: str) -> subprocess.CompletedProcess:
        try:
            code = main(["reduce", *args])
        except SystemExit as exc:
            code = exc.code
        out = capsys.readouterr()
        return subprocess.CompletedProcess(args, code, out.out, out.err)

    return run


def _one_line_error(r: subprocess.CompletedProcess) -> None:
    assert r.returncode == 2, (r.returncode, r.stdout, r.stderr)
    assert "Traceback" not in r.stderr + r.stdout
    lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and lines[0].startswith("agility"), r.stderr


# ---- truncated bags ---------------------------------------------------------------------
def test_writer_killed_mid_run(runs, tmp_path):
    """A recorder SIGKILLed mid-run: no metadata.yaml, no footer; complete chunks are read."""
    data = tmp_path / "runs.pkl"
    data.write_bytes(pickle.dumps(runs))
    n_msgs = len(synth.project_messages(runs))
    kill_at = int(0.8 * n_msgs)
    code = (f"import pickle, sys\nsys.path.insert(0, {str(ROOT / 'tests')!r})\n"
            "from support import synth\n"
            f"runs = pickle.loads(open({str(data)!r}, 'rb').read())\n"
            f"synth.write_project_bag({str(tmp_path / 'killed')!r}, runs, chunk_bytes=32768, "
            f"kill_after={kill_at})\n")
    r = subprocess.run([str(ROOT / "tools/env.sh"), sys.executable, "-c", code],
                       capture_output=True, timeout=120)
    assert r.returncode == -9, r.stderr.decode()[-500:]
    bag = tmp_path / "killed"
    assert not (bag / "metadata.yaml").exists()
    inp = reduce_inputs([bag]).inputs[0]
    assert inp.error is None
    assert any("metadata.yaml missing" in i for i in inp.issues)
    assert any("no footer" in i for i in inp.issues)
    kinds = [tp.point.maneuver for tp in inp.test_points]
    assert kinds[:2] == ["combat_cycle", "loaded_roll"]  # the maneuvers fully on disk
    r = _cli(str(bag))
    assert r.returncode == 0 and "Traceback" not in r.stderr, r.stderr


@pytest.mark.parametrize("fraction", [0.35, 0.7, 0.97])
def test_truncated_file_keeps_what_came_before(runs, clean, tmp_path, fraction):
    bag = synth.write_project_bag(tmp_path / "bag", runs, chunk_bytes=16384)
    mcap = next(bag.glob("*.mcap"))
    data = mcap.read_bytes()
    mcap.write_bytes(data[: int(len(data) * fraction)])
    (bag / "metadata.yaml").unlink()
    inp = reduce_inputs([bag]).inputs[0]
    assert inp.error is None
    assert any("truncated" in i for i in inp.issues)
    assert inp.test_points
    first = inp.test_points[0]
    if fraction > 0.5:  # the first maneuver is complete: same numbers as the clean bag
        assert first.point.maneuver == "combat_cycle"
        assert _values(first) == _values(clean.test_points[0])


def test_header_only_bag_is_a_one_line_error(tmp_path, runs, cli):
    bag = synth.write_project_bag(tmp_path / "bag", runs)
    mcap = next(bag.glob("*.mcap"))
    mcap.write_bytes(mcap.read_bytes()[:200])
    r = cli(str(bag))
    _one_line_error(r)
    assert "nothing readable" in r.stderr or "no usable" in r.stderr or "no mapped" in r.stderr


# ---- gaps, duplicates, order ----------------------------------------------------------
def test_gap_is_flagged_and_invalidates_what_it_touches(runs, tmp_path):
    def drop(msgs):  # 0.3 s of state missing in the middle of the combat cycle's turn
        return [m for m in msgs if not (m[0] == topics.STATE.name and 5.0e9 <= m[1] < 5.3e9)]

    bag = synth.write_project_bag(tmp_path / "gap", runs[:1], mutate=drop)
    inp = reduce_inputs([bag]).inputs[0]
    assert any("data gap" in i for i in inp.issues)
    tp = inp.test_points[0]
    assert tp.point.maneuver == "combat_cycle"
    assert any("data gap" in f for f in tp.flags)
    dt = tp.metrics["dt_m_s"]
    assert not dt.valid and "data gap" in dt.reason
    assert "value would be" in dt.reason


def test_duplicated_and_out_of_order_messages(runs, clean, tmp_path):
    rng = random.Random(4)

    def mess(msgs):
        out = []
        for m in msgs:
            out.append(m)
            if m[0] == topics.STATE.name and rng.random() < 0.05:
                out.append(m)  # duplicated (a QoS re-delivery)
        for i in range(0, len(out) - 8, 8):  # shuffled in blocks of 8 (multi-writer)
            block = out[i:i + 8]
            rng.shuffle(block)
            out[i:i + 8] = block
        return out

    bag = synth.write_project_bag(tmp_path / "messy", runs, mutate=mess)
    inp = reduce_inputs([bag]).inputs[0]
    assert inp.quality.duplicates > 0 and inp.quality.out_of_order > 0
    assert any("duplicated" in i for i in inp.issues)
    assert any("out of time order" in i for i in inp.issues)
    assert [tp.point.maneuver for tp in inp.test_points] == list(CARD)
    for a, b in zip(inp.test_points, clean.test_points, strict=True):
        assert _values(a) == pytest.approx(_values(b), nan_ok=True, rel=1e-12)


def test_low_sample_rate_is_flagged(tmp_path):
    h, _, _ = synth.flight("combat_cycle")
    path = synth.write_project_csv(tmp_path / "slow.csv", synth.resample(h, 5.0))
    tp = reduce_inputs([path]).inputs[0].test_points[0]
    assert any("sample rate too low" in f for f in tp.flags)
    assert not tp.metrics["dt_m_s"].valid
    assert "sample rate too low" in tp.metrics["dt_m_s"].reason


# ---- unknown types ----------------------------------------------------------------------
def test_unknown_state_type_is_a_one_line_error(tmp_path, runs, cli):
    from rosbags.rosbag2 import StoragePlugin, Writer

    bag = tmp_path / "unknown"
    with Writer(bag, version=9, storage_plugin=StoragePlugin.MCAP) as w:
        c = w.add_connection(topics.STATE.name, "agility_msgs/msg/AircraftState", msgdef="",
                             rihs01="RIHS01_" + "0" * 64)
        for k in range(50):
            w.write(c, k * 10_000_000, b"\x00\x01\x00\x00" + bytes(64))
    r = cli(str(bag))
    _one_line_error(r)
    assert "unknown type" in r.stderr or "no mapped" in r.stderr or "no " in r.stderr


# ---- not bags -----------------------------------------------------------------------------
NOT_BAGS = {
    "random.bin": bytes(random.Random(1).getrandbits(8) for _ in range(4096)),
    "empty.mcap": b"",
    "picture.png": b"\x89PNG\r\n\x1a\n" + bytes(100),
    "prose.csv": b"This is a letter, not a time history.\nRegards,\n",
    "header_only.csv": b"time_s,altitude_m,true_airspeed_mps\n",
    "fake.mcap": b"\x89MCAP0\r\n" + b"\xff" * 64,
    "words.txt": b"alpha,beta\ngamma,delta\nepsilon,zeta\n",
}


@pytest.mark.parametrize("name", sorted(NOT_BAGS))
def test_not_a_bag_is_a_one_line_error(tmp_path, name, cli):
    p = tmp_path / name
    p.write_bytes(NOT_BAGS[name])
    with pytest.raises(UnreadableError):
        reduce_inputs([p])
    _one_line_error(cli(str(p)))


def test_not_a_bag_through_the_real_command_line(tmp_path):
    p = tmp_path / "random.bin"
    p.write_bytes(NOT_BAGS["random.bin"])
    _one_line_error(_cli(str(p)))


def test_missing_path_and_empty_directory(tmp_path, cli):
    _one_line_error(cli(str(tmp_path / "nope")))
    (tmp_path / "empty").mkdir()
    _one_line_error(cli(str(tmp_path / "empty")))


def test_bad_channel_map_is_a_one_line_error(tmp_path, cli):
    m = tmp_path / "map.yaml"
    m.write_text("channels: {altitude: {column: A}}\n")
    csv = synth.write_project_csv(tmp_path / "a.csv", synth.flight("loaded_roll")[0])
    _one_line_error(cli(str(csv), "--channels", str(m)))
    m.write_text("channels: [unclosed\n")
    _one_line_error(cli(str(csv), "--channels", str(m)))


def test_one_bad_input_among_good_ones(tmp_path):
    good = synth.write_project_csv(tmp_path / "good.csv", synth.flight("loaded_roll")[0])
    bad = tmp_path / "bad.bin"
    bad.write_bytes(b"\x00" * 100)
    r = _cli(str(bad), str(good))
    assert r.returncode == 0, r.stderr
    assert "warning" in r.stderr and "Traceback" not in r.stderr
    assert "loaded_roll" in r.stdout


def test_csv_with_damaged_rows(tmp_path):
    h, _, _ = synth.flight("loaded_roll")
    path = synth.write_project_csv(tmp_path / "d.csv", h)
    lines = path.read_text().splitlines()
    lines[50] = lines[50][: len(lines[50]) // 2]  # a cut row
    lines[80] = lines[80].replace(",", ",oops,", 1)  # a shifted row with a word
    lines.append(lines[-1][:10])  # the writer died mid-line
    path.write_text("\n".join(lines))
    inp = reduce_inputs([path]).inputs[0]
    assert inp.error is None
    assert any("short rows" in i for i in inp.issues)
    assert [tp.point.maneuver for tp in inp.test_points] == ["loaded_roll"]
    assert np.isfinite(inp.test_points[0].metrics["torsional_agility_rad_s2"].value)
