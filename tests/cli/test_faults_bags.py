"""Bad bag input to ``agility replay``: not a bag, truncated, unknown types. Each gets one
line on stderr naming the path, exit code 2, and no traceback. Most cases call the command
line in this process (its start-up is slow on a loaded 2-core machine); two run it as a
real process."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest
from support.graph import AGILITY, env

pytestmark = pytest.mark.slow

REFERENCE = Path(__file__).resolve().parents[2] / "bags" / "reference" / "loaded_roll"


def replay_process(path: Path, *extra: str) -> subprocess.CompletedProcess:
    return subprocess.run([str(AGILITY), "replay", str(path), *extra], capture_output=True,
                          text=True, env=env(), timeout=300)


def replay(path: Path, *extra: str) -> subprocess.CompletedProcess:
    """``agility replay`` in this process: (exit code, stdout, stderr) as a process would."""
    import contextlib
    import io

    from agility_graph.cli.main import main

    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = main(["replay", str(path), *extra])
        except SystemExit as exc:
            code = exc.code
    return subprocess.CompletedProcess(["agility", "replay"], code, out.getvalue(),
                                       err.getvalue())


def assert_one_line_error(p: subprocess.CompletedProcess, *words: str) -> None:
    assert p.returncode == 2, (p.returncode, p.stdout, p.stderr)
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("agility: error: "), p.stderr
    assert "Traceback" not in p.stderr
    for w in words:
        assert w in lines[0], lines[0]


def _mcap_with_channel(path: Path, schema_name: str, encoding: str, data: bytes,
                       schemaless: bool = False) -> Path:
    from mcap.writer import Writer

    with path.open("wb") as f:
        w = Writer(f)
        w.start(profile="ros2", library="test")
        sid = 0 if schemaless else w.register_schema(schema_name, encoding, data)
        cid = w.register_channel("/foreign", "cdr", sid)
        w.add_message(cid, log_time=1, data=b"\x00\x01\x00\x00", publish_time=1)
        w.finish()
    return path


CASES = {
    "missing": lambda d: d / "nothing-here",
    "empty directory": lambda d: (d / "empty").mkdir() or d / "empty",
    "text file": lambda d: (d / "notes.mcap").write_text("not a bag\n") and d / "notes.mcap",
    "junk directory": lambda d: ((d / "junk").mkdir(), (d / "junk" / "metadata.yaml")
                                 .write_text("{]"), (d / "junk" / "junk.mcap")
                                 .write_bytes(b"\x00" * 100))[0] or d / "junk",
}
WORDS = {"missing": ("no such file",), "empty directory": ("not a rosbag2 directory",),
         "text file": ("not an MCAP file",), "junk directory": ("not an MCAP file",)}


@pytest.mark.parametrize("case", list(CASES), ids=list(CASES))
def test_not_a_bag(tmp_path, case):
    path = CASES[case](tmp_path)
    assert_one_line_error(replay(path), str(path), *WORDS[case])


def test_truncated_bag(tmp_path):
    bag = tmp_path / "cut"
    shutil.copytree(REFERENCE, bag)
    mcap = next(bag.glob("*.mcap"))
    data = mcap.read_bytes()
    mcap.write_bytes(data[: len(data) // 2])
    assert_one_line_error(replay_process(bag), str(bag), "truncated", "--recover")


def test_missing_bag_as_a_process(tmp_path):
    assert_one_line_error(replay_process(tmp_path / "nothing", "--json"), "no such file")


def test_truncated_bag_without_a_state_is_refused_on_recover(tmp_path):
    bag = tmp_path / "cut"
    shutil.copytree(REFERENCE, bag)
    mcap = next(bag.glob("*.mcap"))
    mcap.write_bytes(mcap.read_bytes()[:20000])  # the definitions and the run description
    assert_one_line_error(replay(bag, "--recover"), str(bag), "no state recorded before "
                          "the cut", "byte")


@pytest.mark.graph
@pytest.mark.parametrize("fraction", [0.3, 0.5, 0.8])
def test_cut_bag_replays_to_the_cut(tmp_path, fraction):
    """A bag cut mid-maneuver (a killed recorder): --recover replays what was recorded,
    says where the cut is, and the metric nodes report on the states before it."""
    bag = tmp_path / "cut"
    shutil.copytree(REFERENCE, bag)
    mcap = next(bag.glob("*.mcap"))
    data = mcap.read_bytes()
    mcap.write_bytes(data[: int(len(data) * fraction)])
    (bag / "metadata.yaml").unlink()
    p = replay_process(bag, "--recover", "--json")
    assert p.returncode in (0, 1), p.stderr  # 1: the maneuver did not complete
    assert "Traceback" not in p.stderr
    assert f"recovered {bag}: cut: {mcap.name} at byte" in p.stderr
    import json

    out = json.loads(p.stdout)
    assert out["maneuver"] == "loaded_roll" and out["metrics"], out
    if not out["completed"]:
        assert "the bag ends here" in out["end_reason"]


def test_schemaless_channel_is_an_unknown_type(tmp_path):
    path = _mcap_with_channel(tmp_path / "foreign.mcap", "", "", b"", schemaless=True)
    assert_one_line_error(replay(path), str(path), "no schema")


def test_undefined_nested_type_is_an_unknown_type(tmp_path):
    path = _mcap_with_channel(tmp_path / "foreign.mcap", "foo_msgs/msg/Bar", "ros2msg",
                              b"foo_msgs/Baz baz\n")
    assert_one_line_error(replay(path), str(path), "foo_msgs")


def test_unsupported_schema_encoding_is_an_unknown_type(tmp_path):
    path = _mcap_with_channel(tmp_path / "foreign.mcap", "foo.Bar", "protobuf", b"\x0a\x00")
    assert_one_line_error(replay(path), str(path), "unsupported schema encoding")


def test_bag_without_run_description(tmp_path):
    """A well-formed rosbag2 bag that is not an agility run."""
    from agility_metrics.bag import BagWriter

    w = BagWriter(tmp_path / "other")
    w.add_topic("/chatter", "std_msgs/msg/String")
    w.write("/chatter", 1, b"\x00\x01\x00\x00\x03\x00\x00\x00hi\x00")
    w.close()
    assert_one_line_error(replay(tmp_path / "other"), "no run description")


def test_bad_rate_is_a_usage_error():
    assert_one_line_error(replay(REFERENCE, "--rate", "-1"), "--rate")
