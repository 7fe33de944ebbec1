"""The sweep spec: a YAML file, validated into :class:`SweepSpec`.

Every problem raises :class:`SpecError`, one line naming the file, the key and the allowed
values. ``EXAMPLE`` is the commented example (``agility sweep --example``); bundled specs
live in ``specs/`` beside this module (``agility sweep thesis``).
"""

from __future__ import annotations

import hashlib
import json
import math
import pathlib
from dataclasses import asdict, dataclass, field

from agility_sim.aircraft import load_aircraft
from agility_sim.errors import AgilityError
from agility_sim.input_files import MAX_YAML_BYTES, read_text
from agility_sim.maneuvers.library import MANEUVERS, build_maneuver
from agility_sim.yaml_doc import load_yaml

from agility_metrics.point_metrics import point_metrics

BUNDLED_DIR = pathlib.Path(__file__).resolve().parent / "specs"

#: swept aircraft-file scale factors (1 = the file's value) and their allowed ranges
SCALE_FACTORS: dict[str, tuple[float, float]] = {
    "thrust_scale": (0.1, 5.0), "wing_area_scale": (0.1, 5.0), "weight_scale": (0.1, 5.0),
    "cl_max_scale": (0.1, 5.0), "n_max_scale": (0.1, 5.0), "roll_rate_scale": (0.05, 10.0),
    "g_onset_scale": (0.05, 10.0), "spool_time_scale": (0.05, 10.0),
}
#: swept flight conditions (absolute values) and their ranges (Mach: also < the aircraft's
#: Mach limit, checked when the aircraft is loaded)
CONDITIONS: dict[str, tuple[float, float]] = {"mach": (0.05, 5.0), "altitude_ft": (0.0, 60000.0)}
PARAMETERS = {**SCALE_FACTORS, **CONDITIONS}
METHODS = ("one_at_a_time", "full_factorial", "latin_hypercube", "sobol")
DEFAULT_LEVELS_PCT = (-10.0, -5.0, 0.0, 5.0, 10.0)
MAX_DESIGNS = 1_000_000


class SpecError(AgilityError):
    """A bad sweep spec: one line naming the key and what is allowed."""


@dataclass(frozen=True)
class ManeuverSpec:
    """A maneuver flown for every design; ``label`` prefixes its columns."""

    name: str
    label: str
    params: dict[str, float]
    mach: float | None = None  #: its own initial Mach (default: the spec's condition)
    altitude_ft: float | None = None
    #: one-at-a-time: flown only for the baseline and the designs varying these parameter
    #: labels (empty: every design)
    only: tuple[str, ...] = ()


@dataclass(frozen=True)
class Parameter:
    """A swept parameter: a scale factor or a flight condition."""

    name: str
    label: str
    low: float
    high: float
    inverse: bool = False  #: one-at-a-time: value = nominal / (1 + d) instead of (1 + d)
    levels_pct: tuple[float, ...] = DEFAULT_LEVELS_PCT  #: one-at-a-time levels [%]


@dataclass(frozen=True)
class SweepSpec:
    """A validated sweep spec (see ``EXAMPLE``)."""

    name: str
    aircraft: tuple[str, ...]
    mach: float
    altitude_ft: float
    maneuvers: tuple[ManeuverSpec, ...]
    point_metrics: tuple[str, ...]
    parameters: tuple[Parameter, ...]
    method: str
    levels: int = 3
    samples: int = 64
    seed: int = 0
    batch_size: int = 64
    dt_s: float = 0.01
    source: str = field(default="", compare=False)

    def to_json(self) -> dict:
        d = asdict(self)
        d.pop("source")
        return d

    def digest(self) -> str:
        """A hash of everything that decides the results (not where the spec came from)."""
        return hashlib.sha1(json.dumps(self.to_json(), sort_keys=True).encode()).hexdigest()[:16]

    def nominal(self, p: Parameter) -> float:
        return {"mach": self.mach, "altitude_ft": self.altitude_ft}.get(p.name, 1.0)


def point_metric_names() -> tuple[str, ...]:
    """The keys of :func:`agility_metrics.point_metrics.point_metrics`."""
    import numpy as np

    return tuple(point_metrics(load_aircraft("f99a"), np.array([3048.0]), np.array([0.5])))


