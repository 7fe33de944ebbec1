"""Bar charts in the style of Figs. 52-89: the % change in each metric required for the
figure's change in a trajectory parameter, ours beside the thesis's (PNG, matplotlib Agg)."""

from __future__ import annotations

import math
from pathlib import Path

from agility_metrics.study.correlate import Bar, Figure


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
