# Channel map of a foreign flight-test bag (rosbag2/MCAP) with its own message types.
# The bag (fti_msgs/AirData, Inertial, Loads, Engine): make one from a checkout with
#   tools/env.sh python tools/make_reduce_examples.py DIR
name: FTI bag (fti_msgs, English units)
aircraft: f99a
time: header                      # header.stamp of each message (epoch time)
channels:
  altitude_m:              {topic: /fti/air_data, field: pressure_altitude_ft, units: ft}
  calibrated_airspeed_mps: {topic: /fti/air_data, field: kcas, units: kt}
  true_airspeed_mps:       {topic: /fti/air_data, field: ktas, units: kt}
  mach:                    {topic: /fti/air_data, field: mach_number}
  bank_angle_rad:          {topic: /fti/ins, field: roll_deg, units: deg}
  pitch_angle_rad:         {topic: /fti/ins, field: pitch_deg, units: deg}
  heading_rad:             {topic: /fti/ins, field: true_heading_deg, units: deg, unwrap: true}
  flight_path_angle_rad:   {topic: /fti/ins, field: flight_path_deg, units: deg}
  roll_rate_rad_s:         {topic: /fti/ins, field: roll_rate_dps, units: deg/s}
  north_m:                 {topic: /fti/ins, field: position_ned_ft.x, units: ft}
  east_m:                  {topic: /fti/ins, field: position_ned_ft.y, units: ft}
  load_factor:             {topic: /fti/loads, field: nz_g, units: g}
  angle_of_attack_rad:     {topic: /fti/loads, field: alpha_deg, units: deg}
  throttle:                {topic: /fti/engine, field: pla_deg, range: [18.0, 130.0]}  # idle..max A/B
  thrust_n:                {topic: /fti/engine, field: thrust_lbf, units: lbf}
  speedbrake:              {topic: /fti/engine, field: speedbrake_pct, units: "%"}
  weight_n:                {topic: /fti/engine, field: gross_weight_lb, units: lb}
