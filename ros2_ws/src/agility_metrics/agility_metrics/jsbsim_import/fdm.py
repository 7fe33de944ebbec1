"""The one wrapper around JSBSim: load a model, solve its steady pull-ups, fly it, read
its engines and forces.

A pull-up is solved here on JSBSim's own model, not by JSBSim's trim routine (FGTrim): its
forces and moments are evaluated at an initial condition with the integration suspended
(``run_ic``, which also puts the engines at the throttle's steady thrust), and Newton's
method moves the angle of attack and the pitch command. FGTrim's pull-up mode also trims
the lateral axes, which for these models wander off (at M 0.8 / 10,000 ft and 7.5 g the
F-16's ends at 30 deg of bank and 5.6 deg of sideslip, "vdot doesn't appear to be
trimmable"), and it searches the angle of attack only within the model's alpha limits
(-5 to 20 deg when the model sets none, as these do), so it stopped short of the lift
limit; its throttle axis stops at a command of 1, below the F-15's afterburner.

Imperial units at this edge (JSBSim's own: ft, lbf, slug, deg); callers convert.
"""

from __future__ import annotations

import contextlib
import io
import math
import os
import pathlib
import xml.etree.ElementTree as ET
from dataclasses import dataclass

os.environ.setdefault("JSBSIM_DEBUG", "0")
import jsbsim  # noqa: E402
from agility_sim.errors import AgilityError, UnknownNameError  # noqa: E402

#: The fighters of the jsbsim wheel this project bundles or has imported, by the name the
#: workbench uses -> JSBSim model directory.
FIGHTERS = {"f16": "f16", "f15": "f15", "t38": "T38", "f4n": "F4N", "a4": "A4"}
#: Newton solution of a pull-up (:meth:`Model.pullup`): residual bounds on the normal load
#: factor [-] and on the pitch acceleration [rad/s^2], iteration limit, finite-difference
#: steps (angle of attack [deg], pitch command [-], load factor [-]) and step limits.
N_TOL, QDOT_TOL, ITERATIONS = 1e-5, 1e-5, 30
#: Evaluations of one state (``run_ic``) at most until its forces are steady.
SETTLE_RUNS = 12
FD_STEP = {"alpha": 1e-2, "pitch": 1e-3, "n": 1e-3}
MAX_STEP = {"alpha": 5.0, "pitch": 0.25, "n": 2.0}
ALPHA_RANGE_DEG = (-10.0, 60.0)
#: The pitch command the solution moves (JSBSim's own trim moves the same one).
PITCH_CMD = "fcs/pitch-trim-cmd-norm"
#: Terrain elevation under every condition [ft]: sea level is flown, not landed on.
TERRAIN_FT = -20000.0


class ImportFailure(AgilityError):
    """A model or a condition that cannot be imported (one line, exit 2)."""


def jsbsim_root() -> pathlib.Path:
    return pathlib.Path(jsbsim.get_default_root_dir())


def jsbsim_version() -> str:
    return str(jsbsim.__version__)


def _engine_files(xml_path: pathlib.Path,
                  engine_dirs: list[pathlib.Path]) -> list[ET.Element | None]:
    """The parsed engine files an aircraft XML names (None where one is missing)."""
    try:
        root = ET.parse(xml_path).getroot()
    except (ET.ParseError, OSError):
        return []
    out: list[ET.Element | None] = []
    for eng in root.iter("engine"):
        name = eng.get("file")
        found = None
        for d in engine_dirs:
            f = d / f"{name}.xml"
            if f.is_file():
                with contextlib.suppress(ET.ParseError, OSError):
                    found = ET.parse(f).getroot()
                break
        out.append(found)
    return out


def _engine_dirs(model_dir: pathlib.Path, root: pathlib.Path) -> list[pathlib.Path]:
    return [model_dir / "Engines", model_dir / "engine", root / "engine"]


