"""Pieces shared by the analyses: required data, the atmosphere, the wing and the longitudinal
aerodynamics of equations (4)-(26) and (34), computed once per result."""

from __future__ import annotations

import numpy as np

from .. import formulas as f
from .. import units as u
from ..display import fmt, sig
from ..errors import InputError, Problem
from ..model import Aircraft
from ..result import Recorder, Result

def get(ac: Aircraft, path: str):
    obj = ac
    for part in path.split("."):
        obj = getattr(obj, part, None)
        if obj is None:
            return None
    return obj


def require(ac: Aircraft, command: str, paths: list[tuple[str, str]]) -> None:
    """Raise one InputError naming every key in ``paths`` that the file lacks.

    ``paths`` holds (key path, what it is for)."""
    missing = [Problem(p, "nothing (the key is missing)", f"a value: `aerotrim {command}` "
                       f"needs it for {why}", "add it to the aircraft file "
                       "(docs/aircraft-format.md)") for p, why in paths if get(ac, p) is None]
    if missing:
        raise InputError(missing, ac.source)


def check_positive(name: str, option: str, value) -> None:
    """Options that must be positive (after the CLI parsed them; also for library calls)."""
    v = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(v)) or np.any(v <= 0):
        raise InputError([Problem(option, f"{value!r}", f"a positive, finite {name}",
                                  f"give a value greater than zero for {option}")])


def new_result(ac: Aircraft, command: str) -> tuple[Result, Recorder]:
    res = Result(command=command, aircraft_name=ac.name, aircraft_file=ac.source)
    return res, Recorder(res, ac.overrides)


def atmosphere(r: Recorder, ac: Aircraft, altitude=None, key: str = "rho"):
    cond = ac.conditions
    h = altitude if altitude is not None else (cond.altitude if cond else 0.0)
    density = cond.density if cond and altitude is None else None
    if density is not None:
        rho = r.given(key, density)
    else:
        rho = r.put(key, f.isa_density(h))
    r.result.conditions.update(altitude=_plain(h), density=_plain(rho),
                               gravity=gravity(ac))
    return rho


def gravity(ac: Aircraft) -> float:
    return ac.conditions.gravity if ac.conditions else 9.80665


def wing_geometry(r: Recorder, ac: Aircraft):
    w = ac.wing
    S = r.calc("S", f.trapezoid_area, w.span, w.root_chord, w.taper_ratio)
    return S


def wing_chord_and_slope(r: Recorder, ac: Aircraft, S):
    w = ac.wing
    cbar = r.calc("cbar", f.mean_aerodynamic_chord, w.root_chord, w.taper_ratio)
    AR = r.put("AR", f.aspect_ratio(w.span, S))
    CLa_W = r.calc("CLa_W", f.finite_lift_slope, w.airfoil_lift_slope, AR, w.oswald)
    return cbar, AR, CLa_W


def longitudinal(r: Recorder, ac: Aircraft, xcg, S, cbar, AR, CLa_W) -> None:
    """Record (12), (14)-(24), (26) and the N_p slope (34) into the result."""
    w, fus, h = ac.wing, ac.fuselage, ac.htail
    CL0_W = r.calc("CL0_W", f.wing_cl0, CLa_W, w.incidence, w.zero_lift_angle)
    r.group("Wing–body")
    xac_WB = r.calc("xac_WB", f.wing_body_ac, w.ac, fus.cm_alpha, CLa_W)

    r.group("Horizontal tail")
    l_H = r.calc("l_H", f.tail_arm, cbar, h.distance_from_wing_ac, xcg, w.ac)
    planform = f.trapezoid_area(h.span, h.root_chord, h.taper_ratio)
    if h.area is not None:
        S_H = r.given("S_H", h.area)
        if abs(h.area - planform) > 0.01 * planform:
            r.warn(f"htail.area = {h.area:.3g} m² differs from span × mean chord = "
                   f"{planform:.3g} m² by more than 1%; the given area is used.")
    else:
        S_H = r.put("S_H", planform)
    AR_H = r.put("AR_H", f.aspect_ratio(h.span, S_H))
    V_H = r.put("V_H", f.tail_volume(S_H, l_H, S, cbar))
    eps0 = r.calc("eps0", f.downwash_zero, CL0_W, AR, w.oswald)
    deda = r.calc("deps_dalpha", f.downwash_gradient, CLa_W, AR, w.oswald)
    CLa_H = r.calc("CLa_H", f.finite_lift_slope, h.airfoil_lift_slope, AR_H, h.oswald)

    r.group("Stability and control derivatives")
    eta = h.dynamic_pressure_ratio
    r.calc("CM_alpha", f.cm_alpha, CLa_W, xcg, xac_WB, CLa_H, deda, eta, V_H)
    r.calc("CM_de", f.cm_delta_e, CLa_H, eta, V_H, h.elevator_tau)
    r.calc("CM_iH", f.cm_ih, CLa_H, eta, V_H)
    r.calc("CM0", f.cm_zero, w.cm_ac, fus.cm0, CL0_W, xcg, xac_WB, CLa_H, eta, V_H, eps0)


def normal_force_slope(r: Recorder, ac: Aircraft, S, cbar):
    """Record S_p and (34); return the slope (0 when the propulsors have no normal force)."""
    p = ac.propulsion
    if "dCM_Np" in r.overrides:
        return r.given("dCM_Np", r.overrides["dCM_Np"])
    if p.type != "propeller" or not p.normal_force_slope:
        why = {"jet": "jet engines have no propeller normal force",
               "none": "the aircraft has no propulsors"}.get(
            p.type, "propulsion.normal_force_slope is not given")
        r.note(f"The propeller normal-force terms (32)–(34), (65) vanish: {why}.")
        return 0.0
    S_p = r.put("S_p", f.disc_area(p.propeller_diameter))
    return r.put("dCM_Np", f.cm_normal_force_slope(
        p.engines, S_p, S, p.thrust_x, cbar, p.normal_force_slope, p.upwash_gradient or 0.0))


def _plain(v):
    a = np.asarray(v)
    return float(a) if a.ndim == 0 else a


def warn_engine_limits(r: Recorder, ac: Aircraft, thrust_each=None, power_each=None,
                       who: str = "each engine", consequence: str = "") -> None:
    """Warn when the thrust or shaft power of one engine exceeds the file's maximum."""
    p = ac.propulsion
    tail = f": {consequence}" if consequence else "."
    if thrust_each is not None and p.max_thrust is not None and np.any(thrust_each > p.max_thrust):
        r.warn(f"Thrust of {who} {sig(float(np.max(thrust_each)), 4)} N exceeds "
               f"propulsion.max_thrust = {sig(p.max_thrust, 4)} N{tail}")
    if power_each is not None and p.max_power is not None and np.any(power_each > p.max_power):
        r.warn(f"Shaft power of {who} {sig(float(np.max(power_each)) / 1e3, 4)} kW exceeds "
               f"propulsion.max_power = {sig(p.max_power / 1e3, 4)} kW{tail}")


def warn_stop(r: Recorder, name: str, deflection, stop, consequence: str) -> None:
    """Warn when a control deflection is beyond its stop (when the file gives one)."""
    if stop is not None and np.any(np.abs(deflection) > stop):
        r.warn(f"The {name} deflection {fmt(float(np.max(np.abs(deflection))), u.ANGLE, 3, False)}"
               f" (magnitude) is beyond the stop of {fmt(stop, u.ANGLE, 3, False)}: "
               f"{consequence}.")
