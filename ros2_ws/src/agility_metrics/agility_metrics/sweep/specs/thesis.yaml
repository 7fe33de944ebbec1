# The thesis's parametric study as one sweep: the F-99A's T/W and W/S varied by
# -10, -5, +5, +10 % one at a time in four modes, and its control rates (g onset, roll
# rate, spool time) by -50, -25, +25, +50 %, each trajectory flown with the settings of
# its tables (agility_metrics.study.settings) and the metrics runs (the 180-deg combat
# cycle without control-rate limits) at each trajectory's initial condition.
# As in the study, each trajectory flies the variations of its tables (`only`): the design
# modes everywhere, g onset on trajectory 1's 10 g/s loop, roll rate on the scissors, the
# spool time on trajectory 3's idle start. Table 28's g-onset study varies the unload rate,
# a maneuver parameter rather than an aircraft-file factor, so it is not part of this
# spec (agility study flies it). Point metrics at the condition below (M 0.4).
name: thesis
aircraft: [f99a]
condition: {mach: 0.4, altitude_ft: 10000}
maneuvers:
  # Tables 23-25: unlimited g onset (100 g/s); trajectory 3 at max power, instant unload
  - {name: vertical_loop, label: t1, mach: 0.8, params: {g_onset_scale: 10}, only: &design
       [tw_w_fixed, tw_thrust_fixed, ws_w_fixed, ws_s_fixed]}
  # Table 27's roll-rate study flies Table 24's settings: one maneuver for both
  - {name: scissors, label: t2, mach: 0.4,
     params: {g_onset_scale: 10, reversals: 1, leg_heading_deg: 76},
     only: [tw_w_fixed, tw_thrust_fixed, ws_w_fixed, ws_s_fixed, roll_rate]}
  - {name: max_accel, label: t3, mach: 0.2728,
     params: {g_onset_scale: 10, initial_throttle: 1.0, unload_onset_g_s: 100}, only: *design}
  # Tables 26 and 28: the stated 10 g/s; idle -> max in the spool time, -2 g/s unload
  - {name: vertical_loop, label: t1_g_onset, mach: 0.8, only: [g_onset]}
  - {name: max_accel, label: t3_power, mach: 0.2728,
     params: {initial_throttle: 0.0, unload_onset_g_s: 2.0}, only: [power_time]}
  # metrics runs (Kalviste, Dorn): no control-rate limits
  - {name: combat_cycle, label: m1, mach: 0.8, params: {roll_rate_scale: 10, g_onset_scale: 10},
     only: *design}
  - {name: combat_cycle, label: m2, mach: 0.4, params: {roll_rate_scale: 10, g_onset_scale: 10},
     only: *design}
  - {name: combat_cycle, label: m3, mach: 0.2728,
     params: {roll_rate_scale: 10, g_onset_scale: 10}, only: *design}
point_metrics: all
parameters:
  # the four design modes (the thesis's % change of T/W or W/S)
  - {name: thrust_scale, label: tw_w_fixed, levels_pct: [-10, -5, 5, 10]}
  - {name: weight_scale, label: tw_thrust_fixed, inverse: true, levels_pct: [-10, -5, 5, 10]}
  - {name: wing_area_scale, label: ws_w_fixed, inverse: true, levels_pct: [-10, -5, 5, 10]}
  - {name: weight_scale, label: ws_s_fixed, levels_pct: [-10, -5, 5, 10]}
  # the control rates
  - {name: g_onset_scale, label: g_onset, levels_pct: [-50, -25, 25, 50]}
  - {name: roll_rate_scale, label: roll_rate, levels_pct: [-50, -25, 25, 50]}
  - {name: spool_time_scale, label: power_time, levels_pct: [-50, -25, 25, 50]}
design: {method: one_at_a_time}
run: {batch_size: 29, dt_s: 0.01}   # one partition: its 8 maneuvers are the tasks
