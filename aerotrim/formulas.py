"""Formula functions: one quantity each, SI in and SI out, floats or numpy arrays alike.

Every function names its source: "seed eq. (N)" is the numbered equation of the worked
solution the project started from; other sources are given in full. Units are in brackets.
Sign conventions are those of ``docs/conventions.md``.
"""

from __future__ import annotations

import numpy as np

PI = np.pi

# ---------------------------------------------------------------------------------------------
# Atmosphere and flight condition


def isa_density(h):
    """ISA density [kg/m^3] at the pressure (geopotential) altitude ``h`` [m], up to 20 km.

    rho = rho0 (1 - L h / T0)^(g0 / (R L) - 1), with T0 = 288.15 K, L = 0.0065 K/m,
    rho0 = 1.225 kg/m^3 (ICAO Standard Atmosphere, Doc 7488). Above 11 km the isothermal layer
    rho = rho11 exp(-g0 (h - 11000) / (R T11)) applies.

    >>> round(float(isa_density(0.0)), 4)
    1.225
    >>> round(float(isa_density(3000.0)), 4)   # U.S. Standard Atmosphere 1976: 0.9091
    0.9091
    """
    h = np.asarray(h, dtype=float)
    T0, L, R, g0, rho0 = 288.15, 0.0065, 287.05287, 9.80665, 1.225
    n = g0 / (R * L)
    rho_trop = rho0 * (1.0 - L * np.minimum(h, 11000.0) / T0) ** (n - 1.0)
    T11 = T0 - L * 11000.0
    iso = np.exp(-g0 * np.maximum(h - 11000.0, 0.0) / (R * T11))
    out = rho_trop * iso
    return out if out.ndim else float(out)


def weight(m, g):
    """W = m g [N] from the mass ``m`` [kg] and gravity ``g`` [m/s^2] (seed eq. (5))."""
    return m * g


def dynamic_pressure(rho, V):
    """q = rho V^2 / 2 [Pa] (seed eq. (6), (67))."""
    return 0.5 * rho * V**2


def lift_coefficient(W, q, S):
    """C_L = W / (q S) [-]: level flight, lift equal to weight (seed eq. (3), (5), (69))."""
    return W / (q * S)


def drag_coefficient(CD0, CL, AR, e):
    """C_D = C_D0 + C_L^2 / (pi AR e) [-], parabolic polar (seed eq. (28), (68))."""
    return CD0 + CL**2 / (PI * AR * e)


def drag(CD, q, S):
    """D = C_D q S [N]; in steady level flight T = D (seed eq. (29), (66))."""
    return CD * q * S


# ---------------------------------------------------------------------------------------------
# Planform


def trapezoid_area(b, cr, taper):
    """S = (b/2) c_r (1 + lambda) [m^2] for a trapezoidal planform (seed eq. (4), (16))."""
    return 0.5 * b * cr * (1.0 + taper)


def mean_aerodynamic_chord(cr, taper):
    """c̄ = (2/3) c_r (1 + lambda + lambda^2)/(1 + lambda) [m] (seed eq. (9))."""
    return 2.0 / 3.0 * cr * (1.0 + taper + taper**2) / (1.0 + taper)


def aspect_ratio(b, S):
    """AR = b^2 / S [-] (seed eq. (10), (16))."""
    return b**2 / S


def chord_law(b, cr, taper):
    """Coefficients of the linear chord law c(y) = E y + F of a trapezoidal half-wing.

    E = -2 c_r (1 - lambda)/b [-], F = c_r [m] (seed eq. (83), derived from the planform).
    """
    return -2.0 * cr * (1.0 - taper) / b, cr


def strip_area(b, cr, taper, eta_in, eta_out):
    """Area of both half-wings between the stations eta_in and eta_out [m^2].

    S_strip = 2 ∫ c(y) dy from eta_in b/2 to eta_out b/2, with c(y) = E y + F (seed eq. (83)).
    """
    E, F = chord_law(b, cr, taper)
    y1, y2 = eta_in * b / 2.0, eta_out * b / 2.0
    return 2.0 * (E * (y2**2 - y1**2) / 2.0 + F * (y2 - y1))


