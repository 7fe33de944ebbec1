"""Flight-test-style data reduction: any bag or time history in, a test-point report out.

ROS-free (no rclpy). The pipeline, module by module:

- :mod:`channel_map`, :mod:`units` (and the channel schema, :mod:`agility_sim.channels`) -
  where the inputs are and their units;
- :mod:`csv_reader` and the bag stack's salvage reader (:mod:`agility_metrics.bag.storage`) -
  tolerant readers;
- :mod:`extract`, :mod:`timeseries` - SI samples, cleaned and on one grid, with gaps;
- :mod:`derive` - the documented smoother and the derivation of missing channels;
- :mod:`detect` - test points found from the data alone;
- :mod:`mapping` - each test point to :func:`compute_maneuver_metrics`, plus data flags;
- :mod:`crosscheck` - against recorded maneuver events and live metrics;
- :mod:`report` - HTML with plots, CSV and JSON tables.

Entry point: :func:`reduce_inputs` (``./agility reduce``).
"""

from agility_metrics.reduction.channel_map import ChannelMap, load_channel_map
from agility_metrics.reduction.reduce import (
    InputResult,
    ReduceOptions,
    Reduction,
    TestPointResult,
    reduce_input,
    reduce_inputs,
)

__all__ = ["ChannelMap", "InputResult", "ReduceOptions", "Reduction", "TestPointResult",
           "load_channel_map", "reduce_input", "reduce_inputs"]
