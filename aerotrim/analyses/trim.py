"""Question 2: the coupled lift and pitching-moment trim, the tail load and the hinge moments.

Seed equations (3)-(52). Operating conditions and the cg may be numpy arrays (broadcasting).
"""

from __future__ import annotations

import numpy as np

from .. import formulas as f
from .. import units as u
from ..display import fmt, pct, sig
from ..errors import AnalysisError, InputError, Problem
from ..model import Aircraft
from ..result import Answer, Result
from .common import (atmosphere, check_positive, gravity, longitudinal, new_result,
                     normal_force_slope, require, warn_engine_limits, warn_stop,
                     wing_chord_and_slope, wing_geometry)

HINGE_FORMS = ("seed", "textbook")


def trim(aircraft: Aircraft, speed=None, *, power=None, rpm=None, cg=None, altitude=None,
         hinge_form: str = "seed") -> Result:
    """Trim the aircraft in level flight (seed question 2).

    ``speed`` [m/s], ``power`` shaft power per engine [W], ``rpm`` [rad/s], ``cg`` [fraction of
    the MAC], ``altitude`` [m]; each defaults to the aircraft file. ``hinge_form`` is ``"seed"``
    (C_He with α_H of (46), which includes τ_e δe) or ``"textbook"`` (α_H without the elevator's
    contribution, consistent with the free-elevator factor (61)).
    """
    ac = aircraft
    if hinge_form not in HINGE_FORMS:
        raise InputError([Problem("hinge_form", repr(hinge_form), "seed or textbook",
                                  "use --hinge-form seed (the default) or textbook")])
    cr = ac.cruise
    if speed is None:
        require(ac, "trim", [("cruise.speed", "the speed (or give --speed)")])
        speed = cr.speed
    check_positive("speed", "--speed", speed)
    power = power if power is not None else (cr.shaft_power if cr else None)
    rpm = rpm if rpm is not None else (cr.rpm if cr else None)
    xcg = ac.aircraft.cg if cg is None else cg
    p, h = ac.propulsion, ac.htail

    res, r = new_result(ac, "trim")
    res.options["hinge_form"] = hinge_form

    r.group("Flight condition")
    rho = atmosphere(r, ac, altitude)
    W = r.put("W", f.weight(ac.aircraft.mass, gravity(ac)))
    V = r.given("V", speed)
    S = wing_geometry(r, ac)
    q = r.put("q", f.dynamic_pressure(rho, V))
    CL = r.put("CL", f.lift_coefficient(W, q, S))
    res.conditions.update(speed=V, cg=xcg)

    r.group("Wing")
    cbar, AR, CLa_W = wing_chord_and_slope(r, ac, S)
    longitudinal(r, ac, xcg, S, cbar, AR, CLa_W)
    Q = res.quantities

    r.group("Propulsive effects")
    CMT = 0.0
    if p.type == "none":
        r.note("No propulsors: the thrust terms (28)–(31) vanish; the trim is that of a glide "
               "at a small path angle.")
    else:
        CD = r.put("CD", f.drag_coefficient(ac.aircraft.cd0, CL, AR, ac.aircraft.oswald))
        T = r.put("T", f.drag(CD, q, S))
        if p.type == "propeller":
            if power is not None:
                check_positive("shaft power", "--power", power)
                eta_p = r.put("eta_p", f.propeller_efficiency(T, V, p.engines, power))
                res.conditions["shaft_power"] = power
                if np.any(eta_p >= 1.0):
                    r.warn(f"η_p = {sig(float(np.max(eta_p)), 3)} ≥ 1: the shaft power is too low "
                           "for the thrust required; check cruise.shaft_power.")
            else:
                r.note("No shaft power given (cruise.shaft_power or --power): η_p (30) is not "
                       "computed.")
            if rpm is not None and p.propeller_diameter is not None:
                check_positive("rotational speed", "--rpm", rpm)
                r.put("J", f.advance_ratio(V, rpm, p.propeller_diameter))
                res.conditions["rpm"] = u.from_si(rpm, "rpm")
        warn_engine_limits(r, ac, T / max(p.engines, 1), power)
        CMT = r.put("CM_T", f.cm_thrust(T, p.thrust_z or 0.0, q, S, cbar))
    dCM_Np = normal_force_slope(r, ac, S, cbar)

    r.group("Trim system")
    eta, SH, CLa_H, deda, eps0 = (h.dynamic_pressure_ratio, Q["S_H"].value, Q["CLa_H"].value,
                                  Q["deps_dalpha"].value, Q["eps0"].value)
    A11 = r.put("a11", f.a11(CLa_W, eta, SH, S, CLa_H, deda))
    A12 = r.put("a12", f.a12(eta, SH, S, CLa_H, h.elevator_tau))
    B1 = r.put("b1", f.b1(CL, Q["CL0_W"].value, eta, SH, S, CLa_H, h.incidence, eps0))
    A21 = r.put("a21", f.a21(Q["CM_alpha"].value, dCM_Np))
    A22 = r.put("a22", Q["CM_de"].value)
    B2 = r.put("b2", f.b2(Q["CM0"].value, Q["CM_iH"].value, h.incidence, CMT))
    alpha_B, delta_e, det = f.solve_2x2(A11, A12, A21, A22, B1, B2)
    if np.any(np.abs(det) < 1e-9 * np.abs(A11 * A22)) or np.any(det == 0):
        raise AnalysisError(
            "The trim system (43) is singular (a11 a22 − a12 a21 = 0): the elevator cannot "
            "change the balance of lift and moment independently of α_B. Check "
            "htail.elevator_tau, htail.area and the tail arm.")
    alpha_B = r.put("alpha_B", alpha_B)
    delta_e = r.put("delta_e", delta_e)
    if np.any(A21 >= 0):
        r.warn(f"a21 = C_Mα + dC_M,Np/dα_B = {sig(float(np.max(A21)), 4)} 1/rad ≥ 0: the cg is "
               "at or aft of the stick-fixed neutral point, so this trim is statically unstable "
               "(see `aerotrim neutral-point`).")
    if "S_p" in Q:
        r.put("N_p", f.normal_force(q, Q["S_p"].value, p.normal_force_slope,
                                    p.upwash_gradient or 0.0, alpha_B))

    r.group("Tail load and hinge moments")
    CL_WB = r.put("CL_WB", f.wing_lift_coefficient(Q["CL0_W"].value, CLa_W, alpha_B))
    alpha_H = r.put("alpha_H", f.tail_angle_of_attack(alpha_B, deda, eps0, h.incidence,
                                                      h.elevator_tau, delta_e))
    L_H = r.put("L_H", f.tail_lift(eta, q, SH, CLa_H, alpha_H))
    r.put("L_H_ratio", L_H / W)
    hinge = _hinge(r, ac, hinge_form, alpha_H, delta_e, q, SH)

    _limits(r, ac, CL_WB, alpha_B, delta_e)
    if np.ndim(alpha_B) == 0:
        _series(res, ac, A21, A22, B2, float(alpha_B), float(delta_e))
        _answers(res, hinge)
    return res


