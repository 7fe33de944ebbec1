"""Chart plumbing: one figure -> a PNG and the CSV of its numbers beside it.

matplotlib runs on the Agg backend (no display). Charts are in the thesis's units (ft,
ft/s, deg/s, KCAS/s), converted here at the plotting edge; the CSV columns carry the
same units in their names.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Iterable, Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from agility_sim.errors import AgilityError  # noqa: E402


def figure(nrows: int = 1, ncols: int = 1, width: float = 7.5, height: float = 5.0):
    """A new figure and its axes (always a flat list)."""
    fig, axes = plt.subplots(nrows, ncols, figsize=(width, height), squeeze=False)
    return fig, list(axes.ravel())


def save(fig, out_dir: Path, stem: str, columns: Sequence[str],
         rows: Iterable[Sequence[object]]) -> Path:
    """Write ``stem``.png and ``stem``.csv (the chart's numbers) into ``out_dir``."""
    png = out_dir / f"{stem}.png"
    try:
        fig.tight_layout()
        fig.savefig(png, dpi=110)
        with open(out_dir / f"{stem}.csv", "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(columns)
            for row in rows:
                w.writerow([_cell(v) for v in row])
    except OSError as exc:
        raise AgilityError(f"--out {out_dir}: cannot write {stem}: {exc.strerror}") from None
    finally:
        plt.close(fig)
    return png


def _cell(v: object) -> object:
    if isinstance(v, (float, np.floating)):
        f = float(v)
        return "" if not math.isfinite(f) else repr(f)
    if isinstance(v, (np.integer,)):
        return int(v)
    return v


def contour_map(ax, x, y, z, label: str, levels: int | Sequence[float] = 12, cmap="viridis"):
    """Filled contours with labelled lines over (x, y); NaN cells are left blank."""
    zm = np.ma.masked_invalid(np.asarray(z, dtype=float))
    if zm.count() < 4 or float(zm.max()) == float(zm.min()):
        ax.text(0.5, 0.5, "no valid data", transform=ax.transAxes, ha="center")
        return None
    filled = ax.contourf(x, y, zm, levels=levels, cmap=cmap)
    lines = ax.contour(x, y, zm, levels=filled.levels, colors="k", linewidths=0.5)
    ax.clabel(lines, fmt="%.3g", fontsize=7)
    cb = ax.figure.colorbar(filled, ax=ax)
    cb.set_label(label)
    return filled


def grid_rows(alt_ft: np.ndarray, mach: np.ndarray, *fields: np.ndarray):
    """CSV rows (altitude, Mach, fields...) of a (altitude, Mach) map."""
    for i, a in enumerate(alt_ft):
        for j, m in enumerate(mach):
            yield (float(a), float(m), *(float(f[i, j]) for f in fields))
