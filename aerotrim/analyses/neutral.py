"""Question 4: stick-fixed and stick-free neutral points, with and without the propellers'
normal force, and the static margins at the file's cg. Seed equations (55)-(65)."""

from __future__ import annotations

import numpy as np

from .. import formulas as f
from .. import units as u
from ..display import fmt, pct, sig
from ..model import Aircraft
from ..result import Answer, Result
from .common import (longitudinal, new_result, normal_force_slope, wing_chord_and_slope,
                     wing_geometry)


def neutral_point(aircraft: Aircraft, *, cg=None) -> Result:
    """Neutral points and static margins (seed question 4); ``cg`` as a fraction of the MAC."""
    ac = aircraft
    h = ac.htail
    xcg = ac.aircraft.cg if cg is None else cg
    res, r = new_result(ac, "neutral-point")
    res.conditions["cg"] = xcg

    r.group("Wing")
    S = wing_geometry(r, ac)
    cbar, AR, CLa_W = wing_chord_and_slope(r, ac, S)
    longitudinal(r, ac, xcg, S, cbar, AR, CLa_W)
    Q = res.quantities
    CLa_H, deda, SH, V_H = (Q[k].value for k in ("CLa_H", "deps_dalpha", "S_H", "V_H"))
    eta, xac_WB, CMa = h.dynamic_pressure_ratio, Q["xac_WB"].value, Q["CM_alpha"].value

    r.group("Propeller normal force")
    dCM_Np = normal_force_slope(r, ac, S, cbar)

    r.group("Stick-fixed neutral point")
    CLa = r.calc("CL_alpha", f.total_lift_slope, CLa_W, CLa_H, deda, SH, S, eta)
    x_N = r.put("x_N", f.neutral_point(xcg, CMa, CLa))
    x_Na = r.put("x_N_approx", f.neutral_point_approx(xac_WB, eta, V_H, CLa_H, CLa_W, deda))
    r.put("x_N_error", x_Na - x_N)

    free = h.hinge_alpha is not None and h.hinge_delta is not None or "F" in ac.overrides
    if free:
        r.group("Stick-free neutral point")
        F = r.calc("F", f.free_elevator_factor, h.elevator_tau, h.hinge_alpha, h.hinge_delta)
        if {"CM_alpha", "CL_alpha"} & set(ac.overrides):
            # a given C_Mα or C_Lα carries over: (60) is the stick-fixed slope less the part of
            # the tail's contribution that the floating elevator gives up, (1 − F)
            tail = CLa_H * (1.0 - deda) * eta
            CMa_f = r.put("CM_alpha_free", CMa + (1.0 - F) * tail * V_H)
            CLa_f = r.put("CL_alpha_free", CLa - (1.0 - F) * tail * SH / S)
            r.note("C'_Mα and C'_Lα (60) follow from the given C_Mα / C_Lα: "
                   "C'_Mα = C_Mα + (1 − F) C_Lα,H (1 − dε/dα) η_H V̄_H, "
                   "C'_Lα = C_Lα − (1 − F) C_Lα,H (1 − dε/dα) η_H S_H/S.")
        else:
            CMa_f = r.put("CM_alpha_free",
                          f.cm_alpha(CLa_W, xcg, xac_WB, CLa_H, deda, eta, V_H, F))
            CLa_f = r.put("CL_alpha_free",
                          f.total_lift_slope(CLa_W, CLa_H, deda, SH, S, eta, F))
        x_Nf = r.put("x_Nfree", f.neutral_point(xcg, CMa_f, CLa_f))
        x_Nfa = r.put("x_Nfree_approx",
                      f.neutral_point_approx(xac_WB, eta, V_H, CLa_H, CLa_W, deda, F))
        r.put("x_Nfree_error", x_Nfa - x_Nf)
    else:
        r.note("Stick-free neutral point not computed: the file lacks htail.hinge_alpha and "
               "htail.hinge_delta (or an override of F).")

    r.group("Effect of the propellers' normal force")
    if dCM_Np != 0.0 or "S_p" in Q:
        r.put("dx_N_Np", f.normal_force_np_shift(dCM_Np, CLa_W))
    x_NNp = r.put("x_N_Np", f.neutral_point(xcg, CMa + dCM_Np, CLa))
    if "dx_N_Np" in Q:
        r.put("dx_N_Np_exact", x_NNp - x_N)
    if free:
        x_NfNp = r.put("x_Nfree_Np", f.neutral_point(xcg, CMa_f + dCM_Np, CLa_f))

    r.group("Static margins")
    r.put("SM_no_Np", x_N - xcg)
    if free:
        r.put("SM_free_no_Np", x_Nf - xcg)
    SM = r.put("SM", x_NNp - xcg)
    r.put("cg_travel", SM * cbar)
    if free:
        SMf = r.put("SM_free", x_NfNp - xcg)
        r.put("cg_travel_free", SMf * cbar)
    for name, margin in (("stick fixed", SM), ("stick free", SMf if free else None)):
        if margin is not None and np.any(margin <= 0):
            r.warn(f"Static margin {name} {sig(float(np.min(margin)) * 100, 3)}% ≤ 0: the cg is at"
                   f" or aft of the {name} neutral point — the aircraft is not statically "
                   f"stable {name}. Move the cg forward or enlarge the tail.")
    if np.ndim(SM) == 0:
        _series(res, Q, free)
        _answers(res, free)
    return res