def _hinge(r, ac, form, alpha_H, delta_e, q, SH) -> bool:
    h = ac.htail
    missing = [k for k in ("hinge_alpha", "hinge_delta", "elevator_chord")
               if getattr(h, k) is None]
    if missing:
        r.note("Hinge moments (48)–(52) not computed: the file lacks "
               + ", ".join(f"htail.{k}" for k in missing) + ".")
        return False
    if form == "textbook":
        alpha = r.put("alpha_H_hinge", alpha_H - h.elevator_tau * delta_e)
        r.note("Hinge moment in the textbook form: C_He uses α_H,0 = α_H − τ_e δe (A6), the tail "
               "angle of attack without the elevator's contribution.")
    else:
        alpha = alpha_H
        r.note("Hinge moment in the seed's form: C_He (48) uses α_H of (46), which includes "
               "τ_e δe (`--hinge-form textbook` uses the tail angle without it).")
    C_He = r.put("C_He", f.hinge_coefficient(h.hinge_alpha, alpha, h.hinge_delta, delta_e))
    mean_chord = SH / h.span
    if h.elevator_area is not None:
        S_e = r.given("S_e", h.elevator_area)
    else:
        S_e = r.put("S_e", f.elevator_area(SH, h.elevator_chord, mean_chord))
    H_eA = r.put("H_eA", f.hinge_moment(C_He, q, S_e, h.elevator_chord))
    r.put("H_eC", -H_eA)
    return True


LINEAR_ALPHA = np.radians(15.0)  # beyond it the linear lift and moment model is not credible


