"""``agility correlate``: the study's tables, correlation, charts and report from bags alone."""

from __future__ import annotations

import sys
from pathlib import Path

from agility_sim.errors import AgilityError


def register(sub) -> None:
    p = sub.add_parser(
        "correlate", help="reduce recorded study runs into Tables 2-33, eq. 14 and Figs. 52-89",
        description="Offline, with no rerun: reduce every run under BAGDIR (written by "
                    "`agility study`), fit the slopes through the origin (R^2, residuals), "
                    "write the thesis's Tables 2-33 as Markdown and CSV beside the thesis's "
                    "values, the eq. 14 correlation and its bar charts, and a comparison "
                    "report (report.md, summary.json).")
    p.add_argument("bagdir", help="directory of run records/bags (agility study --bags)")
    p.add_argument("--out", required=True, metavar="DIR", help="output directory")
    p.add_argument("--no-charts", action="store_true", help="skip the PNG charts")
    p.add_argument("--recorded-metrics", action="store_true",
                   help="use the metrics recorded at run time instead of re-reducing")
    p.set_defaults(func=run)


def correlate(bags: Path, out: Path, charts: bool = True, reduce: bool = True,
              ids: set[str] | None = None):
    """Read, reduce and report; prints the headline numbers. Returns the Summary."""
    from agility_metrics.study.reduce import load_results
    from agility_metrics.study.report import build_report

    res, problems = load_results(bags, reduce=reduce, ids=ids)
    for p in problems:
        sys.stderr.write(f"agility correlate: {p}\n")
    if not res.records:
        raise AgilityError(f"{bags}: no study runs found (expected <run>/study_run.json)")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise AgilityError(f"{out}: cannot create: {exc.strerror}") from None
    s = build_report(res, out, charts=charts)
    print(f"runs: {s.runs} ({len(s.failed)} failed)")
    print(f"slope signs agree (Tables 3-6): {s.sign_agree}/{s.sign_cells} = "
          f"{100 * s.sign_fraction:.0f} % (target 80 %)")
    print(f"baseline trajectory outputs within 10 %: {s.baseline_within}/{s.baseline_cells}")
    print(f"report: {out / 'report.md'}")
    return s


def run(args) -> int:
    bags = Path(args.bagdir)
    if not bags.is_dir():
        raise AgilityError(f"{bags}: not a directory")
    correlate(bags, Path(args.out), charts=not args.no_charts, reduce=not args.recorded_metrics)
    return 0
