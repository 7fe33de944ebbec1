# ruff: noqa: E501 - the transcribed tables keep the thesis's long rows on one line each
"""The thesis's Tables 2-33 (Fox 1991, Chapter III and Appendix B), transcribed.

The tables are kept as text in the thesis's own layout: the same rows, columns, printed
digits and units (ft, s, deg, KCAS). They were taken from the OCR text of the thesis
(``reference/000_c1bbbb03fe11b7d3.txt``, lines 637-1560); every departure from that text is
an ``@note`` of its table. The text is parsed once, at import, into :class:`ThesisTable`.

Format of ``_TEXT``:

``@table N kind=K [traj=T] [mach=M] | title | condition``
    kind: ``metric`` (Tables 2, 7-22), ``slopes`` (3-6), ``trajectory`` (23-28, 33),
    ``control`` (29-32). ``traj`` is the trajectory whose initial condition it belongs to.
``@note text``
    a remark on the table (an OCR loss, a thesis inconsistency).
``@block variation=V | header`` / ``@block metric=KEY scale=S units=U | header`` /
``@block section=metrics|trajectory | header``
    a block of rows under the thesis's header. In a ``metric=`` block (Dorn, Tables 17-19)
    the rows are the variations and ``scale`` is the printed factor (x 10^-5 etc.).
``@columns -10 -5 0 5 10`` or ``@columns key=label; key=label``
    the columns of this block and the following ones: variation levels in %, or the
    slope columns of Tables 3-6.
``key | label | units | cell cell ...``
    a row: its key (metric, trajectory output, or variation in a ``metric=`` block), the
    thesis's label and units, and its cells. ``-`` is the thesis's dash (no value), ``?``
    a cell lost in the OCR text, ``a/b`` or ``a/b/c`` a composite cell (Table 13's TR/M,
    Tables 14-16's M_end/M_corner V/Vc); the value of a composite cell is its first part
    for two parts and its last (the ratio) for three.
"""

from __future__ import annotations

from dataclasses import dataclass, field

LEVELS_DESIGN_PCT = (-10.0, -5.0, 0.0, 5.0, 10.0)
LEVELS_CONTROL_PCT = (-50.0, -25.0, 0.0, 25.0, 50.0)
DESIGN_MODES = ("tw_w_fixed", "tw_thrust_fixed", "ws_w_fixed", "ws_s_fixed")
CONTROL_MODES = ("g_onset", "roll_rate", "power_time")
#: the columns of Table 6: (trajectory, control-rate variation)
CONTROL_COLUMNS = {"t1_g_onset": (1, "g_onset"), "t2_roll_rate": (2, "roll_rate"),
                   "t3_g_onset": (3, "g_onset"), "t3_power_time": (3, "power_time")}
MODE_LABELS = {
    "tw_w_fixed": "T/W (Wt = 20000 lbs)", "tw_thrust_fixed": "T/W (Fn = const)",
    "ws_w_fixed": "W/S (Wt = 20000 lbs)", "ws_s_fixed": "W/S (S = 300 ft^2)",
    "g_onset": "G-onset rate", "roll_rate": "Roll rate", "power_time": "Power transition time",
}
#: Tables 3-5 belong to trajectories 1-3; their metrics are at that trajectory's initial Mach
SLOPE_TABLE_OF_TRAJECTORY = {1: 3, 2: 4, 3: 5}
CONTROL_SLOPE_TABLE = 6

