"""Aircraft-file scale factors the core's :class:`agility_sim.state.Design` does not hold.

The core scales thrust, wing area, roll rate, g onset and spool time per aircraft of a
batch (``Design``) and takes the weight per aircraft; its compiled kernels take one
aircraft model per batch. C_Lmax and n_max are therefore scaled on a copy of the
:class:`Aircraft` (its C_Lmax table row and ``load_factor_max``), one copy per distinct
pair of scales, and the designs of a batch that share a pair fly together
(:func:`groups`). For the point metrics, which take no ``Design``, the copy's roll-rate
table is scaled too (the spool-time scale goes to the axial agility's own
``spool_time_scale``: :func:`agility_metrics.sweep.tasks.point_columns`).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from agility_sim.aircraft import AERO_FIELDS, Aircraft
from agility_sim.tables import Table1D, Table2D

CL_MAX_ROW = AERO_FIELDS.index("cl_max")


def scaled_aircraft(ac: Aircraft, cl_max_scale: float = 1.0, n_max_scale: float = 1.0,
                    roll_rate_scale: float = 1.0) -> Aircraft:
    """``ac`` with its C_Lmax table, n_max and roll-rate limit table scaled."""
    changes: dict = {}
    if cl_max_scale != 1.0:
        y = np.array(ac.aero.y, dtype=float)
        y[CL_MAX_ROW] *= cl_max_scale
        changes["aero"] = Table1D(ac.aero.x, y)
    if n_max_scale != 1.0:
        changes["load_factor_max"] = ac.load_factor_max * n_max_scale
    if roll_rate_scale != 1.0:
        t = ac.roll_rate_max_rad_s
        changes["roll_rate_max_rad_s"] = Table2D(t.x, t.y, np.asarray(t.z) * roll_rate_scale)
    return replace(ac, **changes) if changes else ac


def groups(*scales) -> list[tuple[tuple[float, ...], np.ndarray]]:
    """The designs of a batch by their distinct tuple of scales (arrays of one length):
    [(scales, row indices)], in order of first appearance."""
    cols = [np.asarray(s, dtype=float) for s in scales]
    out: dict[tuple[float, ...], list[int]] = {}
    for i in range(cols[0].size):
        out.setdefault(tuple(float(c[i]) for c in cols), []).append(i)
    return [(k, np.array(v, dtype=np.intp)) for k, v in out.items()]
