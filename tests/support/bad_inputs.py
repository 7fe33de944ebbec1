"""Generated bad inputs, and the verdict on what the code did with each.

Five kinds of user input: aircraft files, channel maps, CSV time histories, bags and
command lines. Each kind has a hypothesis strategy that mutates a valid input (or builds a
hostile one) and a ``check_*`` function that feeds it to the real code and returns an
:class:`Outcome`:

- ``accepted``: the input was taken and every result is physically possible;
- ``rejected``: a one-line user error (AgilityError, or exit code 2 with one stderr line);
- ``traceback``: any other exception, a multi-line error, or an internal error that a
  catch-all turned into text;
- ``impossible``: the input was taken but a result is physically impossible (a model
  with a non-positive wing area, a valid metric that is not finite, a sample outside
  its channel's plausibility limits, a command line accepted outside its documented range);
- ``hang``: no answer within the time limit.

The suite (tests/cli/test_bad_input_properties.py) asserts accepted-or-rejected on a few
dozen examples per kind; ``tools/fuzz.py`` counts the outcomes over hundreds.
"""

from __future__ import annotations

import contextlib
import copy
import functools
import io
import math
import os
import re
import signal
import tempfile
import traceback
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml
from hypothesis import strategies as st

ROOT = Path(__file__).resolve().parents[2]
F99A_TEXT = (ROOT / "ros2_ws/src/agility_sim/agility_sim/aircraft/f99a.yaml").read_text()
REFERENCE_BAG = ROOT / "bags/reference/loaded_roll"
KINDS = ("aircraft", "channel_map", "csv", "bag", "cli")
TIME_LIMIT_S = 60  #: an input that takes longer than this counts as a hang
#: what a reduction's catch-all writes for an unexpected exception (a traceback in disguise)
INTERNAL = re.compile(r"cannot reduce \([A-Za-z_]*(Error|Exception|Warning)\b")


@dataclass(frozen=True)
class Outcome:
    kind: str  #: accepted, rejected, traceback, impossible, hang
    detail: str = ""

    @property
    def ok(self) -> bool:
        return self.kind in ("accepted", "rejected")


class Hang(Exception):
    pass


@contextlib.contextmanager
def time_limit(seconds: float):
    """Raise Hang if the block runs longer than ``seconds`` (main thread, POSIX)."""
    def on_alarm(signum, frame):
        raise Hang(f"no answer in {seconds} s")

    old = signal.signal(signal.SIGALRM, on_alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


def verdict(fn, *args) -> Outcome:
    """Run ``fn(*args)``: it returns None (accepted and possible) or why it is impossible."""
    from agility_sim.errors import AgilityError

    try:
        with time_limit(TIME_LIMIT_S):
            problem = fn(*args)
    except Hang as exc:
        return Outcome("hang", str(exc))
    except AgilityError as exc:
        msg = str(exc)
        if not msg.strip() or "\n" in msg:
            return Outcome("traceback", f"not one line: {msg!r}")
        return Outcome("rejected", msg)
    except BaseException as exc:  # noqa: BLE001 - this is what is being counted
        if isinstance(exc, KeyboardInterrupt):
            raise
        return Outcome("traceback", "".join(traceback.format_exception(exc))[-2000:])
    if problem:
        return Outcome("impossible", problem)
    return Outcome("accepted")


# ---- values ------------------------------------------------------------------------------
NASTY_FLOATS = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0.0, -0.0, 1e308, -1e308, 1e-308, -1.0, 1e9, -1e9, 0.5, 2.0, 100.0]))
SCALARS = st.one_of(
    st.none(), st.booleans(), st.integers(-10**12, 10**12), NASTY_FLOATS,
    st.text(max_size=8), st.sampled_from(["ft", "kt", "deg", "lbf", "m", "", "max", "1e400"]))
VALUES = st.recursive(SCALARS, lambda kids: st.one_of(
    st.lists(kids, max_size=5), st.dictionaries(st.text(max_size=6), kids, max_size=4)),
    max_leaves=12)
YAML_NOISE = st.text(alphabet="[]{}:,-&*!|>'\"#?\n\t 0123456789.eE+abcxyz_", max_size=12)


