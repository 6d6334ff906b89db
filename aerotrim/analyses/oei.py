"""Question 5: trim with one outboard engine inoperative. Seed equations (66)-(86), with the
sideslip terms, the side-force bank angle and the coupled roll-yaw solution beyond the seed."""

from __future__ import annotations

import numpy as np

from .. import formulas as f
from .. import units as u
from ..display import fmt
from ..errors import AnalysisError, InputError, Problem
from ..model import Aircraft
from ..result import Answer
from .common import (atmosphere, check_positive, gravity, new_result, require,
                     warn_engine_limits, warn_stop, wing_chord_and_slope, wing_geometry)

DEAD = ("left", "right")


def oei(aircraft: Aircraft, speed=None, *, eta_p=None, beta=None, dead=None, altitude=None):
    """Engine-out trim: ``speed`` [m/s], ``eta_p`` [-], ``beta`` [rad], ``dead`` "left"/"right".

    Each defaults to the file's [engine_out] table.
    """
    ac = aircraft
    p, v, w = ac.propulsion, ac.vtail, ac.wing
    eo = ac.engine_out
    needs = [("vtail", "the fin and rudder ([vtail])"),
             ("wing.aileron", "the ailerons ([wing.aileron])"),
             ("propulsion.thrust_y", "the lateral position of the engines")]
    if speed is None:
        needs.append(("engine_out.speed", "the speed (or give --speed)"))
    require(ac, "oei", needs)
    if p.type == "none" or p.engines < 2:
        raise InputError([Problem("propulsion.engines", f"{p.engines} engine(s) of type "
                                  f"'{p.type}'", "at least two engines for an engine-out trim",
                                  "this analysis applies to multi-engine aircraft")], ac.source)
    speed = eo.speed if speed is None else speed
    check_positive("speed", "--speed", speed)
    if eta_p is None and eo is not None:
        eta_p = eo.propulsive_efficiency
    if beta is None:
        beta = eo.sideslip if eo is not None else 0.0
    dead = dead or (eo.dead_engine if eo is not None else "left")
    if dead not in DEAD:
        raise InputError([Problem("--dead", repr(dead), "left or right", "use --dead left")])
    dead_left = dead == "left"

    res, r = new_result(ac, "oei")
    res.conditions.update(speed=speed, sideslip=beta, dead_engine=dead)
    r.group("Flight condition")
    rho = atmosphere(r, ac, altitude, key="rho_star")
    W = r.put("W", f.weight(ac.aircraft.mass, gravity(ac)))
    V = r.given("V_star", speed)
    S = wing_geometry(r, ac)
    q = r.put("q_star", f.dynamic_pressure(rho, V))
    CL = r.put("CL_star", f.lift_coefficient(W, q, S))
    r.group("Wing")
    cbar, AR, CLa_W = wing_chord_and_slope(r, ac, S)

    r.group("Thrust and power")
    CD = r.put("CD_star", f.drag_coefficient(ac.aircraft.cd0, CL, AR, ac.aircraft.oswald))
    T = r.put("T_star", f.drag(CD, q, S))
    T_e = r.put("T_live", T / (p.engines - 1))
    warn_engine_limits(r, ac, thrust_each=T_e, who="each live engine",
                       consequence="the speed cannot be held")
    if p.type == "propeller":
        if eta_p is None:
            r.note("No propulsive efficiency given (engine_out.propulsive_efficiency or "
                   "--eta-p): the shaft power (72) is not computed.")
        else:
            check_positive("propulsive efficiency", "--eta-p", eta_p)
            if np.any(np.asarray(eta_p) > 1):
                raise InputError([Problem("--eta-p", f"{eta_p!r}", "a value in (0, 1]",
                                          "give an efficiency such as 0.8")])
            res.conditions["propulsive_efficiency"] = eta_p
            P = r.put("P_star", f.power_required(T_e, V, eta_p))
            warn_engine_limits(r, ac, power_each=P, who="the live engine",
                               consequence="the speed cannot be held")
    N_mot = r.put("N_mot", f.engine_yaw_moment(T_e, p.thrust_y, dead_left))
    CNT = r.put("CN_T", f.yaw_coefficient(N_mot, q, S, w.span))
    r.note("As in the seed, the asymmetric thrust is taken to give no rolling moment "
           "(C_l,T = 0; the live propeller's N_p is neglected).")

    r.group("Directional control")
    V_V = r.put("V_V", f.fin_volume(v.area, v.arm, S, w.span))
    CNdr = r.calc("CN_dr", f.cn_delta_r, v.lift_slope, v.dynamic_pressure_ratio, V_V,
                  v.rudder_tau)
    fus_cnb = ac.fuselage.cn_beta
    if fus_cnb is None and np.any(beta != 0) and "CN_beta" not in ac.overrides:
        raise InputError([Problem("fuselage.cn_beta", "nothing (the key is missing)",
                                  "the fuselage yawing-moment slope, needed for β ≠ 0",
                                  'add cn_beta = "-0.00122 1/deg" to [fuselage]')], ac.source)
    CNb = r.calc("CN_beta", f.cn_beta, fus_cnb or 0.0, v.lift_slope, v.dynamic_pressure_ratio,
                 V_V, v.sidewash_gradient)
    dr = r.put("delta_r", f.rudder_for_yaw(CNT, CNb, beta, CNdr))

    r.group("Lateral control")
    al = w.aileron
    E, F = f.chord_law(w.span, w.root_chord, w.taper_ratio)
    r.put("E_chord", E)
    r.put("F_chord", F)
    integral = r.put("aileron_integral",
                     f.chord_moment_integral(w.span, w.root_chord, w.taper_ratio, al.eta_inner,
                                             al.eta_outer))
    Clda = r.calc("Cl_da", f.cl_delta_a, al.empirical_factor, S, w.span, CLa_W, al.tau,
                  integral)
    Cldr = r.calc("Cl_dr", f.cl_delta_r, v.lift_slope, v.dynamic_pressure_ratio, v.rudder_tau,
                  v.area, S, v.height, w.span)
    if "Cl_beta" in ac.overrides:
        Clb = r.given("Cl_beta", ac.overrides["Cl_beta"])
    else:
        AR_ = res.quantities["AR"].value
        c4 = r.put("sweep_c4", f.sweep_at(0.25, w.leading_edge_sweep, AR_, w.taper_ratio))
        a = r.put("Cl_beta_dihedral", f.cl_beta_dihedral(CLa_W, w.dihedral, w.taper_ratio))
        b = r.put("Cl_beta_sweep", f.cl_beta_sweep(CL, c4, w.taper_ratio))
        c = r.put("Cl_beta_fin", f.cl_beta_fin(v.lift_slope, v.dynamic_pressure_ratio,
                                               v.sidewash_gradient, v.area, S, v.height, w.span))
        Clb = r.put("Cl_beta", a + b + c)
    da = r.put("delta_a", f.aileron_for_roll(Clb, beta, Cldr, dr, Clda))
    method = "sequential"
    if al.yaw_derivative is not None:
        method = "coupled"
        da_c, dr_c, det = f.solve_2x2(Clda, Cldr, al.yaw_derivative, CNdr, -Clb * beta,
                                      -CNT - CNb * beta)
        if np.any(det == 0):
            raise AnalysisError("The roll–yaw system (75a)–(75b) is singular with the given "
                                "wing.aileron.yaw_derivative: check C_Nδa.")
        dr = r.put("delta_r_coupled", dr_c)
        da = r.put("delta_a_coupled", da_c)
        r.note("wing.aileron.yaw_derivative is given: δr and δa solve (75a)–(75b) together "
               "(A26, A27); (80) and (86) are the seed's sequential solution.")
    res.options["roll_yaw_solution"] = method

    r.group("Side force (beyond the seed)")
    CYdr = r.calc("CY_dr", f.cy_delta_r, v.lift_slope, v.dynamic_pressure_ratio, v.rudder_tau,
                  v.area, S)
    CYb = r.calc("CY_beta", f.cy_beta_fin, v.lift_slope, v.dynamic_pressure_ratio,
                 v.sidewash_gradient, v.area, S)
    r.put("phi", f.bank_for_side_force(CYb, beta, CYdr, dr, CL))

    for name, value, stop in (("rudder", dr, v.rudder_max_deflection),
                              ("aileron", da, al.max_deflection)):
        warn_stop(r, name, value, stop, "the aircraft cannot be trimmed at this speed (below "
                  "the minimum control speed)")
    if np.ndim(dr) == 0:
        _answers(res, dead, float(dr), float(da))
    return res


