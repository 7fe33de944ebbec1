"""Pure agility-metric functions: no ROS, no simulator; numpy arrays of SI channels in.

One module per family: :mod:`herbst` (instantaneous), :mod:`eidetics` (TA, AA, PA),
:mod:`kalviste` (DT, V/V_c, CCT), :mod:`dorn` (EA, A_LAT), :mod:`mcatee` (turn, bleed and
acceleration rates); :mod:`events` detects starts, stops and captures; :mod:`derivatives`
differentiates channels; :mod:`result` holds :class:`MetricResult`. A time history is a
mapping of the ``agility_sim.sim.Outputs`` field names (SI) to equal-length arrays.
"""

from agility_metrics.metrics.result import MetricResult

__all__ = ["MetricResult"]
