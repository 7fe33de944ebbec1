"""Aircraft-file scale factors the core's :class:`agility_sim.state.Design` does not hold.

The core scales thrust, wing area, roll rate, g onset and spool time per aircraft of a
batch (``Design``) and takes the weight per aircraft. C_Lmax and n_max are scaled here, on
a copy of the :class:`Aircraft`: its C_Lmax table row is multiplied by ``cl_max_scale``
and its ``load_factor_max`` by ``n_max_scale`` (floats, or arrays of the batch's shape,
which every use in the core broadcasts against). For the point metrics, which take no
``Design``, :func:`point_aircraft` also scales the roll-rate table (the spool-time scale
goes to the axial agility's own ``spool_time_scale``: see
:func:`agility_metrics.sweep.tasks.point_columns`).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from agility_sim.aircraft import AERO_FIELDS, Aircraft

CL_MAX_ROW = AERO_FIELDS.index("cl_max")


class ScaledTable:
    """A table whose quantity ``row`` is multiplied by ``scale`` (float or batch array)."""

    def __init__(self, table, row: int, scale) -> None:
        self.table = table
        self.row = row
        self.scale = scale
        for a in ("x", "y", "z"):
            if hasattr(table, a):
                setattr(self, a, getattr(table, a))

    def fields(self, *args):
        values, clamped = self.table.fields(*args)
        values = list(values)
        values[self.row] = values[self.row] * self.scale
        return values, clamped

    def __call__(self, *args):
        """As the table's own call: (values, clamped), values of shape (k, *shape) for a
        stacked table and of the points' shape for a single quantity."""
        values, clamped = self.fields(*args)
        values = np.stack(np.broadcast_arrays(*values))
        t = self.table
        lead = t.z.shape[:-2] if hasattr(t, "z") else t.y.shape[:-1]
        return values.reshape(lead + values.shape[1:]), clamped


def _plain(x):
    a = np.asarray(x, dtype=float)
    if a.ndim == 0 or np.all(a == a.flat[0]):
        v = float(a.flat[0])
        return v, v == 1.0
    return a, False


def flight_aircraft(ac: Aircraft, cl_max_scale=1.0, n_max_scale=1.0) -> Aircraft:
    """The aircraft flown by a batch whose C_Lmax and n_max are scaled per aircraft."""
    cl, cl_one = _plain(cl_max_scale)
    nm, nm_one = _plain(n_max_scale)
    changes = {}
    if not cl_one:
        changes["aero"] = ScaledTable(ac.aero, CL_MAX_ROW, cl)
    if not nm_one:
        changes["load_factor_max"] = ac.load_factor_max * nm
    return replace(ac, **changes) if changes else ac


def point_aircraft(ac: Aircraft, f: dict) -> Aircraft:
    """The aircraft of the point metrics of designs with factors ``f`` (batch arrays):
    C_Lmax, n_max and the roll-rate limit scaled."""
    out = flight_aircraft(ac, f["cl_max_scale"], f["n_max_scale"])
    rr, rr_one = _plain(f["roll_rate_scale"])
    if rr_one:
        return out
    return replace(out, roll_rate_max_rad_s=ScaledTable(ac.roll_rate_max_rad_s, 0, rr))
