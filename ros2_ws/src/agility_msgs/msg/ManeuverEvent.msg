# A maneuver-script event: start, phase change, capture, end or abort.

uint8 START = 0
uint8 PHASE = 1
uint8 CAPTURE = 2
uint8 END = 3
uint8 ABORT = 4

std_msgs/Header header        # stamp = sim time of the event
uint64 step                   # simulation step of the event
string maneuver               # maneuver name, e.g. "combat_cycle"
string phase                  # segment (phase) name, e.g. "turn", "unload"
uint8 event                   # START, PHASE, CAPTURE, END or ABORT
string reason                 # why: trigger that fired, or the abort cause
