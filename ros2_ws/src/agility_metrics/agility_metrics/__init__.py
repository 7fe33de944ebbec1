"""agility_metrics: agility-metric functions, bag I/O and offline analysis (ROS-free).

The metric functions (``agility_metrics.metrics``) import neither ROS nor the simulator:
they work on time histories (dicts of SI numpy arrays) from any source. Model-based
evaluation (``agility_metrics.point``) uses the agility_sim aircraft model.
"""

__version__ = "0.1.0"