def pedal(dr: float) -> str:
    # δr > 0 is the trailing edge left, which yaws the nose left: left pedal
    return "right pedal" if dr < 0 else "left pedal" if dr > 0 else "no pedal"


def wheel(da: float) -> str:
    # δa > 0 is the right aileron trailing edge down, which rolls left: wheel to the left
    return "wheel to the right" if da < 0 else "wheel to the left" if da > 0 else "wheel centred"


def _answers(res, dead: str, dr: float, da: float) -> None:
    Q = res.quantities
    a = [Answer("5(a)", f"Thrust of the live engine T = {fmt(Q['T_live'].value, u.FORCE, 4)} "
                f"({dead} engine inoperative).", ("T_live",))]
    if "P_star" in Q:
        a.append(Answer("5(b)", f"Shaft power Π_a = {fmt(Q['P_star'].value, u.POWER, 4)}.",
                        ("P_star",)))
    a.append(Answer("5(c)", f"δr = {fmt(dr, u.ANGLE, 3)} ({pedal(dr)}); δa = "
                    f"{fmt(da, u.ANGLE, 3)} ({wheel(da)}).", ("delta_r", "delta_a")))
    phi = Q["phi"].value
    side = "right" if phi > 0 else "left"
    a.append(Answer("5", f"Beyond the seed: the rudder's side force is cancelled by a bank of "
                    f"{fmt(abs(phi), u.ANGLE, 3, False)} toward the {side} wing.", ("phi",)))
    res.answers.extend(a)
