"""The correlation figures in the thesis's form: every metric on Figs. 55-85 (our subset
view beside it), the Appendix C legend codes, and the chart files."""

from __future__ import annotations

import csv

from agility_metrics.study.charts import draw_figure
from agility_metrics.study.correlate import (
    APPLICABLE_DESIGN,
    DESIGN_METRICS,
    control_label,
    figure_bars,
    figures,
)
from agility_metrics.study.report import figure_pairs, thesis_slopes, write_correlation


def _thesis_as_ours():
    from agility_metrics.study.fit import Fit

    return {k: Fit(v, 1.0, (), (), (), 5) for k, v in thesis_slopes().items()}


def test_appendix_c_figures_carry_every_metric():
    figs = {f.number: f for f in figures()}
    assert sorted(figs) == list(range(52, 90)) and len(figs) == 38
    for n in range(55, 86):
        assert figs[n].all_metrics and figs[n].mode is not None, n
    assert not figs[53].all_metrics  # the thesis's own applicable-only figure
    pairs = {f.number: (f, o, t) for f, o, t in figure_pairs(_thesis_as_ours())}
    f, o, t = pairs[59]
    assert [b.metric for b in o] == list(DESIGN_METRICS)
    assert [b.label for b in o][:3] == ["1a Herbst Axial", "1b Herbst Turn", "1c Herbst Pitch"]
    # our slopes are the thesis's here, so the required changes are equal bar for bar
    assert [b.required_pct for b in o] == [b.required_pct for b in t]
    sub = figure_bars(f.applicable_only(), {}, {})
    assert [b.metric for b in sub] == list(APPLICABLE_DESIGN[1])


def test_control_figures_use_the_thesis_legend_codes():
    assert control_label("pitch_agility_1s", "t1_g_onset") == "Ep1 Gon (Traj #1)"
    assert control_label("eidetics_torsional", "t2_roll_rate") == "Et Roll (Traj #2)"
    assert control_label("eidetics_axial", "t3_power_time") == "Ea Pow (Traj #3)"
    pairs = {f.number: o for f, o, _ in figure_pairs(_thesis_as_ours())}
    labels = [b.label for b in pairs[87]]
    assert labels == ["Ep1 Gon (Traj #1)", "Ep5 Gon (Traj #1)", "Et Roll (Traj #2)",
                      "Ep1 Gon (Traj #3)", "Ep5 Gon (Traj #3)", "Ea Pow (Traj #3)"]
    assert not any("[" in lab or "_" in lab for lab in labels)


def test_chart_files_and_applicable_column(tmp_path):
    pairs = figure_pairs(_thesis_as_ours())
    write_correlation(pairs, tmp_path, charts=False)
    rows = list(csv.DictReader((tmp_path / "correlation.csv").open()))
    fig59 = [r for r in rows if r["figure"] == "59"]
    assert len(fig59) == len(DESIGN_METRICS)
    assert {r["metric"] for r in fig59 if r["applicable"] == "1"} == set(APPLICABLE_DESIGN[1])
    f, o, t = next(p for p in pairs if p[0].number == 79)
    png = draw_figure(f, o, t, tmp_path / "charts" / "figure_79.png")
    assert png.stat().st_size > 10_000 and png.read_bytes()[:4] == b"\x89PNG"


def test_thesis_list_of_figures_against_what_is_drawn():
    from agility_metrics.study.figure_list import FIGURES, KINDS, chart_count

    assert [f.number for f in FIGURES] == list(range(1, 90))
    assert all(f.kind in KINDS for f in FIGURES)
    drawn, charts = chart_count()
    assert (drawn, charts) == (68, 69)  # Fig. 20 (pitch-capture time) is not drawn
    # every study file named is one that the report writes: Figs. 50-51 and 52-89
    study = {o.split(":", 1)[1] for f in FIGURES for o in f.ours if o.startswith("study:")}
    assert study == {f"figure_{n:02d}" for n in [50, 51, *(f.number for f in figures())]}


def test_figures_50_and_51_drawn(tmp_path):
    from agility_metrics.study.charts import draw_parametric
    from agility_metrics.study.layout import thesis_series

    a, b = draw_parametric(thesis_series, thesis_series, tmp_path / "f50.png",
                           tmp_path / "f51.png")
    assert a.read_bytes()[:4] == b"\x89PNG" and b.stat().st_size > 10_000
