"""The command line: thin commands that load, run an analysis and render.

Each command resolves the file, loads it, runs the analysis, renders the report (or the JSON,
or a plot) and exits. Errors of the user's input exit with code 2 and a message on stderr; an
internal error exits with 1 and, with ``--debug`` or ``AEROTRIM_DEBUG=1``, its traceback.
"""

from __future__ import annotations

import functools
import math
import os
import sys
from enum import Enum
from pathlib import Path
from typing import Annotated, Optional

import numpy as np
import typer

from . import __version__
from . import units as u
from .errors import AerotrimError, InputError, Problem

app = typer.Typer(
    name="aerotrim",
    help="Static stability and trim of conventional aircraft, from TOML aircraft files.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,
)

_state = {"debug": bool(os.environ.get("AEROTRIM_DEBUG"))}


def _stdout():
    from rich.console import Console  # only for a terminal: not on the piped or --json path

    return Console(highlight=False)


def _error(text: str) -> None:
    print(text, file=sys.stderr)


def handled(fn):
    """Map the project's errors to exit code 2 and a message; others to exit code 1."""

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        try:
            return fn(*args, **kwargs)
        except typer.Exit:
            raise
        except AerotrimError as exc:
            _error(f"error: {exc}")
            raise typer.Exit(exc.exit_code) from None
        except Exception as exc:  # an internal error: say so, hide the traceback by default
            if _state["debug"]:
                raise
            _error(f"internal error: {type(exc).__name__}: {exc}\n"
                   "This is a bug in aerotrim; run again with --debug (or AEROTRIM_DEBUG=1) "
                   "for the traceback.")
            raise typer.Exit(1) from None

    return wrapper


# ---------------------------------------------------------------------------------------------
# Options with units


def quantity_option(text: Optional[str], option: str, dim: u.Dim, default_unit: str,
                    positive: bool = False):
    """Parse an option value; a bare number takes ``default_unit``. ``None`` passes through."""
    if text is None:
        return None
    s = text.strip()
    try:
        number, unit = u.parse_quantity(s)
        if unit.dim == u.DIMENSIONLESS and not s.rstrip().endswith("%"):
            unit = u.parse_unit(default_unit)
        if unit.dim != dim:
            raise u.UnitError(f"the unit has the dimension of {u.dim_name(unit.dim)}, not "
                              f"{u.dim_name(dim)}")
        value = number * unit.factor
    except u.UnitError as exc:
        example = u.DIM_EXAMPLES.get(dim, "").split(" (")[0].strip('"')
        raise InputError([Problem(option, f"{text!r} ({exc})",
                                  f"a {u.dim_name(dim)}: a number in {default_unit}, or a "
                                  f"number with its unit",
                                  f"e.g. {option} '{example}'")]) from None
    if not math.isfinite(value):
        raise InputError([Problem(option, repr(text), "a finite number", "give a real value")])
    if positive and value <= 0:
        raise InputError([Problem(option, repr(text), f"a positive {u.dim_name(dim)}",
                                  f"give a value greater than zero for {option}")])
    return value


def number_option(text: Optional[str], option: str, lo: float, hi: float):
    if text is None:
        return None
    try:
        value = float(text)
    except ValueError:
        raise InputError([Problem(option, repr(text), "a number", f"e.g. {option} 0.28")]) from None
    if not math.isfinite(value) or not lo <= value <= hi:
        raise InputError([Problem(option, repr(text), f"a number from {lo:g} to {hi:g}",
                                  "give a value in that range")])
    return value


AircraftArg = Annotated[str, typer.Argument(metavar="AIRCRAFT",
    help="Aircraft TOML file, or the name of a bundled aircraft (see `aerotrim aircraft`).",
    show_default=False)]
JsonOpt = Annotated[bool, typer.Option("--json", help="Print one JSON object instead of the "
                                       "report.")]
PlotOpt = Annotated[Optional[Path], typer.Option(
    "--plot", metavar="FILE",
    help="Write the figures to FILE (.png, .svg or .pdf); see docs/plots.md.",
    show_default=False)]
CgOpt = Annotated[Optional[str], typer.Option(
    "--cg", metavar="X", help="Centre of gravity, fraction of the "
                                              "MAC (overrides aircraft.cg).", show_default=False)]
