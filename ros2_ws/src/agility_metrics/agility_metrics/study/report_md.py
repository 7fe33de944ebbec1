"""The study report's Markdown (report.md) from a :class:`summary.Summary`."""

from __future__ import annotations

import math

from agility_metrics.study import compare
from agility_metrics.study.compare import BASELINE_TOLERANCE, SIGN_TARGET
from agility_metrics.study.differences import KNOWN_DIFFERENCES, TA_MAX_MACH_NOTE
from agility_metrics.study.results import ResultSet
from agility_metrics.study.settings import ALL_SETTINGS, TRAJECTORIES
from agility_metrics.study.summary import Summary
from agility_metrics.study.thesis_tables import CONTROL_COLUMNS


def fmt_value(v, spec=".1f") -> str:
    return "—" if v is None or (isinstance(v, float) and not math.isfinite(v)) else format(v, spec)


def _pct(t: dict, name: str) -> str:
    f = t[f"{name}_fraction"]
    den = t["nontrivial"] if name.startswith("within") else t["cells"]
    return f"{t[name]}/{den} ({100 * f:.0f} %)" if den else "—"


def _magnitude_targets(s: Summary) -> list[str]:
    if not s.slopes:
        return []
    p, r = s.slopes["printed"]["all"], s.slopes["reconstructed"]["all"]
    nd = s.slopes["printed"]["without_duplicates"]
    ok = p["within_25_fraction"] >= compare.MAGNITUDE_TARGET
    return [f"- Slope magnitudes: **{_pct(p, 'within_25')} within ±25 %**, {_pct(p, 'within_50')}"
            f" within ±50 % (goal >= {100 * compare.MAGNITUDE_TARGET:.0f} % within ±25 %: "
            f"{'met' if ok else 'NOT met'}); against the reconstructed thesis "
            f"{_pct(r, 'within_25')} and {_pct(r, 'within_50')}.",
            f"- Slope signs three ways: strict {_pct(p, 'sign_strict')}, 0.02 dead band "
            f"{_pct(p, 'sign_band')}, dead band without Table 6's duplicated cells "
            f"{_pct(nd, 'sign_band')}."]


def magnitude_markdown(s: Summary) -> list[str]:
    """The sign (strict, dead band) and magnitude (+-25 %, +-50 %) counts, and the far
    slopes with their causes."""
    if not s.slopes:
        return []
    head = ["| | Signs, strict | Signs, 0.02 dead band | Within ±25 % | Within ±50 % |",
            "|---|---|---|---|---|"]

    def row(name: str, t: dict) -> str:
        return (f"| {name} | {_pct(t, 'sign_strict')} | {_pct(t, 'sign_band')} | "
                f"{_pct(t, 'within_25')} | {_pct(t, 'within_50')} |")

    p, r = s.slopes["printed"], s.slopes["reconstructed"]
    lines = ["", "## Slopes by magnitude (Tables 3-6)", "",
             f"Magnitudes over the non-trivial thesis slopes (|a| >= {compare.ZERO_SLOPE}); "
             f"goal: {100 * compare.MAGNITUDE_TARGET:.0f} % within ±25 %. 'Reconstructed': "
             "against the thesis with its misprinted or lost cells reconstructed (below); "
             "'without duplicates': Table 6's trajectory-3 cells that repeat another column "
             "counted once.", "", *head,
             row("all, printed", p["all"]),
             row("without duplicates, printed", p["without_duplicates"]),
             row("all, reconstructed", r["all"]),
             row("without duplicates, reconstructed", r["without_duplicates"]),
             "", "By table and by metric family (against the thesis as printed):", "", *head]
    lines += [row(f"Table {n}", t) for n, t in p["by_table"].items()]
    lines += [row(f"{f} rows", t) for f, t in p["by_family"].items() if t["cells"]]
    lines += ["", f"Slopes outside ±50 % of the thesis's ({len(s.far_slopes)}), each with its "
              "cause (model: data the thesis does not give; thesis: its own tables disagree; "
              "ours: a choice or limitation of this reproduction):", "",
              "| Table | Row | Column | Thesis | Ours | Ours / thesis | Cause |",
              "|---|---|---|---|---|---|---|"]
    for f in s.far_slopes:
        views = "" if len(f["views"]) == 2 else f" ({f['views'][0]} only)"
        cause = f"{f['cause_kind']}: {f['cause']}" if f["cause"] else "**not explained**"
        lines.append(f"| {f['table']} | {f['key']} | {f['column']}{views} | {f['thesis']} | "
                     f"{fmt_value(f['ours'], '.3f')} | {fmt_value(f['ratio'], '.2f')} | {cause} |")
    return lines


def composite_markdown(s: Summary) -> list[str]:
    """Composite cells part by part, and the reconstructed cells against both values."""
    lines = []
    if s.composite:
        lines += ["", "## Composite cells, every part", "",
                  "| Table | Row | Part | Cells | Mean Δ % | Range Δ % |",
                  "|---|---|---|---|---|---|"]
        for c in s.composite:
            lines.append(f"| {c['table']} | {c['key']} | {c['name']} | {c['cells']} | "
                         f"{fmt_value(c['mean_diff_pct'], '+.1f')} | "
                         f"{fmt_value(c['min_diff_pct'], '+.1f')} to "
                         f"{fmt_value(c['max_diff_pct'], '+.1f')} |")
        lines += ["", TA_MAX_MACH_NOTE]
    if s.reconstructed_cells:
        lines += ["", "## Reconstructed thesis cells, ours against both values", "",
                  "| Table | Cell | Printed | Reconstructed | Ours | Δ % printed | "
                  "Δ % reconstructed | Evidence |", "|---|---|---|---|---|---|---|---|"]
        for r in s.reconstructed_cells:
            where = " / ".join(x for x in (r["key"], r["variation"], r["column"]) if x)
            lines.append(f"| {r['table']} | {where} | {r['printed']} | {r['reconstructed']:g} | "
                         f"{fmt_value(r['ours'], '.4g')} | {fmt_value(r['diff_printed_pct'])} | "
                         f"{fmt_value(r['diff_reconstructed_pct'])} | {r['evidence']} |")
    return lines


