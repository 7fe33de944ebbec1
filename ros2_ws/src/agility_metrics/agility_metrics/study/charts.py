"""Bar charts in the style of Figs. 52-89: the % change in each metric required for the
figure's change in a trajectory parameter, ours beside the thesis's (PNG, matplotlib Agg)."""

from __future__ import annotations

import math
from pathlib import Path

from agility_metrics.study.correlate import Bar, Figure
from agility_metrics.study.fit import fit_series, percent_change
from agility_metrics.study.thesis_tables import DESIGN_MODES, MODE_LABELS


def draw_figure(fig: Figure, ours: list[Bar], thesis: list[Bar], path: Path,
                title_note: str = "") -> Path:
    """Grouped horizontal bars: ours and the thesis's, per applicable metric."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    labels = [b.label for b in ours]
    th = {(b.metric, b.column): b.required_pct for b in thesis}
    y = list(range(len(ours)))
    vo = [b.required_pct for b in ours]
    vt = [th.get((b.metric, b.column), math.nan) for b in ours]
    finite = [abs(v) for v in vo + vt if math.isfinite(v)]
    height = max(2.5, 0.45 * len(ours) + 1.5)
    f, ax = plt.subplots(figsize=(8.0, height))
    ax.barh([i - 0.2 for i in y], [v if math.isfinite(v) else 0.0 for v in vo], height=0.4,
            label="ours", color="#1f77b4")
    ax.barh([i + 0.2 for i in y], [v if math.isfinite(v) else 0.0 for v in vt], height=0.4,
            label="thesis (Tables 3-6)", color="#ff7f0e")
    for i, (a, b) in enumerate(zip(vo, vt, strict=True)):
        for off, v in ((-0.2, a), (0.2, b)):
            txt = f"{v:+.1f}%" if math.isfinite(v) else "undefined"
            ax.text(0, i + off, " " + txt, va="center", fontsize=7)
    if finite and max(finite) > 50:
        ax.set_xscale("symlog", linthresh=10.0)
    ax.axvline(0, color="k", lw=0.8)
    ax.set_yticks(y, labels, fontsize=8)
    ax.invert_yaxis()
    ax.set_xlabel("required % change in the metric")
    ax.set_title(f"Figure {fig.number}. {fig.title}{title_note}", fontsize=9)
    ax.legend(fontsize=8, loc="best")
    f.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    f.savefig(path, dpi=90)
    plt.close(f)
    return path


def draw_parametric(series_ours, series_thesis, path_values: Path, path_pct: Path,
                    table: int = 7, metric: str = "herbst_axial",
                    label: str = "Herbst's axial agility at M 0.2728",
                    units: str = "ft/s^3") -> tuple[Path, Path]:
    """Figs. 50 and 51: a metric of Table ``table`` against the % design change of each mode
    (Fig. 50), and its % change with the fit through the origin (Fig. 51, the method of
    Fig. 33), ours beside the thesis's. ``series_*`` are :data:`layout.Series`."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figs = [plt.subplots(figsize=(7.5, 5.0)) for _ in range(2)]
    for i, mode in enumerate(DESIGN_MODES):
        color = f"C{i}"
        for series, style, who in ((series_ours, "-o", "ours"), (series_thesis, "--s", "thesis")):
            got = series(table, metric, mode)
            if got is None:
                continue
            x, v = got
            fv = [math.nan if a is None else a for a in v]
            figs[0][1].plot(x, fv, style, color=color, ms=4, label=f"{MODE_LABELS[mode]} ({who})")
            base = v[list(x).index(0.0)]
            y = [math.nan if a is None else a for a in percent_change(v, base)]
            a = fit_series(x, v).slope
            figs[1][1].plot(x, y, style.replace("-", "") if who == "ours" else "s",
                            color=color, ms=4, mfc="none" if who == "thesis" else color)
            figs[1][1].plot([x[0], x[-1]], [a * x[0], a * x[-1]], style[:-1] if who == "ours"
                            else "--", color=color, lw=1.0,
                            label=f"{MODE_LABELS[mode]} ({who}): a = {a:.3f}")
    name = label
    for (f, ax), ylab, title, path in (
            (figs[0], f"{name} [{units}]", f"Figure 50 format: {name}, Table {table}",
             path_values),
            (figs[1], f"% change in {name}", f"Figure 51 format: {name} % change and the fit "
             "through the origin", path_pct)):
        ax.set_xlabel("% change in the design parameter")
        ax.set_ylabel(ylab)
        ax.set_title(title, fontsize=9)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6)
        f.tight_layout()
        path.parent.mkdir(parents=True, exist_ok=True)
        f.savefig(path, dpi=90)
        plt.close(f)
    return path_values, path_pct