class _Checker:
    def __init__(self, source: str) -> None:
        self.source = source

    def fail(self, key: str, problem: str) -> SpecError:
        return SpecError(f"{self.source}: {key}: {problem}")

    def mapping(self, v, key: str, allowed: tuple[str, ...], required: tuple[str, ...] = ()):
        if not isinstance(v, dict):
            raise self.fail(key, f"expected a mapping with keys {', '.join(allowed)}")
        for k in v:
            if k not in allowed:
                raise self.fail(f"{key}.{k}" if key else str(k),
                                f"unknown key; allowed: {', '.join(allowed)}")
        for k in required:
            if k not in v:
                raise self.fail(f"{key}.{k}" if key else k, "missing (required)")
        return v

    def number(self, v, key: str, lo: float, hi: float) -> float:
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) \
                or not lo <= v <= hi:
            raise self.fail(key, f"{v!r} is not a number in {lo:g}..{hi:g}")
        return float(v)

    def integer(self, v, key: str, lo: int, hi: int) -> int:
        if isinstance(v, bool) or not isinstance(v, int) or not lo <= v <= hi:
            raise self.fail(key, f"{v!r} is not an integer in {lo}..{hi}")
        return int(v)

    def name(self, v, key: str) -> str:
        if not isinstance(v, str) or not v.strip() or any(c in v for c in " ,./\\\n\t"):
            raise self.fail(key, f"{v!r} is not a name (letters, digits, _ or -)")
        return v

    def choice(self, v, key: str, allowed) -> str:
        if v not in allowed:
            raise self.fail(key, f"{v!r} is not one of {', '.join(allowed)}")
        return v


def _maneuvers(c: _Checker, raw) -> tuple[ManeuverSpec, ...]:
    if not isinstance(raw, list) or not raw:
        raise c.fail("maneuvers", f"expected a non-empty list of maneuvers "
                                  f"({', '.join(MANEUVERS)})")
    out, labels = [], set()
    for i, m in enumerate(raw):
        key = f"maneuvers[{i}]"
        if isinstance(m, str):
            m = {"name": m}
        c.mapping(m, key, ("name", "label", "params", "mach", "altitude_ft", "only"),
                  ("name",))
        name = c.choice(m["name"], f"{key}.name", tuple(MANEUVERS))
        label = c.name(m.get("label", name), f"{key}.label")
        if label in labels:
            raise c.fail(f"{key}.label", f"{label!r} is used twice; labels must be unique")
        labels.add(label)
        params = m.get("params") or {}
        if not isinstance(params, dict):
            raise c.fail(f"{key}.params", "expected a mapping of maneuver parameters")
        params = {str(k): v for k, v in params.items()}
        for k, v in params.items():
            if isinstance(v, bool) or not isinstance(v, (int, float)):
                raise c.fail(f"{key}.params.{k}", f"{v!r} is not a number")
        if "weight_lb" in params:
            raise c.fail(f"{key}.params.weight_lb", "the weight is the aircraft file's; "
                                                   "sweep weight_scale instead")
        try:
            build_maneuver(name, {k: float(v) for k, v in params.items()})
        except AgilityError as exc:
            raise c.fail(f"{key}.params", str(exc)) from None
        mach = (c.number(m["mach"], f"{key}.mach", *CONDITIONS["mach"])
                if "mach" in m else None)
        alt = (c.number(m["altitude_ft"], f"{key}.altitude_ft", *CONDITIONS["altitude_ft"])
               if "altitude_ft" in m else None)
        only = m.get("only", [])
        if not isinstance(only, list) or not all(isinstance(x, str) for x in only):
            raise c.fail(f"{key}.only", "expected a list of parameter labels")
        out.append(ManeuverSpec(name, label, {k: float(v) for k, v in params.items()},
                                mach, alt, tuple(only)))
    return tuple(out)


def _parameters(c: _Checker, raw, method: str) -> tuple[Parameter, ...]:
    if not isinstance(raw, list) or not raw:
        raise c.fail("parameters", f"expected a non-empty list; names: {', '.join(PARAMETERS)}")
    out, labels = [], set()
    for i, p in enumerate(raw):
        key = f"parameters[{i}]"
        c.mapping(p, key, ("name", "label", "range", "inverse", "levels_pct"), ("name",))
        name = c.choice(p["name"], f"{key}.name", tuple(PARAMETERS))
        label = c.name(p.get("label", name), f"{key}.label")
        if label in labels:
            raise c.fail(f"{key}.label", f"{label!r} is used twice; labels must be unique")
        labels.add(label)
        lo_ok, hi_ok = PARAMETERS[name]
        if "range" in p:
            r = p["range"]
            if not isinstance(r, list) or len(r) != 2:
                raise c.fail(f"{key}.range", f"expected [low, high] within {lo_ok:g}..{hi_ok:g}")
            lo = c.number(r[0], f"{key}.range", lo_ok, hi_ok)
            hi = c.number(r[1], f"{key}.range", lo_ok, hi_ok)
            if not lo < hi:
                raise c.fail(f"{key}.range", f"[{lo:g}, {hi:g}]: low must be below high")
        elif method != "one_at_a_time":
            raise c.fail(f"{key}.range", f"missing (required by {method}): [low, high] "
                                         f"within {lo_ok:g}..{hi_ok:g}")
        else:
            lo, hi = lo_ok, hi_ok
        inverse = p.get("inverse", False)
        if not isinstance(inverse, bool):
            raise c.fail(f"{key}.inverse", f"{inverse!r} is not true or false")
        levels = p.get("levels_pct", list(DEFAULT_LEVELS_PCT))
        if not isinstance(levels, list) or not levels:
            raise c.fail(f"{key}.levels_pct", "expected a list of % changes, e.g. [-10, 0, 10]")
        levels = tuple(sorted({c.number(v, f"{key}.levels_pct", -90.0, 900.0)
                               for v in levels} | {0.0}))
        if method != "one_at_a_time" and ("inverse" in p or "levels_pct" in p):
            raise c.fail(f"{key}.{'inverse' if 'inverse' in p else 'levels_pct'}",
                         "only for design.method one_at_a_time")
        out.append(Parameter(name, label, lo, hi, inverse, levels))
    return tuple(out)


