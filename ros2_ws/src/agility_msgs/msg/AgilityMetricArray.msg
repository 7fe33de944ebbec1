# All metrics one metric node computed for one maneuver, published once when the maneuver
# completes (END, ABORT or LIMIT). It marks that node's metrics of that maneuver as complete.

std_msgs/Header header                   # stamp = run sim time at which the maneuver completed [s, ns]
string node                              # name of the metric node that computed them
string maneuver                          # maneuver name
uint32 maneuver_index                    # index of that maneuver in the run's card, 0-based [-]
agility_msgs/AgilityMetric[] metrics     # the metrics (possibly none for this maneuver)
