"""Reduce recorded study runs: every run's outputs and metrics again from its time history.

``agility correlate`` uses this, so the tables come from the recorded data alone (the
aircraft model named in a run's metadata is loaded for the model-based point metrics at the
run's condition and design).
"""

from __future__ import annotations

from pathlib import Path

from agility_sim.aircraft import load_aircraft

from agility_metrics.study.measure import measure_run
from agility_metrics.study.records import FAILURE_RUN, RunRecord, list_runs, read_record
from agility_metrics.study.results import ResultSet
from agility_metrics.trajectory import trajectory_outputs


def reduce_record(rec: RunRecord, aircraft=None) -> RunRecord:
    """Recompute a record's trajectory outputs and metrics from its time history."""
    if rec.status == "failed" or not rec.history:
        return rec
    rec.outputs = trajectory_outputs(rec.history)
    rec.metrics = measure_run(rec, aircraft)
    return rec


def load_results(bags: str | Path, reduce: bool = True,
                 ids: set[str] | None = None) -> tuple[ResultSet, list[str]]:
    """Every run under ``bags`` (only ``ids`` if given), reduced; and the problems met."""
    problems: list[str] = []
    records: list[RunRecord] = []
    aircraft: dict[str, object] = {}
    for d in list_runs(bags):
        if ids is not None and d.name not in ids:
            continue
        try:
            rec = read_record(d, with_history=reduce)
        except (OSError, ValueError, KeyError) as exc:
            problems.append(f"{d}: unreadable run record ({exc}); skipped")
            continue
        if reduce and rec.status != "failed":
            try:
                if rec.aircraft not in aircraft:
                    aircraft[rec.aircraft] = load_aircraft(rec.aircraft)
                rec = reduce_record(rec, aircraft[rec.aircraft])
            except Exception as exc:  # noqa: BLE001 - one bad run is reported, not fatal
                problems.append(f"{d}: cannot reduce ({type(exc).__name__}: {exc})")
                rec.status, rec.reason = "failed", f"reduction failed: {exc}"
                rec.failure = FAILURE_RUN
        records.append(rec)
    return ResultSet(records), problems
