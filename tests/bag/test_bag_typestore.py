"""The typestore reads the agility message definitions from the installed agility_msgs
package (the ament index), never from the source tree; without it, one clear line."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
from agility_metrics.bag.typestore import AGILITY_MSGS, msg_dir, typestore
from conftest import ROOT

CODE = "from agility_metrics.bag.typestore import typestore; typestore()"


def test_the_definitions_are_the_installed_package_s():
    from ament_index_python.packages import get_package_share_directory

    d = msg_dir()
    assert d == Path(get_package_share_directory("agility_msgs")) / "msg"
    assert ROOT / "ros2_ws" / "src" not in d.parents
    for name in AGILITY_MSGS:
        assert f"agility_msgs/msg/{name}" in typestore().fielddefs


@pytest.mark.parametrize("prefix", ["", str(ROOT / ".venv")], ids=["unset", "no-agility_msgs"])
def test_no_installed_agility_msgs_is_one_clear_line(prefix):
    env = {k: v for k, v in os.environ.items() if k != "AMENT_PREFIX_PATH"}
    if prefix:
        env["AMENT_PREFIX_PATH"] = prefix
    r = subprocess.run([sys.executable, "-c", CODE], env=env, capture_output=True, text=True,
                       timeout=120)
    assert r.returncode != 0
    last = r.stderr.strip().splitlines()[-1]
    assert last.startswith("agility_metrics.bag.typestore.MessagesNotInstalledError: the "
                           "agility_msgs package is not installed ("), last
    assert "make setup" in last
