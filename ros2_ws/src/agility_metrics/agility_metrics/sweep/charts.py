"""Charts of a sweep (PNG, matplotlib Agg): heat maps, tornado plots, a scatter matrix."""

from __future__ import annotations

from pathlib import Path

import numpy as np

#: trajectory outputs shown in tornado plots and the scatter matrix (when present)
KEY_OUTPUTS = ("time_s", "time_mid_s", "downrange_m", "radial_distance_m", "mach",
               "altitude_m", "energy_ratio")


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def key_outputs(columns: list[str], labels: list[str]) -> list[str]:
    """The key trajectory outputs ``L.out.KEY`` present, per maneuver label in order."""
    have = set(columns)
    return [f"{lb}.out.{k}" for lb in labels for k in KEY_OUTPUTS if f"{lb}.out.{k}" in have]


def heatmap(matrix: np.ndarray, rows: list[str], cols: list[str], title: str, path: Path,
            vmin: float = -1.0, vmax: float = 1.0, label: str = "") -> Path:
    plt = _plt()
    h = max(3.0, 0.22 * len(rows) + 1.5)
    w = max(5.0, 0.32 * len(cols) + 4.0)
    fig, ax = plt.subplots(figsize=(w, h))
    im = ax.imshow(np.ma.masked_invalid(matrix), cmap="RdBu_r", vmin=vmin, vmax=vmax,
                   aspect="auto")
    ax.set_xticks(range(len(cols)), cols, rotation=70, ha="right", fontsize=7)
    ax.set_yticks(range(len(rows)), rows, fontsize=7)
    ax.set_title(title, fontsize=10)
    fig.colorbar(im, ax=ax, label=label, shrink=0.8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def tornado(values: dict[str, dict[str, float]], title: str, xlabel: str, path: Path) -> Path:
    """values[response][parameter] -> bar length; one panel per response, bars sorted."""
    plt = _plt()
    resp = list(values)
    n = len(resp)
    ncol = min(3, n)
    nrow = -(-n // ncol)
    fig, axes = plt.subplots(nrow, ncol, figsize=(4.2 * ncol, 2.6 * nrow), squeeze=False)
    for ax, r in zip(axes.flat, resp, strict=False):
        items = sorted(values[r].items(), key=lambda kv: abs(kv[1]) if np.isfinite(kv[1])
                       else -1.0)
        names = [k for k, _ in items]
        v = np.array([x for _, x in items], dtype=float)
        ax.barh(range(len(v)), np.nan_to_num(v), color=np.where(v >= 0, "tab:red", "tab:blue"))
        ax.set_yticks(range(len(v)), names, fontsize=7)
        ax.axvline(0.0, color="k", lw=0.6)
        ax.set_title(r, fontsize=8)
        ax.tick_params(axis="x", labelsize=7)
        ax.set_xlabel(xlabel, fontsize=7)
    for ax in list(axes.flat)[n:]:
        ax.set_visible(False)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def scatter_matrix(x: dict[str, np.ndarray], y: dict[str, np.ndarray], title: str,
                   path: Path) -> Path:
    """Each response (rows) against each parameter (columns)."""
    plt = _plt()
    xs, ys = list(x), list(y)
    fig, axes = plt.subplots(len(ys), len(xs), figsize=(2.2 * len(xs) + 1, 1.8 * len(ys) + 1),
                             squeeze=False, sharex="col", sharey="row")
    for i, yn in enumerate(ys):
        for j, xn in enumerate(xs):
            ax = axes[i, j]
            ax.plot(x[xn], y[yn], ".", ms=3, alpha=0.6)
            ax.tick_params(labelsize=6)
            if i == len(ys) - 1:
                ax.set_xlabel(xn, fontsize=7)
            if j == 0:
                ax.set_ylabel(yn, fontsize=6)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path