def _paths(node, prefix=()):
    """Every (path, value) in a nested dict/list document."""
    yield prefix, node
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _paths(v, (*prefix, k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _paths(v, (*prefix, i))


def _set(doc, path, value, delete=False):
    node = doc
    for k in path[:-1]:
        node = node[k]
    if delete:
        del node[path[-1]]
    else:
        node[path[-1]] = value


@st.composite
def mutated_document(draw, base: dict, max_edits: int = 3):
    """``base`` with a few entries replaced by nasty values, deleted, or nested deep."""
    doc = copy.deepcopy(base)
    for _ in range(draw(st.integers(1, max_edits))):
        paths = [p for p, _ in _paths(doc) if p]
        if not paths:
            break
        path = draw(st.sampled_from(paths))
        op = draw(st.sampled_from(["replace", "replace", "replace", "delete", "scale",
                                   "negate", "nest"]))
        try:
            node = functools.reduce(lambda n, k: n[k], path, doc)
        except (KeyError, IndexError, TypeError):
            continue
        if op == "delete":
            _set(doc, path, None, delete=True)
        elif op in ("scale", "negate") and isinstance(node, (int, float)) \
                and not isinstance(node, bool):
            _set(doc, path, -node if op == "negate" else node * draw(NASTY_FLOATS))
        elif op == "nest":
            _set(doc, path, functools.reduce(lambda v, _: [v], range(draw(
                st.integers(10, 200))), node))
        else:
            _set(doc, path, draw(VALUES))
    return doc


def _dump(doc) -> str:
    try:
        return yaml.safe_dump(doc, sort_keys=False, allow_unicode=True)
    except (yaml.YAMLError, RecursionError, ValueError):
        return "name: x\n"


@st.composite
def mutated_text(draw, base: str, max_edits: int = 4):
    """``base`` with a few spans replaced by YAML punctuation, lines duplicated or cut."""
    text = base
    for _ in range(draw(st.integers(1, max_edits))):
        op = draw(st.sampled_from(["splice", "splice", "dup_line", "cut"]))
        i = draw(st.integers(0, len(text)))
        if op == "splice":
            j = min(len(text), i + draw(st.integers(0, 8)))
            text = text[:i] + draw(YAML_NOISE) + text[j:]
        elif op == "dup_line":
            lines = text.splitlines(keepends=True)
            k = draw(st.integers(0, max(0, len(lines) - 1)))
            text = "".join(lines[:k + 1] + lines[k:k + 1] + lines[k + 1:])
        else:
            text = text[:i]
    return text


# ---- aircraft files ----------------------------------------------------------------------
F99A_DOC = yaml.safe_load(F99A_TEXT)


def aircraft_texts():
    """Aircraft files: structurally mutated documents, edited text, and hostile shapes."""
    return st.one_of(
        mutated_document(F99A_DOC).map(_dump),
        mutated_text(F99A_TEXT),
        st.builds(lambda n: "name: " + "[" * n + "]" * n, st.integers(40, 30000)),
        st.builds(lambda k: F99A_TEXT + "\n" + "\n".join(
            f"x{i}: &a{i} [{', '.join([f'*a{i - 1}'] * 9)}]" if i else "x0: &a0 [1,2,3]"
            for i in range(k)), st.integers(1, 12)),
    )


def _aircraft_problem(ac) -> str | None:
    """Why an accepted aircraft model is physically impossible, or None."""
    scalars = {"wing_area_m2": ac.wing_area_m2, "weight_n": ac.weight_n,
               "alpha_max_rad": ac.alpha_max_rad, "mach_max": ac.mach_max,
               "g_onset_max_per_s": ac.g_onset_max_per_s, "spool_time_s": ac.spool_time_s}
    for k, v in scalars.items():
        if not (math.isfinite(v) and v > 0):
            return f"{k} = {v}"
    if not ac.load_factor_min <= 0 < 1 <= ac.load_factor_max:
        return f"load factors {ac.load_factor_min}..{ac.load_factor_max}"
    thrust = ac.thrust_n.z
    if not np.all(np.isfinite(thrust)) or np.any(thrust < 0):
        return "thrust table not finite or negative"
    if np.any(thrust[0] > thrust[1]) or np.any(thrust[1] > thrust[2]):
        return "idle > MIL or MIL > max thrust"
    aero = ac.aero.y
    if ac.cl_max_altitude is not None:  # the per-Mach C_Lmax row is NaN then
        from agility_sim.aircraft import AERO_FIELDS

        aero = np.vstack([np.delete(aero, AERO_FIELDS.index("cl_max"), axis=0),
                          ac.cl_max_altitude.z])
    if not np.all(np.isfinite(aero)):
        return "aerodynamic table not finite"
    return None


def check_aircraft(text: str) -> Outcome:
    """Load an aircraft file from disk (the CLI's path) and judge the model; a model that
    loads is also flown through the point-performance code at a legal condition."""
    def run():
        from agility_graph.cli.point_cmd import point_dict
        from agility_sim.aircraft import load_aircraft
        from agility_sim.units import FT_M

        with tempfile.TemporaryDirectory() as d:
            p = Path(d) / "fuzz.yaml"
            p.write_text(text, errors="surrogateescape")
            ac = load_aircraft(str(p))
        problem = _aircraft_problem(ac)
        if problem:
            return problem
        mach = min(0.4, 0.5 * ac.mach_max)
        with np.errstate(all="ignore"):
            d = point_dict(ac, 10000.0 * FT_M, mach)
        if not math.isfinite(d["wing_loading_pa"]) or d["wing_loading_pa"] <= 0:
            return f"wing loading {d['wing_loading_pa']}"
        return None

    return verdict(run)


# ---- channel maps ------------------------------------------------------------------------
def _channel_names():
    from agility_sim.channels import CHANNELS

    return [*CHANNELS, "time_s", "bogus", "Altitude"]


def _unit_names():
    from agility_metrics.reduction.units import known_units

    return [*known_units(), "furlong", "", "FT", None]


@st.composite
def channel_map_docs(draw):
    """Channel-map documents: mostly plausible shapes with nasty values in them."""
    names = _channel_names()
    chans = {}
    for ch in draw(st.lists(st.sampled_from(names), min_size=0, max_size=5, unique=True)):
        if draw(st.booleans()):
            chans[ch] = draw(st.sampled_from(["altitude_m", "mach", "time_s", "NOPE"]))
            continue
        spec = {"column": draw(st.sampled_from(["altitude_m", "mach", "true_airspeed_mps",
                                                "heading_rad", "time_s", "NOPE"]))}
        if draw(st.booleans()):
            spec["units"] = draw(st.sampled_from(_unit_names()))
        for key in ("scale", "offset"):
            if draw(st.integers(0, 3)) == 0:
                spec[key] = draw(st.one_of(NASTY_FLOATS, SCALARS))
        if draw(st.integers(0, 4)) == 0:
            spec["range"] = draw(st.one_of(st.lists(NASTY_FLOATS, max_size=3), SCALARS))
        if draw(st.integers(0, 6)) == 0:
            spec[draw(st.sampled_from(["topic", "field", "unwrap", "extra"]))] = draw(VALUES)
        chans[ch] = spec
    doc = {"time": draw(st.one_of(st.just({"column": "time_s", "units": "s"}),
                                  st.sampled_from(["time_s", "header", "log", None]),
                                  st.builds(lambda u: {"column": "time_s", "units": u},
                                            st.sampled_from(_unit_names())), VALUES)),
           "channels": chans}
    if draw(st.integers(0, 2)) == 0:
        doc["constants"] = {draw(st.sampled_from(names)): draw(st.one_of(
            NASTY_FLOATS, st.builds(lambda v, u: {"value": v, "units": u}, NASTY_FLOATS,
                                    st.sampled_from(_unit_names()))))}
    if draw(st.integers(0, 5)) == 0:
        doc[draw(st.sampled_from(["name", "aircraft", "events", "metrics", "junk"]))] = \
            draw(VALUES)
    return doc


#: a channel map that reads the base CSV, and the units each channel could be given in
GOOD_MAP = {"name": "fuzz", "time": {"column": "time_s", "units": "s"},
            "channels": {"altitude_m": {"column": "altitude_m", "units": "m"},
                         "true_airspeed_mps": {"column": "true_airspeed_mps", "units": "m/s"},
                         "heading_rad": {"column": "heading_rad", "units": "rad"},
                         "load_factor": {"column": "load_factor", "units": "g"},
                         "weight_n": {"column": "weight_n", "units": "N"}},
            "constants": {"throttle": 1.0}}


def channel_map_texts():
    return st.one_of(
        channel_map_docs().map(_dump),
        mutated_document(GOOD_MAP, 2).map(_dump),
        st.just(GOOD_MAP).map(_dump).flatmap(lambda t: mutated_text(t, 2)),
        channel_map_docs().map(_dump).flatmap(lambda t: mutated_text(t, 3)))


def _map_problem(cmap) -> str | None:
    from agility_metrics.reduction.plausibility import implausible
    from agility_sim.channels import CHANNELS

    for name, s in cmap.channels.items():
        if s.units_given and s.unit.si != CHANNELS[name].units:
            return f"{name} accepted in {s.unit.si}"
        if not (math.isfinite(s.scale) and s.scale != 0 and math.isfinite(s.offset)):
            return f"{name}: scale {s.scale}, offset {s.offset}"
        if s.range is not None and not (all(map(math.isfinite, s.range))
                                        and s.range[0] != s.range[1]):
            return f"{name}: range {s.range}"
    for name, v in cmap.constants.items():
        if implausible(name, v):
            return f"constant {name} = {v}"
    return None


def check_channel_map(text: str, csv_path: Path) -> Outcome:
    """Load a channel map from disk; one that loads also reduces a real CSV through it."""
    def run():
        from agility_metrics.reduction.channel_map import load_channel_map
        from agility_metrics.reduction.reduce import ReduceOptions, reduce_input

        with tempfile.TemporaryDirectory() as d:
            p = Path(d) / "map.yaml"
            p.write_text(text, errors="surrogateescape")
            cmap = load_channel_map(p)
        problem = _map_problem(cmap)
        if problem:
            return problem
        res = reduce_input(csv_path, ReduceOptions(channel_map=cmap, keep_history=True))
        return _reduction_problem(res)

    return verdict(run)


# ---- reductions (CSV and bags) -----------------------------------------------------------
def _reduction_problem(res) -> str | None:
    """Why a reduction's result lies (an internal error, an impossible sample or a valid
    metric that is not finite), or None. A one-line error entry is a rejection."""
    from agility_metrics.reduction.plausibility import LIMITS, plausible
    from agility_sim.errors import AgilityError

    if res.error:
        if INTERNAL.search(res.error) or "\n" in res.error:
            raise RuntimeError(f"internal error reported as text: {res.error}")
        raise AgilityError(res.error)
    for seg in res.segments:
        for name, v in (seg.history or {}).items():
            if name in LIMITS and not plausible(name, v).all():
                bad = np.asarray(v)[~plausible(name, v)][0]
                return f"segment {seg.index}: {name} = {bad} kept"
    for tp in res.test_points:
        for m in tp.metrics.values():
            if m.valid and not (m.value is not None and math.isfinite(m.value)):
                return f"{tp.id} {m.name} valid with value {m.value}"
    return None


def check_reduce(path: Path, cmap=None) -> Outcome:
    def run():
        from agility_metrics.reduction.reduce import ReduceOptions, reduce_input

        return _reduction_problem(reduce_input(path, ReduceOptions(channel_map=cmap,
                                                                   keep_history=True)))

    return verdict(run)


@functools.lru_cache(maxsize=1)
def base_csv_bytes() -> bytes:
    """A headless combat cycle's time history at 25 Hz, as ``fly --csv`` writes it."""
    from agility_graph.cli.fly_cmd import write_csv
    from agility_sim.aircraft import load_aircraft
    from agility_sim.maneuvers import build_maneuver, fly

    run = fly(build_maneuver("combat_cycle"), load_aircraft("f99a"), dt_s=0.04)
    with tempfile.TemporaryDirectory() as d:
        p = Path(d) / "base.csv"
        write_csv(str(p), run.single())
        return p.read_bytes()


CELL_NOISE = st.one_of(st.sampled_from(["", "nan", "inf", "-inf", "1e308", "-1e308", "0",
                                        "-1", "x", "1,5", '"', "1e999", "0x10"]),
                       st.floats(allow_nan=True, allow_infinity=True).map(repr),
                       st.text(max_size=5))


@st.composite
def csv_bytes(draw):
    """The base CSV with cells, rows, the header or the bytes damaged."""
    text = base_csv_bytes().decode()
    rows = [r.split(",") for r in text.splitlines()]
    for _ in range(draw(st.integers(1, 6))):
        op = draw(st.sampled_from(["cells", "cells", "column", "rows", "header", "shuffle",
                                   "delimiter", "truncate", "bom"]))
        if op == "cells":
            col = draw(st.integers(0, len(rows[0]) - 1))
            lo = draw(st.integers(1, len(rows) - 1))
            hi = min(len(rows), lo + draw(st.integers(1, 200)))
            cell = draw(CELL_NOISE)
            for r in rows[lo:hi]:
                if col < len(r):
                    r[col] = cell
        elif op == "column":  # a whole column scaled, negated or offset
            col = draw(st.integers(1, len(rows[0]) - 1))
            f = draw(st.sampled_from([-1.0, 0.0, 1e6, 1e-6, 1e300]))
            for r in rows[1:]:
                with contextlib.suppress(ValueError, IndexError):
                    r[col] = repr(float(r[col]) * f)
        elif op == "rows":
            k = draw(st.integers(1, len(rows) - 1))
            n = draw(st.integers(1, 300))
            rows = rows[:k] + (rows[k:k + n] * 2 if draw(st.booleans()) else []) + rows[k + n:]
        elif op == "header":
            i = draw(st.integers(0, len(rows[0]) - 1))
            rows[0][i] = draw(st.sampled_from(["", "time_s", "altitude_m", "x", "1.0"]))
        elif op == "shuffle":
            body = rows[1:]
            perm = draw(st.permutations(range(min(len(body), 50))))
            rows = [rows[0], *[body[i] for i in perm], *body[len(perm):]]
    sep = ","
    data = "\n".join(sep.join(r) for r in rows).encode()
    if draw(st.integers(0, 8)) == 0:
        data = data.replace(b",", draw(st.sampled_from([b";", b"\t", b"|", b" "])))
    if draw(st.integers(0, 8)) == 0:
        data = data[:draw(st.integers(0, len(data)))]
    if draw(st.integers(0, 10)) == 0:
        data = b"\xef\xbb\xbf" + data.replace(b"\n", b"\r\n")
    if draw(st.integers(0, 12)) == 0:
        i = draw(st.integers(0, len(data)))
        data = data[:i] + draw(st.binary(max_size=16)) + data[i:]
    return data


def check_csv(data: bytes) -> Outcome:
    with tempfile.TemporaryDirectory() as d:
        p = Path(d) / "fuzz.csv"
        p.write_bytes(data)
        return check_reduce(p)


# ---- bags --------------------------------------------------------------------------------
@functools.lru_cache(maxsize=1)
def _reference_bag() -> tuple[bytes, str]:
    mcap = next(REFERENCE_BAG.glob("*.mcap"))
    return mcap.read_bytes(), (REFERENCE_BAG / "metadata.yaml").read_text()


@st.composite
def bag_dirs(draw):
    """The reference bag (a recorded loaded roll) with its bytes or metadata damaged."""
    data, meta = _reference_bag()
    buf = bytearray(data)
    for _ in range(draw(st.integers(1, 4))):
        op = draw(st.sampled_from(["flip", "flip", "zero", "truncate", "insert", "meta"]))
        i = draw(st.integers(0, len(buf) - 1))
        if op == "flip":
            for _ in range(draw(st.integers(1, 20))):
                j = draw(st.integers(0, len(buf) - 1))
                buf[j] ^= 1 << draw(st.integers(0, 7))
        elif op == "zero":
            n = draw(st.integers(1, 4096))
            buf[i:i + n] = bytes(len(buf[i:i + n]))
        elif op == "truncate":
            del buf[i:]
            if not buf:
                buf = bytearray(b"\x89")
        elif op == "insert":
            buf[i:i] = draw(st.binary(min_size=1, max_size=64))
        else:
            meta = draw(mutated_text(meta, 2))
    return bytes(buf), meta


def check_bag(bag: tuple[bytes, str]) -> Outcome:
    """A damaged bag through both readers: the reduction and the replay's run reader."""
    data, meta = bag
    with tempfile.TemporaryDirectory() as d:
        p = Path(d) / "bag"
        p.mkdir()
        (p / "loaded_roll.mcap").write_bytes(data)
        (p / "metadata.yaml").write_text(meta, errors="surrogateescape")
        first = check_reduce(p)
        if not first.ok:
            return first

        def replay_reader():
            from agility_metrics.bag import open_bag, read_run
            from agility_metrics.bag.errors import TruncatedBagError

            try:
                bagc = open_bag(p)
            except TruncatedBagError:
                bagc = open_bag(p, recover=True)
            records = read_run(bagc)
            for r in records:
                for k, v in r.history.items():
                    if k != "flags" and not np.all(np.isfinite(v)):
                        return f"replayed state {k} not finite"
            return None

        second = verdict(replay_reader)
        return second if not second.ok or first.kind == "rejected" else first


# ---- command lines -----------------------------------------------------------------------
NUMBER_TEXT = st.one_of(
    st.sampled_from(["nan", "-nan", "inf", "-inf", "1e308", "-1e6", "-1", "0", "-0", "1e-300",
                     "0x10", "", "1=2", "max", "10000", "0.4", "0.05", "2.5", "60000",
                     "60001", "-.5", "1e", " 5", "0.1", "left", "right", "1_000"]),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(-10**6, 10**6).map(str), st.text(max_size=6))


@st.composite
def command_lines(draw, paths: dict[str, str]):
    """(argv, oracle): an agility command line with nasty values; ``oracle`` is the set of
    documented constraints a line must meet to be accepted (checked on exit 0)."""
    from agility_sim.maneuvers import MANEUVERS
    from agility_sim.maneuvers.library import COMMON_PARAMS

    cmd = draw(st.sampled_from(["point", "fly", "envelope", "reduce", "correlate",
                                "replay", "study"]))
    argv = [cmd]
    pick = functools.partial(draw)
    path = st.sampled_from(list(paths.values()))
    if cmd in ("point", "fly"):
        if cmd == "fly":
            man = pick(st.sampled_from([*MANEUVERS, "nope", ""]))
            argv.append(man)
            for _ in range(pick(st.integers(0, 3))):
                names = [*MANEUVERS.get(man, MANEUVERS["level_turn"]).params, *COMMON_PARAMS,
                         "bogus"]
                argv += ["--set", f"{pick(st.sampled_from(names))}={pick(NUMBER_TEXT)}"]
            if pick(st.booleans()):
                argv += ["--dt", pick(NUMBER_TEXT)]
            if pick(st.integers(0, 3)) == 0:
                argv += ["--csv", pick(path)]
        for opt in ("--alt-ft", "--mach"):
            if pick(st.booleans()):
                argv += [opt, pick(NUMBER_TEXT)]
        if pick(st.integers(0, 3)) == 0:
            argv += ["--aircraft", pick(st.one_of(path, st.sampled_from(["f99a", "nope"])))]
    elif cmd == "envelope":
        argv += ["--out", pick(path)]
        for opt in ("--alt-ft", "--mach"):
            if pick(st.booleans()):
                argv += [opt, *pick(st.lists(NUMBER_TEXT, min_size=0, max_size=4))]
        if pick(st.booleans()):
            argv += ["--ref-alt-ft", pick(NUMBER_TEXT)]
    elif cmd == "reduce":
        argv += pick(st.lists(path, min_size=1, max_size=2))
        for opt in ("--smooth-window", "--min-rate"):
            if pick(st.booleans()):
                argv += [opt, pick(NUMBER_TEXT)]
        if pick(st.integers(0, 2)) == 0:
            argv += ["--channels", pick(path)]
        if pick(st.integers(0, 3)) == 0:
            argv += ["--aircraft", pick(path)]
    elif cmd == "correlate":
        argv += [pick(path), "--out", pick(path), "--no-charts"]
    elif cmd == "replay":
        argv += [pick(st.sampled_from([paths[k] for k in paths if k != "bag"]))]
        if pick(st.booleans()):
            argv += ["--rate", pick(NUMBER_TEXT)]
    else:  # study: values only; a valid line flies nothing (--runs matches no run)
        argv += ["--out", pick(path), "--headless", "--runs", "no-such-run"]
        for opt in ("--jobs", "--dt"):
            if pick(st.booleans()):
                argv += [opt, pick(NUMBER_TEXT)]
    if pick(st.integers(0, 6)) == 0:  # an unknown option or a stray value
        argv.insert(pick(st.integers(1, len(argv))), pick(st.sampled_from(
            ["--nope", "-x", "-1e6", "--", "--json", "--help"])))
    return argv


def _float(text: str) -> float | None:
    try:
        return float(text)
    except ValueError:
        return None


def _accepted_line_problem(argv: list[str]) -> str | None:
    """An accepted point/fly line must meet the documented ranges; why not, or None."""
    if argv[0] not in ("point", "fly"):
        return None
    vals = {}
    for i, a in enumerate(argv[:-1]):
        if a in ("--alt-ft", "--mach", "--dt"):
            vals[a] = _float(argv[i + 1])
        if a == "--set":
            name, _, value = argv[i + 1].partition("=")
            if name == "direction" and value.strip().lower() not in ("-1", "1", "+1", "left",
                                                                     "right"):
                return f"direction={value} accepted"
    alt, mach, dt = vals.get("--alt-ft", 0.0), vals.get("--mach", 0.4), vals.get("--dt", 0.01)
    if alt is None or not 0.0 <= alt <= 60000.0:
        return f"--alt-ft {alt} accepted"
    if mach is None or not 0.05 <= mach < 2.5:
        return f"--mach {mach} accepted"
    if dt is None or not 1e-4 <= dt <= 0.1:
        return f"--dt {dt} accepted"
    return None


def check_command_line(argv: list[str]) -> Outcome:
    """Run the real parser and each command's own validation; ``point``, ``reduce``,
    ``correlate``, ``study`` and bad-path ``replay`` run in full, ``fly`` and ``envelope``
    stop before flying or drawing (their validation is the part under test)."""
    from agility_graph.cli import common
    from agility_graph.cli.main import build_parser

    out, err = io.StringIO(), io.StringIO()

    def run():
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                args = build_parser().parse_args(argv)
                if args.command == "fly":
                    from agility_graph.cli.fly_cmd import prepare

                    args.headless = True
                    code = common.run_guarded(lambda a: prepare(a) and 0, args)
                elif args.command == "envelope":
                    from agility_metrics.envelope import check_inputs

                    def validate(a):
                        ac = common.get_aircraft(a.aircraft)
                        common.check_output_path(a.out, "--out", [a.aircraft])
                        check_inputs(ac, a.alt_ft, a.mach, a.ref_alt_ft, a.controls)

                    code = common.run_guarded(lambda a: validate(a) or 0, args)
                else:
                    code = common.run_guarded(args.func, args)
            except SystemExit as exc:
                code = exc.code if isinstance(exc.code, int) else 1
        notes = ("agility correlate: ", "agility reduce: warning", "agility study: ")
        lines = [ln for ln in err.getvalue().splitlines() if ln.strip()
                 and (" error: " in ln or not ln.startswith(notes))]
        if "Traceback" in err.getvalue():
            raise RuntimeError(err.getvalue())
        if code == 2 and len(lines) != 1 and "--help" not in argv:
            raise RuntimeError(f"exit 2 with {len(lines)} stderr lines: {err.getvalue()!r}")
        if code not in (0, 1, 2):
            raise RuntimeError(f"exit code {code}")
        if code == 2:
            from agility_sim.errors import AgilityError

            raise AgilityError(lines[0] if lines else "usage")
        return None if "--help" in argv else _accepted_line_problem(argv)

    return verdict(run)


def cli_paths(d: Path) -> dict[str, str]:
    """Paths a generated command line may name: good files, a FIFO, devices, a directory,
    a file standing where a directory is expected, and nothing at all."""
    d.mkdir(parents=True, exist_ok=True)
    (d / "base.csv").write_bytes(base_csv_bytes())
    (d / "aircraft.yaml").write_text(F99A_TEXT)
    (d / "plain").write_text("x")
    fifo = d / "fifo"
    if not fifo.exists():
        os.mkfifo(fifo)
    (d / "dir").mkdir(exist_ok=True)
    return {"csv": str(d / "base.csv"), "aircraft": str(d / "aircraft.yaml"),
            "bag": str(REFERENCE_BAG), "fifo": str(fifo), "zero": "/dev/zero",
            "full": "/dev/full", "dir": str(d / "dir"), "under_file": str(d / "plain/sub"),
            "missing": str(d / "missing/x"), "proc": "/proc/x", "out": str(d / "out")}