def parse_spec(data, source: str = "<spec>") -> SweepSpec:
    """A validated :class:`SweepSpec` from parsed YAML; :class:`SpecError` on any problem."""
    c = _Checker(source)
    top = ("name", "aircraft", "condition", "maneuvers", "point_metrics", "parameters",
           "design", "run")
    c.mapping(data, "", top, ("aircraft", "maneuvers", "parameters", "design"))
    name = c.name(data.get("name", pathlib.Path(source).stem or "sweep"), "name")
    acs = data["aircraft"]
    acs = [acs] if isinstance(acs, str) else acs
    if not isinstance(acs, list) or not acs or not all(isinstance(a, str) for a in acs):
        raise c.fail("aircraft", "expected an aircraft name (f99a, ...) or file, or a list")
    if len(set(acs)) != len(acs):
        raise c.fail("aircraft", "an aircraft is listed twice")
    mach_limits = []
    for a in acs:
        try:
            mach_limits.append(load_aircraft(a).mach_max)
        except AgilityError as exc:
            raise c.fail("aircraft", str(exc)) from None
    cond = c.mapping(data.get("condition", {}), "condition", ("mach", "altitude_ft"))
    mach = c.number(cond.get("mach", 0.4), "condition.mach", *CONDITIONS["mach"])
    alt = c.number(cond.get("altitude_ft", 10000.0), "condition.altitude_ft",
                   *CONDITIONS["altitude_ft"])
    design = c.mapping(data["design"], "design", ("method", "levels", "samples", "seed"),
                       ("method",))
    method = c.choice(design["method"], "design.method", METHODS)
    levels = c.integer(design.get("levels", 3), "design.levels", 2, 101)
    samples = c.integer(design.get("samples", 64), "design.samples", 2, MAX_DESIGNS)
    if method == "sobol" and samples & (samples - 1):
        raise c.fail("design.samples", f"{samples} is not a power of 2 (Sobol base samples)")
    seed = c.integer(design.get("seed", 0), "design.seed", 0, 2**32 - 1)
    maneuvers = _maneuvers(c, data["maneuvers"])
    params = _parameters(c, data["parameters"], method)
    labels = [p.label for p in params]
    for i, m in enumerate(maneuvers):
        if m.only and method != "one_at_a_time":
            raise c.fail(f"maneuvers[{i}].only", "only for design.method one_at_a_time")
        for x in m.only:
            c.choice(x, f"maneuvers[{i}].only", labels)
    names = [p.name for p in params]
    for p in params:
        if p.name in CONDITIONS and method != "one_at_a_time" and names.count(p.name) > 1:
            raise c.fail("parameters", f"{p.name} is swept twice")
        if p.name == "mach" and p.high >= min(mach_limits) \
                and method != "one_at_a_time":
            raise c.fail("parameters", f"mach range [{p.low:g}, {p.high:g}]: must stay below "
                                       f"the aircraft's Mach limit {min(mach_limits):g}")
    for i, m in enumerate(maneuvers):
        for cond_name in CONDITIONS:
            if getattr(m, cond_name) is not None and cond_name in names:
                raise c.fail(f"maneuvers[{i}].{cond_name}",
                             f"fixed, but {cond_name} is a swept parameter; drop one")
    if method != "one_at_a_time" and len(set(names)) != len(names):
        raise c.fail("parameters", "a parameter is swept twice (only one_at_a_time allows it)")
    known = point_metric_names()
    pm = data.get("point_metrics", "all")
    if pm == "all":
        pm = list(known)
    elif pm in ("none", None, False):
        pm = []
    if not isinstance(pm, list):
        raise c.fail("point_metrics", f"expected all, none or a list of {', '.join(known)}")
    for k in pm:
        c.choice(k, "point_metrics", known)
    run = c.mapping(data.get("run", {}), "run", ("batch_size", "dt_s"))
    batch = c.integer(run.get("batch_size", 64), "run.batch_size", 1, 100_000)
    dt = c.number(run.get("dt_s", 0.01), "run.dt_s", 1e-4, 0.1)
    spec = SweepSpec(name, tuple(acs), mach, alt, maneuvers, tuple(pm), params, method,
                     levels, samples, seed, batch, dt, source)
    n = design_count(spec)
    if n > MAX_DESIGNS:
        raise c.fail("design", f"{n} designs; at most {MAX_DESIGNS}")
    return spec


