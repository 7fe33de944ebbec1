# State of the 3-DOF point-mass aircraft at one integration step.
# SI units throughout; position in a local flat-earth north-east-down frame whose
# origin is the run's start point; altitude positive up (REP-103 / REP-105 style).

# Limit and flag bits (bitwise OR in `flags`).
uint32 FLAG_LIFT_LIMITED = 1         # load factor clamped by C_Lmax * q * S / W
uint32 FLAG_G_LIMITED = 2            # load factor clamped by the structural limit n_max (on the normal load factor)
uint32 FLAG_ROLL_RATE_LIMITED = 4    # roll rate clamped by the roll-rate limit
uint32 FLAG_G_ONSET_LIMITED = 8      # load-factor rate clamped by the g-onset limit
uint32 FLAG_COMMAND_REJECTED = 16    # last command was malformed (NaN or out of range) and was clamped
uint32 FLAG_TABLE_CLAMPED = 32       # an aero or propulsion table was evaluated outside its axes (clamped)
uint32 FLAG_MACH_LIMIT = 64          # Mach limit reached: run ended
uint32 FLAG_GROUND = 128             # altitude reached zero: run ended
uint32 FLAG_ENDED = 256              # the run has ended (see flags above for why)
uint32 FLAG_LOW_SPEED = 512          # true airspeed fell below 10 m/s (or the state went non-finite): run ended

std_msgs/Header header               # stamp = run sim time (monotonic over the card) [s, ns]; frame_id = "ned"
uint32 maneuver_index                # index of the maneuver in the run's card, 0-based [-]
uint64 step                          # integration step index within the maneuver, 0 at its initial condition [-]
float64 time_s                       # sim time since the maneuver start [s]

float64 north_m                      # position north of the start point [m]
float64 east_m                       # position east of the start point [m]
float64 altitude_m                   # geometric altitude above sea level [m]
float64 true_airspeed_mps            # true airspeed V [m/s]
float64 calibrated_airspeed_mps      # calibrated airspeed [m/s]
float64 mach                         # Mach number [-]
float64 dynamic_pressure_pa          # dynamic pressure q [Pa]
float64 flight_path_angle_rad        # flight-path angle gamma, positive climbing [rad]
float64 heading_rad                  # heading (track) psi from north, clockwise, unwrapped [rad]
float64 bank_angle_rad               # bank angle mu about the velocity vector, right wing down positive [rad]
float64 roll_rate_rad_s              # bank-angle rate about the velocity vector [rad/s]
float64 angle_of_attack_rad          # angle of attack alpha [rad]
float64 pitch_angle_rad              # pitch attitude theta (zero sideslip) [rad]
float64 load_factor                  # load factor N_z = L/W in wind axes [-]
float64 normal_load_factor           # normal load factor (L + T sin alpha)/W, what turns the flight path [-]
float64 load_factor_rate_per_s       # rate of the load factor N_z over the last step [1/s]
float64 load_factor_available        # largest N_z: C_Lmax q S / W, or where the normal load factor reaches n_max [-]
float64 lift_n                       # lift L [N]
float64 drag_n                       # drag D, including speed brake [N]
float64 thrust_n                     # installed thrust T [N]
float64 weight_n                     # weight W [N]
float64 weight_rate_n_s              # dW/dt = -fuel flow * g [N/s]
float64 specific_energy_m            # h_e = h + V^2/(2 g) [m]
float64 specific_excess_power_mps    # P_s = dh_e/dt [m/s]
float64 throttle                     # engine power level: 0 idle, 0.5 MIL, 1 max afterburner [-]
float64 speedbrake                   # speed-brake position 0 (stowed) .. 1 (full) [-]
uint32 flags                         # FLAG_* bits [-]