SpeedOpt = Annotated[Optional[str], typer.Option(
    "--speed", metavar="SPEED",
    help="Flight speed, km/h unless a unit is given ('108 kt', '55 m/s'); the file's "
    "speed when absent.", show_default=False)]
AltOpt = Annotated[Optional[str], typer.Option(
    "--altitude", metavar="ALTITUDE", help="ISA pressure altitude, m "
                                               "unless a unit is given ('5000 ft').",
                                               show_default=False)]


class HingeForm(str, Enum):
    seed = "seed"
    textbook = "textbook"


class SweepCommand(str, Enum):
    trim = "trim"
    oei = "oei"
    neutral_point = "neutral-point"


class Dead(str, Enum):
    left = "left"
    right = "right"


def _load(path: str):
    from .loader import load_aircraft

    return load_aircraft(path)


def _styled() -> bool:
    """Styles only on a terminal, and never with NO_COLOR set."""
    return sys.stdout.isatty() and not os.environ.get("NO_COLOR")


def _report(res) -> None:
    if _styled():
        from .report import render

        render(res, _stdout())
    else:
        import shutil

        from .report import render_plain

        render_plain(res, sys.stdout, shutil.get_terminal_size((80, 24)).columns)


def _emit(res, as_json: bool, plot: Optional[Path], aircraft=None) -> None:
    if plot is not None:
        from .plots import plot_result  # matplotlib only on this path

        written = plot_result(res, plot, aircraft=aircraft)
    else:
        written = []
    if as_json:
        from .jsonout import dumps

        sys.stdout.write(dumps(res) + "\n")
    else:
        _report(res)
        for path in written:
            print(f"figure written: {path}")
    if as_json and written:
        _error("figures written: " + ", ".join(map(str, written)))


@app.command()
@handled
def trim(aircraft: AircraftArg, speed: SpeedOpt = None,
         power: Annotated[Optional[str], typer.Option(
             metavar="POWER", help="Shaft power per engine, kW unless a "
                                                      "unit is given.", show_default=False)] = None,
         rpm: Annotated[Optional[str], typer.Option(metavar="RPM", help="Propeller speed, rpm.",
                                                    show_default=False)] = None,
         cg: CgOpt = None, altitude: AltOpt = None,
         hinge_form: Annotated[HingeForm, typer.Option(
             "--hinge-form", help="seed: C_He with α_H of (46), including τ_e δe; textbook: "
             "α_H without the elevator's contribution.")] = HingeForm.seed,
         json: JsonOpt = False, plot: PlotOpt = None) -> None:
    """Cruise trim (question 2): α_B, δe, tail load, hinge moments."""
    from .analyses.trim import trim as run

    args = dict(speed=quantity_option(speed, "--speed", u.SPEED, "km/h", True),
                power=quantity_option(power, "--power", u.POWER, "kW", True),
                rpm=quantity_option(rpm, "--rpm", u.ANGULAR_SPEED, "rpm", True),
                cg=number_option(cg, "--cg", -1.0, 2.0),
                altitude=quantity_option(altitude, "--altitude", u.LENGTH, "m"))
    _check_altitude(args["altitude"])
    ac = _load(aircraft)
    _emit(run(ac, hinge_form=hinge_form.value, **args), json, plot, ac)


@app.command("neutral-point")
@handled
def neutral_point(aircraft: AircraftArg, cg: CgOpt = None, json: JsonOpt = False,
                  plot: PlotOpt = None) -> None:
    """Stick-fixed and stick-free neutral points with and without N_p (question 4)."""
    from .analyses.neutral import neutral_point as run

    xcg = number_option(cg, "--cg", -1.0, 2.0)
    ac = _load(aircraft)
    _emit(run(ac, cg=xcg), json, plot, ac)


@app.command()
@handled
def flaps(aircraft: AircraftArg,
          delta_alpha0: Annotated[Optional[str], typer.Option(
              "--delta-alpha0", metavar="ANGLE",
              help="Mean change of the zero-lift angle of the flapped "
              "sections, deg unless a unit is given.", show_default=False)] = None,
          json: JsonOpt = False, plot: PlotOpt = None) -> None:
    """Zero-lift angle and fuselage moment with flaps down (question 3)."""
    from .analyses.flaps import flaps as run

    d = quantity_option(delta_alpha0, "--delta-alpha0", u.ANGLE, "deg")
    if d is not None and abs(d) >= 0.7:
        raise InputError([Problem("--delta-alpha0", repr(delta_alpha0),
                                  "a change smaller than 40 deg in magnitude",
                                  "give the mean Δα0L of the flapped sections, e.g. -4")])
    ac = _load(aircraft)
    _emit(run(ac, delta_alpha0=d), json, plot, ac)