def chord_moment_integral(b, cr, taper, eta_in, eta_out):
    """∫ c(y) y dy from eta_in b/2 to eta_out b/2 [m^3] (the integral of seed eq. (82))."""
    E, F = chord_law(b, cr, taper)
    y1, y2 = eta_in * b / 2.0, eta_out * b / 2.0
    return E * (y2**3 - y1**3) / 3.0 + F * (y2**2 - y1**2) / 2.0


def sweep_at(x, sweep_le, AR, taper):
    """Sweep of the chord line at fraction x of the chord [rad].

    tan Λ_x = tan Λ_le - 4 x (1 - lambda) / (AR (1 + lambda)) (straight-tapered wing;
    Raymer, Aircraft Design, eq. 7.4 form).
    """
    return np.arctan(np.tan(sweep_le) - 4.0 * x * (1.0 - taper) / (AR * (1.0 + taper)))


# ---------------------------------------------------------------------------------------------
# Lift and downwash


def finite_lift_slope(cla, AR, e):
    """C_Lα = C_lα / (1 + C_lα/(pi AR e)) [1/rad] from the 2D slope ``cla`` [1/rad].

    Lifting-line estimate with the span-efficiency factor (seed eq. (11), (21)).
    """
    return cla / (1.0 + cla / (PI * AR * e))


def wing_cl0(CLa, iw, alpha0):
    """(C_L0)_W = (C_Lα)_W (i_W - α0L,W) [-]: wing lift at α_B = 0 (seed eq. (8), (12))."""
    return CLa * (iw - alpha0)


def wing_body_ac(xac_w, CMa_f, CLa_w):
    """x̂_ac,WB = x̂_ac,W - C_Mα,f / C_Lα,W [-] (seed eq. (13), (14))."""
    return xac_w - CMa_f / CLa_w


def tail_arm(cbar, dx_tail, xcg, xac_w):
    """l_H = c̄ [(x̂_ac,H - x̂_ac,W) - (x̂_cg - x̂_ac,W)] [m] (seed eq. (15)).

    ``dx_tail`` is X_ac,H - X_ac,W [m].
    """
    return cbar * (dx_tail / cbar - (xcg - xac_w))


def tail_volume(SH, lH, S, cbar):
    """V̄_H = S_H l_H / (S c̄) [-] (seed eq. (17))."""
    return SH * lH / (S * cbar)


def downwash_zero(CL0, AR, e):
    """ε0 = 2 (C_L0)_W / (pi AR e) [rad] (seed eq. (19))."""
    return 2.0 * CL0 / (PI * AR * e)


def downwash_gradient(CLa, AR, e):
    """dε/dα = 2 (C_Lα)_W / (pi AR e) [-] (seed eq. (20))."""
    return 2.0 * CLa / (PI * AR * e)


# ---------------------------------------------------------------------------------------------
# Pitching moment


def cm_alpha(CLa_w, xcg, xac_wb, CLa_h, deda, etaH, VH, F=1.0):
    """C_Mα = C_Lα,W (x̂_cg - x̂_ac,WB) - C_Lα,H (1 - dε/dα) η_H V̄_H F [1/rad].

    Seed eq. (22) with F = 1 (stick fixed); with the free-elevator factor F it is the
    numerator C'_Mα of seed eq. (60) (stick free).
    """
    return CLa_w * (xcg - xac_wb) - CLa_h * (1.0 - deda) * etaH * VH * F


def cm_delta_e(CLa_h, etaH, VH, tau_e):
    """C_Mδe = -C_Lα,H η_H V̄_H τ_e [1/rad] (seed eq. (23))."""
    return -CLa_h * etaH * VH * tau_e


def cm_ih(CLa_h, etaH, VH):
    """C_MiH = -C_Lα,H η_H V̄_H [1/rad] (seed eq. (24))."""
    return -CLa_h * etaH * VH


def cm_zero(cmac_w, cm0_f, CL0_w, xcg, xac_wb, CLa_h, etaH, VH, eps0):
    """C_M0 = C_Mac,W + C_M0,f + C_L0,W (x̂_cg - x̂_ac,WB) + C_Lα,H η_H V̄_H ε0 [-].

    Pitching moment at α_B = 0, δe = 0, i_H = 0, without propulsion (seed eq. (26)).
    """
    return cmac_w + cm0_f + CL0_w * (xcg - xac_wb) + CLa_h * etaH * VH * eps0


def cm_thrust(T, zT, q, S, cbar):
    """C_M,T = T Z_T / (q S c̄) [-]; Z_T > 0 is a thrust line below the cg, nose up (seed (31))."""
    return T * zT / (q * S * cbar)


