"""Charts of the trajectory metrics (Kalviste DT, V/V_c, CCT; Figs. 4-8, 46-47).

Each chart flies its whole grid in one batched ``fly()`` call (the batch core), with a
progress bar on stderr, and reduces every member with :func:`compute_maneuver_metrics`,
the same function as ``agility fly --json``.

``controls`` says how the turns are flown: ``"aircraft"`` at the aircraft's own roll-rate
and g-onset limits (the airplane as it flies), ``"thesis"`` without control-rate limits,
as the thesis flew its Kalviste and Dorn runs (study.settings.KALVISTE_CONTROLS; Tables
14-19). Every chart title names the choice.
"""

from __future__ import annotations

import dataclasses
import math
import sys
from pathlib import Path

import numpy as np
from agility_sim.aircraft import Aircraft
from agility_sim.errors import UnknownNameError
from agility_sim.maneuvers import build_maneuver, fly
from agility_sim.maneuvers import laws as L
from agility_sim.maneuvers.library import Initial
from agility_sim.units import DEG_RAD as DEG
from agility_sim.units import FT_M

from agility_metrics.envelope.charts import contour_map, figure, grid_rows, save
from agility_metrics.maneuver_metrics import compute_maneuver_metrics, metric_context
from agility_metrics.metrics import kalviste
from agility_metrics.point import load_factor_available
from agility_metrics.study.settings import KALVISTE_CONTROLS

MAX_TIME_S = 30.0  #: cap on each run (points that cannot regain speed stop here)
#: integration step of the maps [s]: twice the flights' 0.01 s, so a map takes half the
#: time; DT, V/V_c and CCT stay within 0.6 % of the 0.01-s values (median 0.1 %; tested in
#: tests/test_metrics_envelope.py)
MAP_DT_S = 0.02
#: how the turns are flown: the maneuver parameters and the words in the chart titles
CONTROLS = {"aircraft": ({}, "aircraft's roll and g-onset limits"),
            "thesis": (dict(KALVISTE_CONTROLS), "no control-rate limits, as the thesis")}


def controls_params(controls: str) -> dict[str, float]:
    """The maneuver parameters of a ``controls`` choice (see the module docstring)."""
    if controls not in CONTROLS:
        raise UnknownNameError("controls", controls, list(CONTROLS))
    return dict(CONTROLS[controls][0])


def _progress(desc: str, enabled: bool):
    """A ``fly(progress=...)`` callback driving a tqdm bar on stderr, and its closer; no bar
    unless ``enabled`` and stderr is a terminal (a pipe or a log gets no ``\\r`` frames)."""
    if not (enabled and sys.stderr.isatty()):
        return None, lambda: None
    from tqdm import tqdm

    bar = tqdm(total=1, desc=desc, unit="step", leave=False, file=sys.stderr)

    def update(k: int, total: int) -> None:
        if bar.total != total:
            bar.total = total
        bar.n = k + 1
        if k % 50 == 0:
            bar.refresh()

    return update, bar.close


class CombatCycleGrid:
    """Kalviste/Dorn metrics of combat cycles over an (altitude, Mach) grid (NaN: no data)."""

    def __init__(self, alt_ft: np.ndarray, machs: np.ndarray, controls: str = "aircraft") -> None:
        shape = (alt_ft.size, machs.size)
        self.alt_ft, self.machs, self.controls = alt_ft, machs, controls
        self.dt_m_s = np.full(shape, np.nan)
        self.v_over_vc = np.full(shape, np.nan)
        self.cct_s = np.full(shape, np.nan)
        self.ea_m_s = np.full(shape, np.nan)
        self.curves: dict[tuple[int, int], tuple[np.ndarray, np.ndarray]] = {}
        #: (heading changes [rad], DT [m s] at each) through the turn (the Fig. 4 format)
        self.dt_curves: dict[tuple[int, int], tuple[np.ndarray, np.ndarray]] = {}


def fly_combat_cycles(ac: Aircraft, alt_ft: np.ndarray, machs: np.ndarray,
                      progress: bool = True, controls: str = "aircraft") -> CombatCycleGrid:
    """One batched run of ``combat_cycle`` over the feasible grid points, flown with
    ``controls`` (see the module docstring).

    A point is feasible if 1 g is available at entry (C_Lmax q S / W >= 1.05).
    """
    params = {"max_time_s": MAX_TIME_S, **controls_params(controls)}
    grid = CombatCycleGrid(alt_ft, machs, controls)
    mm, aa = np.meshgrid(machs, alt_ft)
    n_av, _ = load_factor_available(ac, aa * FT_M, mm)
    ok = (n_av >= 1.05) & (mm < ac.mach_max)
    idx = np.argwhere(ok)
    if idx.size == 0:
        return grid
    man = build_maneuver("combat_cycle", params)
    cb, close = _progress("combat cycles", progress)
    try:
        run = fly(man, ac, MAP_DT_S, mach=mm[ok], altitude_ft=aa[ok], progress=cb)
    finally:
        close()
    for b, (i, j) in enumerate(idx):
        h = run.single(b)
        ctx = metric_context(ac, man.name, h, man.params)
        m = compute_maneuver_metrics(man.name, h, None, ctx)
        grid.dt_m_s[i, j] = m["dt_m_s"].value
        grid.v_over_vc[i, j] = m["v_over_vc"].value
        grid.cct_s[i, j] = m["combat_cycle_time_s"].value
        grid.ea_m_s[i, j] = m["energy_agility_m_s"].value
        grid.curves[(int(i), int(j))] = kalviste.v_over_vc_curve(
            h["true_airspeed_mps"], h["heading_rad"], ctx.corner_speed_mps,
            ctx.heading_change_rad)
        grid.dt_curves[(int(i), int(j))] = dt_heading_curve(h)
    return grid


