"""The layering contract, read from the sources: layers point one way, no import cycles, and
the ROS-free layers never load ROS.

Layers, lowest first (a module may import its own layer and the ones below it):

0. core: ``agility_sim`` (the flight-dynamics core, units, events, channels, card);
1. metric library: ``agility_metrics`` outside ``bag`` and the offline analysis;
2. bag I/O: ``agility_metrics.bag``;
3. offline analysis: ``agility_metrics.reduction``, ``.study``, ``.envelope``, ``.sweep``,
   ``.compare``, ``.jsbsim_import``;
4. graph: ``agility_graph`` (rclpy nodes, launcher) outside ``cli``;
5. command line: ``agility_graph.cli``.

Every import counts, also one inside a function (those are kept for start-up time only).
"""

from __future__ import annotations

import ast
import functools
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import ROOT

SRC = ROOT / "ros2_ws" / "src"
PACKAGES = ("agility_sim", "agility_metrics", "agility_graph")
LAYERS = ("core", "metric library", "bag I/O", "offline analysis", "graph", "command line")
#: third-party modules that are ROS: none may be imported below the graph layer
ROS_MODULES = ("rclpy", "agility_msgs", "std_msgs", "builtin_interfaces", "rosgraph_msgs",
               "geometry_msgs", "nav_msgs", "launch", "launch_ros")


def modules() -> dict[str, Path]:
    """Every project module: dotted name -> file."""
    out = {}
    for pkg in PACKAGES:
        for path in sorted((SRC / pkg / pkg).rglob("*.py")):
            parts = list(path.relative_to(SRC / pkg).with_suffix("").parts)
            if parts[-1] == "__init__":
                parts.pop()
            out[".".join(parts)] = path
    return out


MODULES = modules()


def layer(name: str) -> int:
    if name.startswith("agility_sim"):
        return 0
    if name.startswith("agility_graph.cli"):
        return 5
    if name.startswith("agility_graph"):
        return 4
    sub = name.split(".")[1] if "." in name else ""
    return {"bag": 2, "reduction": 3, "study": 3, "envelope": 3, "sweep": 3, "compare": 3,
            "jsbsim_import": 3}.get(sub, 1)


@functools.cache
def imports_of(name: str) -> list[tuple[str, int]]:
    """(imported module, line) for every import in the module, at any depth."""
    path = MODULES[name]
    tree = ast.parse(path.read_text(), str(path))
    is_pkg = path.name == "__init__.py"
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out += [(a.name, node.lineno) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = name.split(".")
                anchor = anchor[:len(anchor) - node.level + (1 if is_pkg else 0)]
                base = ".".join(anchor + ([base] if base else []))
            out.append((base, node.lineno))
            out += [(f"{base}.{a.name}", node.lineno) for a in node.names
                    if f"{base}.{a.name}" in MODULES]
    return out


def project_edges() -> dict[str, set[str]]:
    edges: dict[str, set[str]] = {m: set() for m in MODULES}
    for m in MODULES:
        for target, _ in imports_of(m):
            # the module itself, or the nearest enclosing package that is a module
            t = target
            while t and t not in MODULES:
                t = t.rpartition(".")[0]
            if t and t != m and target.split(".")[0] in PACKAGES:
                edges[m].add(t)
    return edges


def test_the_layer_table_knows_every_module():
    assert len(MODULES) > 100
    for pkg in PACKAGES:
        assert pkg in MODULES


def test_no_upward_import():
    bad = []
    for m in MODULES:
        for target, line in imports_of(m):
            if target.split(".")[0] in PACKAGES and layer(target) > layer(m):
                bad.append(f"{MODULES[m].relative_to(ROOT)}:{line}: {m} ({LAYERS[layer(m)]}) "
                           f"imports {target} ({LAYERS[layer(target)]})")
    assert not bad, "upward imports:\n" + "\n".join(bad)


def test_no_import_cycle():
    edges = project_edges()
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    cycles: list[list[str]] = []

    def visit(v: str) -> None:  # Tarjan's strongly connected components
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(edges[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                cycles.append(sorted(comp))

    sys.setrecursionlimit(10_000)
    for v in sorted(MODULES):
        if v not in index:
            visit(v)
    # a package's __init__ that re-exports its own modules is not a cycle of the design
    cycles = [c for c in cycles
              if not all(x == c[0] or x.startswith(c[0] + ".") for x in c)]
    assert not cycles, "import cycles: " + "; ".join(" <-> ".join(c) for c in cycles)


def test_ros_free_layers_import_no_ros_module():
    bad = []
    for m in MODULES:
        if layer(m) >= 4:
            continue
        for target, line in imports_of(m):
            if target.split(".")[0] in ROS_MODULES:
                bad.append(f"{MODULES[m].relative_to(ROOT)}:{line}: {m} imports {target}")
    assert not bad, "ROS in a ROS-free layer:\n" + "\n".join(bad)


@pytest.mark.slow
def test_ros_free_layers_load_no_ros_at_run_time():
    """Importing every ROS-free module, and reading the reference bag's run, loads neither
    rclpy nor the agility_msgs Python package (what a static scan cannot see: a dependency's
    own imports)."""
    names = sorted(m for m in MODULES if layer(m) < 4 and not m.endswith("__main__"))
    code = "\n".join([
        "import importlib, sys",
        "from pathlib import Path",
        f"for m in {names!r}: importlib.import_module(m)",
        "from agility_metrics.bag import open_bag, read_run",
        f"read_run(open_bag(Path({str(ROOT / 'bags/reference/loaded_roll')!r})))",
        "bad = sorted(m for m in sys.modules if m.split('.')[0] in ('rclpy', 'agility_msgs'))",
        "sys.exit('loaded: ' + ', '.join(bad) if bad else 0)",
    ])
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
