"""Channel maps: where each metric input lives in a foreign bag or CSV, and in what units.

A channel map is a YAML file (examples in ``reduction/examples/``)::

    name: legacy simulator export              # free text, shown in the report
    aircraft: f99a                             # aircraft model (bundled name or YAML path)
    time: {column: TIME, units: s}             # CSV: the time column
    # time: header                             # bags: header.stamp of each message (default),
    # time: log                                #   or the bag's receive time,
    # time: {field: t, units: ms}              #   or a field of every mapped topic
    channels:                                  # channel: {column|topic+field, units, ...}
      altitude_m:     {column: ALT, units: ft}
      true_airspeed_mps: {topic: /adc, field: tas, units: kt}
      heading_rad:    {topic: /ins, field: attitude.yaw, units: deg}
      throttle:       {topic: /eng, field: pla, range: [18.0, 130.0]}   # raw idle..max -> 0..1
      altitude_m:     {topic: /ins, field: pos.z, units: m, scale: -1}   # NED down -> up
    constants:                                 # channels with a fixed value
      weight_n: {value: 20000, units: lbf}
    events: {topic: /agility/event}            # optional cross-check (ManeuverEvent layout)
    metrics: {topic: /agility/metric}          # optional live metrics to compare with

Conversion to SI happens on load: ``si = unit((raw + offset) * scale)``, or for ``range``
a linear map of ``[idle, max]`` onto ``[0, 1]``. Channels a map leaves out are derived
(see :mod:`derive`) or reported as unavailable.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from agility_sim.channels import CHANNELS, TIME
from agility_sim.errors import AgilityError
from agility_sim.input_files import MAX_YAML_BYTES, read_text
from agility_sim.yaml_doc import load_yaml

from agility_metrics.bag import topics
from agility_metrics.reduction.errors import ChannelMapError
from agility_metrics.reduction.plausibility import implausible
from agility_metrics.reduction.units import Unit, known_units, unit

STATE_TYPE = "agility_msgs/msg/AircraftState"
EVENT_TYPE = "agility_msgs/msg/ManeuverEvent"
METRIC_TYPE = "agility_msgs/msg/AgilityMetric"
METRIC_ARRAY_TYPE = "agility_msgs/msg/AgilityMetricArray"
_SOURCE_KEYS = {"topic", "field", "column", "units", "scale", "offset", "range", "unwrap"}
_TOP_KEYS = {"format", "name", "aircraft", "time", "channels", "constants", "events",
             "metrics", "description"}


@dataclass(frozen=True)
class Source:
    """Where one channel comes from and how to convert it to SI."""

    channel: str
    field: str  #: CSV column, or message field path
    topic: str | None = None  #: bag topic (None for CSV)
    unit: Unit = Unit(1.0, 0.0, "")
    scale: float = 1.0
    offset: float = 0.0
    range: tuple[float, float] | None = None
    unwrap: bool = False
    units_given: bool = False  #: the map named the units (else a CSV units row may)

    def convert(self, raw):
        """Raw values (array) to SI."""
        if self.range is not None:
            lo, hi = self.range
            return (raw - lo) / (hi - lo)
        return ((raw + self.offset) * self.scale) * self.unit.scale + self.unit.offset

    @property
    def label(self) -> str:
        return f"{self.topic}:{self.field}" if self.topic else self.field


@dataclass(frozen=True)
class TimeSource:
    """How sample times are found: "header", "log", "field" (bags) or "column" (CSV)."""

    mode: str = "header"
    field: str = ""
    unit: Unit = Unit(1.0, 0.0, "s")


@dataclass(frozen=True)
class ChannelMap:
    """A validated channel map."""

    name: str
    origin: str  #: file it came from, or "builtin: ..."
    time: TimeSource
    channels: dict[str, Source]
    constants: dict[str, float] = field(default_factory=dict)
    aircraft: str | None = None
    events_topic: str | None = None
    metrics_topic: str | None = None

    @property
    def topics(self) -> set[str]:
        out = {s.topic for s in self.channels.values() if s.topic}
        out |= {t for t in (self.events_topic, self.metrics_topic) if t}
        return out


def _fail(origin: str, where: str, problem: str) -> ChannelMapError:
    return ChannelMapError(f"{origin}: {where}: {problem}")


def _number(origin: str, where: str, value) -> float:
    try:
        f = float(value)
    except (TypeError, ValueError):
        raise _fail(origin, where, f"expected a number, got {value!r}") from None
    if f != f or f in (float("inf"), float("-inf")):
        raise _fail(origin, where, "expected a finite number")
    return f


def _source(origin: str, channel: str, spec) -> Source:
    where = f"channels.{channel}"
    if isinstance(spec, str):
        spec = {"column": spec}
    if not isinstance(spec, dict):
        raise _fail(origin, where, "expected a mapping like {column: NAME, units: ft}")
    extra = set(spec) - _SOURCE_KEYS
    if extra:
        raise _fail(origin, where, f"unknown key {sorted(extra)[0]!r}; allowed: "
                    f"{', '.join(sorted(_SOURCE_KEYS))}")
    fld = spec.get("field", spec.get("column"))
    if not isinstance(fld, str) or not fld:
        raise _fail(origin, where, "needs 'column' (CSV) or 'topic' and 'field' (bag)")
    topic = spec.get("topic")
    if topic is not None and not isinstance(topic, str):
        raise _fail(origin, where + ".topic", "expected a topic name")
    u = _unit_of(origin, channel, where, spec["units"]) if "units" in spec else Unit(
        1.0, 0.0, CHANNELS[channel].units)
    rng = spec.get("range")
    if rng is not None:
        if not (isinstance(rng, (list, tuple)) and len(rng) == 2):
            raise _fail(origin, where + ".range", "expected [raw at 0, raw at 1]")
        rng = (_number(origin, where + ".range", rng[0]),
               _number(origin, where + ".range", rng[1]))
        if rng[0] == rng[1]:
            raise _fail(origin, where + ".range", "the two ends must differ")
    scale = _number(origin, where + ".scale", spec.get("scale", 1.0))
    if scale == 0.0:
        raise _fail(origin, where + ".scale", "must not be 0 (it would erase the channel); "
                    "allowed: any finite non-zero number")
    return Source(channel, fld, topic, u, scale,
                  _number(origin, where + ".offset", spec.get("offset", 0.0)), rng,
                  bool(spec.get("unwrap", channel == "heading_rad")), "units" in spec)


def _unit_of(origin: str, channel: str, where: str, name) -> Unit:
    """The unit ``name`` of a channel, refused unless it measures the channel's dimension."""
    u = unit(name, f"{origin}: {where}.units")
    si = CHANNELS[channel].units
    if u.si != si:
        fits = ", ".join(k for k in known_units() if unit(k).si == si)
        raise _fail(origin, where + ".units", f"{name!r} measures {u.si}, but {channel} is in "
                    f"{si}; allowed: {fits}")
    return u