_TEXT = r"""
@table 2 kind=metric traj=3 mach=0.2728 | Herbst's Agility Metrics | (ALT = 10000 ft, M = 0.2728)
@note Chapter III's example; the same numbers as Table 7.
@block variation=tw_w_fixed | ΔT/W - % WT = 20000 lbs (Baseline T/W = 1.66 @ sea level)
@columns -10 -5 0 5 10
herbst_turn | Turn (deg/sec^2) | deg/sec^2 | -0.7309  -0.8109  -0.8906  -0.9700  -1.0492
herbst_axial | Axial (ft/sec^3) | ft/sec^3 | 1.7164  1.8440  1.9628  2.0733  2.1768
herbst_pitch | Pitch (deg/sec^2) | deg/sec^2 | -0.3936  -0.4367  -0.4802  -0.5225  -0.5652
@block variation=tw_thrust_fixed | ΔT/W - % Thrust = constant (Baseline T/W = 1.66 @ sea level)
herbst_turn | Turn (deg/sec^2) | deg/sec^2 | -0.6830  -0.7846  -0.8906  -1.0008  -1.1169
herbst_axial | Axial (ft/sec^3) | ft/sec^3 | 1.5886  1.7709  1.9628  2.1628  2.3734
herbst_pitch | Pitch (deg/sec^2) | deg/sec^2 | -0.3357  -0.4058  -0.4802  -0.5593  -0.6451
@block variation=ws_w_fixed | ΔW/S - % WT = 20000 lbs (Baseline W/S = 66.7 lbs/ft^2)
herbst_turn | Turn (deg/sec^2) | deg/sec^2 | -0.9383  -0.9169  -0.8906  -0.8598  -0.8257
herbst_axial | Axial (ft/sec^3) | ft/sec^3 | 2.1173  2.0420  1.9628  1.8801  1.7976
herbst_pitch | Pitch (deg/sec^2) | deg/sec^2 | -0.5452  -0.5133  -0.4802  -0.4456  -0.4097
@block variation=ws_s_fixed | ΔW/S - % S = 300 ft^2 (Baseline W/S = 66.7 lbs/ft^2)
herbst_turn | Turn (deg/sec^2) | deg/sec^2 | -1.1434  -1.0070  -0.8906  -0.7894  -0.7008
herbst_axial | Axial (ft/sec^3) | ft/sec^3 | 2.4215  2.1736  1.9628  1.7798  1.6206
herbst_pitch | Pitch (deg/sec^2) | deg/sec^2 | -0.6645  -0.5637  -0.4802  -0.4091  -0.3477

@table 3 kind=slopes traj=1 mach=0.8 | Linear Curve Fits Between Metrics and Design Parameters (Traj #1) |
@note The Eidetics torsional slopes fit the sustained TA of Table 12 (0.307 recomputes), not the instantaneous one (0).
@block section=metrics | { (% ΔMetric) / ( 1 % ΔDesign Parameter) }
@columns tw_w_fixed=T/W (Wt = 20000 lbs); tw_thrust_fixed=T/W (Fn = const); ws_w_fixed=W/S (Wt = 20000 lbs); ws_s_fixed=W/S (S = 300 ft^2)
herbst_axial | Herbst's Axial Agility | - | -1.496  -4.401  2.843  4.342
herbst_turn | Herbst's Turn Agility | - | -1.413  -3.225  1.806  3.230
herbst_pitch | Herbst's Pitch Agility | - | -1.409  -3.228  1.809  3.228
eidetics_torsional_sust | Eidetics' Torsional Agility | - | 0.307  0.507  -0.198  -0.505
eidetics_axial | Eidetics' Axial Agility | - | 0.788  0.849  -0.063  -0.856
kalviste_dt | Kalviste's DT Parameter | - | 0.091  -0.376  0.487  0.248
kalviste_v_vc | Kalviste's V/Vc | - | 0.525  1.285  -0.720  -1.360
kalviste_cct | Kalviste's CCT | - | -1.024  -1.388  0.318  1.388
dorn_alat | Dorn's A _L.A.T. | - | 1.655  3.231  -1.505  -3.348
mcatee_turn_rate | McAtee's Turn Rate | - | 0.0  0.0  0.0  0.0
mcatee_bleed_rate | McAtee's Bleed Rate | - | -1.412  -3.248  1.453  3.239
mcatee_accel_rate | McAtee's Accel Rate | - | 1.178  0.831  0.140  -1.048
@block section=trajectory | { (% ΔTraj. Para.) / ( 1 % ΔDesign Parameter) }
distance | Distance | - | -0.0014  0.089  -0.076  -0.049
mach | Mach | - | 0.412  -0.009  0.467  0.046
time | Time | - | -0.173  -0.815  0.568  0.765
altitude | Altitude | - | 0.027  -0.057  0.082  0.050
energy | Energy | - | 0.194  0.140  0.053  -0.153

@table 4 kind=slopes traj=2 mach=0.4 | Linear Curve Fits Between Metrics and Design Parameters (Traj #2) |
@note The OCR text labels the bleed-rate row 'McAtee's Feed Rate'.
@block section=metrics | { (% ΔMetric) / ( 1 % ΔDesign Parameter) }
@columns tw_w_fixed=T/W (Wt = 20000 lbs); tw_thrust_fixed=T/W (Fn = const); ws_w_fixed=W/S (Wt = 20000 lbs); ws_s_fixed=W/S (S = 300 ft^2)
herbst_axial | Herbst's Axial Agility | - | 22.789  1.962  21.542  -1.993
herbst_turn | Herbst's Turn Agility | - | 23.019  2.054  21.551  -2.096
herbst_pitch | Herbst's Pitch Agility | - | 23.055  2.386  21.386  -2.429
eidetics_torsional_inst | Eidetics' Torsional Agility | - | 0.0  0.731  -0.732  -0.732
eidetics_axial | Eidetics' Axial Agility | - | 0.909  1.000  -0.091  -1.008
kalviste_dt | Kalviste's DT Parameter | - | -0.512  -2.176  1.414  2.095
kalviste_v_vc | Kalviste's V/Vc | - | 0.476  0.551  -0.073  -0.553
kalviste_cct | Kalviste's CCT | - | -0.885  -1.097  0.212  1.044
dorn_alat | Dorn's A _L.A.T. | - | 4.588  3.319  1.080  -3.247
mcatee_turn_rate | McAtee's Turn Rate | - | 0.0  1.070  -1.078  -1.078
mcatee_bleed_rate | McAtee's Bleed Rate | - | 23.015  0.997  22.199  -1.027
mcatee_accel_rate | McAtee's Accel Rate | - | 1.119  1.131  -0.012  -1.139
@block section=trajectory | { (% ΔTraj. Para.) / ( 1 % ΔDesign Parameter) }
distance | Distance | - | -0.081  -0.698  0.617  0.652
mach | Mach | - | 0.331  -0.236  0.568  0.232
time | Time | - | -0.288  -0.423  0.154  0.365
altitude | Altitude | - | 0.101  0.168  -0.067  -0.163
energy | Energy | - | 0.194  0.059  0.134  -0.056

@table 5 kind=slopes traj=3 mach=0.2728 | Linear Curve Fits Between Metrics and Design Parameters (Traj #3) |
@block section=metrics | { (% ΔMetric) / ( 1 % ΔDesign Parameter) }
@columns tw_w_fixed=T/W (Wt = 20000 lbs); tw_thrust_fixed=T/W (Fn = const); ws_w_fixed=W/S (Wt = 20000 lbs); ws_s_fixed=W/S (S = 300 ft^2)
herbst_axial | Herbst's Axial Agility | - | 1.172  1.999  -0.817  -2.033
herbst_turn | Herbst's Turn Agility | - | 1.787  2.434  -0.634  -2.477
herbst_pitch | Herbst's Pitch Agility | - | 1.787  3.216  -1.411  -3.283
eidetics_torsional_inst | Eidetics' Torsional Agility | - | 0.0  1.250  -1.252  -1.252
eidetics_axial | Eidetics' Axial Agility | - | 0.918  1.00  -0.082  -1.009
kalviste_dt | Kalviste's DT Parameter | - | -0.600  -2.263  1.560  2.195
kalviste_v_vc | Kalviste's V/Vc | - | 0.502  0.542  -0.044  -0.545
kalviste_cct | Kalviste's CCT | - | -0.435  -1.113  0.609  1.095
dorn_alat | Dorn's A _L.A.T. | - | -1.785  3.411  -5.437  -3.498
mcatee_turn_rate | McAtee's Turn Rate | - | 0.0  1.438  -1.447  -1.447
mcatee_bleed_rate | McAtee's Bleed Rate | - | 1.788  1.000  0.793  -1.009
mcatee_accel_rate | McAtee's Accel Rate | - | 1.185  1.225  -0.058  -1.255
@block section=trajectory | { (% ΔTraj. Para.) / ( 1 % ΔDesign Parameter) }
distance | Distance | - | -0.829  -0.835  0.0052  0.714
gamma | Gamma | - | -0.829  -0.829  0.0  0.745
time | Time | - | -0.872  -0.872  0.0  0.769
altitude | Altitude | - | 0.0514  0.0518  0.0  -0.0446

@table 6 kind=slopes | Linear Curve Fits Between Metrics and Control Rates (Traj #1-3) |
@note For trajectory 3 the two pitch rows appear swapped: Table 31's 1-s values fit to -2.263 and its 5-s values to -0.425. The power-rate column repeats the g-onset column for the Eidetics metrics.
@block section=metrics | { (% ΔMetric) / ( 1 % ΔControl Rate) }
@columns t1_g_onset=Trajectory #1 (G-onset Rate); t2_roll_rate=Trajectory #2 (Roll Rate); t3_g_onset=Trajectory #3 (G-onset Rate); t3_power_time=Trajectory #3 (Power Rate)
eidetics_torsional | Eidetics' Torsional Agility | - | -  1.00  -  -
eidetics_axial | Eidetics' Axial Agility | - | -  -  -1.280  -1.280
pitch_agility_1s | Eidetics' Pitch Agility (1 sec avg) | - | -0.880  -  -0.425  -0.425
pitch_agility_5s | Eidetics' Pitch Agility (5 sec avg.) | - | -0.126  -  -2.263  -2.263
@block section=trajectory | { (% ΔTraj. Para.) / ( 1 % ΔControl Rate) }
distance | Distance | - | -0.397  -0.098  -0.245  0.145
mach_gamma | Mach/Gamma | - | -0.039  0.116  0.863  0.387
time | Time | - | -0.080  -0.235  -0.258  0.213
altitude | Altitude | - | -0.016  -0.074  -0.033  -0.024
energy | Energy | - | -0.029  -0.023  -  -

@table 7 kind=metric traj=3 mach=0.2728 | Herbst Agility Metrics | (ALT = 10000 ft, M = 0.2728)
@block variation=tw_w_fixed | ΔT/W - % WT = 20000 lbs (Baseline T/W = 1.66 @ sea level)
@columns -10 -5 0 5 10
herbst_turn | Turn (deg/sec^2) | deg/sec^2 | -0.7309  -0.8109  -0.8906  -0.9700  -1.0492
herbst_axial | Axial (ft/sec^3) | ft/sec^3 | 1.7164  1.8440  1.9628  2.0733  2.1768
herbst_pitch | Pitch (deg/sec^2) | deg/sec^2 | -0.3936  -0.4367  -0.4802  -0.5225  -0.5652
@block variation=tw_thrust_fixed | ΔT/W - % Thrust = const (Baseline T/W = 1.66 @ sea level)
herbst_turn | Turn (deg/sec^2) | deg/sec^2 | -0.6830  -0.7846  -0.8906  -1.0008  -1.1169
herbst_axial | Axial (ft/sec^3) | ft/sec^3 | 1.5886  1.7709  1.9628  2.1628  2.3734
herbst_pitch | Pitch (deg/sec^2) | deg/sec^2 | -0.3357  -0.4058  -0.4802  -0.5593  -0.6451
@block variation=ws_w_fixed | ΔW/S - % WT = 20000 lbs (Baseline W/S = 66.7 lbs/ft^2)
herbst_turn | Turn (deg/sec^2) | deg/sec^2 | -0.9383  -0.9169  -0.8906  -0.8598  -0.8257
herbst_axial | Axial (ft/sec^3) | ft/sec^3 | 2.1173  2.0420  1.9628  1.8801  1.7976
herbst_pitch | Pitch (deg/sec^2) | deg/sec^2 | -0.5452  -0.5133  -0.4802  -0.4456  -0.4097
@block variation=ws_s_fixed | ΔW/S - % S = 300 ft^2 (Baseline W/S = 66.7 lbs/ft^2)
herbst_turn | Turn (deg/sec^2) | deg/sec^2 | -1.1434  -1.0070  -0.8906  -0.7894  -0.7008
herbst_axial | Axial (ft/sec^3) | ft/sec^3 | 2.4215  2.1736  1.9628  1.7798  1.6206
herbst_pitch | Pitch (deg/sec^2) | deg/sec^2 | -0.6645  -0.5637  -0.4802  -0.4091  -0.3477

@table 8 kind=metric traj=2 mach=0.4 | Herbst Agility Metrics | (ALT = 10000 ft, M = 0.4)
@block variation=tw_w_fixed | ΔT/W - % WT = 20000 lbs (Baseline T/W = 1.66 @ sea level)
@columns -10 -5 0 5 10
herbst_turn | Turn (deg/sec^2) | deg/sec^2 | .1120  .0130  -.0856  -.1840  -.2821
herbst_axial | Axial (ft/sec^3) | ft/sec^3 | -.4764  -.0560  .3488  .7384  1.1136
herbst_pitch | Pitch (deg/sec^2) | deg/sec^2 | .0863  .0102  -.0658  -.1415  -.2171
@block variation=tw_thrust_fixed | ΔT/W - % Thrust = const (Baseline T/W = 1.66 @ sea level)
herbst_turn | Turn (deg/sec^2) | deg/sec^2 | -.0635  -.0771  -.0856  -.0946  -.1037
herbst_axial | Axial (ft/sec^3) | ft/sec^3 | .2814  .3166  .3488  .3835  .4190
herbst_pitch | Pitch (deg/sec^2) | deg/sec^2 | -.0507  -.0580  -.0658  -.0739  -.0820
@block variation=ws_w_fixed | ΔW/S - % WT = 20000 lbs (Baseline W/S = 66.7 lbs/ft^2)
herbst_turn | Turn (deg/sec^2) | deg/sec^2 | .1394  .0146  -.0856  -.1664  -.2313
herbst_axial | Axial (ft/sec^3) | ft/sec^3 | -.5908  -.0635  .3488  .6708  .9205
herbst_pitch | Pitch (deg/sec^2) | deg/sec^2 | .1102  .0113  -.0658  -.1259  -.1730
@block variation=ws_s_fixed | ΔW/S - % S = 300 ft^2 (Baseline W/S = 66.7 lbs/ft^2)
herbst_turn | Turn (deg/sec^2) | deg/sec^2 | -.1061  -.0951  -.0856  -.0774  -.0701
herbst_axial | Axial (ft/sec^3) | ft/sec^3 | .4282  .3850  .3488  .3173  .2882
herbst_pitch | Pitch (deg/sec^2) | deg/sec^2 | -.0841  -.0744  -.0658  -.0583  -.0522

@table 9 kind=metric traj=1 mach=0.8 | Herbst Agility Metrics | (ALT = 10000 ft, M = 0.8)
@block variation=tw_w_fixed | ΔT/W - % WT = 20000 lbs (Baseline T/W = 1.66 @ sea level)
@columns -10 -5 0 5 10
herbst_turn | Turn (deg/sec^2) | deg/sec^2 | 1.034  0.970  0.906  0.842  0.778
herbst_axial | Axial (ft/sec^3) | ft/sec^3 | -6.798  -6.350  -5.906  -5.467  -5.031
herbst_pitch | Pitch (deg/sec^2) | deg/sec^2 | .9354  .8776  .8202  .7620  .7043
@block variation=tw_thrust_fixed | ΔT/W - % Thrust = const (Baseline T/W = 1.66 @ sea level)
herbst_turn | Turn (deg/sec^2) | deg/sec^2 | 1.219  1.064  0.906  0.769  0.636
herbst_axial | Axial (ft/sec^3) | ft/sec^3 | -8.934  -7.367  -5.906  -4.760  -3.739
herbst_pitch | Pitch (deg/sec^2) | deg/sec^2 | 1.1003  .9558  .8202  .6893  .5717
@block variation=ws_w_fixed | ΔW/S - % WT = 20000 lbs (Baseline W/S = 66.7 lbs/ft^2)
herbst_turn | Turn (deg/sec^2) | deg/sec^2 | 0.747  0.829  0.906  0.995  1.073
herbst_axial | Axial (ft/sec^3) | ft/sec^3 | -4.369  -5.136  -5.906  -6.842  -7.713
herbst_pitch | Pitch (deg/sec^2) | deg/sec^2 | .6714  .7433  .8202  .8934  .9673
@block variation=ws_s_fixed | ΔW/S - % S = 300 ft^2 (Baseline W/S = 66.7 lbs/ft^2)
herbst_turn | Turn (deg/sec^2) | deg/sec^2 | 0.607  0.762  0.906  1.057  1.191
herbst_axial | Axial (ft/sec^3) | ft/sec^3 | -3.525  -4.703  -5.906  -7.296  -8.640
herbst_pitch | Pitch (deg/sec^2) | deg/sec^2 | .5452  .6831  .8202  .9489  1.0742

@table 10 kind=metric traj=3 mach=0.2728 | Eidetics Agility Metrics | (ALT = 10000 ft, M = 0.2728)
@note The OCR text lost the +10 % cell of three torsional rows (marked ?). The W/S headers print 'ft^2' for lbs/ft^2.
@block variation=tw_w_fixed | ΔT/W - % WT = 20000 lbs (Baseline T/W = 1.66 @ sea level)
@columns -10 -5 0 5 10
eidetics_torsional_inst | Torsional (deg/sec^2) | deg/sec^2 | 2.484  2.484  2.484  2.484  2.484
eidetics_axial | Axial (ft/sec^2) | ft/sec^2 | 173.126  181.939  190.716  199.458  208.167
@block variation=tw_thrust_fixed | ΔT/W - % Thrust = const (Baseline T/W = 1.66 @ sea level)
eidetics_torsional_inst | Torsional (deg/sec^2) | deg/sec^2 | 2.159  2.325  2.484  2.635  ?
eidetics_axial | Axial (ft/sec^2) | ft/sec^2 | 171.645  181.177  190.716  200.243  209.787
@block variation=ws_w_fixed | ΔW/S - % WT = 20000 lbs (Baseline W/S = 66.7 ft^2)
eidetics_torsional_inst | Torsional (deg/sec^2) | deg/sec^2 | 2.812  2.643  2.484  2.333  ?
eidetics_axial | Axial (ft/sec^2) | ft/sec^2 | 192.387  191.541  190.716  189.949  189.266
@block variation=ws_s_fixed | ΔW/S - % S = 300 ft^2 (Baseline W/S = 66.7 ft^2)
eidetics_torsional_inst | Torsional (deg/sec^2) | deg/sec^2 | 2.812  2.643  2.484  2.333  ?
eidetics_axial | Axial (ft/sec^2) | ft/sec^2 | 211.934  200.781  190.716  181.623  173.399

@table 11 kind=metric traj=2 mach=0.4 | Eidetics Agility Metrics | (ALT = 10000 ft, M = 0.4)
@block variation=tw_w_fixed | ΔT/W - % WT = 20000 lbs (Baseline T/W = 1.66 @ sea level)
@columns -10 -5 0 5 10
eidetics_torsional_inst | Torsional (deg/sec^2) | deg/sec^2 | 3.530  3.530  3.530  3.530  3.530
eidetics_axial | Axial (ft/sec^2) | ft/sec^2 | 266.550  279.941  293.292  306.604  319.877
@block variation=tw_thrust_fixed | ΔT/W - % Thrust = const (Baseline T/W = 1.66 @ sea level)
eidetics_torsional_inst | Torsional (deg/sec^2) | deg/sec^2 | 3.262  3.399  3.530  3.656  3.778
eidetics_axial | Axial (ft/sec^2) | ft/sec^2 | 263.953  278.658  293.292  307.975  322.635
@block variation=ws_w_fixed | ΔW/S - % WT = 20000 lbs (Baseline W/S = 66.7 ft^2)
eidetics_torsional_inst | Torsional (deg/sec^2) | deg/sec^2 | 3.804  3.663  3.530  3.405  3.287
eidetics_axial | Axial (ft/sec^2) | ft/sec^2 | 296.173  294.693  293.292  292.034  290.817
@block variation=ws_s_fixed | ΔW/S - % S = 300 ft^2 (Baseline W/S = 66.7 ft^2)
eidetics_torsional_inst | Torsional (deg/sec^2) | deg/sec^2 | 3.804  3.663  3.530  3.405  3.287
eidetics_axial | Axial (ft/sec^2) | ft/sec^2 | 325.888  308.748  293.292  279.355  266.648

@table 12 kind=metric traj=1 mach=0.8 | Eidetics Agility Metrics | (ALT = 10000 ft, M = 0.8)
@block variation=tw_w_fixed | ΔT/W - % WT = 20000 lbs (Baseline T/W = 1.66 @ sea level)
@columns -10 -5 0 5 10
eidetics_torsional_inst | Torsional (Inst. deg/sec^2) | deg/sec^2 | 3.165  3.165  3.165  3.165  3.165
eidetics_torsional_sust | Torsional (Sust. deg/sec^2) | deg/sec^2 | 2.641  2.687  2.730  2.770  2.809
eidetics_axial | Axial (ft/sec^2) | ft/sec^2 | 557.639  581.536  605.419  629.289  653.147
@block variation=tw_thrust_fixed | ΔT/W - % Thrust = const (Baseline T/W = 1.66 @ sea level)
eidetics_torsional_inst | Torsional (Inst. deg/sec^2) | deg/sec^2 | 3.165  3.165  3.165  3.165  3.165
eidetics_torsional_sust | Torsional (Sust. deg/sec^2) | deg/sec^2 | 2.584  2.659  2.730  2.797  2.861
eidetics_axial | Axial (ft/sec^2) | ft/sec^2 | 554.396  579.374  605.419  631.261  656.888
@block variation=ws_w_fixed | ΔW/S - % WT = 20000 lbs (Baseline W/S = 66.7 ft^2)
eidetics_torsional_inst | Torsional (Inst. deg/sec^2) | deg/sec^2 | 3.165  3.165  3.165  3.165  3.165
eidetics_torsional_sust | Torsional (Sust. deg/sec^2) | deg/sec^2 | 2.786  2.757  2.730  2.703  2.678
eidetics_axial | Axial (ft/sec^2) | ft/sec^2 | 610.542  607.712  605.419  603.530  603.166
@block variation=ws_s_fixed | ΔW/S - % S = 300 ft^2 (Baseline W/S = 66.7 ft^2)
eidetics_torsional_inst | Torsional (Inst. deg/sec^2) | deg/sec^2 | 3.165  3.165  3.165  3.165  3.165
eidetics_torsional_sust | Torsional (Sust. deg/sec^2) | deg/sec^2 | 2.874  2.800  2.730  2.662  2.598
eidetics_axial | Axial (ft/sec^2) | ft/sec^2 | 662.710  632.633  605.419  580.597  558.970

@table 13 kind=metric | Comparison of Classic Turn Rate (TR) and Eidetics Turn Agility (TA) Metric | (ALT = 10000 ft)
@note Corner and TA-maximum values over a Mach sweep at 10,000 ft (no single trajectory).
@block variation=tw_w_fixed | ΔT/W - % WT = 20000 lbs (Baseline T/W = 1.66 @ sea level)
@columns -10 -5 0 5 10
classic_turn_rate_corner | TR/M_corner (deg/sec) | deg/sec | 26.65/.6395  26.65/.6395  26.65/.6395  26.65/.6395  26.65/.6395
eidetics_torsional_corner | TA/M_corner (deg/sec^2) | deg/sec^2 | 3.890/.6395  3.890/.6395  3.890/.6395  3.890/.6395  3.890/.6395
eidetics_torsional_max | TA_max/M_max (deg/sec^2) | deg/sec^2 | 3.901/.5958  3.901/.5958  3.901/.5958  3.901/.5958  3.901/.5958
@block variation=tw_thrust_fixed | ΔT/W - % Thrust = const (Baseline T/W = 1.66 @ sea level)
classic_turn_rate_corner | TR/M_corner (deg/sec) | deg/sec | 25.29/.6741  25.98/.6562  26.65/.6395  27.31/.6241  27.96/.6098
eidetics_torsional_corner | TA/M_corner (deg/sec^2) | deg/sec^2 | 3.703/.6741  3.798/.6562  3.890/.6395  3.979/.6241  4.067/.6098
eidetics_torsional_max | TA_max/M_max (deg/sec^2) | deg/sec^2 | 3.714/.6280  3.808/.6113  3.901/.5958  3.991/.5814  4.078/.5681
@block variation=ws_w_fixed | ΔW/S - % WT = 20000 lbs (Baseline W/S = 66.7 ft^2)
classic_turn_rate_corner | TR/M_corner (deg/sec) | deg/sec | 28.10/.6067  27.35/.6233  26.65/.6395  26.01/.6553  25.41/.6708
eidetics_torsional_corner | TA/M_corner (deg/sec^2) | deg/sec^2 | 4.086/.6067  3.984/.6233  3.890/.6395  3.802/.6553  3.721/.6708
eidetics_torsional_max | TA_max/M_max (deg/sec^2) | deg/sec^2 | 4.098/.5652  3.995/.5807  3.901/.5958  3.813/.6105  3.731/.6249
@block variation=ws_s_fixed | ΔW/S - % S = 300 ft^2 (Baseline W/S = 66.7 ft^2)
classic_turn_rate_corner | TR/M_corner (deg/sec) | deg/sec | 28.10/.6067  27.35/.6233  26.65/.6395  26.01/.6553  25.41/.6708
eidetics_torsional_corner | TA/M_corner (deg/sec^2) | deg/sec^2 | 4.086/.6067  3.984/.6233  3.890/.6395  3.802/.6553  3.721/.6708
eidetics_torsional_max | TA_max/M_max (deg/sec^2) | deg/sec^2 | 4.098/.5652  3.995/.5807  3.901/.5958  3.813/.6105  3.731/.6249

@table 14 kind=metric traj=3 mach=0.2728 | Kalviste's Performance Metrics | (ALT = 10000 ft, M 0.2728)
@block variation=tw_w_fixed | ΔT/W - % WT = 20000 lbs (Baseline T/W = 1.66 @ sea level)
@columns -10 -5 0 5 10
kalviste_dt | DT (ft-sec) | ft-sec | 29756  28748  28001  27075  26393
kalviste_v_vc | V/Vc | - | .3246/.6395/.5076  .3335/.6395/.5215  .3423/.6395/.5353  .3506/.6395/.5482  .3590/.6395/.5614
kalviste_cct | CCT (sec) | sec | 12.0  11.7  11.5  11.2  11.0
@block variation=tw_thrust_fixed | ΔT/W - % Thrust = const (Baseline T/W = 1.66 @ sea level)
kalviste_dt | DT (ft-sec) | ft-sec | 35392  31228  28001  25143  22592
kalviste_v_vc | V/Vc | - | .3408/.6741/.5056  .3414/.6562/.5203  .3423/.6395/.5353  .3430/.6241/.5496  .3436/.6098/.5635
kalviste_cct | CCT (sec) | sec | 12.9  12.1  11.5  10.9  10.3
@block variation=ws_w_fixed | ΔW/S - % WT = 20000 lbs (Baseline W/S = 66.7 ft^2)
kalviste_dt | DT (ft-sec) | ft-sec | 23573  25744  28001  30121  32305
kalviste_v_vc | V/Vc | - | .3261/.6067/.5375  .3343/.6233/.5363  .3423/.6395/.5353  .3499/.6553/.5340  .3574/.6708/.5328
kalviste_cct | CCT (sec) | sec | 10.7  11.1  11.5  11.8  12.1
@block variation=ws_s_fixed | ΔW/S - % S = 300 ft^2 (Baseline W/S = 66.7 ft^2)
kalviste_dt | DT (ft-sec) | ft-sec | 22127  24862  28001  31131  34359
kalviste_v_vc | V/Vc | - | .3437/.6067/.5665  .3429/.6233/.5501  .3423/.6395/.5353  .3415/.6553/.5211  .3408/.6708/.5081
kalviste_cct | CCT (sec) | sec | 10.2  10.8  11.5  12.1  12.7

@table 15 kind=metric traj=2 mach=0.4 | Kalviste's Performance Metrics | (ALT = 10000 ft, M = 0.4)
@block variation=tw_w_fixed | ΔT/W - % WT = 20000 lbs (Baseline T/W = 1.66 @ sea level)
@columns -10 -5 0 5 10
kalviste_dt | DT (ft-sec) | ft-sec | 27060  26369  25701  25055  24428
kalviste_v_vc | V/Vc | - | .3402/.6395/.5320  .3490/.6395/.5457  .3576/.6395/.5592  .3660/.6395/.5723  .3743/.6395/.5853
kalviste_cct | CCT (sec) | sec | 12.4  11.9  11.3  10.9  10.4
@block variation=tw_thrust_fixed | ΔT/W - % Thrust = const (Baseline T/W = 1.66 @ sea level)
kalviste_dt | DT (ft-sec) | ft-sec | 32172  28740  25701  23204  20963
kalviste_v_vc | V/Vc | - | .3558/.6741/.5278  .3567/.6562/.5436  .3576/.6395/.5592  .3584/.6241/.5743  .3594/.6098/.5894
kalviste_cct | CCT (sec) | sec | 12.7  12.0  11.3  10.8  10.2
@block variation=ws_w_fixed | ΔW/S - % WT = 20000 lbs (Baseline W/S = 66.7 ft^2)
kalviste_dt | DT (ft-sec) | ft-sec | 21666  23751  25701  27718  30050
kalviste_v_vc | V/Vc | - | .3419/.6067/.5635  .3498/.6233/.5612  .3576/.6395/.5592  .3652/.6553/.5573  .3725/.6708/.5553
kalviste_cct | CCT (sec) | sec | 11.1  11.2  11.3  11.4  11.6
@block variation=ws_s_fixed | ΔW/S - % S = 300 ft^2 (Baseline W/S = 66.7 ft^2)
kalviste_dt | DT (ft-sec) | ft-sec | 20717  23135  25701  28416  31538
kalviste_v_vc | V/Vc | - | .3596/.6067/.5927  .3584/.6233/.5750  .3576/.6395/.5592  .3568/.6553/.5445  .3559/.6708/.5306
kalviste_cct | CCT (sec) | sec | 10.2  10.8  11.3  11.9  12.6

@table 16 kind=metric traj=1 mach=0.8 | Kalviste's Performance Metrics | (ALT = 10000 ft, M = 0.8)
@block variation=tw_w_fixed | ΔT/W - % WT = 20000 lbs (Baseline T/W = 1.66 @ sea level)
@columns -10 -5 0 5 10
kalviste_dt | DT (ft-sec) | ft-sec | 24314  24222  24438  24439  24765
kalviste_v_vc | V/Vc | - | .4344/.6395/.6793  .4467/.6395/.6985  .4570/.6395/.7146  .4705/.6395/.7357  .4825/.6395/.7545
kalviste_cct | CCT (sec) | sec | 18.9  17.8  17.0  16.1  15.4
@block variation=tw_thrust_fixed | ΔT/W - % Thrust = const (Baseline T/W = 1.66 @ sea level)
kalviste_dt | DT (ft-sec) | ft-sec | 26899  25137  24438  24290  25028
kalviste_v_vc | V/Vc | - | .4346/.6741/.6447  .4452/.6562/.6785  .4570/.6395/.7146  .4766/.6241/.7637  .5072/.6098/.8317
kalviste_cct | CCT (sec) | sec | 19.4  18.0  17.0  15.8  14.6
@block variation=ws_w_fixed | ΔW/S - % WT = 20000 lbs (Baseline W/S = 66.7 ft^2)
kalviste_dt | DT (ft-sec) | ft-sec | 23958  23908  24438  25240  26267
kalviste_v_vc | V/Vc | - | .4740/.6067/.7813  .4637/.6233/.7439  .4570/.6395/.7146  .4545/.6553/.6936  .4546/.6708/.6777
kalviste_cct | CCT (sec) | sec | 16.3  16.7  17.0  17.2  17.4
@block variation=ws_s_fixed | ΔW/S - % S = 300 ft^2 (Baseline W/S = 66.7 ft^2)
kalviste_dt | DT (ft-sec) | ft-sec | 25344  24325  24438  25117  26463
kalviste_v_vc | V/Vc | - | .5161/.6067/.8507  .4776/.6233/.7662  .4570/.6395/.7146  .4455/.6553/.6798  .4367/.6708/.6510
kalviste_cct | CCT (sec) | sec | 14.3  15.8  17.0  18.0  19.1

@table 17 kind=metric traj=3 mach=0.2728 | Dorn's Large Amplitude Task Agility | (ALT = 10000 ft, M = 0.2728)
@block metric=dorn_inv_dt scale=1e-5 units=(ft-sec)^-1 | 1/DT Parameter - ×10^-5 (ft-sec)^-1
@columns -10 -5 0 5 10
tw_w_fixed | T/W WT = 20000 lbs | - | 3.361  3.479  3.571  3.693  3.789
tw_thrust_fixed | T/W Thrust = const | - | 2.825  3.202  3.571  3.977  4.426
ws_w_fixed | W/S WT = 20000 lbs | - | 4.242  3.884  3.571  3.320  3.095
ws_s_fixed | W/S S = 300 ft | - | 4.519  4.022  3.571  3.212  2.910
@block metric=dorn_ea scale=1 units=ft-sec | Energy Agility - (ft-sec)
tw_w_fixed | T/W WT = 20000 lbs | - | -3901.8  -4508.0  -5134.4  -5652.8  -6209.4
tw_thrust_fixed | T/W Thrust = const | - | -5781.6  -5397.2  -5134.4  -4857.2  -4568.1
ws_w_fixed | W/S WT = 20000 lbs | - | -3467.7  -4276.8  -5134.4  -5963.1  -6822.6
ws_s_fixed | W/S S = 300 ft | - | -4525.1  -4795.4  -5134.4  -5405.0  -5675.6
@block metric=dorn_alat scale=1e-9 units=(ft-sec)^-2 | Large Amplitude Task Agility - A_L.A.T. ×10^-9 (ft-sec)^-2
tw_w_fixed | T/W WT = 20000 lbs | - | -8.614  -7.717  -6.955  -6.533  -6.102
tw_thrust_fixed | T/W Thrust = const | - | -4.886  -5.933  -6.955  -8.188  -9.689
ws_w_fixed | W/S WT = 20000 lbs | - | -12.233  -9.082  -6.955  -5.568  -4.536
ws_s_fixed | W/S S = 300 ft | - | -9.987  -8.387  -6.955  -5.943  -5.127

@table 18 kind=metric traj=2 mach=0.4 | Dorn's Large Amplitude Task Agility | (ALT = 10000 ft, M = 0.4)
@block metric=dorn_inv_dt scale=1e-5 units=(ft-sec)^-1 | 1/DT Parameter - ×10^-5 (ft-sec)^-1
@columns -10 -5 0 5 10
tw_w_fixed | T/W WT = 20000 lbs | - | 3.695  3.792  3.891  3.991  4.094
tw_thrust_fixed | T/W Thrust = const | - | 3.108  3.479  3.891  4.310  4.770
ws_w_fixed | W/S WT = 20000 lbs | - | 4.616  4.210  3.891  3.608  3.328
ws_s_fixed | W/S S = 300 ft | - | 4.827  4.322  3.891  3.519  3.171
@block metric=dorn_ea scale=1 units=ft-sec | Energy Agility - (ft-sec)
tw_w_fixed | T/W WT = 20000 lbs | - | 7144.1  6067.4  5079.1  4169.1  3328.9
tw_thrust_fixed | T/W Thrust = const | - | 5730.6  5409.5  5079.1  4811.8  4535.7
ws_w_fixed | W/S WT = 20000 lbs | - | 6343.3  5759.6  5079.1  4391.0  3743.0
ws_s_fixed | W/S S = 300 ft | - | 4550.5  4816.0  5079.1  5343.5  5679.7
@block metric=dorn_alat scale=1e-9 units=(ft-sec)^-2 | Large Amplitude Task Agility - A_L.A.T. ×10^-9 (ft-sec)^-2
tw_w_fixed | T/W WT = 20000 lbs | - | 5.172  6.250  7.661  9.573  12.298
tw_thrust_fixed | T/W Thrust = const | - | 5.424  6.431  7.661  8.957  10.517
ws_w_fixed | W/S WT = 20000 lbs | - | 7.277  7.310  7.661  8.217  8.891
ws_s_fixed | W/S S = 300 ft | - | 10.608  8.974  7.661  6.586  5.583

@table 19 kind=metric traj=1 mach=0.8 | Dorn's Large Amplitude Task Agility | (ALT = 10000 ft, M = 0.8)
@block metric=dorn_inv_dt scale=1e-5 units=(ft-sec)^-1 | 1/DT Parameter - ×10^-5 (ft-sec)^-1
@columns -10 -5 0 5 10
tw_w_fixed | T/W WT = 20000 lbs | - | 4.113  4.128  4.092  4.092  4.038
tw_thrust_fixed | T/W Thrust = const | - | 3.718  3.978  4.092  4.117  3.996
ws_w_fixed | W/S WT = 20000 lbs | - | 4.174  4.183  4.092  3.962  3.807
ws_s_fixed | W/S S = 300 ft | - | 3.946  4.111  4.092  3.981  3.779
@block metric=dorn_ea scale=1 units=ft-sec | Energy Agility - (ft-sec)
tw_w_fixed | T/W WT = 20000 lbs | - | 88795  80976  75056  68159  62747
tw_thrust_fixed | T/W Thrust = const | - | 94204  83900  75056  64605  53022
ws_w_fixed | W/S WT = 20000 lbs | - | 65772  70607  75056  78248  80573
ws_s_fixed | W/S S = 300 ft | - | 50310  64149  75056  83634  92057
@block metric=dorn_alat scale=1e-10 units=(ft-sec)^-2 | Large Amplitude Task Agility - A_L.A.T. ×10^-10 (ft-sec)^-2
tw_w_fixed | T/W WT = 20000 lbs | - | 4.632  5.098  5.452  6.003  6.435
tw_thrust_fixed | T/W Thrust = const | - | 3.947  4.741  5.452  6.373  7.536
ws_w_fixed | W/S WT = 20000 lbs | - | 6.346  5.924  5.452  5.063  4.725
ws_s_fixed | W/S S = 300 ft | - | 7.843  6.409  5.452  4.760  4.105

@table 20 kind=metric traj=3 mach=0.2728 | McAtee's Metrics | (ALT = 10000 ft, M = 0.2728)
@block variation=tw_w_fixed | ΔT/W - % WT = 20000 lbs (Baseline T/W = 1.66 @ sea level)
@columns -10 -5 0 5 10
mcatee_turn_rate | Turn Rate (deg/sec) | deg/sec | 9.546  9.546  9.546  9.546  9.546
mcatee_bleed_rate | Bleed Rate max g (Kcas/sec) | Kcas/sec | 11.56  12.83  14.09  15.35  16.60
mcatee_accel_rate | Acceleration 1g (Kcas/sec) | Kcas/sec | 17.27  18.43  19.59  20.76  21.91
@block variation=tw_thrust_fixed | ΔT/W - % Thrust = const (Baseline T/W = 1.66 @ sea level)
mcatee_turn_rate | Turn Rate (deg/sec) | deg/sec | 8.139  8.851  9.546  10.221  10.886
mcatee_bleed_rate | Bleed Rate max g (Kcas/sec) | Kcas/sec | 12.68  13.38  14.09  14.79  15.50
mcatee_accel_rate | Acceleration 1g (Kcas/sec) | Kcas/sec | 17.13  18.37  19.59  20.81  21.91
@block variation=ws_w_fixed | ΔW/S - % WT = 20000 lbs (Baseline W/S = 66.7 ft^2)
mcatee_turn_rate | Turn Rate (deg/sec) | deg/sec | 11.035  10.260  9.546  8.883  8.272
mcatee_bleed_rate | Bleed Rate max g (Kcas/sec) | Kcas/sec | 12.84  13.50  14.09  14.61  15.08
mcatee_accel_rate | Acceleration 1g (Kcas/sec) | Kcas/sec | 19.71  19.65  19.59  19.54  19.48
@block variation=ws_s_fixed | ΔW/S - % S = 300 ft^2 (Baseline W/S = 66.7 ft^2)
mcatee_turn_rate | Turn Rate (deg/sec) | deg/sec | 11.035  10.260  9.546  8.883  8.272
mcatee_bleed_rate | Bleed Rate max g (Kcas/sec) | Kcas/sec | 15.65  14.83  14.09  13.42  12.80
mcatee_accel_rate | Acceleration 1g (Kcas/sec) | Kcas/sec | 22.28  20.87  19.59  18.43  17.35

@table 21 kind=metric traj=2 mach=0.4 | McAtee's Metrics | (ALT = 10000 ft, M = 0.4)
@block variation=tw_w_fixed | ΔT/W - % WT = 20000 lbs (Baseline T/W = 1.66 @ sea level)
@columns -10 -5 0 5 10
mcatee_turn_rate | Turn Rate (deg/sec) | deg/sec | 16.20  16.20  16.20  16.20  16.20
mcatee_bleed_rate | Bleed Rate max g (Kcas/sec) | Kcas/sec | -1.550  -.1813  1.186  2.549  3.909
mcatee_accel_rate | Acceleration 1g (Kcas/sec) | Kcas/sec | 18.57  19.74  20.91  22.08  23.25
@block variation=tw_thrust_fixed | ΔT/W - % Thrust = const (Baseline T/W = 1.66 @ sea level)
mcatee_turn_rate | Turn Rate (deg/sec) | deg/sec | 14.46  15.33  16.20  17.06  17.93
mcatee_bleed_rate | Bleed Rate max g (Kcas/sec) | Kcas/sec | 1.069  1.122  1.186  1.243  1.304
mcatee_accel_rate | Acceleration 1g (Kcas/sec) | Kcas/sec | 18.53  19.72  20.91  22.09  23.26
@block variation=ws_w_fixed | ΔW/S - % WT = 20000 lbs (Baseline W/S = 66.7 ft^2)
mcatee_turn_rate | Turn Rate (deg/sec) | deg/sec | 18.12  17.11  16.20  15.37  14.62
mcatee_bleed_rate | Bleed Rate max g (Kcas/sec) | Kcas/sec | -1.724  -.1927  1.186  2.423  3.550
mcatee_accel_rate | Acceleration 1g (Kcas/sec) | Kcas/sec | 20.93  20.92  20.91  20.90  20.88
@block variation=ws_s_fixed | ΔW/S - % S = 300 ft^2 (Baseline W/S = 66.7 ft^2)
mcatee_turn_rate | Turn Rate (deg/sec) | deg/sec | 18.12  17.11  16.20  15.37  14.62
mcatee_bleed_rate | Bleed Rate max g (Kcas/sec) | Kcas/sec | 1.319  1.246  1.186  1.125  1.075
mcatee_accel_rate | Acceleration 1g (Kcas/sec) | Kcas/sec | 23.52  22.15  20.91  19.78  18.75

@table 22 kind=metric traj=1 mach=0.8 | McAtee's Metrics | (ALT = 10000 ft, M = 0.8)
@block variation=tw_w_fixed | ΔT/W - % WT = 20000 lbs (Baseline T/W = 1.66 @ sea level)
@columns -10 -5 0 5 10
mcatee_turn_rate | Turn Rate (deg/sec) | deg/sec | 21.325  21.325  21.325  21.325  21.325
mcatee_bleed_rate | Bleed Rate 10g (Kcas/sec) | Kcas/sec | -22.68  -21.28  -19.87  -18.47  -17.07
mcatee_accel_rate | Acceleration 1g (Kcas/sec) | Kcas/sec | 19.13  20.41  21.69  22.97  24.24
@block variation=tw_thrust_fixed | ΔT/W - % Thrust = const (Baseline T/W = 1.66 @ sea level)
mcatee_turn_rate | Turn Rate (deg/sec) | deg/sec | 21.326  21.308  21.325  21.326  21.312
mcatee_bleed_rate | Bleed Rate 10g (Kcas/sec) | Kcas/sec | -26.76  -23.20  -19.87  -16.77  -13.84
mcatee_accel_rate | Acceleration 1g (Kcas/sec) | Kcas/sec | 19.43  20.56  21.69  22.81  23.94
@block variation=ws_w_fixed | ΔW/S - % WT = 20000 lbs (Baseline W/S = 66.7 ft^2)
mcatee_turn_rate | Turn Rate (deg/sec) | deg/sec | 21.310  21.325  21.325  21.309  21.324
mcatee_bleed_rate | Bleed Rate 10g (Kcas/sec) | Kcas/sec | -16.28  -18.07  -19.87  -21.68  -23.50
mcatee_accel_rate | Acceleration 1g (Kcas/sec) | Kcas/sec | 21.35  21.53  21.69  21.83  21.96
@block variation=ws_s_fixed | ΔW/S - % S = 300 ft^2 (Baseline W/S = 66.7 ft^2)
mcatee_turn_rate | Turn Rate (deg/sec) | deg/sec | 21.310  21.325  21.325  21.309  21.324
mcatee_bleed_rate | Bleed Rate 10g (Kcas/sec) | Kcas/sec | -13.21  -16.61  -19.87  -23.03  -26.09
mcatee_accel_rate | Acceleration 1g (Kcas/sec) | Kcas/sec | 24.19  22.87  21.69  20.61  19.64

@table 23 kind=trajectory traj=1 mach=0.8 | Trajectory Results - Traj #1 - Vertical Loop | (ALT = 10000 ft, M = 0.8)
@note The text repeats 'ΔW/S - % WT = 20000 lbs' over the fourth block; its values differ from the third and it is the S = 300 ft^2 mode.
@block variation=tw_w_fixed | ΔT/W - % WT = 20000 lbs (Baseline T/W = 1.66 @ sea level)
@columns -10 -5 0 5 10
distance | Down Range Distance (ft) | ft | 1439.7  1424.5  1402.6  1424.0  1439.4
mach | M_final | - | .4110  .4202  .4240  .4377  .4459
time | Time_mid (sec) | sec | 8.3  8.2  8.1  8.1  8.0
altitude | Altitude_mid (ft) | ft | 12909  12924  12940  12959  12979
energy | Ratio of Mid to Initial Energy | - | .7039  .7106  .7174  .7244  .7317
@block variation=tw_thrust_fixed | ΔT/W - % Thrust = const (Baseline T/W = 1.66 @ sea level)
distance | Down Range Distance (ft) | ft | 1462.0  1426.5  1402.6  1439.2  1486.8
mach | M_final | - | .4297  .4292  .4240  .4291  .4288
time | Time_mid (sec) | sec | 8.9  8.5  8.1  7.8  7.6
altitude | Altitude_mid (ft) | ft | 13075  12992  12940  12918  12926
energy | Ratio of Mid to Initial Energy | - | .7113  .7133  .7174  .7234  .7314
@block variation=ws_w_fixed | ΔW/S - % WT = 20000 lbs (Baseline W/S = 66.7 ft^2)
distance | Down Range Distance (ft) | ft | 1470.6  1435.7  1402.6  1422.5  1450.5
mach | M_final | - | .4101  .4199  .4240  .4374  .4509
time | Time_mid (sec) | sec | 7.7  7.9  8.1  8.4  8.6
altitude | Altitude_mid (ft) | ft | 12861  12893  12940  13001  13073
energy | Ratio of Mid to Initial Energy | - | .7157  .7159  .7174  .7196  .7233
@block variation=ws_s_fixed | ΔW/S - % S = 300 ft^2 (Baseline W/S = 66.7 ft^2)
distance | Down Range Distance (ft) | ft | 1507.6  1456.5  1402.6  1445.3  1496.2
mach | M_final | - | .4283  .4283  .4240  .4284  .4331
time | Time_mid (sec) | sec | 7.6  7.8  8.1  8.5  8.8
altitude | Altitude_mid (ft) | ft | 12931  12918  12940  12989  13058
energy | Ratio of Mid to Initial Energy | - | .7339  .7237  .7174  .7135  .7115

@table 24 kind=trajectory traj=2 mach=0.4 | Trajectory Results - Traj #2 - Scissors Maneuver | (ALT = 10000 ft, M = 0.4)
@note As Table 23: the fourth block is the S = 300 ft^2 mode (header repeated in the text).
@block variation=tw_w_fixed | ΔT/W - % WT = 20000 lbs (Baseline T/W = 1.66 @ sea level)
@columns -10 -5 0 5 10
distance | Radial Distance (ft) | ft | 3635  3610  3610  3580  3577
mach | M_final | - | .3263  .3318  .3374  .3430  .3486
time | Time_final (sec) | sec | 10.7  10.4  10.4  10.1  10.1
altitude | Altitude_final (ft) | ft | 10115  10174  10224  10275  10323
energy | Ratio of Final to Initial Energy | - | .9338  .9434  .9525  .9618  .9708
@block variation=tw_thrust_fixed | ΔT/W - % Thrust = const (Baseline T/W = 1.66 @ sea level)
distance | Radial Distance (ft) | ft | 3856  3733  3610  3489  3348
mach | M_final | - | .3461  .3415  .3374  .3335  .3302
time | Time_final (sec) | sec | 10.8  10.6  10.4  10.2  9.9
altitude | Altitude_final (ft) | ft | 10037  10134  10224  10308  10380
energy | Ratio of Final to Initial Energy | - | .9465  .9495  .9525  .9553  .9577
@block variation=ws_w_fixed | ΔW/S - % WT = 20000 lbs (Baseline W/S = 66.7 ft^2)
distance | Radial Distance (ft) | ft | 3365  3464  3610  3675  3816
mach | M_final | - | .3176  .3276  .3374  .3468  .3559
time | Time_final (sec) | sec | 10.2  10.2  10.4  10.3  10.5
altitude | Altitude_final (ft) | ft | 10291  10261  10224  10192  10154
energy | Ratio of Final to Initial Energy | - | .9395  .9462  .9525  .9590  .9651
@block variation=ws_s_fixed | ΔW/S - % S = 300 ft^2 (Baseline W/S = 66.7 ft^2)
distance | Radial Distance (ft) | ft | 3333  3462  3610  3729  3788
mach | M_final | - | .3294  .3335  .3374  .3413  .3451
time | Time_final (sec) | sec | 9.9  10.1  10.4  10.6  10.6
altitude | Altitude_final (ft) | ft | 10396  10308  10224  10138  10065
energy | Ratio of Final to Initial Energy | - | .9582  .9552  .9525  .9496  .9476

@table 25 kind=trajectory traj=3 mach=0.2728 | Trajectory Results - Traj #3 - Max Effort Acceleration  Δ100  KCAS | (ALT = 10000 ft, M = .2728, KCAS = 150)
@note As Table 23: the fourth block is the S = 300 ft^2 mode (header repeated in the text). Energy ratios are printed to 2 digits.
@block variation=tw_w_fixed | ΔT/W - % WT = 20000 lbs (Baseline T/W = 1.66 @ sea level)
@columns -10 -5 0 5 10
distance | Down Range Distance (ft) | ft | 1613.4  1541.5  1467.5  1437.8  1360.5
gamma | Flight Path Angle_final (deg) | deg | -20.6  -19.7  -18.8  -18.3  -17.4
time | Time_final (sec) | sec | 4.3  4.1  3.9  3.8  3.6
altitude | Altitude_final (ft) | ft | 9646  9677  9707  9721  9749
energy | Ratio of Final to Initial Energy | - | 1.17  1.18  1.18  1.18  1.18
@block variation=tw_thrust_fixed | ΔT/W - % Thrust = const (Baseline T/W = 1.66 @ sea level)
distance | Down Range Distance (ft) | ft | 1614.0  1541.9  1467.5  1437.4  1359.8
gamma | Flight Path Angle_final (deg) | deg | -20.6  -19.7  -18.8  -18.3  -17.4
time | Time_final (sec) | sec | 4.3  4.1  3.9  3.8  3.6
altitude | Altitude_final (ft) | ft | 9645  9677  9707  9721  9749
energy | Ratio of Final to Initial Energy | - | 1.18  1.18  1.18  1.18  1.18
@block variation=ws_w_fixed | ΔW/S - % WT = 20000 lbs (Baseline W/S = 66.7 ft^2)
distance | Down Range Distance (ft) | ft | 1466.7  1467.1  1467.5  1467.9  1468.3
gamma | Flight Path Angle_final (deg) | deg | -18.8  -18.8  -18.8  -18.8  -18.8
time | Time_final (sec) | sec | 3.9  3.9  3.9  3.9  3.9
altitude | Altitude_final (ft) | ft | 9707  9707  9707  9707  9707
energy | Ratio of Final to Initial Energy | - | 1.18  1.18  1.18  1.18  1.18
@block variation=ws_s_fixed | ΔW/S - % S = 300 ft^2 (Baseline W/S = 66.7 ft^2)
distance | Down Range Distance (ft) | ft | 1362.9  1438.2  1467.5  1542.8  1572.5
gamma | Flight Path Angle_final (deg) | deg | -17.4  -18.3  -18.8  -19.7  -20.2
time | Time_final (sec) | sec | 3.6  3.8  3.9  4.1  4.2
altitude | Altitude_final (ft) | ft | 9749  9721  9707  9677  9662
energy | Ratio of Final to Initial Energy | - | 1.18  1.18  1.18  1.18  1.18

@table 26 kind=trajectory traj=1 mach=0.8 | Trajectory Results - Traj #1 - Vertical Loop | (ALT = 10000 ft, M = 0.8)
@note Baseline differs from Table 23's: this study flies the stated 10 g/s onset limit.
@block variation=g_onset | ΔG-onset - % (Baseline G-onset = 10g/sec) WT = 20000 lbs
@columns -50 -25 0 25 50
distance | Down Range Distance (ft) | ft | 2450.4  2064.1  1869.4  1762.0  1673.8
mach | M_final | - | .4439  .4349  .4305  .4278  .4267
time | Time_mid (sec) | sec | 9.0  8.7  8.5  8.4  8.3
altitude | Altitude_mid (ft) | ft | 13245  13126  13071  13041  13020
energy | Ratio of Mid to Initial Energy | - | .7481  .7371  .7313  .7282  .7258

@table 27 kind=trajectory traj=2 mach=0.4 | Trajectory Results - Traj #2 - Scissors Maneuver | (ALT = 10000 ft, M = 0.4)
@block variation=roll_rate | ΔRoll Rate - % (Baseline Roll Rate = 80 deg/sec) WT = 20000 lbs
@columns -50 -25 0 25 50
distance | Radial Distance (ft) | ft | 3801  3711  3610  3505  3462
mach | M_final | - | .3055  .3293  .3374  .3434  .3472
time | Time_final (sec) | sec | 12.2  11.0  10.4  9.9  9.7
altitude | Altitude_final (ft) | ft | 10838  10390  10224  10106  10034
energy | Ratio of Final to Initial Energy | - | .9709  .9576  .9525  .9493  .9474

@table 28 kind=trajectory traj=3 mach=0.2728 | Trajectory Results - Traj #3 - Max Effort Acceleration  Δ100  KCAS | (ALT = 10000 ft, M = .2728, KCAS = 150)
@note Baselines differ from Table 25's and from each other: the g-onset study's 4.8 s against the power study's 6.2 s implies different power or onset settings.
@block variation=g_onset | ΔG-onset - % (Baseline G-onset = -2g/sec) WT = 20000 lbs
@columns -50 -25 0 25 50
distance | Down Range Distance (ft) | ft | 2163.8  1914.6  1809.0  1734.1  1699.9
gamma | Flight Path Angle_final (deg) | deg | -3.8  -8.7  -11.4  -12.9  -14.0
time | Time_final (sec) | sec | 5.8  5.1  4.8  4.6  4.5
altitude | Altitude_final (ft) | ft | 10178  10000  9916  9870  9835
energy | Ratio of Final to Initial Energy | - | 1.23  1.21  1.20  1.19  1.19
@block variation=power_time | ΔPower Transition Time - % (Baseline Transition Time = 4 sec) WT = 20000 lbs
@columns -50 -25 0 25 50
distance | Down Range Distance (ft) | ft | 1966.2  2022.1  2128.5  2194.2  2265.3
gamma | Flight Path Angle_final (deg) | deg | -16.8  -19.0  -21.3  -23.2  -25.0
time | Time_final (sec) | sec | 5.5  5.8  6.2  6.5  6.8
altitude | Altitude_final (ft) | ft | 9777  9724  9656  9603  9550
energy | Ratio of Final to Initial Energy | - | 1.19  1.18  1.18  1.17  1.16

@table 29 kind=control traj=1 mach=0.8 | Eidetics Agility Metrics For Traj #1 | (ALT = 10000 ft, M = 0.8)
@block variation=g_onset | ΔG-onset - % (Baseline G-onset = 10g/sec) WT = 20000 lbs
@columns -50 -25 0 25 50
pitch_rate_1s | Avg Pitch Rate (for 1 sec) | deg/sec | 16.1  23.7  29.5  31.7  33.2
pitch_agility_1s | Pitch Agility (time to 30 deg) | sec | 1.863  1.266  1.017  .9464  .9036
pitch_rate_5s | Avg Pitch Rate (for 5 sec) | deg/sec | 23.9  25.6  26.4  26.9  27.2
pitch_agility_5s | Pitch Agility (time to 30 deg) | sec | 1.255  1.171  1.136  1.116  1.104

@table 30 kind=control traj=2 mach=0.4 | Eidetics Agility Metrics For Traj #2 | (ALT = 10000 ft, M = 0.4)
@note The header reads 'ΔG-onset - %' but the variation is the roll rate (baseline 80 deg/s); time = 90/p.
@block variation=roll_rate | ΔG-onset - % (Baseline Roll Rate = 80 deg/sec) Turn Rate = 16.2 deg/sec, WT = 20000 lbs
@columns -50 -25 0 25 50
roll_time_90 | Time (sec) (roll to 90 deg) | sec | 2.25  1.50  1.125  .900  .750
eidetics_torsional | Turn Agility (deg/sec^2) | deg/sec^2 | 7.2  10.8  14.4  18.0  21.6

@table 31 kind=control traj=3 mach=0.2728 | Eidetics Agility Metrics For Traj #3 | (ALT = 10000 ft, M = 0.2728)
@block variation=g_onset | ΔG-onset - % (Baseline G-onset = -2g/sec) WT = 20000 lbs
@columns -50 -25 0 25 50
pitch_rate_1s | Avg Pitch Rate (for 1 sec) | deg/sec | -6.4  -14.5  -20.7  -25.0  -29.3
pitch_agility_1s | Pitch Agility (time to 30 deg) | sec | 4.688  2.069  1.449  1.200  1.024
pitch_rate_5s | Avg Pitch Rate (for 5 sec) | deg/sec | -6.12  -7.66  -8.42  -8.86  -9.16
pitch_agility_5s | Pitch Agility (time to 30 deg) | sec | 4.902  3.916  3.563  3.386  3.275

@table 32 kind=control traj=3 mach=0.2728 | Eidetics Agility Metrics For Traj #3 | (ALT = 10000 ft, M = 0.2728)
@note AA = ΔP_s / transition time with ΔP_s = 586.4 ft/s.
@block variation=power_time | ΔPower Rate - % (Baseline Transition Time = 4 sec) ΔP_s = 586.4 ft/sec, WT = 20000 lbs
@columns -50 -25 0 25 50
transition_time | Transition Time (sec) (P_s,max to P_s,min) | sec | 2  3  4  5  6
eidetics_axial | Axial Agility (ft/sec^2) | ft/sec^2 | 293.20  195.47  146.60  117.28  97.73

@table 33 kind=trajectory traj=3 mach=0.2728 | Trajectory Results - Traj #3 - Max Effort Acceleration  Δ100  KCAS | (ALT = 10000 ft, M = .2728, KCAS = 150)
@note Repeats Table 28 except gamma_final at +50 % (-14.6 here, -14.0 in Table 28).
@block variation=g_onset | ΔG-onset - % (Baseline G-onset = -2g/sec) WT = 20000 lbs
@columns -50 -25 0 25 50
distance | Down Range Distance (ft) | ft | 2163.8  1914.6  1809.0  1734.1  1699.9
gamma | Flight Path Angle_final (deg) | deg | -3.8  -8.7  -11.4  -12.9  -14.6
time | Time_final (sec) | sec | 5.8  5.1  4.8  4.6  4.5
altitude | Altitude_final (ft) | ft | 10178  10000  9916  9870  9835
energy | Ratio of Final to Initial Energy | - | 1.23  1.21  1.20  1.19  1.19
@block variation=power_time | ΔPower Transition Time - % (Baseline Transition Time = 4 sec) WT = 20000 lbs
@columns -50 -25 0 25 50
distance | Down Range Distance (ft) | ft | 1966.2  2022.1  2128.5  2194.2  2265.3
gamma | Flight Path Angle_final (deg) | deg | -16.8  -19.0  -21.3  -23.2  -25.0
time | Time_final (sec) | sec | 5.5  5.8  6.2  6.5  6.8
altitude | Altitude_final (ft) | ft | 9777  9724  9656  9603  9550
energy | Ratio of Final to Initial Energy | - | 1.19  1.18  1.18  1.17  1.16
"""


