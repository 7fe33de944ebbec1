"""Several aircraft on one sheet: the doghouse (ITR and STR), Kalviste DT, Eidetics TA,
Herbst turn agility and McAtee's 1-g acceleration against Mach at one altitude, and a
table of the point metrics side by side.

Every number comes from the functions behind ``agility point`` and ``agility envelope``
(agility_metrics.point, point_metrics, envelope.trajectory_charts), so they agree.
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
from agility_sim.aircraft import Aircraft
from agility_sim.errors import AgilityError
from agility_sim.units import FT_M, KT_MPS

from agility_metrics.envelope.charts import figure, save
from agility_metrics.envelope.trajectory_charts import fly_combat_cycles
from agility_metrics.point import point_performance
from agility_metrics.point_metrics import point_metrics

DEG = np.pi / 180.0
#: (key, display name with units, factor from SI) of the side-by-side table.
TABLE = (
    ("load_factor_available", "load factor available [g]", 1.0),
    ("load_factor_sustained", "load factor sustained [g]", 1.0),
    ("turn_rate_instantaneous_rad_s", "ITR [deg/s]", 1 / DEG),
    ("turn_rate_sustained_rad_s", "STR [deg/s]", 1 / DEG),
    ("specific_excess_power_mps", "P_s at 1 g [ft/s]", 1 / FT_M),
    ("cas_rate_1g_mps2", "McAtee 1-g acceleration [KCAS/s]", 1 / KT_MPS),
    ("cas_rate_max_g_mps2", "McAtee max-g bleed rate [KCAS/s]", 1 / KT_MPS),
    ("thrust_to_weight", "T/W (max power)", 1.0),
    ("wing_loading_pa", "W/S [lb/ft^2]", 1 / 47.880259),
    ("herbst_turn_rad_s2", "Herbst turn agility [deg/s^2]", 1 / DEG),
    ("herbst_axial_mps3", "Herbst axial agility [ft/s^3]", 1 / FT_M),
    ("torsional_agility_rad_s2", "Eidetics TA [deg/s^2]", 1 / DEG),
    ("axial_agility_mps2", "Eidetics AA [ft/s^2]", 1 / FT_M),
)


def _curves(ac: Aircraft, h_m: float, machs: np.ndarray, trajectories: bool) -> dict:
    ok = machs < ac.mach_max
    m = machs[ok]
    h = np.full_like(m, h_m)
    pp = point_performance(ac, h, m)
    pm = point_metrics(ac, h, m)
    out = {"mach": m,
           "itr": np.asarray(pp.turn_rate_instantaneous_rad_s) / DEG,
           "str": np.asarray(pp.turn_rate_sustained_rad_s) / DEG,
           "ta": np.asarray(pm["torsional_agility_rad_s2"]) / DEG,
           "herbst": np.asarray(pm["herbst_turn_rad_s2"]) / DEG,
           "mcatee": np.asarray(pp.cas_rate_1g_mps2) / KT_MPS}
    if trajectories:
        grid = fly_combat_cycles(ac, np.array([h_m / FT_M]), m, progress=False)
        out["dt"] = grid.dt_m_s[0] / FT_M
    return out


def compare(aircraft: list[Aircraft], out_dir: str | Path, alt_ft: float = 10000.0,
            machs=None, table_mach: float = 0.6, trajectories: bool = True) -> list[Path]:
    """Write compare.png (+ .csv) and compare_table.md/.csv into ``out_dir``."""
    out = Path(out_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise AgilityError(f"--out {out}: cannot create: {exc.strerror}") from None
    machs = np.round(np.arange(0.3, 0.951, 0.05), 3) if machs is None else np.asarray(machs)
    h_m = alt_ft * FT_M
    fig, axes = figure(2, 3, 16.0, 9.0)
    panels = (("itr", "str", "Doghouse: ITR (solid), STR (dashed) [deg/s]"),
              ("dt", None, "Kalviste DT, combat cycle [ft s]"),
              ("ta", None, "Eidetics torsional agility [deg/s^2]"),
              ("herbst", None, "Herbst turn agility, max available N_z [deg/s^2]"),
              ("mcatee", None, "McAtee 1-g acceleration [KCAS/s]"))
    rows = []
    for i, ac in enumerate(aircraft):
        c = _curves(ac, h_m, machs, trajectories)
        color = f"C{i}"
        for ax, (key, key2, title) in zip(axes, panels, strict=False):
            if key not in c:
                continue
            ax.plot(c["mach"], c[key], color=color, lw=1.8, label=ac.name)
            if key2:
                ax.plot(c["mach"], c[key2], color=color, lw=1.2, ls="--")
            ax.set_title(f"{title}, {alt_ft:,.0f} ft", fontsize=9)
            ax.set_xlabel("Mach")
            ax.grid(alpha=0.3)
        for j, m in enumerate(c["mach"]):
            rows.append((ac.name, float(m), *(float(c[k][j]) if k in c else "" for k in
                                              ("itr", "str", "dt", "ta", "herbst", "mcatee"))))
    if trajectories:
        axes[1].set_yscale("log")
    else:
        axes[1].set_title("Kalviste DT: not flown (--no-trajectories)", fontsize=9)
    for ax in axes[:5]:
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7)
    _table_panel(axes[5], aircraft, h_m, table_mach)
    png = save(fig, out, "compare", ("aircraft", "mach", "itr_deg_s", "str_deg_s", "dt_ft_s",
                                     "ta_deg_s2", "herbst_turn_deg_s2", "mcatee_1g_kcas_s"),
               rows)
    return [png, *_write_table(aircraft, out, h_m, table_mach)]


def table_values(aircraft: list[Aircraft], h_m: float, mach: float) -> list[list[float]]:
    vals = []
    for ac in aircraft:
        if mach >= ac.mach_max:
            vals.append([float("nan")] * len(TABLE))
            continue
        d = dict(point_performance(ac, h_m, mach)._asdict())
        d.update(point_metrics(ac, h_m, mach))
        vals.append([float(np.asarray(d[k])) * f for k, _, f in TABLE])
    return vals


def _table_panel(ax, aircraft, h_m, mach) -> None:
    vals = table_values(aircraft, h_m, mach)
    cells = [[f"{v[i]:.3g}" for v in vals] for i in range(len(TABLE))]
    ax.axis("off")
    t = ax.table(cellText=cells, rowLabels=[label for _, label, _ in TABLE],
                 colLabels=[a.name for a in aircraft], loc="center right", fontsize=6)
    t.auto_set_font_size(False)
    t.set_fontsize(6)
    ax.set_title(f"Point metrics at M {mach:g}, {h_m / FT_M:,.0f} ft, max power", fontsize=9)


def _write_table(aircraft, out: Path, h_m: float, mach: float) -> list[Path]:
    vals = table_values(aircraft, h_m, mach)
    md = out / "compare_table.md"
    lines = [f"Point metrics at M {mach:g}, {h_m / FT_M:,.0f} ft, maximum power\n",
             "| metric | " + " | ".join(a.name for a in aircraft) + " |",
             "|---|" + "---|" * len(aircraft)]
    for i, (_, label, _) in enumerate(TABLE):
        lines.append(f"| {label} | " + " | ".join(f"{v[i]:.4g}" for v in vals) + " |")
    md.write_text("\n".join(lines) + "\n")
    path = out / "compare_table.csv"
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["metric", *(a.name for a in aircraft)])
        for i, (_, label, _) in enumerate(TABLE):
            w.writerow([label, *(f"{v[i]:.6g}" for v in vals)])
    return [md, path]
