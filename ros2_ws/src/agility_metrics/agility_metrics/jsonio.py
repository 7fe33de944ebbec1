"""The one JSON serialiser of the project's outputs (command line, study records, reports).

Values are SI with unit-suffixed keys; numpy scalars and arrays become plain JSON types and
non-finite floats become ``null`` (strict JSON has no NaN or infinity).
"""

from __future__ import annotations

import json
import math

import numpy as np


def to_jsonable(obj):
    """Numpy scalars/arrays to plain JSON types; non-finite floats to null."""
    if isinstance(obj, dict):
        return {str(k): to_jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [to_jsonable(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return to_jsonable(obj.tolist())
    if isinstance(obj, (np.bool_, bool)):
        return bool(obj)
    if isinstance(obj, (np.integer,)):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        f = float(obj)
        return f if math.isfinite(f) else None
    return obj


def dumps(obj, indent: int | None = 2) -> str:
    """Strict JSON text of ``obj`` (see :func:`to_jsonable`)."""
    return json.dumps(to_jsonable(obj), indent=indent, allow_nan=False)
