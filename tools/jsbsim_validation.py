"""Fly JSBSim and the bundled point-mass imports at the same conditions and write the
comparison table into docs/aircraft/jsbsim_validation.md (between its table markers):
``tools/env.sh python tools/jsbsim_validation.py [f16 f15 t38]``."""

from __future__ import annotations

import pathlib
import sys
import time

import yaml
from agility_metrics.jsbsim_import.fdm import Model
from agility_metrics.jsbsim_import.validate import markdown, validate
from agility_sim.aircraft import load_aircraft

DOC = pathlib.Path(__file__).resolve().parents[1] / "docs" / "aircraft" / "jsbsim_validation.md"
BEGIN, END = "<!-- validation table: begin -->", "<!-- validation table: end -->"


ORDER = ("f16", "f15", "t38")


def main(names: list[str]) -> int:
    """Regenerate the sections of ``names`` (default all); the others are kept (the page
    is read after the runs, so runs of different aircraft may overlap)."""
    fresh = {}
    for name in names or ORDER:
        t0 = time.perf_counter()
        ac = load_aircraft(name)
        model = Model(yaml.safe_load(ac.text)["jsbsim"]["model"])
        rows = validate(model, ac)
        fresh[name] = f"### {ac.name}\n\n" + markdown(rows)
        print(f"{name}: {time.perf_counter() - t0:.0f} s", file=sys.stderr)
    text = DOC.read_text()
    head, rest = text.split(BEGIN)
    body, tail = rest.split(END)
    sections = {}
    for chunk in body.split("<!-- aircraft: ")[1:]:
        key, _, md = chunk.partition(" -->")
        sections[key] = md.strip("\n")
    sections.update(fresh)
    keys = [k for k in ORDER if k in sections] + [k for k in sections if k not in ORDER]
    body = "".join(f"\n<!-- aircraft: {k} -->\n{sections[k]}\n" for k in keys)
    DOC.write_text(head + BEGIN + body + END + tail)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