def _limits(r, ac, CL_WB, alpha_B, delta_e):
    if np.any(np.abs(alpha_B) > LINEAR_ALPHA):
        r.warn(f"|α_B| = {fmt(float(np.max(np.abs(alpha_B))), u.ANGLE, 3, False)} exceeds 15 deg: "
               "outside the linear aerodynamics the trim equations assume (check the speed; "
               "give aircraft.cl_max for a stall check).")
    warn_stop(r, "elevator", delta_e, ac.htail.elevator_max_deflection,
              "the aircraft cannot be trimmed at this condition")
    clmax = ac.aircraft.cl_max
    if clmax is not None and np.any(CL_WB > clmax):
        r.warn(f"Wing–body lift coefficient {sig(float(np.max(CL_WB)), 3)} at α_B = "
               f"{fmt(float(np.max(alpha_B)), u.ANGLE, 3, False)} exceeds aircraft.cl_max = "
               f"{sig(clmax, 3)}: the trim is beyond the stall and outside the linear model.")


def _series(res: Result, ac, A21, A22, B2, alpha_B, delta_e):
    """Data of Figure 2 (C_M vs α_B for several δe) and of question 2(e) (C_He vs α_H)."""
    alpha = np.radians(np.linspace(-4.0, 14.0, 37))
    deltas = sorted({round(np.degrees(delta_e), 2), -10.0, -5.0, 0.0, 5.0})
    lines = {f"{d:g}": f.pitching_moment(B2, A21, A22, alpha, np.radians(d)) for d in deltas}
    res.series["cm_vs_alpha"] = dict(
        x=alpha, x_key="alpha_B", lines=lines, line_param="delta_e",
        trim=(alpha_B, 0.0), trim_line=f"{round(np.degrees(delta_e), 2):g}",
        title="Pitching moment of the complete aircraft (seed Figure 2)",
        xlabel="α_B", ylabel="C_M", x_unit="deg")
    h = ac.htail
    if h.hinge_alpha is not None and h.hinge_delta is not None:
        aH = np.radians(np.linspace(-10.0, 10.0, 41))
        de_lines = {f"{round(np.degrees(delta_e), 2):g}": delta_e, "-5": np.radians(-5.0)}
        res.series["hinge_vs_alpha_H"] = dict(
            x=aH, x_key="alpha_H", line_param="delta_e",
            lines={k: f.hinge_coefficient(h.hinge_alpha, aH, h.hinge_delta, d)
                   for k, d in de_lines.items()},
            title="Elevator hinge-moment coefficient (question 2(e))",
            xlabel="α_H", ylabel="C_He", x_unit="deg")


def _answers(res: Result, hinge: bool) -> None:
    Q = res.quantities
    ang = u.ANGLE
    de = Q["delta_e"].value
    a = [Answer("2(a)", f"α_B = {fmt(Q['alpha_B'].value, ang, 3)}; δe = {fmt(de, ang, 3)}, "
                f"trailing edge {'up' if de < 0 else 'down'}, stick fixed.",
                ("alpha_B", "delta_e"))]
    if "eta_p" in Q:
        a.append(Answer("2(b)", f"η_p = {sig(Q['eta_p'].value, 3)} (thrust "
                        f"{fmt(Q['T'].value, u.FORCE, 4)} shared by the engines).",
                        ("eta_p", "T")))
    LH = Q["L_H"].value
    sense = "negative: the tail pushes down" if LH < 0 else "positive: the tail lifts"
    a.append(Answer("2(c)", f"L_H = {fmt(LH, u.FORCE, 3)}, {pct(abs(Q['L_H_ratio'].value))} of "
                    f"the weight; {sense} (α_H = {fmt(Q['alpha_H'].value, ang, 3, False)}).",
                    ("L_H", "L_H_ratio")))
    if hinge:
        C = Q["C_He"].value
        a.append(Answer("2(d)", f"C_He = {sig(C, 3)}: "
                        + ("positive, the air tends to rotate the elevator toward positive δe "
                           "(trailing edge down)." if C > 0 else
                           "negative, the air tends to rotate the elevator toward negative δe "
                           "(trailing edge up)."), ("C_He",)))
        a.append(Answer("2(e)", "C_He = C_Hα,e α_H + C_Hδe,e δe vs α_H: two parallel straight "
                        "lines of slope C_Hα,e, one for the trim δe and one for δe = −5°, "
                        "C_Hδe,e·Δδe apart (series hinge_vs_alpha_H; drawn by --plot).",
                        ("C_He",)))
        HC = Q["H_eC"].value
        hold = ("negative δe (trailing edge up, a pull)" if HC < 0 else
                "positive δe (trailing edge down, a push)")
        a.append(Answer("2(f)", f"H_e,C = {fmt(HC, u.MOMENT, 3)}: the pilot holds the elevator "
                        f"toward {hold}; H_e,A = {fmt(Q['H_eA'].value, u.MOMENT, 3)}.",
                        ("H_eC", "H_eA")))
    res.answers.extend(a)

