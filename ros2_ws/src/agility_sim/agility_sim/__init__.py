"""agility_sim: ROS-free 3-DOF point-mass flight-dynamics core.

No module here imports ROS code; the rclpy nodes over it live in ``agility_graph``.
"""

__version__ = "0.1.0"
