# One agility metric value, computed live from the state stream or offline from a bag.

uint8 SOURCE_LIVE = 0
uint8 SOURCE_OFFLINE = 1

std_msgs/Header header                   # stamp = run sim time at which the metric was completed [s, ns]
string name                              # unit-suffixed metric key, e.g. "dt_m_s"
float64 value                            # metric value in SI units (NaN when not valid) [see units]
string units                             # units of value, e.g. "m*s", "rad/s^2"
bool valid                               # false when the events or tolerances were not met
string reason                            # why not valid (empty when valid)
string maneuver                          # maneuver the metric came from
uint32 maneuver_index                    # index of that maneuver in the run's card, 0-based [-]
float64 mach                             # Mach number at the test-point condition [-]
float64 altitude_m                       # altitude at the test-point condition [m]
float64 load_factor                      # load factor at the test-point condition [-]
float64 window_start_s                   # metric window start, sim time since the maneuver start [s]
float64 window_end_s                     # metric window end, sim time since the maneuver start [s]
uint8 source                             # SOURCE_LIVE or SOURCE_OFFLINE
