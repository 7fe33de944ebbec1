"""Thin rclpy nodes over the core: flight_dynamics and maneuver_script, plus the shared
topics/QoS registry, message conversions and the discovery handshake."""

