"""Units at the boundary: parse ``"13.80 m"``, ``"0.105 1/deg"``, ``"200 km/h"`` into SI floats.

Everything inside aerotrim is SI with angles in radians. This module is the only place that
knows about other units; the loader and the CLI options call :func:`parse_quantity`, the report
calls :func:`from_si` to print a value in a display unit.

A dimension is a 5-tuple of exponents ``(length, mass, time, angle, temperature)``. Angles are
treated as a dimension of their own so that ``"0.105 1/m"`` is rejected where ``1/deg`` belongs,
even though the SI radian is dimensionless.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

Dim = tuple[int, int, int, int, int]

DIMENSIONLESS: Dim = (0, 0, 0, 0, 0)
LENGTH: Dim = (1, 0, 0, 0, 0)
AREA: Dim = (2, 0, 0, 0, 0)
VOLUME: Dim = (3, 0, 0, 0, 0)
MASS: Dim = (0, 1, 0, 0, 0)
TIME: Dim = (0, 0, 1, 0, 0)
ANGLE: Dim = (0, 0, 0, 1, 0)
PER_ANGLE: Dim = (0, 0, 0, -1, 0)
SPEED: Dim = (1, 0, -1, 0, 0)
ACCELERATION: Dim = (1, 0, -2, 0, 0)
DENSITY: Dim = (-3, 1, 0, 0, 0)
FORCE: Dim = (1, 1, -2, 0, 0)
MOMENT: Dim = (2, 1, -2, 0, 0)
PRESSURE: Dim = (-1, 1, -2, 0, 0)
POWER: Dim = (2, 1, -3, 0, 0)
ANGULAR_SPEED: Dim = (0, 0, -1, 1, 0)
TEMPERATURE: Dim = (0, 0, 0, 0, 1)

DIM_NAMES: dict[Dim, str] = {
    DIMENSIONLESS: "dimensionless",
    LENGTH: "length",
    AREA: "area",
    VOLUME: "volume",
    MASS: "mass",
    TIME: "time",
    ANGLE: "angle",
    PER_ANGLE: "per angle (a slope)",
    SPEED: "speed",
    ACCELERATION: "acceleration",
    DENSITY: "density",
    FORCE: "force",
    MOMENT: "moment",
    PRESSURE: "pressure",
    POWER: "power",
    ANGULAR_SPEED: "rotational speed",
    TEMPERATURE: "temperature",
}

#: Example units shown in error messages, per dimension.
DIM_EXAMPLES: dict[Dim, str] = {
    DIMENSIONLESS: "0.87 (a bare number, no quotes)",
    LENGTH: '"13.80 m" (m, cm, mm, km, ft, in)',
    AREA: '"19.0 m^2" (m^2, ft^2, in^2)',
    MASS: '"2500 kg" (kg, g, lb, t)',
    ANGLE: '"2.5 deg" (deg, rad)',
    PER_ANGLE: '"0.105 1/deg" or "6.02 1/rad"',
    SPEED: '"200 km/h" (m/s, km/h, kt, mph, ft/s)',
    ACCELERATION: '"9.81 m/s^2"',
    DENSITY: '"1.225 kg/m^3" (kg/m^3, slug/ft^3)',
    FORCE: '"1750 N" (N, kN, kgf, lbf)',
    MOMENT: '"32.7 N*m" (N*m, lbf*ft)',
    PRESSURE: '"1890 Pa" (Pa, kPa, N/m^2)',
    POWER: '"65 kW" (W, kW, hp)',
    ANGULAR_SPEED: '"2800 rpm" (rpm, rad/s)',
    TEMPERATURE: '"288.15 K"',
}

G0 = 9.80665  # standard gravity [m/s^2], for kgf and lbf
_FT = 0.3048
_LB = 0.45359237



#: symbol -> (factor to SI, dimension)
UNITS: dict[str, tuple[float, Dim]] = {
    "1": (1.0, DIMENSIONLESS),
    "%": (0.01, DIMENSIONLESS),
    # length
    "m": (1.0, LENGTH),
    "cm": (0.01, LENGTH),
    "mm": (0.001, LENGTH),
    "km": (1000.0, LENGTH),
    "ft": (_FT, LENGTH),
    "in": (0.0254, LENGTH),
    "nmi": (1852.0, LENGTH),
    # mass
    "kg": (1.0, MASS),
    "g": (0.001, MASS),
    "t": (1000.0, MASS),
    "lb": (_LB, MASS),
    "lbm": (_LB, MASS),
    "slug": (14.593902937206364, MASS),
    # time
    "s": (1.0, TIME),
    "min": (60.0, TIME),
    "h": (3600.0, TIME),
    # angle
    "rad": (1.0, ANGLE),
    "deg": (math.pi / 180.0, ANGLE),
    "°": (math.pi / 180.0, ANGLE),
    "rev": (2.0 * math.pi, ANGLE),
    # derived
    "kt": (1852.0 / 3600.0, SPEED),
    "kn": (1852.0 / 3600.0, SPEED),
    "mph": (1609.344 / 3600.0, SPEED),
    "N": (1.0, FORCE),
    "kN": (1000.0, FORCE),
    "kgf": (G0, FORCE),
    "kp": (G0, FORCE),
    "lbf": (_LB * G0, FORCE),
    "Pa": (1.0, PRESSURE),
    "kPa": (1000.0, PRESSURE),
    "hPa": (100.0, PRESSURE),
    "W": (1.0, POWER),
    "kW": (1000.0, POWER),
    "MW": (1.0e6, POWER),
    "hp": (745.6998715822702, POWER),
    "CV": (735.49875, POWER),
    "rpm": (2.0 * math.pi / 60.0, ANGULAR_SPEED),
    "K": (1.0, TEMPERATURE),
}

_SUPERSCRIPTS = str.maketrans({"²": "^2", "³": "^3", "⁻": "^-", "¹": "1", "·": "*", "×": "*"})
_TOKEN = re.compile(r"\s*([*/])?\s*([A-Za-z%°]+|1)(?:\s*\^\s*(-?\s*\d+))?\s*")


class UnitError(ValueError):
    """A unit or quantity string that cannot be understood."""


@dataclass(frozen=True)
class Unit:
    factor: float
    dim: Dim


def parse_unit(text: str) -> Unit:
    """Parse a unit expression such as ``"1/deg"``, ``"kg/m^3"``, ``"N*m"``, ``"deg^-1"``.

    Products use ``*`` (or a space), quotients ``/``; everything after ``/`` up to the next
    ``*`` is in the denominator (``"kg/m^3"``, ``"m/s^2"``). Unicode superscripts ``² ³ ⁻¹``
    are accepted.
    """
    s = text.strip().translate(_SUPERSCRIPTS)
    s = re.sub(r"\^-\s*1(?!\d)", "^-1", s)
    if not s:
        return Unit(1.0, DIMENSIONLESS)
    pos = 0
    factor = 1.0
    dim = [0, 0, 0, 0, 0]
    first = True
    while pos < len(s):
        m = _TOKEN.match(s, pos)
        if not m or m.end() == pos:
            raise UnitError(f"cannot read the unit {text!r} (at {s[pos:]!r})")
        op, sym, exp = m.group(1), m.group(2), m.group(3)
        if op is None and not first:
            op = "*"
        first = False
        if sym not in UNITS:
            raise UnitError(f"unknown unit {sym!r} in {text!r}")
        f, d = UNITS[sym]
        e = int(exp.replace(" ", "")) if exp else 1
        if op == "/":
            e = -e
        factor *= f**e
        for i in range(5):
            dim[i] += d[i] * e
        pos = m.end()
    return Unit(factor, tuple(dim))  # type: ignore[arg-type]


_NUMBER = re.compile(r"^\s*([-+]?(?:\d+(?:[.,]\d*)?|[.,]\d+)(?:[eE][-+]?\d+)?)\s*(.*)$")


def parse_quantity(text: str) -> tuple[float, Unit]:
    """Split ``"13.80 m"`` into the number and its unit. A comma decimal separator is accepted."""
    m = _NUMBER.match(text)
    if not m:
        raise UnitError(f"{text!r} does not start with a number")
    number = float(m.group(1).replace(",", "."))
    return number, parse_unit(m.group(2))


def to_si(text_or_number: str | float | int, dim: Dim) -> float:
    """Convert a value of the expected dimension to SI (radians for angles).

    A bare number is accepted only for dimensionless quantities.
    """
    if isinstance(text_or_number, bool):
        raise UnitError("a true/false value is not a number")
    if isinstance(text_or_number, (int, float)):
        if dim != DIMENSIONLESS:
            raise UnitError("a bare number has no unit")
        return float(text_or_number)
    if not isinstance(text_or_number, str):
        raise UnitError(f"a {type(text_or_number).__name__} is not a number")
    number, unit = parse_quantity(text_or_number)
    if unit.dim != dim:
        raise UnitError(
            f"the unit has the dimension of {dim_name(unit.dim)}, not {dim_name(dim)}"
        )
    return number * unit.factor


def dim_name(dim: Dim) -> str:
    if dim in DIM_NAMES:
        return DIM_NAMES[dim]
    names = ("m", "kg", "s", "rad", "K")
    parts = [f"{n}^{e}" if e != 1 else n for n, e in zip(names, dim) if e]
    return "*".join(parts) or "dimensionless"


def from_si(value, unit: str):
    """Express an SI value in a display unit, e.g. ``from_si(0.0805, "deg")``."""
    return value / parse_unit(unit).factor


# SI unit strings used by the JSON output, per dimension.
SI_UNIT: dict[Dim, str] = {
    DIMENSIONLESS: "",
    LENGTH: "m",
    AREA: "m^2",
    VOLUME: "m^3",
    MASS: "kg",
    TIME: "s",
    ANGLE: "rad",
    PER_ANGLE: "1/rad",
    SPEED: "m/s",
    ACCELERATION: "m/s^2",
    DENSITY: "kg/m^3",
    FORCE: "N",
    MOMENT: "N*m",
    PRESSURE: "Pa",
    POWER: "W",
    ANGULAR_SPEED: "rpm",
    TEMPERATURE: "K",
}


def message_unit(dim: Dim) -> str:
    """The unit a message or a document shows a value of ``dim`` in (deg for angles)."""
    return {ANGLE: "deg", PER_ANGLE: "1/deg", ANGULAR_SPEED: "rpm"}.get(dim, SI_UNIT.get(dim, ""))
