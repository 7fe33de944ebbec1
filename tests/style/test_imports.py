"""Project imports sit at module level. The exceptions are deliberate and listed here: the
command line imports every ``*_cmd`` module to build its parser, so a subcommand imports
its heavy modules (rclpy, matplotlib, jsbsim, rosbags, pyarrow, the thesis tables) when it
runs. A test checks that the command line's start-up indeed loads none of them.
"""

from __future__ import annotations

import ast
import subprocess
import sys

from conftest import ROOT

SRC = ROOT / "ros2_ws" / "src"
PROJECT = ("agility_sim", "agility_metrics", "agility_graph", "agility_msgs")

#: (importing module or package prefix, imported module or package prefix): allowed inside
#: a function, and why
LAZY = {
    ("agility_graph.cli", "agility_graph.launcher"): "rclpy",
    ("agility_graph.cli", "agility_graph.cli.graph_runs"): "rclpy (the launcher)",
    ("agility_graph.cli", "agility_graph.study_run"): "rclpy (the launcher)",
    ("agility_graph.cli", "agility_metrics.jsbsim_import"): "jsbsim",
    ("agility_graph.cli", "agility_metrics.compare"): "matplotlib",
    ("agility_graph.cli", "agility_metrics.envelope"): "matplotlib",
    ("agility_graph.cli", "agility_metrics.sweep.report"): "pyarrow",
    ("agility_graph.cli", "agility_metrics.sweep.run"): "pyarrow, dask",
    ("agility_graph.cli", "agility_metrics.bag"): "rosbags",
    ("agility_graph.cli", "agility_metrics.reduction"): "rosbags",
    ("agility_graph.cli", "agility_metrics.study.driver"): "rosbags",
    ("agility_graph.cli", "agility_metrics.study.reduce"): "rosbags",
    ("agility_graph.cli", "agility_metrics.study.report"): "rosbags",
    ("agility_graph.cli", "agility_metrics.study.matrix"): "the thesis tables (parsed)",
}
#: what the command line's start-up (import, parser) must not load
HEAVY = ("rclpy", "agility_msgs", "matplotlib", "dask", "distributed", "jsbsim", "rosbags",
         "pyarrow", "agility_metrics.study.thesis_tables")


def _under(name: str, prefix: str) -> bool:
    return name == prefix or name.startswith(prefix + ".")


def function_level_imports():
    """(file, line, importing module, imported module) of every project import inside a
    function."""
    out = []
    for pkg in ("agility_sim", "agility_metrics", "agility_graph"):
        for path in sorted((SRC / pkg / pkg).rglob("*.py")):
            tree = ast.parse(path.read_text(), str(path))
            rel = path.relative_to(SRC / pkg).with_suffix("").parts
            me = ".".join(rel[:-1] if rel[-1] == "__init__" else rel)
            seen = set()
            for fn in ast.walk(tree):
                if not isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef)):
                    continue
                for node in ast.walk(fn):
                    if id(node) in seen:
                        continue
                    seen.add(id(node))
                    if isinstance(node, ast.ImportFrom) and node.level == 0:
                        names = [node.module or ""]
                    elif isinstance(node, ast.Import):
                        names = [a.name for a in node.names]
                    elif isinstance(node, ast.ImportFrom):  # relative: always the project's
                        names = [f"{me}(relative)"]
                    else:
                        continue
                    for n in names:
                        if n.split(".")[0] in PROJECT or n.endswith("(relative)"):
                            out.append((path.relative_to(ROOT), node.lineno, me, n))
    return out


def test_project_imports_are_at_module_level_but_for_the_listed_lazy_ones():
    found = function_level_imports()
    bad = [f"{f}:{line}: {what} (in a function)" for f, line, me, what in found
           if not any(_under(me, a) and _under(what, b) for a, b in LAZY)]
    assert not bad, ("move these imports to module level, or list them in LAZY with the "
                     "heavy thing they keep out of start-up:\n" + "\n".join(bad))
    unused = [k for k in LAZY if not any(_under(me, k[0]) and _under(what, k[1])
                                         for _, _, me, what in found)]
    assert not unused, f"LAZY entries no import needs any more: {unused}"


def test_command_line_start_up_loads_nothing_heavy():
    code = ("import sys; import agility_graph.cli.main as m; m.build_parser(); "
            f"bad = sorted(x for x in sys.modules if any(x == h or x.startswith(h + '.') "
            f"for h in {HEAVY!r})); sys.exit(', '.join(bad) if bad else 0)")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 0, f"the command line's start-up loads: {r.stderr[-2000:]}"