@dataclass(frozen=True)
class Row:
    """One printed row. ``values`` are floats in the thesis's printed units (None: no value)."""

    key: str  #: metric or output key (in a ``metric=`` block: the variation)
    label: str
    units: str
    cells: tuple[str, ...]  #: the cells as printed
    values: tuple[float | None, ...]
    parts: tuple[tuple[float, ...] | None, ...]  #: composite cells split, else None


@dataclass(frozen=True)
class Block:
    """Rows under one header. ``columns`` are level % (as text) or slope-column keys."""

    header: str
    columns: tuple[str, ...]
    column_labels: tuple[str, ...]
    rows: tuple[Row, ...]
    variation: str | None = None  #: the design/control variation of every row
    metric: str | None = None  #: Dorn blocks: the metric of every row (rows are variations)
    section: str | None = None  #: slope tables: "metrics" or "trajectory"
    scale: float = 1.0  #: printed value x scale = value in the units of ``units``
    units: str = ""

    @property
    def levels_pct(self) -> tuple[float, ...]:
        return tuple(float(c) for c in self.columns)

    def entries(self):
        """(metric, variation, row) for each row, whichever way the block is keyed."""
        for r in self.rows:
            if self.metric is not None:
                yield self.metric, r.key, r
            else:
                yield r.key, self.variation, r