def _time(origin: str, spec) -> TimeSource:
    if spec is None or spec == "header":
        return TimeSource("header")
    if spec == "log":
        return TimeSource("log")
    if isinstance(spec, str):
        return TimeSource("column", spec)
    if not isinstance(spec, dict) or not ({"field", "column"} & set(spec)):
        raise _fail(origin, "time", "expected header, log, or {column|field: NAME, units: s}")
    mode = "column" if "column" in spec else "field"
    u = unit(spec.get("units", "s"), f"{origin}: time.units")
    if u.si != "s":
        raise _fail(origin, "time.units", f"{spec.get('units')!r} is not a time unit")
    return TimeSource(mode, str(spec[mode]), u)


def parse_channel_map(doc, origin: str) -> ChannelMap:
    """Validate a channel-map document (already parsed YAML)."""
    if not isinstance(doc, dict):
        raise _fail(origin, "top level", "expected a mapping with 'channels'")
    extra = set(doc) - _TOP_KEYS
    if extra:
        raise _fail(origin, sorted(extra)[0],
                    f"unknown key; allowed: {', '.join(sorted(_TOP_KEYS))}")
    chans = doc.get("channels")
    if not isinstance(chans, dict) or not chans:
        raise _fail(origin, "channels", "expected a non-empty mapping of channel: source")
    sources = {}
    for name, spec in chans.items():
        if name == TIME:
            raise _fail(origin, "channels.time_s", "give the time under 'time:'")
        if name not in CHANNELS:
            raise _fail(origin, f"channels.{name}", "unknown channel; known: "
                        + ", ".join(CHANNELS))
        sources[name] = _source(origin, name, spec)
    consts = {}
    constants = doc.get("constants") or {}
    if not isinstance(constants, dict):
        raise _fail(origin, "constants", "expected a mapping of channel: value")
    for name, spec in constants.items():
        if name not in CHANNELS:
            raise _fail(origin, f"constants.{name}", "unknown channel")
        if isinstance(spec, dict):
            u = _unit_of(origin, name, f"constants.{name}",
                         spec.get("units", CHANNELS[name].units))
            consts[name] = _number(origin, f"constants.{name}.value", spec.get("value")) * \
                u.scale + u.offset
        else:
            consts[name] = _number(origin, f"constants.{name}", spec)
        problem = implausible(name, consts[name])
        if problem:
            raise _fail(origin, f"constants.{name}", problem)
    topics = {s.topic for s in sources.values()}
    if None in topics and len(topics) > 1:
        raise _fail(origin, "channels", "mixes CSV columns and bag topics")

    def topic_of(key):
        v = doc.get(key)
        if v is None:
            return None
        if isinstance(v, dict) and isinstance(v.get("topic"), str):
            return v["topic"]
        if isinstance(v, str):
            return v
        raise _fail(origin, key, "expected {topic: NAME}")

    aircraft = doc.get("aircraft")
    if aircraft is not None and not isinstance(aircraft, str):
        raise _fail(origin, "aircraft", "expected an aircraft name or file path")
    return ChannelMap(str(doc.get("name", Path(origin).stem)), origin,
                      _time(origin, doc.get("time")),
                      sources, consts, aircraft, topic_of("events"), topic_of("metrics"))


