"""Each package.xml declares every runtime dependency its code imports (so rosdep can
install them), read from the sources: every import at any depth, mapped to its rosdep key.

Keys ending in ``-pip`` follow rosdep's convention for packages that only PyPI has.
"""

from __future__ import annotations

import ast
import sys
import xml.etree.ElementTree as ET

from conftest import ROOT

SRC = ROOT / "ros2_ws" / "src"
PACKAGES = ("agility_sim", "agility_metrics", "agility_graph")
#: import name -> rosdep key
KEYS = {
    "numpy": "python3-numpy", "numba": "python3-numba", "scipy": "python3-scipy",
    "yaml": "python3-yaml",
    "matplotlib": "python3-matplotlib", "tqdm": "python3-tqdm", "lz4": "python3-lz4",
    "ambiance": "python3-ambiance-pip", "rosbags": "python3-rosbags-pip",
    "mcap": "python3-mcap-pip", "pyarrow": "python3-pyarrow-pip",
    "distributed": "python3-distributed-pip", "dask": "python3-dask-pip",
    "jsbsim": "python3-jsbsim-pip",
    "backports": "python3-backports-zstd-pip", "compression": "python3-backports-zstd-pip",
    "ament_index_python": "ament_index_python", "rclpy": "rclpy", "launch": "launch",
    "launch_ros": "launch_ros", "agility_msgs": "agility_msgs", "std_msgs": "std_msgs",
    "builtin_interfaces": "builtin_interfaces", "rosgraph_msgs": "rosgraph_msgs",
    "geometry_msgs": "geometry_msgs", "nav_msgs": "nav_msgs",
    "agility_sim": "agility_sim", "agility_metrics": "agility_metrics",
}


def imported(pkg: str) -> dict[str, str]:
    """Top-level module imported by the package -> one place that imports it."""
    out: dict[str, str] = {}
    for path in sorted((SRC / pkg).rglob("*.py")):
        if "setup.py" == path.name:
            continue
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            names = []
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and not node.level and node.module:
                names = [node.module]
            for n in names:
                top = n.split(".")[0]
                if top not in sys.stdlib_module_names and top not in ("__future__", pkg):
                    out.setdefault(top, f"{path.relative_to(ROOT)}:{node.lineno}")
    return out


def declared(pkg: str) -> set[str]:
    root = ET.parse(SRC / pkg / "package.xml").getroot()
    tags = ("depend", "exec_depend", "build_export_depend")
    return {e.text.strip() for t in tags for e in root.iter(t) if e.text}


def test_every_import_is_declared():
    bad = []
    for pkg in PACKAGES:
        have = declared(pkg)
        for top, where in sorted(imported(pkg).items()):
            key = KEYS.get(top)
            if key is None:
                bad.append(f"{where}: {top} has no rosdep key here (add it to KEYS)")
            elif key not in have:
                bad.append(f"{where}: {pkg}/package.xml does not declare {key} ({top})")
    assert not bad, "\n".join(bad)


def test_ros_free_packages_declare_no_rclpy():
    for pkg in ("agility_sim", "agility_metrics"):
        assert not declared(pkg) & {"rclpy", "std_msgs", "launch", "launch_ros"}, pkg
