"""Question 3: the wing's zero-lift angle with flaps down and the fuselage moment with flaps.
Seed equations (53)-(54)."""

from __future__ import annotations

import numpy as np

from .. import formulas as f
from .. import units as u
from ..display import fmt, pct, sig
from ..model import Aircraft
from ..result import Answer
from .common import new_result, require, wing_chord_and_slope, wing_geometry

CM_AC_NOTE = (
    "Q3(c): C_Mac,W = (2/(S c̄)) ∫ c_mac(y) c(y)² dy over the span (plus the lift-distribution "
    "term of a swept, twisted wing). A flap adds camber to the sections it spans, so their "
    "section c_mac becomes more negative (nose down); the integral, weighted by c², changes "
    "with the flapped part of the span: C_Mac,W grows more negative with flap deflection.")
CM0_F_NOTE = (
    "Q3(b): C_M0,f is the fuselage's moment when the wing carries no lift, set by how far the "
    "fuselage is then pitched against the flow: C_M0,f ∝ ∫ w_f² (α0L,W + i_cl) dx (Perkins & "
    "Hage). Flaps make α0L,W more negative, so at the wing's zero lift the fuselage is more "
    "nose-down and C_M0,f,flap = C_M0,f + C_Mα,f (α0L,W,flap − α0L,W) is more negative. The "
    "flapped wing also turns the flow more strongly around the fuselage, so the real slope "
    "grows (C_Mα,f,flap > C_Mα,f, more destabilising), the dashed line of the seed's Figure 3.")


def flaps(aircraft: Aircraft, *, delta_alpha0=None):
    """Zero-lift angle with flaps (53) and the fuselage zero-lift moment with flaps (54).

    ``delta_alpha0`` [rad] overrides the file's ``wing.flap.delta_zero_lift_angle``.
    """
    ac = aircraft
    require(ac, "flaps", [("wing.flap", "the flap extent and Δα0L ([wing.flap])")])
    w, fl, fus = ac.wing, ac.wing.flap, ac.fuselage
    dalpha0 = fl.delta_zero_lift_angle if delta_alpha0 is None else delta_alpha0
    res, r = new_result(ac, "flaps")
    res.conditions["delta_alpha0"] = dalpha0

    r.group("Wing")
    S = wing_geometry(r, ac)
    wing_chord_and_slope(r, ac, S)

    r.group("Flaps")
    S_plan = r.put("S_flap_planform", f.strip_area(w.span, w.root_chord, w.taper_ratio,
                                                   fl.eta_inner, fl.eta_outer))
    if fl.area is not None:
        S_flap = r.given("S_flap", fl.area)
        diff = r.put("S_flap_diff", (S_flap - S_plan) / S_plan)
        if abs(diff) > 0.01:
            r.note(f"The given flapped area {fmt(S_flap, u.AREA, 3)} differs from the planform "
                   f"integral {fmt(S_plan, u.AREA, 3)} by {pct(diff)}; the given area is used "
                   "(a part of the span inside the fuselage or the nacelles is typically not "
                   "flapped).")
    else:
        S_flap = r.put("S_flap", S_plan)
    a0f = r.put("alpha0_flap", f.flapped_zero_lift_angle(w.zero_lift_angle, dalpha0, S_flap, S))
    CMa_f = fl.cm_alpha_fuselage if fl.cm_alpha_fuselage is not None else fus.cm_alpha
    if fl.cm_alpha_fuselage is None:
        r.note("C_Mα,f,flap ≈ C_Mα,f, as in the seed; give wing.flap.cm_alpha_fuselage to use "
               "the slope of the flapped configuration.")
    CM0ff = r.put("CM0_f_flap", f.flapped_fuselage_cm0(fus.cm0, fus.cm_alpha, a0f,
                                                        w.zero_lift_angle))
    r.note(CM0_F_NOTE)
    r.note(CM_AC_NOTE)

    # Figure 3: the fuselage line C_M,f = C_M0,f + C_Mα,f α_B flaps up and down
    alpha = np.radians(np.linspace(-6.0, 14.0, 41))
    res.series["fuselage_cm"] = dict(
        x=alpha, x_key="alpha_B", line_param="flaps",
        lines={"flaps up": fus.cm0 + fus.cm_alpha * alpha,
               "flaps down": CM0ff + CMa_f * alpha},
        title="Fuselage pitching moment in the presence of the wing (seed Figure 3)",
        xlabel="α_B", ylabel="C_M,f", x_unit="deg")
    if np.ndim(a0f) == 0:
        res.answers += [
            Answer("3(a)", f"α0L,W,flap = {fmt(a0f, u.ANGLE, 3)} (from "
                   f"{fmt(w.zero_lift_angle, u.ANGLE, 3, False)} with Δα0L = "
                   f"{fmt(dalpha0, u.ANGLE, 3, False)} over S_flap = "
                   f"{fmt(S_flap, u.AREA, 3)}).", ("alpha0_flap", "S_flap")),
            Answer("3(b)", f"C_M0,f,flap = {sig(CM0ff, 3)} (flaps up {sig(fus.cm0, 3)}): the "
                   "fuselage moment when the flapped wing carries no lift; more nose-down, "
                   "because the fuselage then meets the flow more nose-down.",
                   ("CM0_f_flap",)),
            Answer("3(c)", "C_Mac,W changes because the flaps change the camber, hence c_mac, of "
                   "the sections they span (see the notes).", ()),
        ]
    return res