def points_count(spec: SweepSpec) -> int:
    k = len(spec.parameters)
    if spec.method == "one_at_a_time":
        return 1 + sum(len([lv for lv in p.levels_pct if lv != 0.0]) for p in spec.parameters)
    if spec.method == "full_factorial":
        return spec.levels ** k
    if spec.method == "latin_hypercube":
        return spec.samples
    return spec.samples * (k + 2)


def design_count(spec: SweepSpec) -> int:
    return points_count(spec) * len(spec.aircraft)


def load_spec(path_or_name: str) -> SweepSpec:
    """A spec from a YAML file, or a bundled one by name (``thesis``)."""
    p = pathlib.Path(path_or_name)
    if not p.exists() and (BUNDLED_DIR / f"{path_or_name}.yaml").exists():
        p = BUNDLED_DIR / f"{path_or_name}.yaml"
    if not p.exists():
        bundled = ", ".join(sorted(x.stem for x in BUNDLED_DIR.glob("*.yaml")))
        raise SpecError(f"{path_or_name}: no such spec file (bundled specs: {bundled})")
    try:
        data = load_yaml(read_text(p, "sweep spec", MAX_YAML_BYTES), str(p))
    except AgilityError as exc:  # InputFileError, YamlError: one line naming the file
        raise SpecError(str(exc)) from None
    return parse_spec(data, str(p))


EXAMPLE = """\
# agility sweep spec: `agility sweep THIS.yaml --out DIR`. Every key is checked; a bad one
# stops the sweep with a one-line error naming it and what is allowed.
name: example                 # names the report (letters, digits, _ or -)

# aircraft: bundled names or paths to aircraft files; every design is flown by each
aircraft: [f99a]

# the nominal flight condition: point metrics and maneuvers without their own are here
condition: {mach: 0.4, altitude_ft: 10000}

# maneuvers flown for every design (the maneuver library; `agility fly --list`), each
# with parameter overrides and optionally its own initial condition. Columns are
# prefixed with the label (default: the name).
maneuvers:
  - name: combat_cycle        # Kalviste DT, V/Vc, CCT; Dorn EA
    params: {roll_rate_scale: 10, g_onset_scale: 10}
  - name: max_accel           # thesis trajectory 3
    label: accel
    mach: 0.2728
    params: {initial_throttle: 1.0}

# model-based point metrics at the condition: all, none, or a list of their keys
point_metrics: all

# swept parameters. Scale factors on the aircraft file (1 = as the file):
#   thrust_scale, wing_area_scale, weight_scale, cl_max_scale, n_max_scale,
#   roll_rate_scale, g_onset_scale, spool_time_scale
# flight conditions (absolute): mach, altitude_ft
# range: [low, high] (required except for one_at_a_time). A maneuver's own scale
# parameter (e.g. g_onset_scale above) is multiplied by the swept one.
parameters:
  - {name: thrust_scale, range: [0.9, 1.1]}
  - {name: wing_area_scale, range: [0.9, 1.1]}
  - {name: weight_scale, range: [0.9, 1.1]}

# the design of experiments:
#   one_at_a_time   the thesis's: each parameter alone at levels_pct % about nominal
#                   (per parameter: levels_pct: [-10, -5, 0, 5, 10], inverse: true for
#                   value = nominal / (1 + d)); slopes through the origin
#   full_factorial  levels points per parameter over its range, every combination
#   latin_hypercube samples designs (scipy.stats.qmc, scrambled with seed)
#   sobol           Saltelli: samples (a power of 2) x (parameters + 2) designs, for
#                   first-order and total Sobol indices
design:
  method: latin_hypercube
  samples: 32
  seed: 1

# how it runs: designs per Dask task (each task flies them as one vectorised batch) and
# the integration step [s]
run: {batch_size: 16, dt_s: 0.01}
"""
