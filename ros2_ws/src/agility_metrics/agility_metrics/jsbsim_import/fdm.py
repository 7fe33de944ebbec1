"""The one wrapper around JSBSim: load a model, trim it, read its engines and forces.

Imperial units at this edge (JSBSim's own: ft, lbf, slug, deg); callers convert.
"""

from __future__ import annotations

import contextlib
import math
import os
import pathlib
import xml.etree.ElementTree as ET
from dataclasses import dataclass

os.environ.setdefault("JSBSIM_DEBUG", "0")
import jsbsim  # noqa: E402
from agility_sim.errors import AgilityError, UnknownNameError  # noqa: E402

#: JSBSim's trim modes (FGTrim): full (level) and pull-up (load factor held).
TRIM_FULL, TRIM_PULLUP = 1, 3
#: The fighters of the jsbsim wheel this project bundles or has imported, by the name the
#: workbench uses -> JSBSim model directory.
FIGHTERS = {"f16": "f16", "f15": "f15", "t38": "T38", "f4n": "F4N", "a4": "A4"}


class ImportFailure(AgilityError):
    """A model or a condition that cannot be imported (one line, exit 2)."""


def jsbsim_root() -> pathlib.Path:
    return pathlib.Path(jsbsim.get_default_root_dir())


def jsbsim_version() -> str:
    return str(jsbsim.__version__)


def _engine_kinds(xml_path: pathlib.Path, engine_dirs: list[pathlib.Path]) -> list[str]:
    """Root tags of the engine files an aircraft XML names (e.g. turbine_engine)."""
    try:
        root = ET.parse(xml_path).getroot()
    except (ET.ParseError, OSError):
        return []
    kinds = []
    for eng in root.iter("engine"):
        name = eng.get("file")
        for d in engine_dirs:
            f = d / f"{name}.xml"
            if f.is_file():
                try:
                    kinds.append(ET.parse(f).getroot().tag)
                except (ET.ParseError, OSError):
                    kinds.append("?")
                break
    return kinds


def importable_models() -> list[str]:
    """JSBSim models of the wheel powered only by turbine (jet) engines."""
    root = jsbsim_root()
    out = []
    for d in sorted((root / "aircraft").iterdir()):
        xml = d / f"{d.name}.xml"
        if not xml.is_file():
            continue
        kinds = _engine_kinds(xml, [d / "Engines", d / "engine", root / "engine"])
        if kinds and all(k == "turbine_engine" for k in kinds):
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
    """Silence JSBSim's console messages (C++ streams on fds 1 and 2)."""
    saved = [os.dup(1), os.dup(2)]
    null = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(null, 1)
        os.dup2(null, 2)
        yield
    finally:
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        for fd in (*saved, null):
            os.close(fd)