@dataclass(frozen=True)
class ThesisTable:
    number: int
    kind: str
    title: str
    condition: str
    blocks: tuple[Block, ...]
    trajectory: int | None = None
    mach: float | None = None
    notes: tuple[str, ...] = field(default_factory=tuple)

    def row(self, metric: str, variation: str | None = None) -> tuple[Block, Row]:
        """The (block, row) of ``metric`` under ``variation`` (the first match)."""
        for b in self.blocks:
            for m, v, r in b.entries():
                if m == metric and (variation is None or v == variation):
                    return b, r
        raise KeyError(f"Table {self.number}: no row {metric!r} for {variation!r}")

    def keys(self) -> list[tuple[str, str | None]]:
        """(metric, variation) of every row, in print order (duplicates kept once)."""
        seen: list[tuple[str, str | None]] = []
        for b in self.blocks:
            for m, v, _ in b.entries():
                if (m, v) not in seen:
                    seen.append((m, v))
        return seen


def _cell(text: str) -> tuple[float | None, tuple[float, ...] | None]:
    if text in ("-", "?"):
        return None, None
    if "/" in text:
        parts = tuple(float(p) for p in text.split("/"))
        return (parts[-1] if len(parts) == 3 else parts[0]), parts
    return float(text), None


def _attrs(text: str) -> dict[str, str]:
    return dict(item.split("=", 1) for item in text.split())