def disc_area(Dp):
    """S_p = pi D_p^2 / 4 [m^2], one propeller disc (seed eq. (34))."""
    return PI * Dp**2 / 4.0


def cm_normal_force_slope(n, Sp, S, xT, cbar, dCNp, deu):
    """dC_M,Np/dα_B = n (S_p/S)(X_T/c̄) dC_Np/dα_p (1 + dε_u/dα_B) [1/rad] (seed eq. (33), (34)).

    ``n`` propellers with their discs ``xT`` [m] ahead of the cg; positive is destabilising.
    """
    return n * (Sp / S) * (xT / cbar) * dCNp * (1.0 + deu)


def normal_force(q, Sp, dCNp, deu, alpha_B):
    """N_p = q S_p dC_Np/dα_p (1 + dε_u/dα_B) α_B [N], one propeller (seed eq. (32))."""
    return q * Sp * dCNp * (1.0 + deu) * alpha_B


def propeller_efficiency(T, V, n, P):
    """η_p = T V / (n Π_a) [-]: ``n`` engines of shaft power ``P`` [W] (seed eq. (30))."""
    return T * V / (n * P)


def advance_ratio(V, omega, Dp):
    """J = V / (n_p D_p) [-] with n_p = Ω/(2 pi) in rev/s; ``omega`` in rad/s."""
    return V / (omega / (2.0 * PI) * Dp)


# ---------------------------------------------------------------------------------------------
# Longitudinal trim: a11 αB + a12 δe = b1 (lift), a21 αB + a22 δe = b2 (moment)


def a11(CLa_w, etaH, SH, S, CLa_h, deda):
    """a11 = C_Lα,W + η_H (S_H/S) C_Lα,H (1 - dε/dα) [1/rad] (seed eq. (42a))."""
    return CLa_w + etaH * SH / S * CLa_h * (1.0 - deda)


def a12(etaH, SH, S, CLa_h, tau_e):
    """a12 = η_H (S_H/S) C_Lα,H τ_e [1/rad] (seed eq. (42b))."""
    return etaH * SH / S * CLa_h * tau_e


def b1(CL, CL0_w, etaH, SH, S, CLa_h, iH, eps0):
    """b1 = C_L - C_L0,W - η_H (S_H/S) C_Lα,H (i_H - ε0) [-] (seed eq. (42c))."""
    return CL - CL0_w - etaH * SH / S * CLa_h * (iH - eps0)


def a21(CMa, dCM_Np):
    """a21 = C_Mα + dC_M,Np/dα_B [1/rad] (seed eq. (42d))."""
    return CMa + dCM_Np


def b2(CM0, CMiH, iH, CMT):
    """b2 = -(C_M0 + C_MiH i_H + C_M,T) [-] (seed eq. (42f))."""
    return -(CM0 + CMiH * iH + CMT)


