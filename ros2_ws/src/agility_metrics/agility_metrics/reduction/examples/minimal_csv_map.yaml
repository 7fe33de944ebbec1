# The least a CSV needs: time, altitude, one airspeed and a heading (or a ground track).
# Everything else (bank, N_z, gamma, P_s, ...) is derived from the kinematics and the
# standard atmosphere; thrust and throttle stay unavailable (no power-transition metrics).
name: GPS/air-data logger (minimal)
time: {column: t, units: s}
channels:
  altitude_m:        {column: alt_ft, units: ft}
  true_airspeed_mps: {column: tas_kt, units: kt}
  heading_rad:       {column: trk_deg, units: deg, unwrap: true}
