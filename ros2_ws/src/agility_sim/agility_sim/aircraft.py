"""Aircraft data: a YAML file of tables with explicit units, converted to SI on load.

The file layout is documented in ``aircraft/README.md``. Every problem with a file raises
:class:`AircraftFileError` naming the file, the field and the allowed range.
"""

from __future__ import annotations

import math
import pathlib
from dataclasses import dataclass

import numpy as np

from agility_sim.errors import AircraftFileError, UnknownNameError
from agility_sim.input_files import MAX_YAML_BYTES, InputFileError, read_text
from agility_sim.tables import LayeredTable2D, Table1D, Table2D
from agility_sim.units import TO_SI, UNIT_KINDS
from agility_sim.yaml_doc import YamlError, load_yaml

#: Order of the stacked aerodynamic tables (all against Mach).
AERO_FIELDS = ("lift_curve_slope", "cl_max", "cd0", "induced_drag_factor", "speedbrake_cd")
AERO_RANGES = {"lift_curve_slope": (1e-3, 100.0), "cl_max": (1e-3, 10.0), "cd0": (0.0, 5.0),
               "induced_drag_factor": (0.0, 10.0), "speedbrake_cd": (0.0, 5.0)}
THRUST_FIELDS = ("thrust_idle", "thrust_mil", "thrust_max")
#: What the parabolic polar's K multiplies: the lift coefficient C_L = L/(q S), or the
#: normal-force coefficient C_N = (L + T sin(alpha))/(q S) (agility_sim.aerodynamics).
INDUCED_DRAG_BASES = ("lift", "normal_force")
#: The physical kind of each field with units (agility_sim.units.UNIT_KINDS); a field not
#: listed accepts any unit of TO_SI.
FIELD_KINDS = {
    "configuration.wing_area": "area", "configuration.weight": "force",
    "configuration.alpha_max": "angle",
    "aerodynamics.lift_curve_slope": "per angle",
    **{f"aerodynamics.{f}": "dimensionless" for f in AERO_FIELDS[1:]},
    "aerodynamics.drag_polar": "dimensionless", "aerodynamics.cl_max.altitude": "length",
    "aerodynamics.drag_polar.altitude": "length",
    "propulsion.altitude": "length",
    **{f"propulsion.{f}": "force" for f in THRUST_FIELDS},
    "propulsion.tsfc_max": "rate", "propulsion.tsfc_mil": "rate",
    "controls.roll_rate_max": "angular rate", "controls.roll_capture_time_90": "time",
    "controls.g_onset_max": "rate", "controls.spool_time": "time",
    "controls.speedbrake_time": "time", "controls.ps_transition_time": "time",
}

BUNDLED_DIR = pathlib.Path(__file__).resolve().parent / "aircraft"