def solve_2x2(a11_, a12_, a21_, a22_, b1_, b2_):
    """Solve the 2x2 linear system by Cramer's rule (broadcasts over arrays).

    Returns (x1, x2, det). The caller checks ``det`` for a singular system.
    """
    det = np.asarray(a11_ * a22_ - a12_ * a21_, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        x1 = np.divide(b1_ * a22_ - a12_ * b2_, det)
        x2 = np.divide(a11_ * b2_ - b1_ * a21_, det)
    if np.ndim(x1) == 0 and np.ndim(x2) == 0:
        return float(x1), float(x2), float(det)
    return x1, x2, det


def pitching_moment(b2_, a21_, a22_, alpha_B, delta_e):
    """C_M = -b2 + a21 α_B + a22 δe [-]: seed eq. (25) written with the coefficients (42d)-(42f).

    The moment of the complete aircraft about the cg, propulsion included; zero at trim.
    """
    return -b2_ + a21_ * alpha_B + a22_ * delta_e


def tail_angle_of_attack(alpha_B, deda, eps0, iH, tau_e, delta_e):
    """α_H = (1 - dε/dα) α_B - ε0 + i_H + τ_e δe [rad] (seed eq. (39), (46))."""
    return (1.0 - deda) * alpha_B - eps0 + iH + tau_e * delta_e


def wing_lift_coefficient(CL0_w, CLa_w, alpha_B):
    """C_L,WB = C_L0,W + C_Lα,W α_B [-] (seed eq. (7), (36))."""
    return CL0_w + CLa_w * alpha_B


def tail_lift(etaH, q, SH, CLa_h, alpha_H):
    """L_H = η_H q S_H C_Lα,H α_H [N], positive up (seed eq. (37), (38), (47))."""
    return etaH * q * SH * CLa_h * alpha_H


def hinge_coefficient(CHa, alpha, CHd, delta_e):
    """C_He = C_Hα,e α + C_Hδe,e δe [-] (seed eq. (48)).

    Positive tends to rotate the elevator toward positive δe (trailing edge down).
    """
    return CHa * alpha + CHd * delta_e


def elevator_area(SH, ce, cH):
    """S_e = S_H c̄_e / c̄_H [m^2] (seed eq. (50))."""
    return SH * ce / cH


def hinge_moment(CH, q, Se, ce):
    """H_e,A = C_He q S_e c̄_e [N m], aerodynamic hinge moment (seed eq. (49), (51))."""
    return CH * q * Se * ce


# ---------------------------------------------------------------------------------------------
# Flaps


def flapped_zero_lift_angle(alpha0, dalpha0, Sflap, S):
    """α0L,W,flap = α0L,W + Δα0L S_flap / S [rad] (seed eq. (53))."""
    return alpha0 + dalpha0 * Sflap / S


def flapped_fuselage_cm0(cm0_f, CMa_f, alpha0_flap, alpha0):
    """C_M0,f,flap = C_M0,f + C_Mα,f (α0L,W,flap - α0L,W) [-] (seed eq. (54))."""
    return cm0_f + CMa_f * (alpha0_flap - alpha0)


# ---------------------------------------------------------------------------------------------
# Neutral points


def total_lift_slope(CLa_w, CLa_h, deda, SH, S, etaH, F=1.0):
    """C_Lα = C_Lα,W + C_Lα,H (1 - dε/dα)(S_H/S) η_H F [1/rad] (seed eq. (56); with F, (60))."""
    return CLa_w + CLa_h * (1.0 - deda) * SH / S * etaH * F


def neutral_point(xcg, CMa, CLa):
    """x̂_N = x̂_cg - C_Mα / C_Lα [-] (seed eq. (55), (57), (60), (62))."""
    return xcg - CMa / CLa


def neutral_point_approx(xac_wb, etaH, VH, CLa_h, CLa_w, deda, F=1.0):
    """x̂_N ≈ x̂_ac,WB + η_H V̄_H (C_Lα,H/C_Lα,W)(1 - dε/dα) F [-] (seed eq. (58), (63))."""
    return xac_wb + etaH * VH * CLa_h / CLa_w * (1.0 - deda) * F


def free_elevator_factor(tau_e, CHa, CHd):
    """F = 1 - τ_e C_Hα,e / C_Hδe,e [-] (seed eq. (61))."""
    return 1.0 - tau_e * CHa / CHd


def normal_force_np_shift(dCM_Np, CLa):
    """Δx̂_N|Np = -(dC_M,Np/dα_B) / C_Lα [-] (seed eq. (65)); negative is a forward shift."""
    return -dCM_Np / CLa


# ---------------------------------------------------------------------------------------------
# Lateral-directional (engine out)


def power_required(T, V, eta):
    """Π_a = T V / η_p [W] (seed eq. (72))."""
    return T * V / eta


def engine_yaw_moment(T_engine, yT, dead_left=True):
    """N_mot = ∓T Y_T [N m] (seed eq. (73)): a live right engine yaws the nose left (N < 0)."""
    return -T_engine * yT if dead_left else T_engine * yT


def yaw_coefficient(N, q, S, b):
    """C_N = N / (q S b) [-] (seed eq. (74))."""
    return N / (q * S * b)


def fin_volume(SV, lV, S, b):
    """V̄_V = (S_V/S)(l_V/b) [-] (seed eq. (78))."""
    return SV / S * lV / b


def cn_delta_r(CLa_v, etaV, VV, tau_r):
    """C_Nδr = -C_Lα,V η_V V̄_V τ_r [1/rad] (seed eq. (77), (79)); δr > 0 is TE left."""
    return -CLa_v * etaV * VV * tau_r


def cl_delta_r(CLa_v, etaV, tau_r, SV, S, hV, b):
    """C_lδr = C_Lα,V η_V τ_r (S_V/S)(h_V/b) [1/rad] (seed eq. (85))."""
    return CLa_v * etaV * tau_r * SV / S * hV / b


def cy_delta_r(CLa_v, etaV, tau_r, SV, S):
    """C_Yδr = C_Lα,V η_V τ_r S_V/S [1/rad]: fin side force per rudder deflection.

    Same fin model as seed eq. (77) and (85) (Nelson, Flight Stability and Automatic
    Control, 2nd ed., sec. 2.6).
    """
    return CLa_v * etaV * tau_r * SV / S


def cl_delta_a(k, S, b, CLa_w, tau_a, integral):
    """C_lδa = -k (2/(S b)) C_Lα,W τ_a ∫ c(y) y dy [1/rad] (seed eq. (82), (84)).

    Strip theory with an empirical factor k (0.9 in the seed); δa > 0 is the right aileron TE
    down, which rolls left (C_lδa < 0).
    """
    return -k * 2.0 / (S * b) * CLa_w * tau_a * integral


def cn_beta(cn_beta_f, CLa_v, etaV, VV, dsdb):
    """C_Nβ = C_Nβ,f + C_Lα,V η_V V̄_V (1 - dσ/dβ) [1/rad] (fuselage plus fin).

    Nelson, Flight Stability and Automatic Control, 2nd ed., eq. (2.73) with the fin term
    written with the seed's symbols.
    """
    return cn_beta_f + CLa_v * etaV * VV * (1.0 - dsdb)


def cl_beta_dihedral(CLa_w, dihedral, taper):
    """C_lβ,Γ = -(C_Lα,W Γ / 6)(1 + 2λ)/(1 + λ) [1/rad], strip theory for a tapered wing.

    Integrating the local angle-of-attack change β Γ over a linear chord law (the same strip
    theory as seed eq. (82)); -C_Lα Γ/4 for a rectangular wing.
    """
    return -CLa_w * dihedral / 6.0 * (1.0 + 2.0 * taper) / (1.0 + taper)


def cl_beta_sweep(CL, sweep_c4, taper):
    """C_lβ,Λ = -C_L tan Λ_c/4 (1 + 2λ) / (3 (1 + λ)) [1/rad], strip theory.

    Each half-wing sees the normal dynamic pressure change with cos²(Λ ∓ β); integrated over a
    linear chord law with a uniform section lift coefficient C_L.
    """
    return -CL * np.tan(sweep_c4) * (1.0 + 2.0 * taper) / (3.0 * (1.0 + taper))


def cl_beta_fin(CLa_v, etaV, dsdb, SV, S, hV, b):
    """C_lβ,V = -C_Lα,V η_V (1 - dσ/dβ)(S_V/S)(h_V/b) [1/rad] (fin above the velocity vector).

    The fin side force of seed eq. (85) driven by the sideslip instead of the rudder
    (Nelson, 2nd ed., sec. 5.2).
    """
    return -CLa_v * etaV * (1.0 - dsdb) * SV / S * hV / b


def cy_beta_fin(CLa_v, etaV, dsdb, SV, S):
    """C_Yβ,V = -C_Lα,V η_V (1 - dσ/dβ) S_V/S [1/rad], the fin's share of the side force slope."""
    return -CLa_v * etaV * (1.0 - dsdb) * SV / S


def rudder_for_yaw(CNT, CNb, beta, CNdr):
    """δr = -(C_N,T + C_Nβ β) / C_Nδr [rad] (seed eq. (76)), aileron yaw neglected."""
    return -(CNT + CNb * beta) / CNdr


def aileron_for_roll(Clb, beta, Cldr, delta_r, Clda):
    """δa = -(C_lβ β + C_lδr δr) / C_lδa [rad] (seed eq. (81) with the β term kept)."""
    return -(Clb * beta + Cldr * delta_r) / Clda


def bank_for_side_force(CYb, beta, CYdr, delta_r, CL):
    """φ = asin(-(C_Yβ β + C_Yδr δr) / C_L) [rad]: the weight component cancels the side force.

    Side-force balance C_Y,aero + C_L sin φ = 0 for small flight-path angles (φ > 0 right
    wing down; Etkin & Reid, Dynamics of Flight, sec. 6.11).
    """
    s = -(CYb * beta + CYdr * delta_r) / CL
    return np.arcsin(np.clip(s, -1.0, 1.0))