def kalviste_map_charts(ac: Aircraft, out: Path, grid: CombatCycleGrid) -> list[Path]:
    """DT (Fig. 46), V/V_c and CCT (Fig. 8 data) on altitude-Mach."""
    mm, aa = np.meshgrid(grid.machs, grid.alt_ft)
    paths = []
    for stem, z, label, title in (
            ("dt_alt_mach", grid.dt_m_s / FT_M, "DT [ft s]", "Kalviste global DT parameter"),
            ("v_over_vc_alt_mach", grid.v_over_vc, "V/V_c at 180 deg [-]",
             "Kalviste relative energy state V/V_c"),
            ("cct_alt_mach", grid.cct_s, "CCT [s]", "Kalviste combat cycle time")):
        fig, (ax,) = figure()
        contour_map(ax, mm, aa, z, label, cmap="viridis_r" if stem != "v_over_vc_alt_mach"
                    else "viridis")
        ax.set_title(f"{title}, {ac.name}\n180 deg max-performance level turn, max A/B, "
                     f"{CONTROLS[grid.controls][1]}", fontsize=9)
        ax.set_xlabel("initial Mach")
        ax.set_ylabel("altitude [ft]")
        paths.append(save(fig, out, stem, ("altitude_ft", "mach", "dt_ft_s", "v_over_vc",
                                           "combat_cycle_time_s", "energy_agility_ft_s"),
                          grid_rows(grid.alt_ft, grid.machs, grid.dt_m_s / FT_M,
                                    grid.v_over_vc, grid.cct_s, grid.ea_m_s / FT_M)))
    return paths


def _mach_picks(grid: CombatCycleGrid) -> np.ndarray:
    """Up to six entry-Mach indices spread evenly over the grid, one line each on a chart."""
    return np.unique(np.linspace(0, grid.machs.size - 1, min(6, grid.machs.size)).astype(int))


def v_over_vc_heading_chart(ac: Aircraft, out: Path, grid: CombatCycleGrid,
                            alt_index: int) -> Path:
    """V/V_c against heading change through the turn (the Fig. 6 format), one altitude."""
    fig, (ax,) = figure()
    rows = []
    for j in _mach_picks(grid):
        curve = grid.curves.get((alt_index, int(j)))
        if curve is None:
            continue
        psi, r = curve
        ax.plot(psi / DEG, r, label=f"M {grid.machs[j]:.2f}")
        rows += [(float(grid.machs[j]), float(p / DEG), float(x))
                 for p, x in zip(psi[::5], r[::5], strict=True)]
    ax.axhline(1.0, color="k", lw=1.2, label="corner speed V_c")
    for psi_mark in (90.0, 180.0):
        ax.axvline(psi_mark, color="0.6", lw=0.8, ls="--")
    ax.set_xlim(0.0, 185.0)
    ax.set_title(f"Relative energy state through the turn, {grid.alt_ft[alt_index]:,.0f} ft, "
                 f"{ac.name}\n(two-turn criterion: V/V_c >= 1 at 180 deg; "
                 f"{CONTROLS[grid.controls][1]})", fontsize=9)
    ax.set_xlabel("heading change [deg]")
    ax.set_ylabel("V/V_c [-]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return save(fig, out, "v_over_vc_heading", ("mach", "heading_change_deg", "v_over_vc"),
                rows)


#: heading changes of the DT-against-heading-change chart [deg]
DT_HEADINGS_DEG = tuple(float(x) for x in range(15, 181, 15))


def dt_heading_curve(h, headings_deg=DT_HEADINGS_DEG) -> tuple[np.ndarray, np.ndarray]:
    """DT at each required heading change of one turn history, from its first sample
    (kalviste.point_and_shoot); NaN where the turn did not reach it."""
    changes = np.radians(np.asarray(headings_deg, dtype=float))
    dt = np.array([kalviste.point_and_shoot(h["time_s"], h["north_m"], h["east_m"],
                                            h["heading_rad"], float(c)).dt_m_s
                   for c in changes])
    return changes, dt


