"""How numbers are shown: display units per dimension and significant digits.

Used by the terminal report and the answers; the JSON output stays SI.
"""

from __future__ import annotations

import math

import numpy as np

from . import units as u

#: (primary display unit, secondary display unit or None) per dimension
DISPLAY: dict[u.Dim, tuple[str, str | None]] = {
    u.ANGLE: ("deg", "rad"),
    u.PER_ANGLE: ("1/rad", "1/deg"),
    u.FORCE: ("N", "kgf"),
    u.SPEED: ("m/s", "km/h"),
    u.POWER: ("kW", None),
    u.PRESSURE: ("Pa", None),
    u.DENSITY: ("kg/m^3", None),
    u.LENGTH: ("m", None),
    u.MASS: ("kg", None),
    u.AREA: ("m^2", None),
    u.MOMENT: ("N*m", None),
    u.ANGULAR_SPEED: ("rpm", None),
    u.ACCELERATION: ("m/s^2", None),
    u.VOLUME: ("m^3", None),
}

PRETTY = {"m/s^2": "m/s²", "m^2": "m²", "m^3": "m³", "kg/m^3": "kg/m³", "N*m": "N·m"}


def sig(x: float, digits: int = 4) -> str:
    """Format with ``digits`` significant digits, no exponent for ordinary magnitudes."""
    if x == 0 or not math.isfinite(x):
        return f"{x:g}" if x != 0 else "0"
    mag = math.floor(math.log10(abs(x)))
    if mag >= 6 or mag < -4:
        return f"{x:.{digits - 1}e}"
    decimals = max(digits - 1 - mag, 0)
    return f"{x:.{decimals}f}"


def fmt(value, dim: u.Dim, digits: int = 4, secondary: bool = True) -> str:
    """``fmt(0.0805, ANGLE)`` -> ``'4.612 deg (0.08050 rad)'``; arrays show their range."""
    unit, second = DISPLAY.get(dim, ("", None))
    if np.ndim(value):
        a = np.asarray(value)
        lo, hi = u.from_si(np.min(a), unit) if unit else np.min(a), \
            u.from_si(np.max(a), unit) if unit else np.max(a)
        return f"{sig(float(lo), digits)} … {sig(float(hi), digits)} {PRETTY.get(unit, unit)}" \
               f" ({a.size} values)".replace("  ", " ")
    v = float(value)
    text = sig(u.from_si(v, unit) if unit else v, digits)
    if unit:
        text += " " + PRETTY.get(unit, unit)
    if secondary and second:
        text += f" ({sig(u.from_si(v, second), digits)} {PRETTY.get(second, second)})"
    return text


def pct(x: float, digits: int = 3) -> str:
    return f"{sig(100.0 * x, digits)}%"
