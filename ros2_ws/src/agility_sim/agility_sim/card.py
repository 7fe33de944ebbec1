"""The card of a graph run: the maneuvers to fly in sequence, as node parameters, and the
run description (aircraft file content, maneuvers, parameters, software version) that the
flight-dynamics node latches on ``/agility/run_info`` and the recorder stores in the bag."""

from __future__ import annotations

import json
import math
from typing import NamedTuple

from agility_sim import __version__
from agility_sim.aircraft import Aircraft, aircraft_from_text
from agility_sim.maneuvers.library import Maneuver, build_maneuver


class CardEntry(NamedTuple):
    """One maneuver of a card: name, initial condition and parameter overrides."""

    name: str
    mach: float | None = None
    altitude_ft: float | None = None
    overrides: dict[str, float] = {}

    def build(self) -> Maneuver:
        return build_maneuver(self.name, dict(self.overrides), mach=self.mach,
                              altitude_ft=self.altitude_ft)


def _enc(v: float) -> float | str:
    return v if math.isfinite(v) else ("inf" if v > 0 else "-inf")


def _dec(v) -> float:
    return float(v)  # float("inf") parses the encoded infinities


def encode_entry(e: CardEntry) -> str:
    """A card entry as the JSON string of a node parameter."""
    return json.dumps({"name": e.name, "mach": e.mach, "altitude_ft": e.altitude_ft,
                       "set": {k: _enc(float(v)) for k, v in e.overrides.items()}},
                      sort_keys=True)


def decode_entry(text: str) -> CardEntry:
    d = json.loads(text)
    return CardEntry(d["name"], d.get("mach"), d.get("altitude_ft"),
                     {k: _dec(v) for k, v in (d.get("set") or {}).items()})


def entry_of(man: Maneuver) -> CardEntry:
    """The card entry that rebuilds ``man`` (its non-default parameters as overrides)."""
    defaults = build_maneuver(man.name).params
    over = {k: v for k, v in man.params.items() if defaults.get(k) != v}
    return CardEntry(man.name, float(man.mach), float(man.altitude_ft), over)


def run_info(aircraft: Aircraft, card: list[CardEntry], dt_s: float, mode: str,
             software_version: str = "") -> dict:
    """The run description (JSON-able, strict JSON: infinities as strings)."""
    mans = []
    for e in card:
        m = e.build()
        mans.append({"name": m.name, "mach": m.mach, "altitude_ft": m.altitude_ft,
                     "params": {k: _enc(float(v)) for k, v in m.params.items()},
                     "overrides": {k: _enc(float(v)) for k, v in e.overrides.items()}})
    return {
        "software_version": software_version or f"agility_sim {__version__}",
        "aircraft": {"name": aircraft.name, "source": aircraft.source, "text": aircraft.text},
        "maneuvers": mans,
        "dt_s": dt_s,
        "mode": mode,
    }


def aircraft_from_info(info: dict) -> Aircraft:
    """The aircraft model recorded in a run description (from the file's content)."""
    a = info["aircraft"]
    return aircraft_from_text(a["text"], a.get("source", "<run_info>"))


def card_from_info(info: dict) -> list[CardEntry]:
    return [CardEntry(m["name"], m.get("mach"), m.get("altitude_ft"),
                      {k: _dec(v) for k, v in (m.get("overrides") or {}).items()})
            for m in info["maneuvers"]]
