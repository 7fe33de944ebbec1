# A maneuver-script event: start, phase change, capture, end, abort, or the end at a limit
# of the core (Mach, ground, speed: the next state, one step later at the same time, is
# the last, flagged FLAG_ENDED).

uint8 START = 0
uint8 PHASE = 1
uint8 CAPTURE = 2
uint8 END = 3
uint8 ABORT = 4
uint8 LIMIT = 5

std_msgs/Header header        # stamp = run sim time of the event [s, ns]
uint32 maneuver_index         # index of the maneuver in the run's card, 0-based [-]
uint64 step                   # simulation step of the event within the maneuver [-]
float64 time_s                # sim time since the maneuver start [s]
string maneuver               # maneuver name, e.g. "combat_cycle"
string phase                  # segment (phase) name, e.g. "turn", "unload"
uint8 event                   # START, PHASE, CAPTURE, END, ABORT or LIMIT
string reason                 # why: trigger that fired, or the abort cause (for people)
