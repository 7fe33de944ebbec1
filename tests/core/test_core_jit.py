"""The compiled kernels' on-disk cache: where it lives, and that a warm start loads it."""

from __future__ import annotations

import os
import pathlib
import subprocess
import sys

import pytest


def test_cache_dir_is_named_by_the_sources_and_never_the_package(monkeypatch, tmp_path):
    from agility_sim import jit

    monkeypatch.setenv("AGILITY_CACHE_DIR", str(tmp_path))
    path = jit.cache_dir()
    assert path.parent == tmp_path and path.name == jit._sources_hash()
    assert pathlib.Path(jit.__file__).resolve().parent not in path.parents
    monkeypatch.delenv("AGILITY_CACHE_DIR")
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path / "numba"))
    assert jit.cache_dir().parent == tmp_path / "numba"
    monkeypatch.delenv("NUMBA_CACHE_DIR")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert jit.cache_dir().parent == tmp_path / "xdg" / "agility" / "numba"


def test_unwritable_cache_falls_back_to_a_temporary_directory(monkeypatch, tmp_path):
    from agility_sim import jit

    monkeypatch.setenv("AGILITY_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(jit, "_writable", lambda p: False)
    path = jit.cache_dir()
    assert str(path).startswith(os.path.realpath(__import__("tempfile").gettempdir()))


def test_a_changed_kernel_source_changes_the_cache(monkeypatch, tmp_path):
    """A kernel calls kernels of other modules: any kernel module's change must miss."""
    from agility_sim import jit

    before = jit._sources_hash()
    fake = tmp_path / "agility_sim"
    fake.mkdir()
    for name in jit.KERNEL_MODULES:
        src = jit._PACKAGE / f"{name}.py"
        if src.is_file():
            (fake / f"{name}.py").parent.mkdir(parents=True, exist_ok=True)
            (fake / f"{name}.py").write_bytes(src.read_bytes())
    monkeypatch.setattr(jit, "_PACKAGE", fake)
    assert jit._sources_hash() == before
    (fake / "atmosphere.py").write_text((fake / "atmosphere.py").read_text() + "\n# edit\n")
    assert jit._sources_hash() != before


@pytest.mark.slow
def test_warm_start_loads_every_kernel_from_the_cache():
    """Two processes fly a maneuver with the cache every command uses: the second compiles
    nothing (numba's dispatchers report cache hits only). The first compiles only if the
    cache is cold (after ``make setup``'s warm-up it is not: then it loads too)."""
    code = (
        "from agility_sim.aircraft import load_aircraft\n"
        "from agility_sim.maneuvers import build_maneuver, fly\n"
        "from agility_sim.maneuvers import pilot\n"
        "from agility_sim import sim\n"
        "fly(build_maneuver('combat_cycle'), load_aircraft('f99a'))\n"
        "d = [pilot.fly_chunk, sim.outputs_packed]\n"
        "print(sum(sum(x.stats.cache_misses.values()) for x in d),"
        " sum(sum(x.stats.cache_hits.values()) for x in d))\n"
    )
    env = {k: v for k, v in os.environ.items() if k not in ("AGILITY_CACHE_DIR",
                                                           "NUMBA_CACHE_DIR")}
    runs = [[int(v) for v in subprocess.run([sys.executable, "-c", code], env=env,
                                            capture_output=True, text=True,
                                            check=True).stdout.split()] for _ in range(2)]
    assert sum(runs[0]) == 2  # each kernel compiled and written, or loaded
    assert runs[1] == [0, 2]  # loaded


@pytest.mark.slow
def test_a_warm_flight_does_not_import_scipy_linalg():
    """numba's BLAS probe (a scipy.linalg import, a third of a second of every command's
    start-up) is skipped: no kernel uses np.dot or np.linalg. The second process runs warm."""
    code = (
        "import sys\n"
        "from agility_sim.aircraft import load_aircraft\n"
        "from agility_sim.maneuvers import build_maneuver, fly\n"
        "fly(build_maneuver('loaded_roll'), load_aircraft('f99a'))\n"
        "print('scipy.linalg' in sys.modules)\n"
    )
    runs = [subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                           check=True).stdout.split() for _ in range(2)]
    assert runs[1] == ["False"]