def load_channel_map(path: str | Path) -> ChannelMap:
    """Load and validate a channel-map YAML file (one-line ChannelMapError if malformed)."""
    p = Path(path)
    try:
        doc = load_yaml(read_text(p, "channel map", MAX_YAML_BYTES), str(p))
    except AgilityError as exc:  # InputFileError, YamlError: one line naming the file
        raise ChannelMapError(str(exc)) from None
    return parse_channel_map(doc, str(p))


def project_bag_map(state_topic: str = topics.STATE.name, events_topic: str | None = None,
                    metrics_topic: str | None = None) -> ChannelMap:
    """The map of this project's own bags: every AircraftState field, time = header.stamp."""
    chans = {name: Source(name, name, state_topic) for name in CHANNELS}
    chans["heading_rad"] = Source("heading_rad", "heading_rad", state_topic, unwrap=True)
    return ChannelMap("agility bag", "builtin: agility_msgs/msg/AircraftState",
                      TimeSource("header"), chans, {}, None, events_topic, metrics_topic)


def project_csv_map(columns: list[str]) -> ChannelMap:
    """The map of this project's CSVs (``./agility fly --csv``): SI columns by name."""
    chans = {c: Source(c, c, None, unwrap=(c == "heading_rad")) for c in columns if c in CHANNELS}
    return ChannelMap("agility CSV", "builtin: SI columns named like AircraftState",
                      TimeSource("column", TIME), chans)
