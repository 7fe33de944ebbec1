"""agility_graph: all rclpy code of the project, over the ROS-free core and metric library.

The nodes (``nodes/``: flight_dynamics, maneuver_script, the metric nodes, recorder,
player), the topics/QoS registry, message conversions, the discovery handshake, the
launcher, and the ``agility`` command line (``cli/``, the top layer).
"""