def dt_heading_chart(ac: Aircraft, out: Path, grid: CombatCycleGrid, alt_index: int) -> Path:
    """DT against the required heading change (the thesis's Fig. 4 format), one altitude,
    a line per entry Mach."""
    fig, (ax,) = figure()
    rows = []
    for j in _mach_picks(grid):
        curve = grid.dt_curves.get((alt_index, int(j)))
        if curve is None:
            continue
        psi, dt = curve
        ax.plot(psi / DEG, dt / FT_M, "o-", ms=3, label=f"M {grid.machs[j]:.2f}")
        rows += [(float(grid.machs[j]), round(float(p / DEG), 9), float(d / FT_M))
                 for p, d in zip(psi, dt, strict=True)]
    ax.set_xlim(0.0, 185.0)
    ax.set_title(f"Kalviste DT against heading change, {grid.alt_ft[alt_index]:,.0f} ft, "
                 f"{ac.name}\n(max-performance level turn, max A/B; "
                 f"{CONTROLS[grid.controls][1]})", fontsize=9)
    ax.set_xlabel("required heading change [deg]")
    ax.set_ylabel("DT [ft s]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return save(fig, out, "dt_heading", ("mach", "heading_change_deg", "dt_ft_s"), rows)


def fly_fixed_g_turns(ac: Aircraft, h_m: float, machs: np.ndarray, load_factors,
                      progress: bool = True, controls: str = "aircraft"
                      ) -> dict[float, np.ndarray]:
    """DT of 180-deg level turns at fixed N_z: one batch over (N_z, Mach), flown with
    ``controls``.

    A turn counts if N_z is available at entry and held within 0.05 g once reached.
    """
    n_grid, m_grid = np.meshgrid(np.asarray(load_factors, dtype=float), machs, indexing="ij")
    n_av, _ = load_factor_available(ac, np.full(m_grid.shape, h_m), m_grid)
    ok = n_grid <= n_av + 1e-9
    out = {float(n): np.full(machs.size, np.nan) for n in load_factors}
    if not np.any(ok):
        return out
    n_cmd = n_grid[ok]
    base = build_maneuver("level_turn", {"max_time_s": MAX_TIME_S, "duration_s": MAX_TIME_S,
                                         **controls_params(controls)})
    seg = L.Segment("turn", L.LevelBank(1), L.LoadFactor(n_cmd), L.Power(1.0), 0.0,
                    L.HeadingChange(math.pi), capture=True)
    man = dataclasses.replace(base, name="fixed_g_turn", segments=(seg,),
                              initial=Initial(throttle=1.0))
    cb, close = _progress("fixed-g turns", progress)
    try:
        run = fly(man, ac, MAP_DT_S, mach=m_grid[ok], altitude_ft=np.full(n_cmd.shape, h_m / FT_M),
                  progress=cb)
    finally:
        close()
    for b, (i, j) in enumerate(np.argwhere(ok)):
        h = run.single(b)
        pas = kalviste.point_and_shoot(h["time_s"], h["north_m"], h["east_m"], h["heading_rad"])
        nz = np.asarray(h["load_factor"])
        reached = np.flatnonzero(nz >= n_cmd[b] - 1e-6)
        held = reached.size and np.max(np.abs(nz[reached[0]:] - n_cmd[b])) <= 0.05
        out[float(n_grid[i, j])][j] = pas.dt_m_s if held else np.nan
    return out


def dt_mach_chart(ac: Aircraft, out: Path, h_m: float, machs: np.ndarray,
                  fixed: dict[float, np.ndarray], grid: CombatCycleGrid | None,
                  alt_index: int | None, controls: str = "aircraft") -> Path:
    """DT vs Mach with N_z contours (Fig. 47), and the max-performance turn."""
    fig, (ax,) = figure()
    rows = []
    for n, dt in fixed.items():
        ax.plot(machs, dt / FT_M, lw=1.0, marker=".", label=f"N_z {n:g}")
        rows += [("N_z", n, float(m), float(d / FT_M)) for m, d in zip(machs, dt, strict=True)
                 if np.isfinite(d)]
    if grid is not None and alt_index is not None:
        d = grid.dt_m_s[alt_index] / FT_M
        ax.plot(grid.machs, d, "k-", lw=2.0, label="max available N_z (combat cycle)")
        rows += [("max available", math.nan, float(m), float(x))
                 for m, x in zip(grid.machs, d, strict=True) if np.isfinite(x)]
    ax.set_title(f"Kalviste DT parameter, 180 deg level turns, {h_m / FT_M:,.0f} ft, {ac.name}"
                 f"\n{CONTROLS[controls][1]}", fontsize=9)
    ax.set_xlabel("initial Mach")
    ax.set_ylabel("DT [ft s]")
    ax.set_yscale("log")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    return save(fig, out, "dt_mach", ("series", "load_factor", "mach", "dt_ft_s"), rows)