def _parse(text: str) -> dict[int, ThesisTable]:
    tables: dict[int, ThesisTable] = {}
    cur: dict | None = None
    blocks: list[dict] = []
    columns: tuple[tuple[str, ...], tuple[str, ...]] = ((), ())

    def close() -> None:
        if cur is None:
            return
        built = tuple(Block(b["header"], b["columns"][0], b["columns"][1], tuple(b["rows"]),
                            b.get("variation"), b.get("metric"), b.get("section"),
                            float(b.get("scale", 1.0)), b.get("units", "")) for b in blocks)
        tables[cur["number"]] = ThesisTable(cur["number"], cur["kind"], cur["title"],
                                            cur["condition"], built, cur.get("traj"),
                                            cur.get("mach"), tuple(cur["notes"]))

    for raw in text.strip().splitlines():
        line = raw.strip()
        if not line:
            continue
        if line.startswith("@table "):
            close()
            head, title, condition = (p.strip() for p in line[7:].split("|"))
            num, *rest = head.split()
            a = _attrs(" ".join(rest))
            cur = {"number": int(num), "kind": a["kind"], "title": title,
                   "condition": condition, "notes": [],
                   "traj": int(a["traj"]) if "traj" in a else None,
                   "mach": float(a["mach"]) if "mach" in a else None}
            blocks = []
            columns = ((), ())
        elif line.startswith("@note "):
            cur["notes"].append(line[6:])
        elif line.startswith("@block "):
            head, header = line[7:].split("|", 1)
            blocks.append({**_attrs(head), "header": header.strip(), "rows": [],
                           "columns": columns})
        elif line.startswith("@columns "):
            body = line[9:]
            if "=" in body:
                pairs = [p.split("=", 1) for p in body.split(";")]
                columns = (tuple(k.strip() for k, _ in pairs), tuple(v.strip() for _, v in pairs))
            else:
                columns = (tuple(body.split()), tuple(body.split()))
            blocks[-1]["columns"] = columns
        else:
            key, label, units, cells = (p.strip() for p in line.split("|"))
            toks = tuple(cells.split())
            b = blocks[-1]
            if len(toks) != len(b["columns"][0]):
                raise ValueError(f"thesis table {cur['number']}: row {key!r} has {len(toks)} "
                                 f"cells for {len(b['columns'][0])} columns")
            vals, parts = zip(*(_cell(t) for t in toks), strict=True)
            b["rows"].append(Row(key, label, "" if units == "-" else units, toks, vals, parts))
    close()
    return tables


TABLES: dict[int, ThesisTable] = _parse(_TEXT)


def thesis_table(number: int) -> ThesisTable:
    """Thesis Table ``number`` (2-33)."""
    try:
        return TABLES[number]
    except KeyError:
        raise KeyError(f"the thesis has no Table {number} here (2-33)") from None


def thesis_series(number: int, metric: str, variation: str) -> tuple[float | None, ...]:
    """The printed values of ``metric`` under ``variation`` in Table ``number`` (by level)."""
    return thesis_table(number).row(metric, variation)[1].values


def thesis_slope(number: int, key: str, column: str) -> float | None:
    """A slope of Tables 3-6: row ``key`` (metric or trajectory output), column key."""
    t = thesis_table(number)
    for b in t.blocks:
        for r in b.rows:
            if r.key == key:
                return r.values[b.columns.index(column)]
    raise KeyError(f"Table {number}: no slope row {key!r}")