@app.command()
@handled
def oei(aircraft: AircraftArg, speed: SpeedOpt = None,
        eta_p: Annotated[Optional[str], typer.Option(
            "--eta-p", metavar="ETA", help="Propulsive efficiency of "
                                                     "the live engine.",
                                                     show_default=False)] = None,
        beta: Annotated[Optional[str], typer.Option(
            metavar="ANGLE", help="Sideslip angle, deg unless a unit is "
                                                    "given.", show_default=False)] = None,
        dead: Annotated[Optional[Dead], typer.Option(help="Inoperative engine.",
                                                     show_default=False)] = None,
        altitude: AltOpt = None, json: JsonOpt = False, plot: PlotOpt = None) -> None:
    """Trim with one engine inoperative (question 5): thrust, power, rudder, aileron."""
    from .analyses.oei import oei as run

    b = quantity_option(beta, "--beta", u.ANGLE, "deg")
    if b is not None and abs(b) >= 0.5:
        raise InputError([Problem("--beta", repr(beta), "a sideslip below 28 deg in magnitude",
                                  "give a small sideslip angle, e.g. --beta 2")])
    args = dict(speed=quantity_option(speed, "--speed", u.SPEED, "km/h", True),
                eta_p=number_option(eta_p, "--eta-p", 1e-6, 1.0), beta=b,
                dead=dead.value if dead else None,
                altitude=quantity_option(altitude, "--altitude", u.LENGTH, "m"))
    _check_altitude(args["altitude"])
    ac = _load(aircraft)
    _emit(run(ac, **args), json, plot, ac)


@app.command("aircraft")
@handled
def aircraft_cmd(show: Annotated[Optional[str], typer.Option(
        "--show", metavar="NAME",
        help="Print the file of this bundled aircraft.", show_default=False)] = None
                 ) -> None:
    """List the bundled aircraft (or print one with --show)."""
    from .loader import bundled_aircraft, load_aircraft, resolve

    if show:
        sys.stdout.write(resolve(show).read_text(encoding="utf-8"))
        return
    for path in bundled_aircraft():
        print(f"{path.stem:<16} {load_aircraft(path).name}")


@app.command()
@handled
def sweep(command: Annotated[SweepCommand, typer.Argument(metavar="COMMAND", help="trim, oei "
                                                          "or neutral-point.")],
          aircraft: AircraftArg,
          speed: Annotated[Optional[str], typer.Option(
              "--speed", metavar="RANGE", help="Speeds: start:stop:step (stop included), a "
              "list 150,200,250 or one value; km/h unless a unit follows ('80:160:20 kt').",
              show_default=False)] = None,
          cg: Annotated[Optional[str], typer.Option(
              "--cg", metavar="RANGE", help="Centres of gravity, fraction of the MAC, as for "
              "--speed.", show_default=False)] = None,
          quantity: Annotated[Optional[list[str]], typer.Option(
              "--quantity", "-q", metavar="KEY", help="Quantity to show, by registry key "
              "(repeat, or separate with commas); a default set per command.",
              show_default=False)] = None,
          json: JsonOpt = False,
          csv: Annotated[Optional[Path], typer.Option(
              "--csv", metavar="FILE", help="Also write the table as CSV.",
              show_default=False)] = None) -> None:
    """Trade study: one analysis over ranges of speed and cg, a row per point."""
    from . import sweep as sw

    name = command.value
    axes = []
    for var, text in (("speed", speed), ("cg", cg)):
        if text is None:
            continue
        if var not in sw.VARIABLES[name]:
            raise InputError([Problem(f"--{var}", text, "a range of "
                                      + " or ".join(f"--{v}" for v in sw.VARIABLES[name])
                                      + f" for {name}", f"remove --{var}")])
        if var == "speed":
            values, unit = sw.parse_range(text, "--speed", u.SPEED, "km/h")
            if np.any(values <= 0):
                raise InputError([Problem("--speed", text, "positive speeds",
                                          "start the range above zero")])
            axes.append(sw.Axis("speed", "--speed", values, unit))
        else:
            values, _ = sw.parse_range(text, "--cg", u.DIMENSIONLESS, "1")
            if np.any((values < -1) | (values > 2)):
                raise InputError([Problem("--cg", text, "fractions of the MAC from -1 to 2",
                                          "give the cg range as fractions of the MAC")])
            axes.append(sw.Axis("cg", "--cg", values, ""))
    ac = _load(aircraft)
    res = sw.run_sweep(name, ac, axes)
    keys = [k.strip() for q in (quantity or []) for k in q.split(",") if k.strip()]
    if keys:
        sw.check_keys(name, res, keys)
    else:
        keys = [k for k in sw.DEFAULT_KEYS[name] if k in res]
    head, rows = sw.table(res, axes, keys)
    if csv is not None:
        from .files import check_output, write_text
        from .loader import resolve

        check_output(csv, "--csv", resolve(aircraft), (".csv",))
        write_text(csv, sw.to_csv(head, rows))
    if json:
        sys.stdout.write(sw.to_json(name, res, axes, keys) + "\n")
        return
    sys.stdout.write(f"aerotrim sweep {name} — {res.aircraft_name} ({res.aircraft_file})\n")
    sys.stdout.write(sw.to_text(head, rows))
    for w in dict.fromkeys(res.warnings):
        sys.stdout.write(f"warning: {w}\n")
    if csv is not None:
        sys.stdout.write(f"written: {csv}\n")


