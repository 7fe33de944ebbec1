# Pilot inputs to the point-mass simulation, as in the thesis: roll angle or roll rate,
# g or g-onset, power level or power rate, speed brake. SI units.

uint8 ROLL_BANK_ANGLE = 0     # roll_value is a bank-angle command [rad], flown at the roll-rate limit
uint8 ROLL_RATE = 1           # roll_value is a roll-rate command [rad/s]
uint8 NORMAL_LOAD_FACTOR = 0  # normal_value is a load-factor command [-], flown at the g-onset limit
uint8 NORMAL_G_ONSET = 1      # normal_value is a load-factor rate command [1/s]
uint8 POWER_LEVEL = 0         # power_value is a power-level command 0..1 [-], flown with spool dynamics
uint8 POWER_RATE = 1          # power_value is a power-level rate command [1/s]

std_msgs/Header header        # stamp = run sim time the command applies from [s, ns]
uint32 maneuver_index         # maneuver of the card this command is for (lockstep handshake) [-]
uint64 step                   # simulation step this command is for (lockstep handshake) [-]
uint8 roll_mode               # ROLL_BANK_ANGLE or ROLL_RATE [-]
float64 roll_value            # [rad] or [rad/s], see roll_mode
uint8 normal_mode             # NORMAL_LOAD_FACTOR or NORMAL_G_ONSET [-]
float64 normal_value          # [-] or [1/s], see normal_mode
uint8 power_mode              # POWER_LEVEL or POWER_RATE [-]
float64 power_value           # [-] or [1/s], see power_mode
float64 speedbrake            # speed-brake command 0 (stowed) .. 1 (full) [-]
