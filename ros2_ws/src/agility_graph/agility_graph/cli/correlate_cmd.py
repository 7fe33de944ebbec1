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
    p.add_argument("--json", action="store_true",
                   help="print the comparison (signs three ways, magnitudes within +-25 %% "
                        "and +-50 %% per table and metric family, baselines) as JSON")
    p.add_argument("--recorded-metrics", action="store_true",
                   help="use the metrics recorded at run time instead of re-reducing")
    p.set_defaults(func=run)


def correlate(bags: Path, out: Path, charts: bool = True, reduce: bool = True,
              ids: set[str] | None = None, as_json: bool = False):
    """Read, reduce and report; prints the headline numbers. Returns the Summary."""
    from agility_metrics.study.matrix import expected_run_ids
    from agility_metrics.study.reduce import load_results
    from agility_metrics.study.report import build_report

    res, problems = load_results(bags, reduce=reduce, ids=ids)
    for p in problems:
        sys.stderr.write(f"agility correlate: {p}\n")
    if not res.records:
        raise AgilityError(f"{bags}: no study runs found (expected <run>/study_run.json)")
    present = {r.spec.run_id for r in res.records}
    expected = sorted(ids) if ids is not None else expected_run_ids([r.spec for r in res.records])
    missing = [i for i in expected if i not in present]
    if missing:
        sys.stderr.write(f"agility correlate: warning: {len(missing)} runs of the study are "
                         f"missing, their table cells are not computed: {', '.join(missing)}\n")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise AgilityError(f"{out}: cannot create: {exc.strerror}") from None
    s = build_report(res, out, charts=charts, missing_runs=missing)
    if as_json:
        import json

        print(json.dumps(s.to_json(), indent=1, default=str))
        return s
    p, nd = s.slopes["printed"]["all"], s.slopes["printed"]["without_duplicates"]
    print(f"runs: {s.runs} ({len(s.failed)} failed, {len(missing)} missing)")
    print(f"slope signs agree (Tables 3-6): {s.sign_agree}/{s.sign_cells} = "
          f"{100 * s.sign_fraction:.0f} % (target 80 %)")
    print(f"slope signs, strict: {p['sign_strict']}/{p['cells']}; dead band without Table 6's "
          f"duplicates: {nd['sign_band']}/{nd['cells']}")
    print(f"slope magnitudes: {p['within_25']}/{p['nontrivial']} within 25 %, "
          f"{p['within_50']}/{p['nontrivial']} within 50 % (goal 85 % within 25 %)")
    print(f"baseline trajectory outputs within 10 %: {s.baseline_within}/{s.baseline_cells}")
    print(f"report: {out / 'report.md'}")
    return s


def run(args) -> int:
    bags = Path(args.bagdir)
    if not bags.is_dir():
        raise AgilityError(f"{bags}: not a directory")
    correlate(bags, Path(args.out), charts=not args.no_charts, reduce=not args.recorded_metrics,
              as_json=args.json)
    return 0
