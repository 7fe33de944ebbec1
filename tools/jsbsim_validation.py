"""Fly JSBSim and the bundled point-mass imports at the same conditions and write the
comparison tables into docs/aircraft/jsbsim_validation.md (between its table markers):
``tools/env.sh python tools/jsbsim_validation.py [f16 f15 t38 f4n a4]``.

Two tables per aircraft: at M 0.4, 0.6, 0.8, 0.9 at 10,000 and 20,000 ft (points of the
import's grid) with the maximum level Mach at 10,000 ft, and between the import's grid
points (M 0.45, 0.75, 0.85 at 15,000 and 27,500 ft), where the
file's tables interpolate."""

from __future__ import annotations

import pathlib
import sys
import time

import yaml
from agility_metrics.jsbsim_import.fdm import Model
from agility_metrics.jsbsim_import.validate import markdown, validate
from agility_sim.aircraft import load_aircraft

DOC = pathlib.Path(__file__).resolve().parents[1] / "docs" / "aircraft" / "jsbsim_validation.md"
TABLES = {"validation table": {},
          "off-grid table": {"machs": (0.45, 0.75, 0.85), "alts": (15000.0, 27500.0),
                             "max_mach_alt_ft": None}}
ORDER = ("f16", "f15", "t38", "f4n", "a4")


def _replace(text: str, marker: str, fresh: dict[str, str]) -> str:
    begin, end = f"<!-- {marker}: begin -->", f"<!-- {marker}: end -->"
    head, rest = text.split(begin)
    body, tail = rest.split(end)
    sections = {}
    for chunk in body.split("<!-- aircraft: ")[1:]:
        key, _, md = chunk.partition(" -->")
        sections[key] = md.strip("\n")
    sections.update(fresh)
    keys = [k for k in ORDER if k in sections] + [k for k in sections if k not in ORDER]
    body = "".join(f"\n<!-- aircraft: {k} -->\n{sections[k]}\n" for k in keys)
    return head + begin + body + end + tail


def main(names: list[str]) -> int:
    """Regenerate the sections of ``names`` (default all); the others are kept (the page
    is read after the runs, so runs of different aircraft may overlap)."""
    fresh: dict[str, dict[str, str]] = {k: {} for k in TABLES}
    for name in names or ORDER:
        t0, c0 = time.perf_counter(), time.process_time()
        ac = load_aircraft(name)
        model = Model(yaml.safe_load(ac.text)["jsbsim"]["model"])
        for marker, grid in TABLES.items():
            rows = validate(model, ac, **grid)
            fresh[marker][name] = f"#### {ac.name}\n\n" + markdown(rows)
        print(f"{name}: {time.perf_counter() - t0:.0f} s wall, "
              f"{time.process_time() - c0:.0f} s CPU", file=sys.stderr)
    text = DOC.read_text()
    for marker in TABLES:
        text = _replace(text, marker, fresh[marker])
    DOC.write_text(text)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
