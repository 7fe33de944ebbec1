"""The workspace works installed as ROS packages are, without ``--symlink-install``: the
Python packages are built by colcon into a temporary prefix (copies, not links to the
source tree) and run from there. Their data (the bundled aircraft, the thesis tables, the
reduction's example maps, the study spec) must be found through the installed package, and
the message definitions through the installed agility_msgs (the ament index)."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest
from conftest import ROOT

pytestmark = pytest.mark.slow

PACKAGES = ("agility_sim", "agility_metrics", "agility_graph")

CHECK = """
import json, sys
from pathlib import Path
prefix = Path(sys.argv[1]).resolve()
import agility_sim, agility_metrics, agility_graph
for m in (agility_sim, agility_metrics, agility_graph):
    assert prefix in Path(m.__file__).resolve().parents, (m.__file__, 'not the copy')
from agility_sim.aircraft import load_aircraft
ac = load_aircraft("f99a")
from agility_metrics.study.thesis_tables import thesis_table
assert thesis_table(14).blocks
from agility_metrics.reduction import load_channel_map
import agility_metrics.reduction as red
maps = sorted((Path(red.__file__).parent / "examples").glob("*.yaml"))
assert maps and all(load_channel_map(p) for p in maps), maps
from agility_sim.maneuvers import build_maneuver, fly
run = fly(build_maneuver("loaded_roll", {}), ac)
# the message definitions come from the installed agility_msgs (ament index), and a bag
# written and read back by the installed bag stack holds the run
from ament_index_python.packages import get_package_share_directory
from agility_metrics.bag import open_bag, read_run, write_run
from agility_metrics.bag.typestore import msg_dir
from agility_sim.events import event_dicts
assert msg_dir() == Path(get_package_share_directory("agility_msgs")) / "msg", msg_dir()
bag = write_run(prefix.parent / "bag", run.single(), event_dicts(run.events_of(0)),
                "loaded_roll", {}, 0.01)
back = read_run(open_bag(bag))[0]
assert len(back.history["time_s"]) == len(run.single()["time_s"]) and back.end_step > 0
print(json.dumps({"aircraft": ac.name, "completed": bool(run.completed)}))
"""


def test_plain_colcon_install_runs(tmp_path):
    venv = ROOT / ".venv"
    env = dict(os.environ, PATH=f"{venv / 'bin'}:{os.environ['PATH']}")
    cmd = [str(venv / "bin" / "colcon"), "--log-base", str(tmp_path / "log"), "build",
           "--base-paths", str(ROOT / "ros2_ws" / "src"), "--packages-select", *PACKAGES,
           "--build-base", str(tmp_path / "build"), "--install-base", str(tmp_path / "install"),
           "--event-handlers", "console_direct-", "status-"]
    r = subprocess.run(cmd, cwd=tmp_path, env=env, capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    install = tmp_path / "install"
    for pkg in PACKAGES:  # copies, not links into the source tree
        mod = next((install / pkg / "lib").glob(f"python3*/site-packages/{pkg}/__init__.py"))
        assert not mod.is_symlink() and ROOT not in mod.resolve().parents
    site = [str(next((install / p / "lib").glob("python3*/site-packages"))) for p in PACKAGES]
    env["PYTHONPATH"] = os.pathsep.join(site + [os.environ.get("PYTHONPATH", "")])
    r = subprocess.run([sys.executable, "-c", CHECK, str(install)], cwd=tmp_path, env=env,
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-3000:]
    assert '"completed": true' in r.stdout
    # the installed command line, from the installed console script
    agility = install / "agility_graph" / "lib" / "agility_graph" / "agility"
    r = subprocess.run([sys.executable, str(agility), "point", "--alt-ft", "10000", "--mach",
                        "0.4", "--json"], cwd=tmp_path, env=env, capture_output=True,
                       text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-3000:]
    assert '"turn_rate_instantaneous_rad_s"' in r.stdout
