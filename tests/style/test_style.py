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


def test_core_imports_no_ros():
    """The numerical cores (agility_sim but nodes/, agility_metrics.metrics) import no rclpy."""
    code = ("import sys, agility_sim.maneuvers, agility_sim.sim, agility_metrics.metrics, "
            "agility_metrics.maneuver_metrics, agility_metrics.reduction; "
            "sys.exit(1 if 'rclpy' in sys.modules else 0)")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0, "rclpy was imported by the core: " + r.stderr
