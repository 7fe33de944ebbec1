"""Import JSBSim aircraft as point-mass aircraft files, and check them against JSBSim.

Everything here drives JSBSim (the ``jsbsim`` wheel) and is offline: the core simulator
never imports it. :mod:`.fdm` is the only module that talks to JSBSim (one place a later
6-DOF flight-dynamics backend could reuse); :mod:`.survey` solves its pull-ups over a grid,
:mod:`.flights` flies step inputs, :mod:`.fit` turns the data into the aircraft file and
:mod:`.validate` compares the file's point performance with JSBSim's solved values.
"""
