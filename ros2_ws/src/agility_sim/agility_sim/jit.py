"""The compiler settings of the core: numba ``njit`` with an on-disk cache.

The first run after an install (or after a kernel's source changes) compiles the kernels
and writes them to the cache; later runs load them from it. The cache lives in a
directory named by a hash of the kernel modules' sources and numba's version, so a kernel
never runs stale machine code when a function it calls (in another module) changed. It is
``$AGILITY_CACHE_DIR``, else ``$NUMBA_CACHE_DIR``, else the user's cache directory
(``$XDG_CACHE_HOME`` or ``~/.cache``) under ``agility/numba``: never the package's own
directory, so a read-only install works. If none of these is writable, a temporary
directory.
"""

from __future__ import annotations

import hashlib
import os
import pathlib
import tempfile

import numba
import numpy as np

#: the modules whose functions are kernels or are called by kernels
KERNEL_MODULES = ("jit", "tables", "atmosphere", "aerodynamics", "propulsion", "controls",
                  "eom", "model", "sim", "maneuvers/laws", "maneuvers/pilot")
_PACKAGE = pathlib.Path(__file__).resolve().parent


def _sources_hash() -> str:
    h = hashlib.sha256(f"numba {numba.__version__} numpy {np.__version__}".encode())
    for name in KERNEL_MODULES:
        path = _PACKAGE / f"{name}.py"
        if path.is_file():
            h.update(path.read_bytes())
    return h.hexdigest()[:16]


def _writable(path: pathlib.Path) -> bool:
    try:
        path.mkdir(parents=True, exist_ok=True)
        probe = tempfile.NamedTemporaryFile(dir=path, prefix=".probe-")
        probe.close()
        return True
    except OSError:
        return False


def cache_dir() -> pathlib.Path:
    """The directory of the compiled kernels (see the module docstring)."""
    base = os.environ.get("AGILITY_CACHE_DIR") or os.environ.get("NUMBA_CACHE_DIR")
    if base:
        root = pathlib.Path(base)
    else:
        xdg = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
        root = pathlib.Path(xdg) / "agility" / "numba"
    path = root / _sources_hash()
    if not _writable(path):
        path = pathlib.Path(tempfile.gettempdir()) / f"agility-numba-{os.getuid()}" / path.name
    return path


def _skip_blas_probe() -> None:
    """When numba first loads its numpy implementations (at the first kernel a process
    runs) it imports scipy.linalg, a third of a second, only to learn whether np.dot and
    np.linalg may be compiled. No kernel here uses them, so the probe answers "no BLAS"
    at once (a kernel that used them would fail to compile with the message below);
    ``AGILITY_NUMBA_BLAS=1`` keeps numba's probe."""
    if os.environ.get("AGILITY_NUMBA_BLAS") == "1":
        return
    import numba.np.linalg as numba_linalg

    def no_blas() -> None:
        raise ImportError("numba's BLAS is switched off by agility_sim.jit (its scipy.linalg "
                          "import costs every command's start-up); set AGILITY_NUMBA_BLAS=1")

    numba_linalg.ensure_blas = no_blas


_skip_blas_probe()
CACHE_DIR = cache_dir()
# The parallel kernels' OpenMP threads sleep between parallel regions instead of spinning
# (the default spins for a while): on a machine shared with other work the spinning takes
# the cores from it, for a few microseconds saved per region.
os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
numba.config.CACHE_DIR = str(CACHE_DIR)  # read by each cached kernel as it is defined

#: a compiled kernel: no fast-math (IEEE operations in the order written), cached on disk;
#: kernels never allocate (their callers pass the output arrays), so without numba's
#: reference counting
kernel = numba.njit(cache=True, nogil=True, error_model="numpy", _nrt=False)
#: a kernel whose ``numba.prange`` loop runs on all cores
parallel_kernel = numba.njit(cache=True, nogil=True, error_model="numpy", _nrt=False,
                             parallel=True)
#: a small kernel called by other kernels: inlined into them by numba (no call overhead)
inline = numba.njit(cache=True, nogil=True, error_model="numpy", _nrt=False,
                    inline="always")


def flat_broadcast(*values) -> tuple[tuple[int, ...], list[np.ndarray]]:
    """(common shape, the values broadcast to it as contiguous 1-d float arrays): the
    arguments of a kernel's loop over the points of numpy inputs."""
    arrays = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in values))
    return arrays[0].shape, [np.array(a, order="C").reshape(-1) for a in arrays]