@dataclass(frozen=True)
class Aircraft:
    """An aircraft model in SI units. Tables take Mach, altitude [m], load factor [-]."""

    name: str
    source: str  #: file the model came from
    text: str  #: the file's content, recorded into bags
    wing_area_m2: float
    weight_n: float
    engines: int
    load_factor_max: float
    load_factor_min: float
    mach_max: float
    alpha_max_rad: float
    aero: Table1D  #: stacked (mach): AERO_FIELDS
    thrust_n: Table2D  #: stacked (altitude_m, mach): idle, MIL, max A/B [N]
    tsfc_max_per_s: float  #: fuel flow / thrust at max A/B [1/s] (weight units per s per N)
    tsfc_mil_per_s: float
    roll_rate_max_rad_s: Table2D  # (load_factor, mach)
    roll_capture_time_90_s: Table1D  # (load_factor): time to roll 90 deg and stop, loaded
    g_onset_max_per_s: float
    spool_time_s: float  #: idle to max A/B (and back) at the power-rate limit [s]
    speedbrake_time_s: float  #: stowed to full travel [s]
    #: Time to change P_s states, max A/B to idle, as a model input of the point axial
    #: agility (the thesis's Fig. 21) [s]; optional in the file, default the spool time.
    ps_transition_time_s: float
    #: One of INDUCED_DRAG_BASES; optional in the file (``aerodynamics.induced_drag_basis``),
    #: default "lift".
    induced_drag_basis: str = "lift"
    #: Optional tabulated clean polar C_D(|C|, Mach), per altitude [m] where the file gives
    #: layers (``aerodynamics.drag_polar``), replacing C_D0 + K C^2; None: the parabola.
    drag_polar: LayeredTable2D | None = None
    #: Optional C_Lmax(altitude [m], Mach) (``aerodynamics.cl_max`` with an ``altitude``
    #: axis); the ``cl_max`` row of ``aero`` is then NaN: read C_Lmax by :meth:`cl_max`.
    cl_max_altitude: Table2D | None = None

    @property
    def drag_on_normal_force(self) -> bool:
        """True when the polar's K multiplies C_N, not C_L."""
        return self.induced_drag_basis == "normal_force"

    def aero_coefficients(self, mach) -> tuple[np.ndarray, np.ndarray]:
        """(k, *shape) array of AERO_FIELDS at ``mach``, and the clamped mask (the cl_max
        row is NaN when C_Lmax depends on altitude: :meth:`cl_max`)."""
        return self.aero(mach)

    def cl_max(self, altitude_m, mach) -> tuple[np.ndarray, np.ndarray]:
        """(C_Lmax, clamped) at (``altitude_m``, ``mach``), broadcast together: the
        altitude table where the file has one, else the per-Mach row."""
        if self.cl_max_altitude is not None:
            (v,), clamped = self.cl_max_altitude.fields(altitude_m, mach)
            return v, clamped
        shape = np.broadcast_shapes(np.shape(altitude_m), np.shape(mach))
        fields, clamped = self.aero.fields(np.broadcast_to(np.asarray(mach, float), shape))
        v = fields[AERO_FIELDS.index("cl_max")]
        return v, clamped

    @property
    def wing_loading_pa(self) -> float:
        """W/S [Pa]."""
        return self.weight_n / self.wing_area_m2


class _Reader:
    """Validating accessor over the parsed YAML mapping."""

    def __init__(self, data: object, source: str) -> None:
        if not isinstance(data, dict):
            raise AircraftFileError(source, "<root>", "expected a mapping of sections")
        self.data = data
        self.source = source

    def _get(self, path: str, expected: str = "") -> object:
        node: object = self.data
        for key in path.split("."):
            if not isinstance(node, dict) or key not in node:
                raise AircraftFileError(self.source, path,
                                        f"missing; expected {expected}" if expected else "missing")
            node = node[key]
        return node

    def _fail(self, path: str, problem: str) -> AircraftFileError:
        return AircraftFileError(self.source, path, problem)

    def _number(self, value: object, path: str, lo: float, hi: float) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self._fail(path, f"expected a number in [{lo}, {hi}], got {value!r}")
        v = float(value)
        if math.isnan(v) or not lo <= v <= hi:
            raise self._fail(path, f"{v} is outside the allowed range [{lo}, {hi}]")
        return v

    def _units(self, node: dict, path: str) -> float:
        units = node.get("units")
        kind = FIELD_KINDS.get(path)
        allowed = sorted(u for u, k in UNIT_KINDS.items() if kind in (None, k))
        if units not in allowed:
            what = f" for {kind}" if kind else ""
            raise self._fail(path + ".units",
                             f"unknown units {units!r}{what}; allowed: {', '.join(allowed)}")
        return TO_SI[units]

    def quantity(self, path: str, lo: float, hi: float) -> float:
        """A scalar ``{value: x, units: u}`` converted to SI; range checked in file units."""
        node = self._get(path, f"a mapping {{value: number in [{lo}, {hi}], units: ...}}")
        if not isinstance(node, dict):
            raise self._fail(path, f"expected a mapping {{value: number in [{lo}, {hi}], "
                                   "units: ...}")
        if "value" not in node:
            raise self._fail(path + ".value", f"missing; expected a number in [{lo}, {hi}]")
        return self._number(node["value"], path + ".value", lo, hi) * self._units(node, path)

    def scalar(self, path: str, lo: float, hi: float) -> float:
        """A plain dimensionless number."""
        return self._number(self._get(path, f"a number in [{lo}, {hi}]"), path, lo, hi)

    def array(self, node: object, path: str, lo: float, hi: float, ndim: int) -> np.ndarray:
        try:
            arr = np.asarray(node, dtype=float)
        except (TypeError, ValueError):
            raise self._fail(path, f"expected a {ndim}-D list of numbers") from None
        if arr.ndim != ndim or arr.size == 0:
            raise self._fail(path, f"expected a non-empty {ndim}-D list of numbers")
        if np.any(np.isnan(arr)):
            raise self._fail(path, f"contains NaN; allowed: numbers in [{lo}, {hi}]")
        if np.any(arr < lo) or np.any(arr > hi):
            bad = arr[(arr < lo) | (arr > hi)].flat[0]
            raise self._fail(path, f"value {bad} is outside the allowed range [{lo}, {hi}]")
        return arr

    def axis(self, path: str, lo: float, hi: float) -> np.ndarray:
        node = self._get(path, f"a strictly increasing list of numbers in [{lo}, {hi}]")
        if isinstance(node, dict):
            values = node.get("values")
            scale = self._units(node, path)
        else:
            values, scale = node, 1.0
        arr = self.array(values, path, lo, hi, 1)
        if arr.size < 2:
            raise self._fail(path, "axis needs at least two points")
        if np.any(np.diff(arr) <= 0):
            raise self._fail(path, f"axis must be strictly increasing (values in [{lo}, {hi}])")
        return arr * scale

    def table(self, path: str, shape: tuple[int, ...], lo: float, hi: float) -> np.ndarray:
        node = self._get(path, f"a mapping {{units: ..., values: {len(shape)}-D list of numbers "
                               f"in [{lo}, {hi}]}}")
        if not isinstance(node, dict) or "values" not in node:
            raise self._fail(path, "expected a mapping with 'values' and 'units'")
        arr = self.array(node["values"], path + ".values", lo, hi, len(shape))
        if arr.shape != shape:
            raise self._fail(path + ".values", f"shape {arr.shape} does not match axes {shape}")
        return arr * self._units(node, path)


