"""The frozen SI model of an aircraft, and the schema of the aircraft file in one place.

Each dataclass below is one table of the TOML file; each field carries, in its metadata, the
dimension, the seed's symbol, the valid range and the documentation. The loader validates
against these fields and ``docs/aircraft-format.md`` is generated from them, so the file format,
its validation and its documentation cannot drift apart.

All values are SI with angles in radians. Positions along the mean aerodynamic chord are
fractions of the MAC measured aft from its leading edge (``x̂ = X / c̄``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from . import units as u


def spec(
    dim: u.Dim,
    symbol: str,
    doc: str,
    *,
    required: bool = True,
    default: Any = None,
    gt: float | None = None,
    ge: float | None = None,
    lt: float | None = None,
    le: float | None = None,
    choices: tuple[str, ...] | None = None,
    integer: bool = False,
    seed: str = "",
    example: Any = None,
    text: bool = False,
):
    """A field of the aircraft file: dimension, seed symbol, documentation and valid range."""
    meta = dict(
        dim=dim, symbol=symbol, doc=doc, required=required, default=default,
        gt=gt, ge=ge, lt=lt, le=le, choices=choices, integer=integer, seed=seed,
        example=example, text=text or choices is not None,
    )
    return field(default=default, metadata=meta)


def section(cls, doc: str, *, required: bool = True):
    """A sub-table of the aircraft file."""
    return field(default=None, metadata=dict(section=cls, doc=doc, required=required))


D = u.DIMENSIONLESS


@dataclass(frozen=True, eq=False)
class Aileron:
    eta_inner: float = spec(D, "η_inner", "Inner end of the aileron, fraction of the semispan",
                            ge=0.0, lt=1.0, seed="Table 3")
    eta_outer: float = spec(D, "η_outer", "Outer end of the aileron, fraction of the semispan",
                            gt=0.0, le=1.0, seed="Table 3")
    tau: float = spec(D, "τ_a", "Aileron effectiveness factor dα/dδa", gt=0.0, le=1.0,
                      seed="Table 3")
    empirical_factor: float = spec(
        D, "k_a", "Empirical reduction factor of the strip-theory roll power (82)",
        required=False, default=0.9, gt=0.0, le=1.0, seed="eq. (82)")
    yaw_derivative: float | None = spec(
        u.PER_ANGLE, "C_Nδa", "Adverse-yaw derivative of the ailerons; when given, roll and "
        "yaw are solved together (otherwise the seed's sequential solution)", required=False)
    max_deflection: float | None = spec(
        u.ANGLE, "δa,max", "Aileron stop (magnitude); a trim beyond it is a warning",
        required=False, gt=0.0, le=1.5708)


@dataclass(frozen=True, eq=False)
class Flap:
    eta_inner: float = spec(D, "η_flap,inner", "Inner end of the flaps, fraction of the semispan",
                            ge=0.0, lt=1.0, seed="Q3")
    eta_outer: float = spec(D, "η_flap,outer", "Outer end of the flaps, fraction of the semispan",
                            gt=0.0, le=1.0, seed="Q3")
    area: float | None = spec(
        u.AREA, "S_flap", "Wing area spanned by the pair of flaps; computed from the planform "
        "and the spanwise extent when absent (and checked against it when given)",
        required=False, gt=0.0, seed="Q3")
    delta_zero_lift_angle: float = spec(
        u.ANGLE, "Δα0L", "Mean change of the zero-lift angle of the flapped sections "
        "(negative for a flap down); `aerotrim flaps --delta-alpha0` overrides it",
        lt=0.7, gt=-0.7, seed="Q3")
    cm_alpha_fuselage: float | None = spec(
        u.PER_ANGLE, "C_Mα,f,flap", "Fuselage pitching-moment slope with flaps down; the seed "
        "assumes it equal to the flaps-up slope when absent", required=False, seed="eq. (54)")


@dataclass(frozen=True, eq=False)
class Wing:
    span: float = spec(u.LENGTH, "b", "Wing span", gt=0.0, seed="Table 3")
    root_chord: float = spec(u.LENGTH, "c_r", "Root chord (trapezoidal planform)", gt=0.0,
                             seed="Table 3")
    taper_ratio: float = spec(D, "λ", "Taper ratio c_t/c_r", gt=0.0, le=1.0, seed="Table 3")
    airfoil_lift_slope: float = spec(u.PER_ANGLE, "C_lα,W", "2D lift-curve slope of the airfoil",
                                     gt=0.0, seed="Table 3")
    tip_twist: float = spec(u.ANGLE, "ε_t", "Geometric tip twist (negative is washout)",
                            required=False, default=0.0, gt=-0.35, lt=0.35, seed="Table 3")
    zero_lift_angle: float = spec(u.ANGLE, "α0L,W", "Zero-lift angle of the wing (3D), "
                                  "relative to the root chord", gt=-0.35, lt=0.35, seed="Table 3")
    incidence: float = spec(u.ANGLE, "i_W", "Incidence of the root chord on the fuselage "
                            "reference line", gt=-0.35, lt=0.35, seed="Table 3")
    ac: float = spec(D, "x̂_ac,W", "Wing aerodynamic centre, fraction of the MAC aft of its "
                     "leading edge (3D)", ge=-1.0, le=2.0, seed="Table 3")
    cm_ac: float = spec(D, "C_Mac,W", "Wing pitching moment about its aerodynamic centre (3D)",
                        ge=-1.0, le=1.0, seed="Table 3")
    oswald: float = spec(D, "e_W", "Oswald factor of the wing (induced drag, downwash)",
                         gt=0.0, le=1.0, seed="Table 3")
    leading_edge_sweep: float = spec(u.ANGLE, "Λ_le", "Leading-edge sweep", required=False,
                                     default=0.0, gt=-1.2, lt=1.2, seed="Table 3")
    dihedral: float = spec(u.ANGLE, "Γ", "Dihedral angle", required=False, default=0.0,
                           gt=-0.6, lt=0.6, seed="Table 3")
    aileron: Aileron | None = section(Aileron, "Ailerons (Table 3); needed by `oei`",
                                      required=False)
    flap: Flap | None = section(Flap, "Flaps (question 3); needed by `flaps`", required=False)


@dataclass(frozen=True, eq=False)
class Fuselage:
    cm0: float = spec(D, "C_M0,f", "Zero-lift pitching moment of the fuselage in the presence "
                      "of the wing", ge=-1.0, le=1.0, seed="Table 2")
    cm_alpha: float = spec(u.PER_ANGLE, "C_Mα,f", "Pitching-moment slope of the fuselage "
                           "(positive: destabilising)", seed="Table 2")
    cn_beta: float | None = spec(u.PER_ANGLE, "C_Nβ,f", "Yawing-moment slope of the fuselage "
                                 "(negative: destabilising); needed for β ≠ 0",
                                 required=False, seed="Table 2")


@dataclass(frozen=True, eq=False)
class HorizontalTail:
    area: float | None = spec(u.AREA, "S_H", "Reference area; computed from span, root chord "
                              "and taper (16) when absent, checked against them when given",
                              required=False, gt=0.0, seed="Table 4")
    span: float = spec(u.LENGTH, "b_H", "Span", gt=0.0, seed="Table 4")
    root_chord: float = spec(u.LENGTH, "c_r,H", "Root chord", gt=0.0, seed="Table 4")
    taper_ratio: float = spec(D, "λ_H", "Taper ratio (1 for the seed's rectangular tail)",
                              required=False, default=1.0, gt=0.0, le=1.0)
    distance_from_wing_ac: float = spec(
        u.LENGTH, "X_ac,H − X_ac,W", "Distance of the tail aerodynamic centre aft of the wing "
        "aerodynamic centre", gt=0.0, seed="Table 4")
    airfoil_lift_slope: float = spec(u.PER_ANGLE, "C_lα,H", "2D lift-curve slope of the tail "
                                     "airfoil", gt=0.0, seed="Table 4")
    oswald: float = spec(D, "e_H", "Oswald factor of the tail", gt=0.0, le=1.0, seed="Table 4")
    dynamic_pressure_ratio: float = spec(D, "η_H", "Dynamic-pressure ratio q̄_H/q̄∞",
                                         gt=0.0, le=1.5, seed="Table 4")
    incidence: float = spec(u.ANGLE, "i_H", "Tail incidence on the fuselage reference line "
                            "(positive leading edge up)", gt=-0.35, lt=0.35, seed="Table 4")
    elevator_tau: float = spec(D, "τ_e", "Elevator effectiveness factor dα_H/dδe",
                               gt=0.0, le=1.0, seed="Table 4")
    hinge_alpha: float | None = spec(u.PER_ANGLE, "C_Hα,e", "Elevator hinge-moment slope with "
                                     "the tail angle of attack", required=False, seed="Table 4")
    hinge_delta: float | None = spec(u.PER_ANGLE, "C_Hδe,e", "Elevator hinge-moment slope with "
                                     "the elevator deflection", required=False, seed="Table 4")
    elevator_chord: float | None = spec(u.LENGTH, "c̄_e", "Reference chord of the elevator "
                                        "(hinge-moment coefficient)", required=False, gt=0.0,
                                        seed="Table 4")
    elevator_area: float | None = spec(u.AREA, "S_e", "Reference area of the elevator; "
                                       "S_H·c̄_e/c̄_H (50) when absent", required=False,
                                       gt=0.0, seed="eq. (50)")
    elevator_max_deflection: float | None = spec(
        u.ANGLE, "δe,max", "Elevator stop (magnitude); a trim beyond it is a warning",
        required=False, gt=0.0, le=1.5708)


@dataclass(frozen=True, eq=False)
class VerticalTail:
    area: float = spec(u.AREA, "S_V", "Reference area", gt=0.0, seed="Table 5")
    arm: float = spec(u.LENGTH, "l_V", "Distance of the fin aerodynamic centre aft of the cg",
                      gt=0.0, seed="Table 5")
    height: float = spec(u.LENGTH, "h_V", "Mean height of the fin aerodynamic centre above the "
                         "velocity direction", ge=0.0, seed="Table 5")
    lift_slope: float = spec(u.PER_ANGLE, "C_Lα,V", "Lift-curve slope of the fin (3D)", gt=0.0,
                             seed="Table 5")
    dynamic_pressure_ratio: float = spec(D, "η_V", "Dynamic-pressure ratio q̄_V/q̄∞", gt=0.0,
                                         le=1.5, seed="Table 5")
    rudder_tau: float = spec(D, "τ_r", "Rudder effectiveness factor", gt=0.0, le=1.0,
                             seed="Table 5")
    sidewash_gradient: float = spec(D, "dσ/dβ", "Sidewash gradient at the fin", required=False,
                                    default=0.0, gt=-1.0, lt=1.0, seed="Table 5")
    rudder_max_deflection: float | None = spec(
        u.ANGLE, "δr,max", "Rudder stop (magnitude); a trim beyond it is a warning",
        required=False, gt=0.0, le=1.5708)


@dataclass(frozen=True, eq=False)
class Propulsion:
    type: str = spec(D, "", "Kind of propulsor: `propeller` (thrust and normal force N_p), "
                     "`jet` (thrust only) or `none` (a glider: no propulsive terms)",
                     choices=("propeller", "jet", "none"), example="propeller")
    engines: int = spec(D, "n", "Number of engines, in symmetric pairs (2, 4, …)",
                        required=False, default=2, integer=True, ge=0, le=16)
    propeller_diameter: float | None = spec(u.LENGTH, "D_p", "Propeller diameter (propeller)",
                                            required=False, gt=0.0, seed="Table 6")
    upwash_gradient: float | None = spec(D, "dε_u/dα_B", "Upwash gradient at the propeller "
                                         "disc", required=False, default=0.0, gt=-1.0, lt=5.0,
                                         seed="Table 6")
    normal_force_slope: float | None = spec(u.PER_ANGLE, "dC_Np/dα_p", "Slope of the propeller "
                                            "normal-force coefficient N_p/(q∞ S_p)",
                                            required=False, ge=0.0, seed="Table 6")
    thrust_x: float | None = spec(u.LENGTH, "X_T", "Distance of the thrust point (propeller "
                                  "disc) ahead of the cg (negative: behind, a pusher)",
                                  required=False, default=0.0, seed="Table 6")
    thrust_y: float | None = spec(u.LENGTH, "Y_T", "Lateral distance of the outboard engine "
                                  "from the plane of symmetry", required=False, ge=0.0,
                                  seed="Table 6")
    thrust_z: float | None = spec(u.LENGTH, "Z_T", "Distance of the thrust line below the cg "
                                  "(negative: above)", required=False, default=0.0,
                                  seed="Table 6")
    max_power: float | None = spec(u.POWER, "Π_max", "Maximum shaft power of one engine "
                                   "(propeller); a requirement beyond it is a warning",
                                   required=False, gt=0.0)
    max_thrust: float | None = spec(u.FORCE, "T_max", "Maximum thrust of one engine; a "
                                    "requirement beyond it is a warning", required=False, gt=0.0)


@dataclass(frozen=True, eq=False)
class Cruise:
    speed: float = spec(u.SPEED, "V", "Cruise speed (question 2); `--speed` overrides",
                        gt=0.0, seed="Q2")
    shaft_power: float | None = spec(u.POWER, "Π_a", "Shaft power of each engine; `--power` "
                                     "overrides", required=False, gt=0.0, seed="Q2")
    rpm: float | None = spec(u.ANGULAR_SPEED, "Ω_p", "Propeller rotational speed; `--rpm` "
                             "overrides", required=False, gt=0.0, seed="Q2")


@dataclass(frozen=True, eq=False)
class EngineOut:
    speed: float = spec(u.SPEED, "V∗", "Speed with one engine inoperative (question 5); "
                        "`--speed` overrides", gt=0.0, seed="Q5")
    propulsive_efficiency: float | None = spec(D, "η_p,∗", "Propulsive efficiency of the live "
                                               "engine; `--eta-p` overrides", required=False,
                                               gt=0.0, le=1.0, seed="Q5")
    sideslip: float = spec(u.ANGLE, "β", "Sideslip angle; `--beta` overrides", required=False,
                           default=0.0, gt=-0.5, lt=0.5, seed="Q5")
    dead_engine: str = spec(D, "", "Which outboard engine is inoperative; `--dead` overrides",
                            required=False, default="left", choices=("left", "right"),
                            seed="Q5", example="left")


@dataclass(frozen=True, eq=False)
class Conditions:
    altitude: float = spec(u.LENGTH, "h", "Pressure altitude (ISA); `--altitude` overrides",
                           required=False, default=0.0, ge=-500.0, le=20000.0)
    density: float | None = spec(u.DENSITY, "ρ", "Air density; overrides the ISA density of "
                                 "the altitude", required=False, gt=0.0, le=2.0)
    gravity: float = spec(u.ACCELERATION, "g", "Acceleration of gravity (the seed uses 9.81)",
                          required=False, default=u.G0, gt=0.0)


@dataclass(frozen=True, eq=False)
class GlobalData:
    mass: float = spec(u.MASS, "m", "Total mass", gt=0.0, seed="Table 1")
    cd0: float = spec(D, "C_D0", "Zero-lift drag coefficient", ge=0.0, lt=1.0, seed="Table 1")
    oswald: float = spec(D, "e_tot", "Oswald factor of the aircraft polar", gt=0.0, le=1.0,
                         seed="Table 1")
    cg: float = spec(D, "x̂_cg", "Centre of gravity, fraction of the MAC aft of its leading "
                     "edge; `--cg` overrides", ge=-1.0, le=2.0, seed="Table 1")
    cl_max: float | None = spec(D, "C_Lmax", "Maximum lift coefficient; a trim beyond it is a "
                                "warning", required=False, gt=0.0, le=5.0)


@dataclass(frozen=True, eq=False)
class Aircraft:
    name: str = spec(D, "", "Name shown in reports", example="Light twin", text=True)
    description: str | None = spec(D, "", "Free text", required=False, example="…", text=True)
    aircraft: GlobalData | None = section(GlobalData, "Global data (Table 1)")
    wing: Wing | None = section(Wing, "Wing (Table 3)")
    fuselage: Fuselage | None = section(Fuselage, "Fuselage (Table 2)")
    htail: HorizontalTail | None = section(HorizontalTail, "Horizontal tail and elevator "
                                           "(Table 4)")
    vtail: VerticalTail | None = section(VerticalTail, "Vertical tail and rudder (Table 5); "
                                         "needed by `oei`", required=False)
    propulsion: Propulsion | None = section(Propulsion, "Propulsion (Table 6)")
    cruise: Cruise | None = section(Cruise, "Cruise condition of question 2", required=False)
    engine_out: EngineOut | None = section(EngineOut, "Engine-out condition of question 5",
                                           required=False)
    conditions: Conditions | None = section(Conditions, "Atmosphere", required=False)
    #: estimated quantities replaced by given values, by registry key (SI)
    overrides: dict[str, float] = field(default_factory=dict)
    #: where the file came from (not a TOML key)
    source: str = field(default="")


TOP_LEVEL_NON_SPEC = ("overrides", "source")
