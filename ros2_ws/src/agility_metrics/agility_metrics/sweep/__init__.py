"""Design-space sweeps: a YAML spec of aircraft, parameter ranges, a design of experiments,
maneuvers and point metrics, flown in vectorised batches on Dask, written to Parquet and
analysed (slopes, linear and Sobol sensitivities, metric x trajectory correlations).

Modules: :mod:`spec` (the spec and its validation), :mod:`design` (the designs),
:mod:`tasks` (one batch of designs flown and measured), :mod:`run` (partitions, Dask,
resume, output files), :mod:`analysis`, :mod:`charts` and :mod:`report`.
"""