def verdict(sm: float) -> str:
    if sm > 1e-4:
        return "stable"
    if sm < -1e-4:
        return "unstable"
    return "neutral"


def _series(res: Result, Q, free: bool) -> None:
    """C_M vs C_L at the cg: slope dC_M/dC_L = −(static margin)."""
    CL = np.linspace(0.0, 1.2, 13)
    keys = {"stick fixed, no N_p": "SM_no_Np", "stick fixed, with N_p": "SM"}
    if free:
        keys.update({"stick free, no N_p": "SM_free_no_Np", "stick free, with N_p": "SM_free"})
    lines = {name: -Q[key].value * CL for name, key in keys.items()}
    res.series["cm_vs_cl"] = dict(x=CL, x_key="CL", lines=lines, line_param="case", margins=keys,
                                  title="Pitching-moment slope at the cg (C_M − C_M0 vs C_L)",
                                  xlabel="C_L", ylabel="C_M − C_M0", x_unit="")


def _answers(res: Result, free: bool) -> None:
    Q = res.quantities
    cg = res.conditions["cg"]
    a = [Answer("4", f"Stick fixed: x̂_N = {sig(Q['x_N'].value, 3)} without N_p, "
                f"{sig(Q['x_N_Np'].value, 3)} with N_p.", ("x_N", "x_N_Np"))]
    if free:
        a.append(Answer("4", f"Stick free: x̂_N' = {sig(Q['x_Nfree'].value, 3)} without N_p, "
                        f"{sig(Q['x_Nfree_Np'].value, 3)} with N_p.", ("x_Nfree", "x_Nfree_Np")))
    if "dx_N_Np" in Q:
        d = Q["dx_N_Np"].value
        a.append(Answer("4", f"N_p shift (65): Δx̂_N = {sig(d, 3)} ({pct(abs(d), 2)} of the MAC "
                        f"{'forward' if d < 0 else 'aft'}); exact shift with C_Lα: "
                        f"{sig(Q['dx_N_Np_exact'].value, 3)}.", ("dx_N_Np", "dx_N_Np_exact")))
    sm = Q["SM"].value
    a.append(Answer("4", f"At x̂_cg = {sig(cg, 3)}: static margin stick fixed {pct(sm)} "
                    f"({verdict(sm)}); the cg may move {fmt(Q['cg_travel'].value, u.LENGTH, 3)}"
                    " aft before it vanishes.", ("SM", "cg_travel")))
    if free:
        smf = Q["SM_free"].value
        a.append(Answer("4", f"Stick free {pct(smf)} ({verdict(smf)}); cg travel "
                        f"{fmt(Q['cg_travel_free'].value, u.LENGTH, 3)}.",
                        ("SM_free", "cg_travel_free")))
    res.answers.extend(a)