def report_markdown(res: ResultSet, s: Summary) -> str:
    ok_sign = s.sign_cells and s.sign_fraction >= SIGN_TARGET
    lines = ["# Study report: the thesis's Tables 2-33 reproduced", "",
             f"Runs: {s.runs} ({len(s.failed)} failed"
             + (f"; **{len(s.missing_runs)} missing: {', '.join(s.missing_runs)}**, so the "
                "tables leave their cells out (—)" if s.missing_runs else "")
             + "). Tables: `tables/table_NN.md` "
             "(ours, thesis, difference) and `.csv`; correlation: `correlation.md`, "
             "`charts/`.", "",
             "## Targets", "",
             f"- Slope signs (Tables 3-6): **{s.sign_agree}/{s.sign_cells} agree = "
             f"{100 * s.sign_fraction:.0f} %** (target >= {100 * SIGN_TARGET:.0f} %: "
             f"{'met' if ok_sign else 'NOT met'}). Slopes we could not compute: "
             f"{s.missing_slopes}.",
             *_magnitude_targets(s),
             f"- Baseline trajectory outputs within {100 * BASELINE_TOLERANCE:.0f} %: "
             f"**{s.baseline_within}/{s.baseline_cells}**.",
             f"- Chart formats of the thesis's list of figures drawn: "
             f"**{s.figures['drawn']}/{s.figures['charts']}** (this report's Figs. 50-89 and "
             f"`agility envelope`; not drawn: "
             f"{', '.join(f'Fig. {n}' for n in s.figures['not_drawn']) or 'none'}; the other "
             f"{s.figures['diagrams']} figures are diagrams).", "",
             "| Table | Slopes compared | Signs agree |", "|---|---|---|"]
    for n, (tot, ok) in sorted(s.sign_by_table.items()):
        lines.append(f"| {n} | {tot} | {ok} ({100 * ok / tot:.0f} %) |")
    for sec, (tot, ok) in sorted(s.sign_by_section.items()):
        lines.append(f"| {sec} rows | {tot} | {ok} ({100 * ok / tot:.0f} %) |")
    lines += magnitude_markdown(s)
    lines += composite_markdown(s)
    lines += ["", "## Baseline trajectory outputs", "",
              "| Table | Study | Output | Thesis | Ours | Δ % | within 10 % |",
              "|---|---|---|---|---|---|---|"]
    for b in s.baseline_rows:
        lines.append(f"| {b['table']} | {b['variation']} | {b['label']} | {b['thesis_text']} | "
                     f"{fmt_value(b['ours'], b['format'])} | {fmt_value(b['diff_pct'])} | "
                     f"{'yes' if b['within'] else '**no**'} |")
    mitchell = s.mitchell
    if mitchell:
        lines += ["", "## Mitchell's T_steer and T_roll", "",
                  "Defined by the thesis (Ch. I: the least time for a 180-deg level turn; the "
                  "least time to bank 90 deg about the velocity vector) but not tabulated. "
                  "T_steer: the metrics run's 180-deg max-performance level turn; T_roll: 90 "
                  "deg over the roll-rate limit at the available load factor.", "",
                  "| Trajectory | Mach | T_steer (s) | T_roll (s) |", "|---|---|---|---|"]
        lines += [f"| {r['trajectory']} | {r['mach']} | {fmt_value(r['t_steer_s'], '.2f')} | "
                  f"{fmt_value(r['t_roll_s'], '.3f')} |" for r in mitchell]
    lines += ["", "## Trajectory settings (what was flown for each table)", ""]
    for st in ALL_SETTINGS.values():
        lines.append(f"- `{st.name}`: {st.doc}; parameters {st.params}")
    lines += ["", "Trajectories: " + "; ".join(
        f"#{t.number} {t.name} = `{t.maneuver}` at M {t.mach}, {t.altitude_ft:,.0f} ft"
        for t in TRAJECTORIES.values()), ""]
    lines += ["## Why the reproduction differs where it does", ""]
    for title, text in KNOWN_DIFFERENCES:
        lines += [f"- **{title}.** {text}"]
    lines += ["", "## The thesis's own consistency", "",
              "Tables 3-6 recomputed from the thesis's Appendix B with the same fit: "
              f"{len(s.thesis_inconsistent)} printed slopes differ by more than 2 %:", ""]
    for d in s.thesis_inconsistent:
        lines.append(f"- Table {d['table']}, {d['key']} / {d['column']}: printed "
                     f"{d['printed']}, recomputed {d['recomputed']}")
    left = s.thesis_inconsistent_reconstructed
    lines += ["", f"With the reconstructed cells (both the slopes and their tables), "
              f"{len(left)} differ: " + "; ".join(
                  f"Table {d['table']} {d['key']} / {d['column']} ({d['printed']} vs "
                  f"{d['recomputed']})" for d in left) + "."]
    if s.failed:
        lines += ["", "## Failed runs", "", *[f"- {f}" for f in s.failed]]
    lines += ["", "## Columns of Table 6", "",
              ", ".join(f"`{k}` = trajectory {v[0]} {v[1]}" for k, v in CONTROL_COLUMNS.items()),
              ""]
    return "\n".join(lines)