@dataclass
class TrimPoint:
    """A trimmed JSBSim state, in JSBSim's units."""

    mach: float
    altitude_ft: float
    target_nlf: float
    gamma_deg: float
    alpha_deg: float
    lift_lbf: float
    drag_lbf: float
    thrust_lbf: float  #: along the body x axis, all engines
    throttle_cmd: float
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
        """(L + T sin(alpha)) / W."""
        return (self.lift_lbf + self.thrust_lbf * math.sin(math.radians(self.alpha_deg))) \
            / self.weight_lbf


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
        #: a fly-by-wire pitch law the trim would fight; bypassed for trims when present
        self.fbw_override = "fcs/fbw-override" in self.props
        self.path = str(self.aircraft_dir / self.name)

    def reload(self) -> None:
        """A fresh instance of the model: FCS states (flaps, integrators) survive an
        initial condition, so one follows every failed trim and every flight."""
        self._load()

    def _load(self) -> None:
        """(Re)load the model (see :meth:`reload`)."""
        aircraft_dir, root = self.aircraft_dir, jsbsim_root()
        with quiet():
            fdm = jsbsim.FGFDMExec(str(root), None)
            fdm.set_debug_level(0)
            model_dir = aircraft_dir / self.name
            engine_dirs = [model_dir / "Engines", model_dir / "engine", root / "engine"]
            engine_dir = next((d for d in engine_dirs if d.is_dir()), root / "engine")
            try:
                ok = fdm.load_model_with_paths(self.name, str(aircraft_dir), str(engine_dir),
                                               str(root / "systems"))
            except jsbsim.BaseError:
                ok = False
        if not ok:
            raise ImportFailure(f"JSBSim model {self.name!r}: JSBSim cannot load it")
        self.fdm = fdm

    def _tank(self, i: int) -> str:
        return f"propulsion/tank[{i}]/contents-lbs"

    def __getitem__(self, prop: str) -> float:
        return self.fdm[prop]

    def set_throttle(self, cmd: float) -> None:
        for i in range(self.engines):
            self.fdm[f"fcs/throttle-cmd-norm[{i}]"] = cmd

    def start(self, mach: float, altitude_ft: float, gamma_deg: float = 0.0,
              target_nlf: float = 1.0, throttle: float = 0.5, fcs: bool = True) -> None:
        """Set the initial condition, refuel, run the engines, one step of the models."""
        fdm = self.fdm
        for i, lbs in zip(self.tanks, self.fuel_lbs, strict=True):
            fdm[self._tank(i)] = lbs
        fdm["ic/h-sl-ft"] = altitude_ft
        fdm["ic/mach"] = mach
        fdm["ic/gamma-deg"] = gamma_deg
        fdm["ic/phi-deg"] = 0.0
        fdm["ic/beta-deg"] = 0.0
        fdm["ic/psi-true-deg"] = 0.0
        fdm["ic/targetNlf"] = target_nlf
        fdm["ic/p-rad_sec"] = 0.0
        fdm["ic/q-rad_sec"] = 0.0
        fdm["ic/r-rad_sec"] = 0.0
        with quiet():
            fdm.run_ic()
            fdm.get_propulsion().init_running(-1)
            self.set_throttle(throttle)
            if self.fbw_override:
                fdm["fcs/fbw-override"] = 0.0 if fcs else 1.0
            fdm.run()

    def trim(self, mach: float, altitude_ft: float, nlf: float = 1.0,
             gamma_deg: float = 0.0) -> TrimPoint | None:
        """A JSBSim trim (pull-up mode: lift/weight held at ``nlf``; wings level) at the
        condition with the FCS pitch law bypassed; None when it does not trim."""
        self.start(mach, altitude_ft, gamma_deg, nlf, fcs=False)
        fdm = self.fdm
        with quiet():
            try:
                fdm["simulation/do_simple_trim"] = TRIM_FULL if nlf == 1.0 and gamma_deg == 0 \
                    else TRIM_PULLUP
            except jsbsim.BaseError:
                self._load()
                return None
        return self.read(mach, altitude_ft, nlf, gamma_deg)

    def read(self, mach: float, altitude_ft: float, nlf: float, gamma_deg: float) -> TrimPoint:
        f = self.fdm
        return TrimPoint(
            mach=mach, altitude_ft=altitude_ft, target_nlf=nlf, gamma_deg=gamma_deg,
            alpha_deg=f["aero/alpha-deg"], lift_lbf=f["forces/fwz-aero-lbs"],
            drag_lbf=f["forces/fwx-aero-lbs"], thrust_lbf=f["forces/fbx-prop-lbs"],
            throttle_cmd=f["fcs/throttle-cmd-norm"], elevator_deg=f["fcs/elevator-pos-deg"],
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

    def engine_tsfc(self) -> tuple[float, float]:
        """JSBSim's (dry, afterburner) thrust-specific fuel consumption [lb/h per lbf]."""
        tsfc = self.fdm["propulsion/engine/tsfc"]
        atsfc = self.fdm["propulsion/engine/atsfc"] if "propulsion/engine/atsfc" in self.props \
            else tsfc
        return tsfc, atsfc or tsfc
