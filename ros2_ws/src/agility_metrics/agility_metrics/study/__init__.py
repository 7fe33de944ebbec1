"""The thesis's study (Fox 1991, Ch. III, App. B-C): the parametric matrix, its runs, the
slope fits, the eq. 14 correlation, Tables 2-33, Figs. 50-89 and the comparison report.

Modules: thesis_tables (the parser of the transcribed tables, thesis_tables.txt, with
their reconstructed and duplicated cells), figure_list (the thesis's list of figures),
settings (what is flown per table), matrix (run specifications), headless / driver (flying
and recording), records (runs on disk, their bags through agility_metrics.bag), measure /
pointrows (each run's metrics), reduce / results (reading runs back, in the thesis's
units), fit / layout / correlate (slopes and eq. 14), compare / causes (slopes by sign and
magnitude; why a slope is far off), tables / charts / summary / report / report_md /
differences (outputs). No module imports ROS: a graph run's flyer is given to the driver by
the graph layer (agility_graph.study_run).
"""