def importable_models() -> list[str]:
    """JSBSim models of the wheel powered only by turbine (jet) engines."""
    root = jsbsim_root()
    out = []
    for d in sorted((root / "aircraft").iterdir()):
        xml = d / f"{d.name}.xml"
        if not xml.is_file():
            continue
        engines = _engine_files(xml, _engine_dirs(d, root))
        if engines and all(e is not None and e.tag == "turbine_engine" for e in engines):
            out.append(d.name)
    return out


def resolve_model(spec: str) -> tuple[str, pathlib.Path]:
    """(model name, aircraft directory's parent) of a name (``f16``, ``T38``) or a path to a
    JSBSim aircraft directory or XML file."""
    p = pathlib.Path(spec)
    if p.suffix == ".xml" and p.is_file():
        return p.stem, p.resolve().parent.parent
    if p.is_dir() and (p / f"{p.name}.xml").is_file():
        return p.name, p.resolve().parent
    if p.exists() or "/" in spec:
        raise ImportFailure(f"{spec}: not a JSBSim aircraft directory (DIR/DIR.xml) or XML file")
    models = importable_models()
    name = FIGHTERS.get(spec.lower(), spec)
    for m in models:
        if m.lower() == name.lower():
            return m, jsbsim_root() / "aircraft"
    raise UnknownNameError("JSBSim model", spec, models)


@contextlib.contextmanager
def quiet():
    """Silence JSBSim's console messages (C++ streams on fds 1 and 2, and its Python logger
    on sys.stdout and sys.stderr, whatever they are)."""
    saved = [os.dup(1), os.dup(2)]
    null = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(null, 1)
        os.dup2(null, 2)
        with contextlib.redirect_stdout(io.StringIO()), \
                contextlib.redirect_stderr(io.StringIO()):
            yield
    finally:
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        for fd in (*saved, null):
            os.close(fd)


@dataclass
class TrimPoint:
    """A solved pull-up of JSBSim, in JSBSim's units."""

    mach: float
    altitude_ft: float
    target_nlf: float  #: the normal load factor (L + T_n)/W solved for
    alpha_deg: float
    lift_lbf: float
    drag_lbf: float
    thrust_lbf: float  #: along the body x axis, all engines
    thrust_z_lbf: float  #: along the body z axis (down), all engines
    throttle_cmd: float
    pitch_cmd: float  #: the pitch command of the solution (PITCH_CMD)
    elevator_deg: float
    weight_lbf: float
    qbar_psf: float
    wing_area_ft2: float
    vt_fps: float
    udot_fps2: float
    wdot_fps2: float
    qdot_rps2: float

    @property
    def cl(self) -> float:
        return self.lift_lbf / (self.qbar_psf * self.wing_area_ft2)

    @property
    def cd(self) -> float:
        return self.drag_lbf / (self.qbar_psf * self.wing_area_ft2)

    @property
    def normal_load_factor(self) -> float:
        """(L + T_x sin(alpha) - T_z cos(alpha)) / W: the force normal to the path / W."""
        a = math.radians(self.alpha_deg)
        return (self.lift_lbf + self.thrust_lbf * math.sin(a) - self.thrust_z_lbf * math.cos(a)) \
            / self.weight_lbf

    @property
    def along_lbf(self) -> float:
        """T_x cos(alpha) + T_z sin(alpha) - D: the force along the path [lbf]."""
        a = math.radians(self.alpha_deg)
        return self.thrust_lbf * math.cos(a) + self.thrust_z_lbf * math.sin(a) - self.drag_lbf

    @property
    def ps_fps(self) -> float:
        """Specific excess power V (T_along - D)/W [ft/s] (level flight)."""
        return self.vt_fps * self.along_lbf / self.weight_lbf


def _augmentation(engine: ET.Element | None) -> tuple[bool, int]:
    """(augmented, JSBSim's augmethod) of a turbine engine file."""
    if engine is None:
        return False, 0

    def num(tag: str) -> int:
        el = engine.find(tag)
        try:
            return int(float(el.text)) if el is not None and el.text else 0
        except ValueError:
            return 0

    return num("augmented") == 1, num("augmethod")


