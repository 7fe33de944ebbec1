"""Charts of the model-based metrics (thesis Figs. 36-45, 48-49), vectorised over grids.

Every value comes from :mod:`agility_metrics.point_metrics` / :mod:`agility_metrics.point`,
the same functions as ``agility point``, so the charts and the command agree.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from agility_sim.aircraft import Aircraft
from agility_sim.atmosphere import atmosphere
from agility_sim.units import DEG_RAD as DEG
from agility_sim.units import FT_M, KT_MPS
from agility_sim.units import G0_MPS2 as G0

from agility_metrics.envelope.charts import contour_map, figure, grid_rows, save
from agility_metrics.point import level_forces, load_factor_available, sustained_load_factor
from agility_metrics.point_metrics import (
    axial_agility_point,
    herbst_point,
    torsional_agility_point,
)

NZ_CONTOURS = (2.0, 4.0, 6.0, 8.0, 10.0)


def _at_n(values, n, n_avail):
    """Mask values where the load factor n is not available."""
    return np.where(n <= n_avail + 1e-9, values, np.nan)


def herbst_chart(ac: Aircraft, out: Path, h_m: float, machs: np.ndarray) -> Path:
    """Herbst axial, turn and pitch agility vs Mach, N_z contours (Figs. 36-38)."""
    fig, axes = figure(3, 1, 7.5, 10.0)
    rows = []
    n_av, _ = load_factor_available(ac, h_m, machs)
    series = [(f"N_z {n:g}", np.full_like(machs, n)) for n in NZ_CONTOURS
              if n < ac.load_factor_max]
    series.append(("max available", n_av))
    for label, n in series:
        hb = herbst_point(ac, np.full_like(machs, h_m), machs, n)
        ok = n <= n_av + 1e-9
        vals = (_at_n(hb.axial_mps3 / FT_M, n, n_av), _at_n(hb.turn_rad_s2 / DEG, n, n_av),
                _at_n(hb.pitch_rad_s2 / DEG, n, n_av))
        style = {"lw": 2.0, "color": "k"} if label == "max available" else {"lw": 1.0}
        for ax, v in zip(axes, vals, strict=True):
            ax.plot(machs, v, label=label, **style)
        for j, m in enumerate(machs):
            if ok[j]:
                rows.append((label, float(n[j]), float(m), *(float(v[j]) for v in vals)))
    titles = ("Herbst axial agility (coordinated level turn)",
              "Herbst turn agility (coordinated level turn)",
              "Herbst pitch agility (wings-level pull through gamma = 0)")
    units = ("V'' [ft/s^3]", "psi'' [deg/s^2]", "gamma'' [deg/s^2]")
    for ax, title, unit in zip(axes, titles, units, strict=True):
        ax.set_title(f"{title}, {h_m / FT_M:,.0f} ft, {ac.name}")
        ax.set_xlabel("Mach")
        ax.set_ylabel(unit)
        ax.axhline(0.0, color="0.6", lw=0.5)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, ncol=3)
    return save(fig, out, "herbst_mach",
                ("series", "load_factor", "mach", "herbst_axial_ft_s3", "herbst_turn_deg_s2",
                 "herbst_pitch_deg_s2"), rows)


def torsional_mach_chart(ac: Aircraft, out: Path, h_m: float, machs: np.ndarray) -> Path:
    """Eidetics TA vs Mach with N_z contours (Fig. 39)."""
    fig, (ax,) = figure()
    h = np.full_like(machs, h_m)
    n_av, _ = load_factor_available(ac, h, machs)
    rows = []
    for n in NZ_CONTOURS:
        ta = torsional_agility_point(ac, h, machs, load_factor=np.full_like(machs, n))
        v = _at_n(ta.value_rad_s2 / DEG, n, n_av)
        ax.plot(machs, v, lw=1.0, label=f"N_z {n:g}")
        rows += [("N_z", n, float(m), float(x)) for m, x in zip(machs, v, strict=True)
                 if np.isfinite(x)]
    for label, sustained, style in (("instantaneous (max available N_z)", False, "k-"),
                                    ("sustained (P_s = 0)", True, "k--")):
        ta = torsional_agility_point(ac, h, machs, sustained=sustained)
        v = ta.value_rad_s2 / DEG
        ax.plot(machs, v, style, lw=2.0, label=label)
        rows += [(label, float(n), float(m), float(x))
                 for m, n, x in zip(machs, ta.load_factor, v, strict=True)]
    ax.set_title(f"Eidetics torsional agility, {h_m / FT_M:,.0f} ft, {ac.name} "
                 "(roll-capture model, Fig. 19)")
    ax.set_xlabel("Mach")
    ax.set_ylabel("TA = psi' / dt_c90 [deg/s^2]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return save(fig, out, "torsional_agility_mach",
                ("series", "load_factor", "mach", "ta_deg_s2"), rows)


def ps_torsional_chart(ac: Aircraft, out: Path, h_m: float, machs: np.ndarray) -> Path:
    """P_s vs Mach with TA contours (Fig. 40); the P_s = 0 line is sustained TA."""
    fig, (ax,) = figure()
    n_av, _ = load_factor_available(ac, h_m, machs)
    frac = np.linspace(0.0, 1.0, 40)
    nn = 1.0 + np.outer(frac, np.maximum(n_av - 1.0, 0.0))  # (n, Mach): 1 g .. available
    mm = np.broadcast_to(machs, nn.shape)
    hh = np.full(nn.shape, h_m)
    ps = level_forces(ac, hh, mm, nn).specific_excess_power_mps / FT_M
    ta = torsional_agility_point(ac, hh, mm, load_factor=nn).value_rad_s2 / DEG
    lines = ax.contour(mm, ps, ta, levels=12, cmap="plasma")
    ax.clabel(lines, fmt="%.2f", fontsize=7)
    for k in (0, len(frac) // 2, len(frac) - 1):
        ax.plot(machs, ps[k], color="0.5", lw=0.8, ls=":")
    ax.axhline(0.0, color="k", lw=1.5, label="P_s = 0 (sustained TA)")
    ax.plot([], [], color="0.5", ls=":", label="1 g, half and full available N_z")
    ax.set_title(f"Eidetics TA contours [deg/s^2] on P_s-Mach, {h_m / FT_M:,.0f} ft, max A/B")
    ax.set_xlabel("Mach")
    ax.set_ylabel("P_s [ft/s]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    rows = [(float(mm[i, j]), float(nn[i, j]), float(ps[i, j]), float(ta[i, j]))
            for i in range(nn.shape[0]) for j in range(nn.shape[1])]
    return save(fig, out, "ps_torsional_agility",
                ("mach", "load_factor", "ps_ft_s", "ta_deg_s2"), rows)


def torsional_map_chart(ac: Aircraft, out: Path, alt_ft: np.ndarray, machs: np.ndarray) -> Path:
    """Instantaneous and sustained TA on altitude-Mach (Figs. 41-42)."""
    mm, aa = np.meshgrid(machs, alt_ft)
    flyable = load_factor_available(ac, aa * FT_M, mm)[0] >= 1.0
    inst = torsional_agility_point(ac, aa * FT_M, mm).value_rad_s2 / DEG
    sust = torsional_agility_point(ac, aa * FT_M, mm, sustained=True).value_rad_s2 / DEG
    inst, sust = np.where(flyable, inst, np.nan), np.where(flyable, sust, np.nan)
    fig, axes = figure(1, 2, 12.0, 5.0)
    for ax, z, title in ((axes[0], inst, "instantaneous"), (axes[1], sust, "sustained")):
        contour_map(ax, mm, aa, z, "TA [deg/s^2]")
        ax.set_title(f"Eidetics {title} torsional agility, {ac.name}")
        ax.set_xlabel("Mach")
        ax.set_ylabel("altitude [ft]")
    return save(fig, out, "torsional_agility_alt_mach",
                ("altitude_ft", "mach", "ta_inst_deg_s2", "ta_sust_deg_s2"),
                grid_rows(alt_ft, machs, inst, sust))


def axial_map_chart(ac: Aircraft, out: Path, alt_ft: np.ndarray, machs: np.ndarray) -> Path:
    """Eidetics AA at 1 g on altitude-Mach (Fig. 43)."""
    mm, aa = np.meshgrid(machs, alt_ft)
    ax_ag = axial_agility_point(ac, aa * FT_M, mm)
    flyable = load_factor_available(ac, aa * FT_M, mm)[0] >= 1.0
    z = np.where(flyable, ax_ag.value_mps2 / FT_M, np.nan)
    fig, (ax,) = figure()
    contour_map(ax, mm, aa, z, "AA [ft/s^2]")
    ax.set_title(f"Eidetics axial agility (1 g, dt = {float(ax_ag.transition_time_s.flat[0]):.1f}"
                 f" s), {ac.name}")
    ax.set_xlabel("Mach")
    ax.set_ylabel("altitude [ft]")
    return save(fig, out, "axial_agility_alt_mach",
                ("altitude_ft", "mach", "aa_ft_s2", "delta_ps_ft_s"),
                grid_rows(alt_ft, machs, z, ax_ag.delta_ps_mps / FT_M))


def axial_mach_chart(ac: Aircraft, out: Path, h_m: float, alt_ft: np.ndarray,
                     machs: np.ndarray) -> Path:
    """AA vs Mach with altitude contours (Fig. 44) and N_z contours (Fig. 45)."""
    fig, axes = figure(1, 2, 12.0, 5.0)
    rows = []
    for a in alt_ft:
        h = np.full_like(machs, a * FT_M)
        n_av, _ = load_factor_available(ac, h, machs)
        v = np.where(n_av >= 1.0, axial_agility_point(ac, h, machs).value_mps2 / FT_M, np.nan)
        axes[0].plot(machs, v, label=f"{a:,.0f} ft")
        rows += [("altitude", float(a), 1.0, float(m), float(x))
                 for m, x in zip(machs, v, strict=True) if np.isfinite(x)]
    h = np.full_like(machs, h_m)
    n_av, _ = load_factor_available(ac, h, machs)
    for n in (1.0, 2.0, 4.0, 6.0, 8.0):
        v = _at_n(axial_agility_point(ac, h, machs, load_factor=n).value_mps2 / FT_M, n, n_av)
        axes[1].plot(machs, v, label=f"N_z {n:g}")
        rows += [("load_factor", h_m / FT_M, n, float(m), float(x))
                 for m, x in zip(machs, v, strict=True) if np.isfinite(x)]
    axes[0].set_title(f"Eidetics axial agility at 1 g, altitude contours, {ac.name}")
    axes[1].set_title(f"Eidetics axial agility, N_z contours, {h_m / FT_M:,.0f} ft")
    for ax in axes:
        ax.set_xlabel("Mach")
        ax.set_ylabel("AA [ft/s^2]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    return save(fig, out, "axial_agility_mach",
                ("contour", "altitude_ft", "load_factor", "mach", "aa_ft_s2"), rows)


def mcatee_map_chart(ac: Aircraft, out: Path, alt_ft: np.ndarray, machs: np.ndarray) -> Path:
    """McAtee 1-g acceleration contours on altitude-Mach (Fig. 48), KCAS/s."""
    mm, aa = np.meshgrid(machs, alt_ft)
    h = aa * FT_M
    one = level_forces(ac, h, mm, 1.0)
    accel = one.cas_per_tas * one.acceleration_mps2 / KT_MPS
    n_av, _ = load_factor_available(ac, h, mm)
    top = level_forces(ac, h, mm, n_av)
    bleed = top.cas_per_tas * top.acceleration_mps2 / KT_MPS
    accel = np.where(n_av >= 1.0, accel, np.nan)
    bleed = np.where(n_av >= 1.0, bleed, np.nan)
    fig, (ax,) = figure()
    contour_map(ax, mm, aa, accel, "1-g acceleration [KCAS/s]", cmap="RdYlGn")
    ax.set_title(f"McAtee 1-g acceleration (max A/B), {ac.name}")
    ax.set_xlabel("Mach")
    ax.set_ylabel("altitude [ft]")
    return save(fig, out, "mcatee_accel_alt_mach",
                ("altitude_ft", "mach", "accel_1g_kcas_s", "bleed_max_g_kcas_s"),
                grid_rows(alt_ft, machs, accel, bleed))


def doghouse_chart(ac: Aircraft, out: Path, h_m: float, machs: np.ndarray) -> Path:
    """The doghouse (turn rate vs Mach: P_s, N_z and radius contours) and McAtee's MCM 3-1
    format (bleed-rate contours on it), at one altitude (Figs. 10, 49)."""
    h = np.full_like(machs, h_m)
    v = machs * atmosphere(h_m).speed_of_sound_mps
    n_av, _ = load_factor_available(ac, h, machs)
    n_s = sustained_load_factor(ac, h, machs)
    itr = G0 * np.sqrt(np.maximum(n_av**2 - 1.0, 0.0)) / v / DEG
    str_ = G0 * np.sqrt(np.maximum(n_s**2 - 1.0, 0.0)) / v / DEG
    frac = np.linspace(0.0, 1.0, 50)
    nn = 1.0 + np.outer(frac, np.maximum(n_av - 1.0, 0.0))
    mm = np.broadcast_to(machs, nn.shape)
    vv = np.broadcast_to(v, nn.shape)
    rate = G0 * np.sqrt(nn**2 - 1.0) / vv / DEG
    lf = level_forces(ac, np.full(nn.shape, h_m), mm, nn)
    ps = lf.specific_excess_power_mps / FT_M
    bleed = lf.cas_per_tas * lf.acceleration_mps2 / KT_MPS
    fig, axes = figure(1, 2, 13.0, 5.5)
    top = np.nanmax(itr) * 1.1
    for ax in axes:
        ax.plot(machs, itr, "k-", lw=2.0, label="instantaneous (lift limit / n_max)")
        ax.plot(machs, str_, "k--", lw=1.5, label="sustained (P_s = 0)")
        for n in NZ_CONTOURS:
            ax.plot(machs, np.where(n <= n_av + 1e-9, G0 * np.sqrt(n * n - 1) / v / DEG, np.nan),
                    color="0.55", lw=0.6)
            k = int(np.nanargmin(np.where(n <= n_av + 1e-9, machs, np.inf))) \
                if np.any(n <= n_av + 1e-9) else None
            if k is not None:
                ax.annotate(f"{n:g} g", (machs[k], G0 * np.sqrt(n * n - 1) / v[k] / DEG),
                            fontsize=7, color="0.4")
        ax.set_xlabel("Mach")
        ax.set_ylabel("turn rate [deg/s]")
        ax.set_ylim(0.0, top)
        ax.grid(alpha=0.3)
    for r_ft in (1000.0, 2000.0, 4000.0, 8000.0):
        r_rate = v / (r_ft * FT_M) / DEG
        axes[0].plot(machs, r_rate, color="tab:blue", lw=0.6, ls=":")
        k = min(int(np.searchsorted(r_rate, 0.9 * top)), machs.size - 1)
        axes[0].annotate(f"R {r_ft:,.0f} ft", (machs[k], min(r_rate[k], 0.9 * top)),
                         fontsize=7, color="tab:blue")
    cs = axes[0].contour(mm, rate, ps, levels=np.arange(-1600.0, 1601.0, 200.0),
                         cmap="coolwarm_r", linewidths=0.9)
    axes[0].clabel(cs, fmt="%g", fontsize=7)
    axes[0].set_title(f"Doghouse, {h_m / FT_M:,.0f} ft, max A/B: P_s [ft/s] contours, "
                      "N_z and radius lines", fontsize=9)
    cb = axes[1].contour(mm, rate, bleed, levels=np.arange(-40.0, 41.0, 5.0),
                         cmap="coolwarm_r", linewidths=0.9)
    axes[1].clabel(cb, fmt="%g", fontsize=7)
    axes[1].set_title(f"McAtee turn rate with bleed-rate contours [KCAS/s], "
                      f"{h_m / FT_M:,.0f} ft", fontsize=9)
    axes[0].plot([], [], color="tab:blue", ls=":", label="constant radius")
    axes[0].plot([], [], color="0.55", lw=0.6, label="constant N_z")
    for ax in axes:
        ax.legend(fontsize=7, loc="upper left")
    rows = [("boundary", float(m), float(a), float(b), float(c), float(d), "", "", "")
            for m, a, b, c, d in zip(machs, n_av, itr, n_s, str_, strict=True)]
    rows += [("grid", float(mm[i, j]), float(nn[i, j]), float(rate[i, j]), "", "",
              float(ps[i, j]), float(bleed[i, j]),
              float(vv[i, j] ** 2 / (G0 * np.sqrt(nn[i, j] ** 2 - 1.0)) / FT_M)
              if nn[i, j] > 1.0 else "")
             for i in range(nn.shape[0]) for j in range(nn.shape[1])]
    return save(fig, out, "doghouse",
                ("kind", "mach", "load_factor", "turn_rate_deg_s", "load_factor_sustained",
                 "turn_rate_sustained_deg_s", "ps_ft_s", "cas_rate_kcas_s", "radius_ft"), rows)


#: Mach lines of McAtee's dynamic-speed-turn plot
DST_MACHS = (0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9)


def dst_data(ac: Aircraft, h_m: float, machs=DST_MACHS, points: int = 25):
    """McAtee's dynamic-speed-turn data at one altitude, max A/B: for each Mach, N_z from
    1 g to the available load factor; returns (mach, N_z, turn rate [deg/s], dV_CAS/dt
    [KCAS/s]) arrays of shape (len(machs), points)."""
    m = np.asarray(machs, dtype=float)
    n_av, _ = load_factor_available(ac, np.full_like(m, h_m), m)
    frac = np.linspace(0.0, 1.0, points)
    nn = 1.0 + np.outer(np.maximum(n_av - 1.0, 0.0), frac)
    mm = np.broadcast_to(m[:, None], nn.shape)
    v = mm * atmosphere(h_m).speed_of_sound_mps
    rate = G0 * np.sqrt(nn**2 - 1.0) / v / DEG
    lf = level_forces(ac, np.full(nn.shape, h_m), mm, nn)
    cas_rate = lf.cas_per_tas * lf.acceleration_mps2 / KT_MPS
    return mm, nn, rate, cas_rate


def dst_chart(ac: Aircraft, out: Path, h_m: float) -> Path:
    """McAtee's dynamic-speed-turn plot (the thesis's Fig. 10 format): turn rate against the
    rate of change of calibrated airspeed, one line per Mach from 1 g (the 1-g acceleration,
    zero turn rate) to the available load factor (the max-g bleed rate), N_z lines across."""
    mm, nn, rate, cas_rate = dst_data(ac, h_m)
    fig, (ax,) = figure(width=7.5, height=5.5)
    for i in range(mm.shape[0]):
        ax.plot(cas_rate[i], rate[i], lw=1.6, label=f"M {mm[i, 0]:.1f}")
        ax.plot(cas_rate[i, -1], rate[i, -1], "k.", ms=5)
    for n in NZ_CONTOURS:
        if n >= ac.load_factor_max + 1e-9:
            continue
        x = [np.interp(n, nn[i], cas_rate[i]) if nn[i, -1] >= n else np.nan
             for i in range(mm.shape[0])]
        y = [np.interp(n, nn[i], rate[i]) if nn[i, -1] >= n else np.nan
             for i in range(mm.shape[0])]
        ax.plot(x, y, color="0.55", lw=0.7, ls="--")
        k = next((i for i, v in enumerate(x) if np.isfinite(v)), None)
        if k is not None:
            ax.annotate(f"{n:g} g", (x[k], y[k]), fontsize=7, color="0.4")
    ax.axvline(0.0, color="k", lw=0.8)
    ax.set_xlabel("rate of change of airspeed dV_CAS/dt [KCAS/s] (bleed < 0 < accelerate)")
    ax.set_ylabel("turn rate [deg/s]")
    ax.set_title(f"McAtee dynamic-speed-turn plot, {ac.name}, {h_m / FT_M:,.0f} ft, max A/B"
                 "\n(dots: max-g bleed rate at the available load factor; dashed: "
                 "constant N_z)", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="lower left")
    rows = [(float(mm[i, j]), float(nn[i, j]), float(rate[i, j]), float(cas_rate[i, j]))
            for i in range(mm.shape[0]) for j in range(mm.shape[1])]
    return save(fig, out, "mcatee_dst", ("mach", "load_factor", "turn_rate_deg_s",
                                         "cas_rate_kcas_s"), rows)