def load_aircraft(name_or_path: str) -> Aircraft:
    """Load a bundled aircraft by name (e.g. ``f99a``) or a YAML file by path."""
    path = pathlib.Path(name_or_path)
    if not path.suffix and not path.is_file():
        candidate = BUNDLED_DIR / f"{name_or_path}.yaml"
        if not candidate.exists():
            known = [p.stem for p in BUNDLED_DIR.glob("*.yaml")]
            raise UnknownNameError("aircraft", name_or_path, known)
        path = candidate
    source = str(path)
    try:
        text = read_text(path, "aircraft file", MAX_YAML_BYTES)
    except InputFileError as exc:
        raise AircraftFileError(source, "<file>", f"cannot read: {exc.problem}") from None
    data = parse_aircraft_yaml(text, source)
    return parse_aircraft(data, source, text)


def parse_aircraft_yaml(text: str, source: str) -> object:
    """The parsed YAML of an aircraft file (AircraftFileError naming the line if refused)."""
    try:
        return load_yaml(text, source)
    except YamlError as exc:
        raise AircraftFileError(source, "<yaml>", exc.problem) from None


def aircraft_from_text(text: str, source: str) -> Aircraft:
    """An aircraft from a file's content (e.g. the copy recorded in a bag)."""
    return parse_aircraft(parse_aircraft_yaml(text, source), source, text)


