"""The equation registry: one entry per reported quantity.

Every number aerotrim prints is recorded under one of these keys. The entry gives the label
(the seed's equation number, e.g. "44" or "42a", or the project's own "A…" label), the symbol,
the unit (by dimension), the formula, the function that computes it, what it depends on, and
the source. The terminal report, the JSON output, ``docs/equations.md`` and ``aerotrim explain``
all read this table, so a label, its formula and its number cannot drift apart.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from . import formulas as f
from . import units as u


@dataclass(frozen=True)
class Equation:
    key: str
    label: str
    symbol: str
    name: str
    dim: u.Dim
    formula: str
    depends: tuple[str, ...] = ()
    func: Callable | None = None
    source: str = ""
    overridable: bool = False
    commands: tuple[str, ...] = ()

    @property
    def unit(self) -> str:
        """SI unit string (JSON spelling)."""
        return u.SI_UNIT[self.dim]



D, ANG, SLOPE = u.DIMENSIONLESS, u.ANGLE, u.PER_ANGLE
TRIM, NP, FLAPS, OEI = "trim", "neutral-point", "flaps", "oei"
LONG = (TRIM, NP)


def _seed(n: str) -> str:
    return f"seed eq. ({n})"


_E: list[Equation] = [
    # flight condition ----------------------------------------------------------------------------
    Equation("rho", "A1", "ρ", "air density", u.DENSITY,
             "ρ = ρ0 (1 − L h/T0)^(g0/(R L) − 1)  (ISA troposphere), or the file's density",
             ("conditions.altitude", "conditions.density"), f.isa_density,
             "ICAO Standard Atmosphere (Doc 7488); the seed uses ρ = 1.225 kg/m³ at sea level",
             commands=(TRIM,)),
    Equation("W", "A2", "W", "weight", u.FORCE, "W = m g", ("aircraft.mass", "conditions.gravity"),
             f.weight, "definition; seed eq. (5) with g = 9.81 m/s²", commands=(TRIM, OEI)),
    Equation("V", "A3", "V", "flight speed", u.SPEED, "V (given, in m/s)", ("cruise.speed",),
             None, "question 2: V = 200 km/h", commands=(TRIM,)),
    Equation("S", "4", "S", "wing reference area", u.AREA, "S = (b/2) c_r (1 + λ)",
             ("wing.span", "wing.root_chord", "wing.taper_ratio"), f.trapezoid_area, _seed("4"),
             overridable=True, commands=(TRIM, NP, FLAPS, OEI)),
    Equation("q", "6", "q∞", "dynamic pressure", u.PRESSURE, "q∞ = ρ V²/2", ("rho", "V"),
             f.dynamic_pressure, _seed("6"), commands=(TRIM,)),
    Equation("CL", "5", "C_L", "trim lift coefficient", D, "C_L = W/(q∞ S)", ("W", "q", "S"),
             f.lift_coefficient, _seed("3") + " and (5)", commands=(TRIM,)),
    # wing ----------------------------------------------------------------------------------------
    Equation("cbar", "9", "c̄", "mean aerodynamic chord", u.LENGTH,
             "c̄ = (2/3) c_r (1 + λ + λ²)/(1 + λ)", ("wing.root_chord", "wing.taper_ratio"),
             f.mean_aerodynamic_chord, _seed("9"), overridable=True,
             commands=(TRIM, NP, FLAPS, OEI)),
    Equation("AR", "10", "AR_W", "wing aspect ratio", D, "AR_W = b²/S", ("wing.span", "S"),
             f.aspect_ratio, _seed("10"), commands=(TRIM, NP, FLAPS, OEI)),
    Equation("CLa_W", "11", "C_Lα,W", "wing lift-curve slope (3D)", SLOPE,
             "C_Lα,W = C_lα,W / (1 + C_lα,W/(π AR_W e_W))",
             ("wing.airfoil_lift_slope", "AR", "wing.oswald"), f.finite_lift_slope, _seed("11"),
             overridable=True, commands=(TRIM, NP, FLAPS, OEI)),
    Equation("CL0_W", "12", "C_L0,W", "wing lift at α_B = 0", D, "C_L0,W = C_Lα,W (i_W − α0L,W)",
             ("CLa_W", "wing.incidence", "wing.zero_lift_angle"), f.wing_cl0,
             _seed("8") + " and (12)", overridable=True, commands=LONG),
    # wing-body -----------------------------------------------------------------------------------
    Equation("xac_WB", "14", "x̂_ac,WB", "wing–body aerodynamic centre (fraction of MAC)", D,
             "x̂_ac,WB = x̂_ac,W − C_Mα,f / C_Lα,W", ("wing.ac", "fuselage.cm_alpha", "CLa_W"),
             f.wing_body_ac, _seed("13") + " and (14)", overridable=True, commands=LONG),
    # horizontal tail -----------------------------------------------------------------------------
    Equation("l_H", "15", "l_H", "tail arm from the cg", u.LENGTH,
             "l_H = c̄ [(x̂_ac,H − x̂_ac,W) − (x̂_cg − x̂_ac,W)]",
             ("cbar", "htail.distance_from_wing_ac", "aircraft.cg", "wing.ac"), f.tail_arm,
             _seed("15"), overridable=True, commands=LONG),
    Equation("S_H", "16", "S_H", "horizontal-tail area", u.AREA, "S_H = (b_H/2) c_r,H (1 + λ_H)",
             ("htail.span", "htail.root_chord", "htail.taper_ratio"), f.trapezoid_area,
             _seed("16") + " (b_H c_r,H for the rectangular tail)", commands=LONG),
    Equation("AR_H", "16", "AR_H", "horizontal-tail aspect ratio", D, "AR_H = b_H²/S_H",
             ("htail.span", "S_H"), f.aspect_ratio, _seed("16"), commands=LONG),
    Equation("V_H", "17", "V̄_H", "horizontal-tail volume ratio", D, "V̄_H = S_H l_H/(S c̄)",
             ("S_H", "l_H", "S", "cbar"), f.tail_volume, _seed("17"), commands=LONG),
    Equation("eps0", "19", "ε0", "downwash at α_B = 0", ANG, "ε0 = 2 C_L0,W/(π AR_W e_W)",
             ("CL0_W", "AR", "wing.oswald"), f.downwash_zero, _seed("19"), overridable=True,
             commands=LONG),
    Equation("deps_dalpha", "20", "dε/dα", "downwash gradient", D, "dε/dα = 2 C_Lα,W/(π AR_W e_W)",
             ("CLa_W", "AR", "wing.oswald"), f.downwash_gradient, _seed("20"), overridable=True,
             commands=LONG),
    Equation("CLa_H", "21", "C_Lα,H", "tail lift-curve slope (3D)", SLOPE,
             "C_Lα,H = C_lα,H / (1 + C_lα,H/(π AR_H e_H))",
             ("htail.airfoil_lift_slope", "AR_H", "htail.oswald"), f.finite_lift_slope,
             _seed("21"), overridable=True, commands=LONG),
    # derivatives ---------------------------------------------------------------------------------
    Equation("CM_alpha", "22", "C_Mα", "pitch stiffness, stick fixed, without propulsion", SLOPE,
             "C_Mα = C_Lα,W (x̂_cg − x̂_ac,WB) − C_Lα,H (1 − dε/dα) η_H V̄_H",
             ("CLa_W", "aircraft.cg", "xac_WB", "CLa_H", "deps_dalpha",
              "htail.dynamic_pressure_ratio", "V_H"), f.cm_alpha, _seed("22"), overridable=True,
             commands=LONG),
    Equation("CM_de", "23", "C_Mδe", "elevator control power", SLOPE, "C_Mδe = −C_Lα,H η_H V̄_H τ_e",
             ("CLa_H", "htail.dynamic_pressure_ratio", "V_H", "htail.elevator_tau"), f.cm_delta_e,
             _seed("23"), overridable=True, commands=LONG),
    Equation("CM_iH", "24", "C_MiH", "tail-incidence moment derivative", SLOPE,
             "C_MiH = −C_Lα,H η_H V̄_H", ("CLa_H", "htail.dynamic_pressure_ratio", "V_H"),
             f.cm_ih, _seed("24"), overridable=True, commands=LONG),
    Equation("CM0", "26", "C_M0", "pitching moment at α_B = 0, δe = 0, i_H = 0", D,
             "C_M0 = C_Mac,W + C_M0,f + C_L0,W (x̂_cg − x̂_ac,WB) + C_Lα,H η_H V̄_H ε0",
             ("wing.cm_ac", "fuselage.cm0", "CL0_W", "aircraft.cg", "xac_WB", "CLa_H",
              "htail.dynamic_pressure_ratio", "V_H", "eps0"), f.cm_zero, _seed("26"),
             overridable=True, commands=LONG),
    # propulsion ----------------------------------------------------------------------------------
    Equation("CD", "28", "C_D", "trim drag coefficient", D, "C_D = C_D0 + C_L²/(π AR_W e_tot)",
             ("aircraft.cd0", "CL", "AR", "aircraft.oswald"), f.drag_coefficient, _seed("28"),
             commands=(TRIM,)),
    Equation("T", "29", "T", "thrust required (all engines)", u.FORCE, "T = D = q∞ S C_D",
             ("CD", "q", "S"), f.drag, _seed("29"), commands=(TRIM,)),
    Equation("eta_p", "30", "η_p", "propeller efficiency", D, "η_p = T V/(n Π_a)",
             ("T", "V", "propulsion.engines", "cruise.shaft_power"), f.propeller_efficiency,
             _seed("30"), commands=(TRIM,)),
    Equation("J", "A4", "J", "propeller advance ratio", D, "J = V/(n_p D_p), n_p = Ω_p/(2π)",
             ("V", "cruise.rpm", "propulsion.propeller_diameter"), f.advance_ratio,
             "definition (e.g. McCormick, Aerodynamics, Aeronautics and Flight Mechanics, "
             "ch. 6)", commands=(TRIM,)),
    Equation("CM_T", "31", "C_M,T", "pitching moment of the thrust", D, "C_M,T = T Z_T/(q∞ S c̄)",
             ("T", "propulsion.thrust_z", "q", "S", "cbar"), f.cm_thrust, _seed("31"),
             commands=(TRIM,)),
    Equation("S_p", "A5", "S_p", "propeller disc area", u.AREA, "S_p = π D_p²/4",
             ("propulsion.propeller_diameter",), f.disc_area, "seed eq. (34), first factor",
             commands=LONG),
    Equation("dCM_Np", "34", "dC_M,Np/dα_B", "moment slope of the propellers' normal force",
             SLOPE, "dC_M,Np/dα_B = n (S_p/S)(X_T/c̄) dC_Np/dα_p (1 + dε_u/dα_B)",
             ("propulsion.engines", "S_p", "S", "propulsion.thrust_x", "cbar",
              "propulsion.normal_force_slope", "propulsion.upwash_gradient"),
             f.cm_normal_force_slope, _seed("33") + " and (34)", overridable=True,
             commands=LONG),
    # trim system ---------------------------------------------------------------------------------
    Equation("a11", "42a", "a11", "lift equation, α_B coefficient", SLOPE,
             "a11 = C_Lα,W + η_H (S_H/S) C_Lα,H (1 − dε/dα)",
             ("CLa_W", "htail.dynamic_pressure_ratio", "S_H", "S", "CLa_H", "deps_dalpha"), f.a11,
             _seed("42a"), commands=(TRIM,)),
    Equation("a12", "42b", "a12", "lift equation, δe coefficient", SLOPE,
             "a12 = η_H (S_H/S) C_Lα,H τ_e",
             ("htail.dynamic_pressure_ratio", "S_H", "S", "CLa_H", "htail.elevator_tau"), f.a12,
             _seed("42b"), commands=(TRIM,)),
    Equation("b1", "42c", "b1", "lift equation, known term", D,
             "b1 = C_L − C_L0,W − η_H (S_H/S) C_Lα,H (i_H − ε0)",
             ("CL", "CL0_W", "htail.dynamic_pressure_ratio", "S_H", "S", "CLa_H",
              "htail.incidence", "eps0"), f.b1, _seed("42c"), commands=(TRIM,)),
    Equation("a21", "42d", "a21", "moment equation, α_B coefficient", SLOPE,
             "a21 = C_Mα + dC_M,Np/dα_B", ("CM_alpha", "dCM_Np"), f.a21, _seed("42d"),
             commands=(TRIM,)),
    Equation("a22", "42e", "a22", "moment equation, δe coefficient", SLOPE, "a22 = C_Mδe",
             ("CM_de",), None, _seed("42e"), commands=(TRIM,)),
    Equation("b2", "42f", "b2", "moment equation, known term", D,
             "b2 = −(C_M0 + C_MiH i_H + C_M,T)",
             ("CM0", "CM_iH", "htail.incidence", "CM_T"), f.b2, _seed("42f"), commands=(TRIM,)),
    Equation("alpha_B", "44", "α_B", "trim angle of attack of the fuselage reference line", ANG,
             "α_B = (b1 a22 − a12 b2)/(a11 a22 − a12 a21)",
             ("a11", "a12", "a21", "a22", "b1", "b2"), f.solve_2x2, _seed("43") + " and (44)",
             commands=(TRIM,)),
    Equation("delta_e", "45", "δe", "trim elevator deflection, stick fixed", ANG,
             "δe = (a11 b2 − b1 a21)/(a11 a22 − a12 a21)",
             ("a11", "a12", "a21", "a22", "b1", "b2"), f.solve_2x2, _seed("43") + " and (45)",
             commands=(TRIM,)),
    Equation("N_p", "32", "N_p", "normal force of one propeller at trim", u.FORCE,
             "N_p = q∞ S_p dC_Np/dα_p (1 + dε_u/dα_B) α_B",
             ("q", "S_p", "propulsion.normal_force_slope", "propulsion.upwash_gradient",
              "alpha_B"), f.normal_force, _seed("32"), commands=(TRIM,)),
    # tail load and hinge moment ------------------------------------------------------------------
    Equation("CL_WB", "36", "C_L,WB", "wing–body lift coefficient at trim", D,
             "C_L,WB = C_L0,W + C_Lα,W α_B", ("CL0_W", "CLa_W", "alpha_B"),
             f.wing_lift_coefficient, _seed("36"), commands=(TRIM,)),
    Equation("alpha_H", "46", "α_H", "tail angle of attack at trim", ANG,
             "α_H = (1 − dε/dα) α_B − ε0 + i_H + τ_e δe",
             ("deps_dalpha", "alpha_B", "eps0", "htail.incidence", "htail.elevator_tau",
              "delta_e"), f.tail_angle_of_attack, _seed("39") + " and (46)", commands=(TRIM,)),
    Equation("L_H", "47", "L_H", "tail load at trim (positive up)", u.FORCE,
             "L_H = η_H q∞ S_H C_Lα,H α_H",
             ("htail.dynamic_pressure_ratio", "q", "S_H", "CLa_H", "alpha_H"), f.tail_lift,
             _seed("37") + ", (38) and (47)", commands=(TRIM,)),
    Equation("L_H_ratio", "47", "L_H/W", "tail load as a fraction of the weight", D, "L_H/W",
             ("L_H", "W"), None, _seed("47") + " (text: 2.8% of the weight)", commands=(TRIM,)),
    Equation("alpha_H_hinge", "A6", "α_H,0", "tail angle of attack without the elevator's "
             "contribution (textbook hinge form)", ANG, "α_H,0 = α_H − τ_e δe",
             ("alpha_H", "htail.elevator_tau", "delta_e"), None,
             "Etkin & Reid, Dynamics of Flight, sec. 2.6: C_He = b0 + b1 α_t + b2 δe with α_t "
             "the tail angle of attack at δe = 0; consistent with the free-elevator factor (61)",
             commands=(TRIM,)),
    Equation("C_He", "48", "C_He", "elevator hinge-moment coefficient at trim", D,
             "C_He = C_Hα,e α_H + C_Hδe,e δe",
             ("htail.hinge_alpha", "alpha_H", "htail.hinge_delta", "delta_e"),
             f.hinge_coefficient, _seed("48"), commands=(TRIM,)),
    Equation("S_e", "50", "S_e", "elevator reference area", u.AREA, "S_e = S_H c̄_e/c̄_H",
             ("S_H", "htail.elevator_chord", "htail.span"), f.elevator_area,
             _seed("50") + " (c̄_H = S_H/b_H, the root chord of the rectangular tail)",
             commands=(TRIM,)),
    Equation("H_eA", "51", "H_e,A", "aerodynamic hinge moment on the elevator", u.MOMENT,
             "H_e,A = C_He q∞ S_e c̄_e", ("C_He", "q", "S_e", "htail.elevator_chord"),
             f.hinge_moment, _seed("49") + " and (51)", commands=(TRIM,)),
    Equation("H_eC", "52", "H_e,C", "control hinge moment to hold the elevator", u.MOMENT,
             "H_e,C = −H_e,A", ("H_eA",), None, _seed("52"), commands=(TRIM,)),
    # flaps ---------------------------------------------------------------------------------------
    Equation("S_flap_planform", "A7", "S_flap,planform", "flapped area from the planform",
             u.AREA, "S_flap = 2 ∫ c(y) dy over η_flap,inner·b/2 … η_flap,outer·b/2",
             ("wing.span", "wing.root_chord", "wing.taper_ratio", "wing.flap.eta_inner",
              "wing.flap.eta_outer"), f.strip_area, "integral of the chord law (83)",
             commands=(FLAPS,)),
    Equation("S_flap", "A8", "S_flap", "flapped area used in (53)", u.AREA,
             "S_flap (given), else S_flap,planform", ("wing.flap.area", "S_flap_planform"), None,
             "question 3 gives S_flap = 5.71 m²", commands=(FLAPS,)),
    Equation("S_flap_diff", "A9", "ΔS_flap/S_flap,planform",
             "given flapped area against the planform "
             "integral", D, "(S_flap − S_flap,planform)/S_flap,planform",
             ("S_flap", "S_flap_planform"), None, "consistency check", commands=(FLAPS,)),
    Equation("alpha0_flap", "53", "α0L,W,flap", "wing zero-lift angle with flaps down", ANG,
             "α0L,W,flap = α0L,W + Δα0L S_flap/S",
             ("wing.zero_lift_angle", "wing.flap.delta_zero_lift_angle", "S_flap", "S"),
             f.flapped_zero_lift_angle, _seed("53"), commands=(FLAPS,)),
    Equation("CM0_f_flap", "54", "C_M0,f,flap", "fuselage zero-lift pitching moment with flaps "
             "down", D, "C_M0,f,flap = C_M0,f + C_Mα,f (α0L,W,flap − α0L,W)",
             ("fuselage.cm0", "fuselage.cm_alpha", "alpha0_flap", "wing.zero_lift_angle"),
             f.flapped_fuselage_cm0, _seed("54"), commands=(FLAPS,)),
    # neutral points ------------------------------------------------------------------------------
    Equation("CL_alpha", "56", "C_Lα", "lift-curve slope of the complete aircraft", SLOPE,
             "C_Lα = C_Lα,W + C_Lα,H (1 − dε/dα)(S_H/S) η_H",
             ("CLa_W", "CLa_H", "deps_dalpha", "S_H", "S", "htail.dynamic_pressure_ratio"),
             f.total_lift_slope, _seed("56"), overridable=True, commands=(NP,)),
    Equation("x_N", "57", "x̂_N", "stick-fixed neutral point, without N_p", D,
             "x̂_N = x̂_cg − C_Mα/C_Lα", ("aircraft.cg", "CM_alpha", "CL_alpha"), f.neutral_point,
             _seed("55") + " and (57)", commands=(NP,)),
    Equation("x_N_approx", "59", "x̂_N,approx", "stick-fixed neutral point, approximate form", D,
             "x̂_N ≈ x̂_ac,WB + η_H V̄_H (C_Lα,H/C_Lα,W)(1 − dε/dα)",
             ("xac_WB", "htail.dynamic_pressure_ratio", "V_H", "CLa_H", "CLa_W", "deps_dalpha"),
             f.neutral_point_approx, _seed("58") + " and (59)", commands=(NP,)),
    Equation("x_N_error", "A10", "Δx̂_N,approx", "approximate minus exact stick-fixed neutral "
             "point (fraction of MAC)", D, "x̂_N,approx − x̂_N", ("x_N_approx", "x_N"), None,
             "seed text after (59): about 4% of the MAC", commands=(NP,)),
    Equation("F", "61", "F", "free-elevator factor", D, "F = 1 − τ_e C_Hα,e/C_Hδe,e",
             ("htail.elevator_tau", "htail.hinge_alpha", "htail.hinge_delta"),
             f.free_elevator_factor, _seed("61"), overridable=True, commands=(NP,)),
    Equation("CM_alpha_free", "60", "C'_Mα", "pitch stiffness, stick free, without propulsion",
             SLOPE, "C'_Mα = C_Lα,W (x̂_cg − x̂_ac,WB) − C_Lα,H (1 − dε/dα) η_H V̄_H F",
             ("CLa_W", "aircraft.cg", "xac_WB", "CLa_H", "deps_dalpha",
              "htail.dynamic_pressure_ratio", "V_H", "F"), f.cm_alpha, _seed("60") + " numerator",
             commands=(NP,)),
    Equation("CL_alpha_free", "60", "C'_Lα", "lift-curve slope, stick free", SLOPE,
             "C'_Lα = C_Lα,W + C_Lα,H (1 − dε/dα)(S_H/S) η_H F",
             ("CLa_W", "CLa_H", "deps_dalpha", "S_H", "S", "htail.dynamic_pressure_ratio", "F"),
             f.total_lift_slope, _seed("60") + " denominator", commands=(NP,)),
    Equation("x_Nfree", "62", "x̂_N'", "stick-free neutral point, without N_p", D,
             "x̂_N' = x̂_cg − C'_Mα/C'_Lα", ("aircraft.cg", "CM_alpha_free", "CL_alpha_free"),
             f.neutral_point, _seed("60") + " and (62)", commands=(NP,)),
    Equation("x_Nfree_approx", "64", "x̂_N',approx", "stick-free neutral point, approximate form",
             D, "x̂_N' ≈ x̂_ac,WB + η_H V̄_H (C_Lα,H/C_Lα,W)(1 − dε/dα) F",
             ("xac_WB", "htail.dynamic_pressure_ratio", "V_H", "CLa_H", "CLa_W", "deps_dalpha",
              "F"), f.neutral_point_approx, _seed("63") + " and (64)", commands=(NP,)),
    Equation("x_Nfree_error", "A11", "Δx̂_N',approx", "approximate minus exact stick-free "
             "neutral point (fraction of MAC)", D, "x̂_N',approx − x̂_N'",
             ("x_Nfree_approx", "x_Nfree"), None, "seed text after (64): about 2% of the MAC",
             commands=(NP,)),
    Equation("dx_N_Np", "65", "Δx̂_N|Np", "neutral-point shift due to the propellers' normal "
             "force (seed form, C_Lα,W)", D, "Δx̂_N|Np = −(dC_M,Np/dα_B)/C_Lα,W",
             ("dCM_Np", "CLa_W"), f.normal_force_np_shift, _seed("65"), commands=(NP,)),
    Equation("x_N_Np", "A12", "x̂_N,Np", "stick-fixed neutral point with N_p (exact)", D,
             "x̂_N,Np = x̂_cg − (C_Mα + dC_M,Np/dα_B)/C_Lα",
             ("aircraft.cg", "CM_alpha", "dCM_Np", "CL_alpha"), f.neutral_point,
             "seed eq. (55) with the N_p slope of (34) added to C_Mα (question 4)",
             commands=(NP,)),
    Equation("x_Nfree_Np", "A13", "x̂_N',Np", "stick-free neutral point with N_p (exact)", D,
             "x̂_N',Np = x̂_cg − (C'_Mα + dC_M,Np/dα_B)/C'_Lα",
             ("aircraft.cg", "CM_alpha_free", "dCM_Np", "CL_alpha_free"), f.neutral_point,
             "seed eq. (60) with the N_p slope of (34) added to C'_Mα (question 4)",
             commands=(NP,)),
    Equation("dx_N_Np_exact", "A31", "Δx̂_N|Np,exact", "neutral-point shift due to N_p with "
             "the complete aircraft's C_Lα", D, "Δx̂_N|Np,exact = x̂_N,Np − x̂_N",
             ("x_N_Np", "x_N"), None, "exact variant of seed eq. (65) (docs/theory.md §2)",
             commands=(NP,)),
    Equation("SM_no_Np", "A32", "SM_0", "static margin, stick fixed, without N_p", D,
             "SM_0 = x̂_N − x̂_cg", ("x_N", "aircraft.cg"), None,
             "definition, with the neutral point of seed eq. (57)", commands=(NP,)),
    Equation("SM_free_no_Np", "A33", "SM'_0", "static margin, stick free, without N_p", D,
             "SM'_0 = x̂_N' − x̂_cg", ("x_Nfree", "aircraft.cg"), None,
             "definition, with the neutral point of seed eq. (62)", commands=(NP,)),
    Equation("SM", "A14", "SM", "static margin, stick fixed, with N_p", D, "SM = x̂_N,Np − x̂_cg",
             ("x_N_Np", "aircraft.cg"), None,
             "definition (Etkin & Reid, sec. 2.3); positive is stable", commands=(NP,)),
    Equation("SM_free", "A15", "SM'", "static margin, stick free, with N_p", D,
             "SM' = x̂_N',Np − x̂_cg", ("x_Nfree_Np", "aircraft.cg"), None,
             "definition (Etkin & Reid, sec. 2.6); positive is stable", commands=(NP,)),
    Equation("cg_travel", "A16", "ΔX_cg", "aft cg travel before the stick-fixed margin "
             "vanishes", u.LENGTH, "ΔX_cg = SM c̄", ("SM", "cbar"), None, "from A14",
             commands=(NP,)),
    Equation("cg_travel_free", "A17", "ΔX'_cg", "aft cg travel before the stick-free margin "
             "vanishes", u.LENGTH, "ΔX'_cg = SM' c̄", ("SM_free", "cbar"), None, "from A15",
             commands=(NP,)),
    # engine out ----------------------------------------------------------------------------------
    Equation("rho_star", "A1", "ρ", "air density", u.DENSITY,
             "ρ = ρ0 (1 − L h/T0)^(g0/(R L) − 1)  (ISA troposphere), or the file's density",
             ("conditions.altitude", "conditions.density"), f.isa_density,
             "ICAO Standard Atmosphere (Doc 7488)", commands=(OEI,)),
    Equation("V_star", "A3", "V∗", "engine-out flight speed", u.SPEED, "V∗ (given, in m/s)",
             ("engine_out.speed",), None, "question 5: V∗ = 190 km/h", commands=(OEI,)),
    Equation("q_star", "67", "q∗", "dynamic pressure, engine out", u.PRESSURE, "q∗ = ρ V∗²/2",
             ("rho_star", "V_star"), f.dynamic_pressure, _seed("67"), commands=(OEI,)),
    Equation("CL_star", "69", "C_L∗", "lift coefficient, engine out (wing alone)", D,
             "C_L∗ = W/(q∗ S)", ("W", "q_star", "S"), f.lift_coefficient, _seed("69"),
             commands=(OEI,)),
    Equation("CD_star", "70", "C_D∗", "drag coefficient, engine out", D,
             "C_D∗ = C_D0 + C_L∗²/(π AR_W e_tot)",
             ("aircraft.cd0", "CL_star", "AR", "aircraft.oswald"), f.drag_coefficient,
             _seed("68") + " and (70)", commands=(OEI,)),
    Equation("T_star", "71", "T∗", "thrust required, engine out (all live engines)", u.FORCE,
             "T∗ = D∗ = C_D∗ q∗ S", ("CD_star", "q_star", "S"), f.drag,
             _seed("66") + " and (71)", commands=(OEI,)),
    Equation("T_live", "A18", "T_e", "thrust of each live engine", u.FORCE, "T_e = T∗/(n − 1)",
             ("T_star", "propulsion.engines"), None, "symmetric pairs, one outboard engine dead; "
             "T_e = T∗ for a twin", commands=(OEI,)),
    Equation("P_star", "72", "Π_a,∗", "shaft power of each live engine", u.POWER,
             "Π_a,∗ = T_e V∗/η_p,∗", ("T_live", "V_star", "engine_out.propulsive_efficiency"),
             f.power_required, _seed("72"), commands=(OEI,)),
    Equation("N_mot", "73", "N_mot", "yawing moment of the asymmetric thrust", u.MOMENT,
             "N_mot = −T_e Y_T (left engine dead; +T_e Y_T right engine dead)",
             ("T_live", "propulsion.thrust_y"), f.engine_yaw_moment, _seed("73"),
             commands=(OEI,)),
    Equation("CN_T", "74", "C_N,T", "yawing-moment coefficient of the thrust", D,
             "C_N,T = N_mot/(q∗ S b)", ("N_mot", "q_star", "S", "wing.span"), f.yaw_coefficient,
             _seed("74"), commands=(OEI,)),
    Equation("V_V", "78", "V̄_V", "vertical-tail volume ratio", D, "V̄_V = (S_V/S)(l_V/b)",
             ("vtail.area", "S", "vtail.arm", "wing.span"), f.fin_volume, _seed("78"),
             commands=(OEI,)),
    Equation("CN_dr", "79", "C_Nδr", "rudder control power (yaw)", SLOPE,
             "C_Nδr = −C_Lα,V η_V V̄_V τ_r",
             ("vtail.lift_slope", "vtail.dynamic_pressure_ratio", "V_V", "vtail.rudder_tau"),
             f.cn_delta_r, _seed("77") + " and (79)", overridable=True, commands=(OEI,)),
    Equation("CN_beta", "A19", "C_Nβ", "directional stability (fuselage and fin)", SLOPE,
             "C_Nβ = C_Nβ,f + C_Lα,V η_V V̄_V (1 − dσ/dβ)",
             ("fuselage.cn_beta", "vtail.lift_slope", "vtail.dynamic_pressure_ratio", "V_V",
              "vtail.sidewash_gradient"), f.cn_beta,
             "Nelson, Flight Stability and Automatic Control, 2nd ed., sec. 2.6",
             overridable=True, commands=(OEI,)),
    Equation("delta_r", "80", "δr", "rudder deflection (aileron yaw neglected)", ANG,
             "δr = −(C_N,T + C_Nβ β)/C_Nδr", ("CN_T", "CN_beta", "engine_out.sideslip", "CN_dr"),
             f.rudder_for_yaw, _seed("76") + " and (80)", commands=(OEI,)),
    Equation("E_chord", "83", "E", "slope of the chord law c(y) = E y + F", D,
             "E = −2 c_r (1 − λ)/b", ("wing.root_chord", "wing.taper_ratio", "wing.span"),
             f.chord_law, _seed("83"), commands=(OEI,)),
    Equation("F_chord", "83", "F", "root value of the chord law c(y) = E y + F", u.LENGTH,
             "F = c_r", ("wing.root_chord",), f.chord_law, _seed("83"), commands=(OEI,)),
    Equation("aileron_integral", "A20", "∫c y dy", "chord moment over the aileron span",
             u.VOLUME, "∫ (E y + F) y dy over η_inner·b/2 … η_outer·b/2",
             ("E_chord", "F_chord", "wing.aileron.eta_inner", "wing.aileron.eta_outer"),
             f.chord_moment_integral, "seed eq. (82), the integral in closed form",
             commands=(OEI,)),
    Equation("Cl_da", "84", "C_lδa", "aileron control power (roll)", SLOPE,
             "C_lδa = −k_a (2/(S b)) C_Lα,W τ_a ∫ c(y) y dy",
             ("wing.aileron.empirical_factor", "S", "wing.span", "CLa_W", "wing.aileron.tau",
              "aileron_integral"), f.cl_delta_a, _seed("82") + " and (84)", overridable=True,
             commands=(OEI,)),
    Equation("Cl_dr", "85", "C_lδr", "rudder rolling-moment derivative", SLOPE,
             "C_lδr = C_Lα,V η_V τ_r (S_V/S)(h_V/b)",
             ("vtail.lift_slope", "vtail.dynamic_pressure_ratio", "vtail.rudder_tau",
              "vtail.area", "S", "vtail.height", "wing.span"), f.cl_delta_r, _seed("85"),
             overridable=True, commands=(OEI,)),
    Equation("sweep_c4", "A21", "Λ_c/4", "quarter-chord sweep", ANG,
             "tan Λ_c/4 = tan Λ_le − (1 − λ)/(AR_W (1 + λ))",
             ("wing.leading_edge_sweep", "AR", "wing.taper_ratio"), f.sweep_at,
             "straight-tapered planform geometry (Raymer, Aircraft Design, ch. 7)",
             commands=(OEI,)),
    Equation("Cl_beta_dihedral", "A22", "C_lβ,Γ", "dihedral effect of the wing dihedral", SLOPE,
             "C_lβ,Γ = −(C_Lα,W Γ/6)(1 + 2λ)/(1 + λ)",
             ("CLa_W", "wing.dihedral", "wing.taper_ratio"), f.cl_beta_dihedral,
             "strip theory over the linear chord law (83); −C_Lα Γ/4 for a rectangular wing "
             "(Phillips, Mechanics of Flight, sec. 5.7)", commands=(OEI,)),
    Equation("Cl_beta_sweep", "A23", "C_lβ,Λ", "dihedral effect of the wing sweep", SLOPE,
             "C_lβ,Λ = −C_L∗ tan Λ_c/4 (1 + 2λ)/(3 (1 + λ))",
             ("CL_star", "sweep_c4", "wing.taper_ratio"), f.cl_beta_sweep,
             "strip theory, normal dynamic pressure ∝ cos²(Λ ∓ β) over the chord law (83)",
             commands=(OEI,)),
    Equation("Cl_beta_fin", "A24", "C_lβ,V", "dihedral effect of the fin", SLOPE,
             "C_lβ,V = −C_Lα,V η_V (1 − dσ/dβ)(S_V/S)(h_V/b)",
             ("vtail.lift_slope", "vtail.dynamic_pressure_ratio", "vtail.sidewash_gradient",
              "vtail.area", "S", "vtail.height", "wing.span"), f.cl_beta_fin,
             "the fin force of seed eq. (85) driven by β (Nelson, 2nd ed., sec. 5.2)",
             commands=(OEI,)),
    Equation("Cl_beta", "A25", "C_lβ", "dihedral effect of the aircraft", SLOPE,
             "C_lβ = C_lβ,Γ + C_lβ,Λ + C_lβ,V", ("Cl_beta_dihedral", "Cl_beta_sweep",
                                                 "Cl_beta_fin"), None, "sum of A22–A24",
             overridable=True, commands=(OEI,)),
    Equation("delta_a", "86", "δa", "aileron deflection", ANG,
             "δa = −(C_lβ β + C_lδr δr)/C_lδa",
             ("Cl_beta", "engine_out.sideslip", "Cl_dr", "delta_r", "Cl_da"), f.aileron_for_roll,
             _seed("81") + " and (86) (with the β term kept)", commands=(OEI,)),
    Equation("delta_r_coupled", "A26", "δr,coupled", "rudder deflection, roll and yaw solved "
             "together", ANG, "[C_lδa C_lδr; C_Nδa C_Nδr][δa; δr] = [−C_lβ β; −C_N,T − C_Nβ β]",
             ("Cl_da", "Cl_dr", "wing.aileron.yaw_derivative", "CN_dr", "Cl_beta", "CN_T",
              "CN_beta", "engine_out.sideslip"), f.solve_2x2, "seed eq. (75a)–(75b) solved "
             "simultaneously (Cramer's rule)", commands=(OEI,)),
    Equation("delta_a_coupled", "A27", "δa,coupled", "aileron deflection, roll and yaw solved "
             "together", ANG, "[C_lδa C_lδr; C_Nδa C_Nδr][δa; δr] = [−C_lβ β; −C_N,T − C_Nβ β]",
             ("Cl_da", "Cl_dr", "wing.aileron.yaw_derivative", "CN_dr", "Cl_beta", "CN_T",
              "CN_beta", "engine_out.sideslip"), f.solve_2x2, "seed eq. (75a)–(75b) solved "
             "simultaneously (Cramer's rule)", commands=(OEI,)),
    Equation("CY_dr", "A28", "C_Yδr", "side force per rudder deflection", SLOPE,
             "C_Yδr = C_Lα,V η_V τ_r S_V/S",
             ("vtail.lift_slope", "vtail.dynamic_pressure_ratio", "vtail.rudder_tau",
              "vtail.area", "S"), f.cy_delta_r, "fin model of seed eq. (77)/(85)",
             overridable=True, commands=(OEI,)),
    Equation("CY_beta", "A29", "C_Yβ", "side-force slope with sideslip (fin)", SLOPE,
             "C_Yβ = −C_Lα,V η_V (1 − dσ/dβ) S_V/S",
             ("vtail.lift_slope", "vtail.dynamic_pressure_ratio", "vtail.sidewash_gradient",
              "vtail.area", "S"), f.cy_beta_fin, "fin model; give it in [overrides] to add the "
             "fuselage", overridable=True, commands=(OEI,)),
    Equation("phi", "A30", "φ", "bank angle that cancels the side force (beyond the seed)", ANG,
             "sin φ = −(C_Yβ β + C_Yδr δr)/C_L∗",
             ("CY_beta", "engine_out.sideslip", "CY_dr", "delta_r", "CL_star"),
             f.bank_for_side_force, "Etkin & Reid, Dynamics of Flight, sec. 6.11",
             commands=(OEI,)),
]

REGISTRY: dict[str, Equation] = {}
for _eq in _E:
    if _eq.key in REGISTRY:
        raise RuntimeError(f"duplicate registry key {_eq.key}")
    REGISTRY[_eq.key] = _eq

OVERRIDABLE: dict[str, Equation] = {k: e for k, e in REGISTRY.items() if e.overridable}


def by_label(label: str) -> list[Equation]:
    """All entries with this label (a label may name two quantities, e.g. (16): S_H and AR_H)."""
    return [e for e in REGISTRY.values() if e.label.lower() == label.lower()]


def lookup(term: str) -> list[Equation]:
    """Entries whose label, key or symbol is ``term`` (case-insensitive for labels and keys)."""
    t = term.strip().strip("()")
    found = by_label(t)
    if not found:
        found = [e for e in REGISTRY.values()
                 if e.key.lower() == t.lower() or _plain(e.symbol) == _plain(t)]
    # the density and speed appear under two keys (cruise and engine out): show one each
    seen, out = set(), []
    for e in found:
        if (e.label, e.symbol) not in seen:
            seen.add((e.label, e.symbol))
            out.append(e)
    return out


def _plain(s: str) -> str:
    return (s.replace("̂", "").replace("̄", "").replace(",", "").replace("_", "")
            .replace(" ", "").lower())
