# Channel map of a legacy-simulator CSV export: ';'-separated, a units row, English units,
# heading 0..360 deg. The file: tools/make_reduce_examples.py.
name: legacy 6-DOF export (ft, kt, deg)
aircraft: f99a
time: {column: TIME, units: s}
channels:
  altitude_m:              {column: ALT, units: ft}
  calibrated_airspeed_mps: {column: KCAS, units: kt}
  true_airspeed_mps:       {column: KTAS, units: kt}
  mach:                    {column: MACH}
  bank_angle_rad:          {column: PHI, units: deg}
  pitch_angle_rad:         {column: THETA, units: deg}
  heading_rad:             {column: PSI, units: deg, unwrap: true}
  flight_path_angle_rad:   {column: GAMMA, units: deg}
  angle_of_attack_rad:     {column: ALPHA, units: deg}
  roll_rate_rad_s:         {column: P, units: deg/s}
  load_factor:             {column: NZ, units: g}
  north_m:                 {column: XN, units: ft}
  east_m:                  {column: YE, units: ft}
  throttle:                {column: PLA, units: "%"}
  thrust_n:                {column: THRUST, units: lbf}
  speedbrake:              {column: SPDBRK, units: "%"}
  weight_n:                {column: GW, units: lb}