class Model:
    """One loaded JSBSim aircraft, engines running, fuel held at its initial load."""

    def __init__(self, spec: str) -> None:
        self.name, self.aircraft_dir = resolve_model(spec)
        self._load()
        fdm = self.fdm
        self.props = {p.split(" ")[0] for p in fdm.query_property_catalog("").split("\n") if p}
        self.engines = fdm.get_propulsion().get_num_engines()
        if self.engines < 1:
            raise ImportFailure(f"JSBSim model {self.name!r}: has no engine")
        self.tanks = [i for i in range(32) if self._tank(i) in self.props]
        self.fuel_lbs = [fdm[self._tank(i)] for i in self.tanks]
        #: a fly-by-wire pitch law the solution would fight; bypassed for it when present
        self.fbw_override = "fcs/fbw-override" in self.props
        self.path = str(self.aircraft_dir / self.name)
        self.max_throttle, self.augmentation = self._max_power()

    def reload(self) -> None:
        """A fresh instance of the model: FCS states (flaps, integrators) survive an
        initial condition, so one follows every flight."""
        self._load()

    def _load(self) -> None:
        """(Re)load the model (see :meth:`reload`)."""
        aircraft_dir, root = self.aircraft_dir, jsbsim_root()
        with quiet():
            fdm = jsbsim.FGFDMExec(str(root), None)
            fdm.set_debug_level(0)
            dirs = _engine_dirs(aircraft_dir / self.name, root)
            engine_dir = next((d for d in dirs if d.is_dir()), root / "engine")
            try:
                ok = fdm.load_model_with_paths(self.name, str(aircraft_dir), str(engine_dir),
                                               str(root / "systems"))
            except jsbsim.BaseError:
                ok = False
        if not ok:
            raise ImportFailure(f"JSBSim model {self.name!r}: JSBSim cannot load it")
        self.fdm = fdm

    def _max_power(self) -> tuple[float, str]:
        """(throttle command of maximum power, how it was found).

        JSBSim's turbine lights its afterburner by one of three methods (augmethod): 1, a
        throttle position above 0.99; 2, a throttle position above 1 (the range 1..2 is the
        afterburner's); 0, a property of its own. A model with augmethod 2 whose FCS
        throttle law maps the command 1 below position 2 (the F-15's has no throttle law:
        position = command) reaches maximum afterburner at command 2 / position(1)."""
        root = jsbsim_root()
        model_dir = self.aircraft_dir / self.name
        engines = _engine_files(model_dir / f"{self.name}.xml", _engine_dirs(model_dir, root))
        aug = {_augmentation(e) for e in engines}
        if not any(a for a, _ in aug):
            return 1.0, "not augmented: maximum power is MIL, fcs/throttle-cmd-norm = 1"
        methods = {m for a, m in aug if a}
        if methods == {1}:
            return 1.0, ("afterburner at throttle position > 0.99 (augmethod 1): "
                         "fcs/throttle-cmd-norm = 1")
        if methods == {2}:
            self.start(0.6, 10000.0, throttle=1.0)
            pos = self.fdm["fcs/throttle-pos-norm"]
            cmd = 1.0 if pos >= 2.0 - 1e-9 else 2.0 / pos
            return cmd, (f"afterburner over throttle positions 1..2 (augmethod 2); the FCS "
                         f"maps a command of 1 to position {pos:g}: maximum afterburner at "
                         f"fcs/throttle-cmd-norm = {cmd:g}")
        raise ImportFailure(f"JSBSim model {self.name!r}: afterburner commanded by a property "
                            f"(augmethod {sorted(methods)}), which the import does not drive")

    def _tank(self, i: int) -> str:
        return f"propulsion/tank[{i}]/contents-lbs"

    def __getitem__(self, prop: str) -> float:
        return self.fdm[prop]

    def set_throttle(self, cmd: float) -> None:
        for i in range(self.engines):
            self.fdm[f"fcs/throttle-cmd-norm[{i}]"] = cmd

    def start(self, mach: float, altitude_ft: float, throttle: float = 0.5,
              fcs: bool = True) -> None:
        """Set a level initial condition, refuel, run the engines, one step of the models."""
        fdm = self.fdm
        self._condition(mach, altitude_ft, 2.0, 0.0)
        with quiet():
            fdm.run_ic()
            fdm.get_propulsion().init_running(-1)
            self.set_throttle(throttle)
            if self.fbw_override:
                fdm["fcs/fbw-override"] = 0.0 if fcs else 1.0
            fdm.run()

    def _condition(self, mach: float, altitude_ft: float, alpha_deg: float,
                   q_rps: float) -> None:
        fdm = self.fdm
        for i, lbs in zip(self.tanks, self.fuel_lbs, strict=True):
            fdm[self._tank(i)] = lbs
        # clean and airborne: the gear up (JSBSim's models start with it down, and the
        # F-16's and T-38's gear drag nearly doubles their drag at M 0.6), the ground far
        # below the lowest altitude flown
        fdm["gear/gear-cmd-norm"] = 0.0
        fdm["ic/terrain-elevation-ft"] = TERRAIN_FT
        fdm["ic/h-sl-ft"] = altitude_ft
        fdm["ic/mach"] = mach
        fdm["ic/gamma-deg"] = 0.0
        fdm["ic/alpha-deg"] = alpha_deg
        fdm["ic/phi-deg"] = 0.0
        fdm["ic/beta-deg"] = 0.0
        fdm["ic/psi-true-deg"] = 0.0
        fdm["ic/p-rad_sec"] = 0.0
        fdm["ic/q-rad_sec"] = q_rps
        fdm["ic/r-rad_sec"] = 0.0

    def _evaluate(self, mach: float, altitude_ft: float, n: float, alpha_deg: float,
                  pitch: float, throttle: float) -> TrimPoint:
        """JSBSim's state at a level pull-up (pitch rate g (n - 1)/V), integration
        suspended."""
        fdm = self.fdm
        self._condition(mach, altitude_ft, alpha_deg, 0.0)
        fdm["ic/q-rad_sec"] = fdm["accelerations/gravity-ft_sec2"] * (n - 1.0) \
            / fdm["ic/vt-fps"]
        fdm[PITCH_CMD] = pitch
        self.set_throttle(throttle)
        if self.fbw_override:
            fdm["fcs/fbw-override"] = 1.0
        # FCS elements in trim status pass their input through; the rates of the
        # previous evaluation (alphadot) feed the next, so it is repeated until steady
        fdm.set_trim_status(True)
        last = None
        with quiet():
            for _ in range(SETTLE_RUNS):
                fdm.run_ic()
                now = (fdm["forces/fwz-aero-lbs"], fdm["accelerations/qdot-rad_sec2"])
                if last is not None and abs(now[0] - last[0]) <= 1e-7 * abs(now[0]) \
                        and abs(now[1] - last[1]) <= 0.1 * QDOT_TOL:
                    break
                last = now
        fdm.set_trim_status(False)
        return self.read(mach, altitude_ft, n, pitch)

    def pullup(self, mach: float, altitude_ft: float, n: float | None = None,
               alpha_deg: float | None = None, throttle: float | None = None,
               guess: TrimPoint | None = None) -> TrimPoint | None:
        """A steady level pull-up, wings level: pitch rate g (n - 1)/V, the throttle held
        (maximum power unless given), the FCS pitch law bypassed where the model lets it
        be; the angle of attack (or, with ``alpha_deg`` given instead of ``n``, the load
        factor) and the pitch command solved for (L + T_n)/W = n and qdot = 0 by Newton's
        method (finite-difference Jacobian). The speed is not held: udot is what the
        thrust leaves over. None where there is no solution on the rising side of the lift
        curve (the elevator at its stop, past the lift peak, outside ALPHA_RANGE_DEG)."""
        if (n is None) == (alpha_deg is None):
            raise ValueError("give exactly one of n and alpha_deg")
        thr = self.max_throttle if throttle is None else throttle
        free = "alpha" if n is not None else "n"
        x = {"alpha": alpha_deg if alpha_deg is not None else (guess.alpha_deg if guess
                                                               else 2.0 + 2.5 * (n - 1.0)),
             "n": n if n is not None else (guess.target_nlf if guess else 1.0),
             "pitch": guess.pitch_cmd if guess else 0.0}
        keys = (free, "pitch")

        def residual(v: dict) -> tuple[list[float], TrimPoint]:
            p = self._evaluate(mach, altitude_ft, v["n"], v["alpha"], v["pitch"], thr)
            return [p.normal_load_factor - v["n"], p.qdot_rps2], p

        for _ in range(ITERATIONS):
            r, p = residual(x)
            if abs(r[0]) <= N_TOL and abs(r[1]) <= QDOT_TOL:
                rising = residual({**x, "alpha": x["alpha"] + FD_STEP["alpha"]})[0][0] \
                    > r[0] if free == "alpha" else True
                if not rising:
                    return None
                p = self._evaluate(mach, altitude_ft, x["n"], x["alpha"], x["pitch"], thr)
                return p
            jac = []
            for k in keys:
                rk, _ = residual({**x, k: x[k] + FD_STEP[k]})
                jac.append([(rk[i] - r[i]) / FD_STEP[k] for i in range(2)])
            (a, c), (b, d) = jac  # columns: d r / d free, d r / d pitch
            det = a * d - b * c
            if det == 0.0 or not math.isfinite(det):
                return None
            step = {keys[0]: -(d * r[0] - b * r[1]) / det,
                    keys[1]: -(-c * r[0] + a * r[1]) / det}
            for k in keys:
                x[k] += max(-MAX_STEP[k], min(MAX_STEP[k], step[k]))
            if not (-1.0 <= x["pitch"] <= 1.0 and ALPHA_RANGE_DEG[0] <= x["alpha"]
                    <= ALPHA_RANGE_DEG[1]):
                return None
        return None

    def begin_flight(self, fcs: bool = True) -> None:
        """Fly on from the last solved state: engines running at its throttle, the FCS
        pitch law on (its pitch trim command cleared: the law holds 1 g itself)."""
        fdm = self.fdm
        with quiet():
            fdm.get_propulsion().init_running(-1)
            if self.fbw_override and fcs:
                fdm["fcs/fbw-override"] = 0.0
                fdm[PITCH_CMD] = 0.0

    def read(self, mach: float, altitude_ft: float, nlf: float, pitch: float) -> TrimPoint:
        f = self.fdm
        return TrimPoint(
            mach=mach, altitude_ft=altitude_ft, target_nlf=nlf,
            alpha_deg=f["aero/alpha-deg"], lift_lbf=f["forces/fwz-aero-lbs"],
            drag_lbf=f["forces/fwx-aero-lbs"], thrust_lbf=f["forces/fbx-prop-lbs"],
            thrust_z_lbf=f["forces/fbz-prop-lbs"], throttle_cmd=f["fcs/throttle-cmd-norm"],
            pitch_cmd=pitch, elevator_deg=f["fcs/elevator-pos-deg"],
            weight_lbf=f["inertia/weight-lbs"], qbar_psf=f["aero/qbar-psf"],
            wing_area_ft2=f["metrics/Sw-sqft"], vt_fps=f["velocities/vt-fps"],
            udot_fps2=f["accelerations/udot-ft_sec2"],
            wdot_fps2=f["accelerations/wdot-ft_sec2"],
            qdot_rps2=f["accelerations/qdot-rad_sec2"])

    def steady_thrust(self, throttle: float) -> float:
        """Thrust along body x [lbf] of all engines run to steady state at ``throttle``, at
        the present state."""
        with quiet():
            self.set_throttle(throttle)
            self.fdm.run()
            self.fdm.get_propulsion().get_steady_state()
        return self.fdm["forces/fbx-prop-lbs"]
