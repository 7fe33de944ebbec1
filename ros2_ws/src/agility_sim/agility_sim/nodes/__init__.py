"""Thin rclpy nodes over the core: flight_dynamics and maneuver_script, plus the shared
topics/QoS registry, message conversions and the discovery handshake."""

import faulthandler as _faulthandler
import signal as _signal

# `kill -USR1 <pid>` dumps every thread's stack to the node's log (the launcher does it for
# nodes that never become ready).
_faulthandler.register(_signal.SIGUSR1, all_threads=True)
