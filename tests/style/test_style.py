"""Style gate: ruff (line length 99, config in ruff.toml) over sources, tests, benchmarks."""

from __future__ import annotations

import subprocess
import sys

from conftest import ROOT


def test_ruff_is_clean():
    ruff = ROOT / ".venv" / "bin" / "ruff"
    r = subprocess.run([str(ruff), "check", "ros2_ws/src", "tests", "benchmarks", "tools"],
                       cwd=ROOT, capture_output=True, text=True)
    sys.stdout.write(r.stdout)
    assert r.returncode == 0, r.stdout + r.stderr
