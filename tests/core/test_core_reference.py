"""Today's core equals its recorded reference (``tests/data/core_reference.npz``) within
1e-12 relative on every Outputs field, for all eight library maneuvers flown one aircraft at
a time and as one batch (each aircraft up to its end step), with the same end steps and
events.

The reference was recorded from the pure-numpy core before it was compiled; if the core's
numbers change on purpose, record it again with ``python tests/support/core_reference.py``.
"""

from __future__ import annotations

import numpy as np
import pytest
from support.core_reference import FIXTURE, arrays, flights


@pytest.fixture(scope="module")
def reference():
    with np.load(FIXTURE) as data:
        return {k: data[k] for k in data.files}


@pytest.fixture(scope="module")
def today():
    return {key: arrays(run) for key, run in flights().items()}


def test_reference_covers_every_maneuver_single_and_batched(reference):
    from agility_sim.maneuvers import maneuver_names

    keys = {k.rsplit("/", 1)[0] for k in reference}
    assert keys == {f"{n}/{kind}" for n in maneuver_names() for kind in ("single", "batch")}
    assert len(maneuver_names()) == 8


@pytest.mark.parametrize("kind", ["single", "batch"])
def test_outputs_equal_the_reference(reference, today, kind):
    from agility_sim.sim import Outputs

    worst = 0.0
    for key, now in today.items():
        if not key.endswith(kind):
            continue
        np.testing.assert_array_equal(now["end_step"], reference[f"{key}/end_step"], key)
        np.testing.assert_array_equal(now["rows"], reference[f"{key}/rows"], key)
        np.testing.assert_array_equal(now["events"], reference[f"{key}/events"], key)
        np.testing.assert_array_equal(now["event_text"], reference[f"{key}/event_text"], key)
        # each aircraft up to its own end step (a batch no longer steps the ended ones)
        flown = now["rows"][:, None] <= now["end_step"][None, :]
        for field in Outputs._fields:
            a, b = now[f"h.{field}"], reference[f"{key}/h.{field}"]
            if kind == "batch":
                a, b = a[flown], b[flown]
            if b.dtype.kind in "iub":
                np.testing.assert_array_equal(a, b, err_msg=f"{key} {field}")
                continue
            scale = max(1.0, float(np.max(np.abs(b))))
            np.testing.assert_allclose(a, b, rtol=1e-12, atol=1e-12 * scale,
                                       err_msg=f"{key} {field}")
            both = np.isfinite(a) & np.isfinite(b)
            worst = max(worst, float(np.max(np.abs(a - b)[both] / scale, initial=0.0)))
    print(f"largest difference from the reference ({kind}): {worst:.2e} of the field's scale")
