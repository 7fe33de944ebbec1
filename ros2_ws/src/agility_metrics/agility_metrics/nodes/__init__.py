"""The agility_metrics nodes: live metric nodes, the recorder and the player."""

import faulthandler as _faulthandler
import signal as _signal

# `kill -USR1 <pid>` dumps every thread's stack to the node's log (the launcher does it for
# nodes that never become ready).
_faulthandler.register(_signal.SIGUSR1, all_threads=True)