def parse_aircraft(data: object, source: str, text: str = "") -> Aircraft:
    """Validate a parsed aircraft mapping and build the SI model."""
    r = _Reader(data, source)
    name = r._get("name")
    if not isinstance(name, str):
        raise AircraftFileError(source, "name", "expected a string")
    engines = r.scalar("configuration.engines", 1, 8)
    if engines != int(engines):
        raise AircraftFileError(source, "configuration.engines", "expected an integer in [1, 8]")

    mach_aero = r.axis("aerodynamics.mach", 0.0, 10.0)
    n_aero = (mach_aero.size,)

    cl_node = (data.get("aerodynamics") or {}).get("cl_max")
    cl_max_altitude = None
    rows = []
    for f in AERO_FIELDS:
        if f == "cl_max" and isinstance(cl_node, dict) and "altitude" in cl_node:
            # C_Lmax against altitude (rows) and the aerodynamic Mach axis (columns)
            alt_cl = r.axis("aerodynamics.cl_max.altitude", -2000.0, 100000.0)
            cl_max_altitude = Table2D(alt_cl, mach_aero, r.table(
                "aerodynamics.cl_max", (alt_cl.size, mach_aero.size), *AERO_RANGES[f]))
            rows.append(np.full(n_aero, np.nan))
        else:
            rows.append(r.table(f"aerodynamics.{f}", n_aero, *AERO_RANGES[f]))
    aero = np.stack(rows)
    basis = (data.get("aerodynamics") or {}).get("induced_drag_basis", "lift")
    if basis not in INDUCED_DRAG_BASES:
        raise AircraftFileError(source, "aerodynamics.induced_drag_basis",
                                f"{basis!r} is not allowed; allowed: "
                                + ", ".join(INDUCED_DRAG_BASES))

    polar = None
    if "drag_polar" in (data.get("aerodynamics") or {}):
        c_axis = r.axis("aerodynamics.drag_polar.lift_coefficient", 0.0, 10.0)
        m_axis = r.axis("aerodynamics.drag_polar.mach", 0.0, 10.0)
        alt_p = None
        shape_p = (c_axis.size, m_axis.size)
        node = data["aerodynamics"]["drag_polar"]
        if isinstance(node, dict) and "altitude" in node:
            alt_p = r.axis("aerodynamics.drag_polar.altitude", -2000.0, 100000.0)
            shape_p = (alt_p.size, *shape_p)
        polar = LayeredTable2D(alt_p, c_axis, m_axis,
                               r.table("aerodynamics.drag_polar", shape_p, 0.0, 5.0))

    alt = r.axis("propulsion.altitude", -2000.0, 100000.0)
    mach_prop = r.axis("propulsion.mach", 0.0, 10.0)
    shape_prop = (alt.size, mach_prop.size)

    thrust = np.stack([r.table(f"propulsion.{f}", shape_prop, 0.0, 1e7) for f in THRUST_FIELDS])
    if alt.size < 2 or mach_prop.size < 2:
        raise AircraftFileError(source, "propulsion", "needs two or more altitudes and Machs")

    n_roll = r.axis("controls.roll_rate_max.load_factor", -20.0, 20.0)
    m_roll = r.axis("controls.roll_rate_max.mach", 0.0, 10.0)
    if n_roll.size < 2 or m_roll.size < 2:
        raise AircraftFileError(source, "controls.roll_rate_max",
                                "needs two or more points per axis")
    roll = r.table("controls.roll_rate_max", (n_roll.size, m_roll.size), 1e-3, 1000.0)
    n_cap = r.axis("controls.roll_capture_time_90.load_factor", -20.0, 20.0)
    cap = r.table("controls.roll_capture_time_90", (n_cap.size,), 1e-3, 100.0)

    ac = Aircraft(
        name=name,
        source=source,
        text=text,
        wing_area_m2=r.quantity("configuration.wing_area", 1e-3, 1e5),
        weight_n=r.quantity("configuration.weight", 1e-3, 1e8),
        engines=int(engines),
        load_factor_max=r.scalar("configuration.load_factor_max", 1.0, 20.0),
        load_factor_min=r.scalar("configuration.load_factor_min", -20.0, 0.0),
        mach_max=r.scalar("configuration.mach_max", 0.1, 10.0),
        alpha_max_rad=r.quantity("configuration.alpha_max", 1e-3, 90.0),
        aero=Table1D(mach_aero, aero),
        thrust_n=Table2D(alt, mach_prop, thrust),
        tsfc_max_per_s=r.quantity("propulsion.tsfc_max", 0.0, 10.0),
        tsfc_mil_per_s=r.quantity("propulsion.tsfc_mil", 0.0, 10.0),
        roll_rate_max_rad_s=Table2D(n_roll, m_roll, roll),
        roll_capture_time_90_s=Table1D(n_cap, cap),
        g_onset_max_per_s=r.quantity("controls.g_onset_max", 1e-3, 1000.0),
        spool_time_s=r.quantity("controls.spool_time", 1e-3, 100.0),
        speedbrake_time_s=r.quantity("controls.speedbrake_time", 1e-3, 100.0),
        ps_transition_time_s=(r.quantity("controls.ps_transition_time", 1e-3, 100.0)
                              if "ps_transition_time" in (data.get("controls") or {})
                              else r.quantity("controls.spool_time", 1e-3, 100.0)),
        induced_drag_basis=basis,
        drag_polar=polar,
        cl_max_altitude=cl_max_altitude,
    )
    idle, mil, mx = thrust
    if np.any(idle > mil):
        raise AircraftFileError(source, "propulsion.thrust_idle", "must not exceed thrust_mil")
    if np.any(mil > mx):
        raise AircraftFileError(source, "propulsion.thrust_mil", "must not exceed thrust_max")
    return ac
