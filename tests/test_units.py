"""Units at the boundary: every conversion against its definition."""

from __future__ import annotations

import math

import pytest

from aerotrim import units as u


@pytest.mark.parametrize("text,dim,expected", [
    ("13.80 m", u.LENGTH, 13.80),
    ("40 ft", u.LENGTH, 40 * 0.3048),                      # 1 ft = 0.3048 m exactly
    ("12 in", u.LENGTH, 0.3048),
    ("19.0 m^2", u.AREA, 19.0),
    ("100 ft^2", u.AREA, 100 * 0.3048**2),
    ("19 m²", u.AREA, 19.0),
    ("2500 kg", u.MASS, 2500.0),
    ("12000 lb", u.MASS, 12000 * 0.45359237),              # 1 lb = 0.45359237 kg exactly
    ("200 km/h", u.SPEED, 200 / 3.6),
    ("100 kt", u.SPEED, 100 * 1852 / 3600),                # 1 kt = 1852 m/h
    ("60 mph", u.SPEED, 60 * 1609.344 / 3600),
    ("55.5 m/s", u.SPEED, 55.5),
    ("65 kW", u.POWER, 65e3),
    ("100 hp", u.POWER, 100 * 745.6998715822702),          # mechanical horsepower
    ("2800 rpm", u.ANGULAR_SPEED, 2800 * 2 * math.pi / 60),
    ("293.2 rad/s", u.ANGULAR_SPEED, 293.2),
    ("2.5 deg", u.ANGLE, 2.5 * math.pi / 180),
    ("-1,05 deg", u.ANGLE, -1.05 * math.pi / 180),         # decimal comma
    ("0.0436 rad", u.ANGLE, 0.0436),
    ("0.105 1/deg", u.PER_ANGLE, 0.105 * 180 / math.pi),
    ("0.105 deg^-1", u.PER_ANGLE, 0.105 * 180 / math.pi),
    ("0.105 deg⁻¹", u.PER_ANGLE, 0.105 * 180 / math.pi),
    ("3.04 1/rad", u.PER_ANGLE, 3.04),
    ("1.225 kg/m^3", u.DENSITY, 1.225),
    ("9.81 m/s^2", u.ACCELERATION, 9.81),
    ("1 kgf", u.FORCE, 9.80665),
    ("32.7 N*m", u.MOMENT, 32.7),
    ("1890 N/m^2", u.PRESSURE, 1890.0),
    ("5 %", u.DIMENSIONLESS, 0.05),
])
def test_conversions(text, dim, expected):
    assert u.to_si(text, dim) == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("text,dim,match", [
    ("13.8 kg", u.LENGTH, "dimension of mass"),
    ("13.8 furlong", u.LENGTH, "unknown unit"),
    ("m 13.8", u.LENGTH, "does not start with a number"),
    ("0.105 1/m", u.PER_ANGLE, "dimension"),
    ("2800 1/s", u.ANGULAR_SPEED, "dimension"),   # a frequency is not an angular speed here
])
def test_rejections(text, dim, match):
    with pytest.raises(u.UnitError, match=match):
        u.to_si(text, dim)


def test_bare_number_only_for_dimensionless():
    assert u.to_si(0.87, u.DIMENSIONLESS) == 0.87
    with pytest.raises(u.UnitError, match="no unit"):
        u.to_si(13.8, u.LENGTH)
    with pytest.raises(u.UnitError):
        u.to_si(True, u.DIMENSIONLESS)


def test_from_si_round_trip():
    assert u.from_si(u.to_si("4.6 deg", u.ANGLE), "deg") == pytest.approx(4.6)
    assert u.from_si(u.to_si("2800 rpm", u.ANGULAR_SPEED), "rpm") == pytest.approx(2800)