@app.command()
@handled
def report(aircraft: AircraftArg,
           output: Annotated[Path, typer.Option(
               "--output", "-o", metavar="FILE", help="File to write: .md "
                                                "(LaTeX math, figures as PNG beside it) or .pdf "
                                                "(needs the pdf extra).", show_default=False)],
           hinge_form: Annotated[HingeForm, typer.Option(
               "--hinge-form", help="Hinge-moment form of question 2, as for trim.")
           ] = HingeForm.seed) -> None:
    """The whole worked solution, questions 1-5, as Markdown or PDF."""
    from .document import write_report

    ac = _load(aircraft)
    for path in write_report(ac, output, hinge_form.value):
        print(f"written: {path}")


@app.command()
@handled
def export(aircraft: AircraftArg,
           output: Annotated[str, typer.Option(
               "--output", "-o", metavar="FILE", help="TOML file to write, or "
                                               "- for stdout.")] = "-") -> None:
    """Write the validated aircraft as TOML in SI, every default explicit."""
    from .export import to_toml

    ac = _load(aircraft)
    text = to_toml(ac)
    if output == "-":
        sys.stdout.write(text)
        return
    from .files import check_output, write_text

    from .loader import resolve

    path = Path(output)
    check_output(path, "--output", resolve(aircraft), (".toml",))
    write_text(path, text)
    print(f"written: {path}")


@app.command()
@handled
def explain(term: Annotated[str, typer.Argument(
    metavar="LABEL", help="An equation label (44, 42a, A12), a "
                                                "quantity key (alpha_B) or a symbol (x_N).")],
            aircraft: Annotated[Optional[str], typer.Option(
                "--aircraft", metavar="AIRCRAFT", help="Also show the numbers for this aircraft.",
                show_default=False)] = None) -> None:
    """Explain an equation: formula, dependencies, units, source, command."""
    from .explain import explain as run

    ac = _load(aircraft) if aircraft else None
    sys.stdout.write(run(term, ac))


def _check_altitude(h) -> None:
    if h is not None and not -500.0 <= h <= 20000.0:
        raise InputError([Problem("--altitude", f"{h:g} m", "an altitude from -500 m to 20 km "
                                  "(the ISA model used)", "give a pressure altitude in range")])


def _version(value: bool) -> None:
    if value:
        print(f"aerotrim {__version__}")
        raise typer.Exit()


@app.callback()
def _main(debug: Annotated[bool, typer.Option("--debug", help="Show tracebacks of internal "
                                              "errors.")] = False,
          version: Annotated[bool, typer.Option("--version", callback=_version, is_eager=True,
                                                help="Print the version.")] = False) -> None:
    if debug:
        _state["debug"] = True


def main() -> None:
    app()


if __name__ == "__main__":  # pragma: no cover
    main()
