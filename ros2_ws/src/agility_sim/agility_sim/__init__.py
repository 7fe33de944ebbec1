"""agility_sim: ROS-free 3-DOF point-mass flight-dynamics core and its thin rclpy nodes.

The core modules (everything except ``agility_sim.nodes``) import no ROS code.
"""

__version__ = "0.1.0"
