"""Figures (``--plot FILE``): drawn from the series and quantities of a result.

matplotlib is imported here only, with the non-interactive Agg backend, so that the CLI starts
without it. One file per command; commands with two graphs draw two panels side by side.
Lines differ by style and marker as well as colour, so the figures read in black and white.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .files import atomic_path, check_output
from .result import Result

FORMATS = (".png", ".svg", ".pdf")
STYLES = [("-", "o"), ("--", "s"), ("-.", "^"), (":", "D"), ((0, (5, 1, 1, 1)), "v"),
          ((0, (1, 1)), "x")]


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def check_target(path: Path, aircraft_file: str = "") -> None:
    check_output(path, "--plot", aircraft_file, FORMATS)


def save(fig, path: Path) -> None:
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format=path.suffix[1:].lower(), dpi=150, bbox_inches="tight")


def _lines(ax, series: dict, label_fmt, highlight: str | None = None) -> None:
    x = np.asarray(series["x"])
    xs = np.degrees(x) if series.get("x_unit") == "deg" else x
    for i, (name, y) in enumerate(series["lines"].items()):
        ls, marker = STYLES[i % len(STYLES)]
        lw = 2.4 if name == highlight else 1.3
        ax.plot(xs, np.broadcast_to(y, x.shape), linestyle=ls, marker=marker, markevery=6,
                markersize=4, linewidth=lw, color="0.1" if name == highlight else None,
                label=label_fmt(name))
    ax.axhline(0.0, color="0.5", linewidth=0.7)
    ax.grid(True, linewidth=0.4, alpha=0.6)
    unit = f" [{series['x_unit']}]" if series.get("x_unit") else ""
    ax.set_xlabel(series["xlabel"] + unit)
    ax.set_ylabel(series["ylabel"] + " [-]")
    ax.set_title(series["title"], fontsize=10)
    ax.legend(fontsize=8)


def _trim(res: Result, plt):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.4))
    s = res.series["cm_vs_alpha"]
    _lines(axes[0], s, lambda n: f"δe = {n}°" + (" (trim)" if n == s["trim_line"] else ""),
           highlight=s["trim_line"])
    a, _ = s["trim"]
    axes[0].plot([np.degrees(a)], [0.0], marker="*", markersize=13, color="k", linestyle="none",
                 label=f"trim α_B = {np.degrees(a):.2f}°")
    axes[0].legend(fontsize=8)
    if "hinge_vs_alpha_H" in res.series:
        h = res.series["hinge_vs_alpha_H"]
        _lines(axes[1], h, lambda n: f"δe = {n}°")
        aH = res.alpha_H_hinge if "alpha_H_hinge" in res else res.alpha_H
        axes[1].plot([np.degrees(aH)], [res.C_He], marker="*", markersize=13, color="k",
                     linestyle="none", label=f"trim C_He = {res.C_He:.4f}")
        axes[1].legend(fontsize=8)
    else:
        axes[1].set_axis_off()
        axes[1].text(0.5, 0.5, "no hinge-moment data in the file", ha="center")
    return fig


def _neutral(res: Result, plt):
    fig, ax = plt.subplots(figsize=(6.5, 4.6))
    s = res.series["cm_vs_cl"]
    _lines(ax, s, lambda n: f"{n}: SM = {100 * res[s['margins'][n]].value:.1f}% MAC")
    return fig


def _flaps(res: Result, plt):
    fig, ax = plt.subplots(figsize=(6.5, 4.6))
    _lines(ax, res.series["fuselage_cm"], lambda n: n)
    # (26) takes C_M0,f at α_B = 0, so both zero-lift moments are read there
    ax.plot([0.0], [res.CM0_f_flap], marker="*", markersize=12, color="k", linestyle="none",
            label=f"C_M0,f,flap = {res.CM0_f_flap:.4f} (54)")
    ax.legend(fontsize=8)
    return fig


def _oei(res: Result, plt, aircraft):
    from .analyses.oei import oei

    V0 = float(res.V_star)
    speeds = np.linspace(0.7 * V0, 1.6 * V0, 46)
    c = res.conditions
    sweep = oei(aircraft, speeds, beta=c["sideslip"], dead=c["dead_engine"],
                eta_p=c.get("propulsive_efficiency"), altitude=c["altitude"])
    dr = sweep.delta_r_coupled if "delta_r_coupled" in sweep else sweep.delta_r
    da = sweep.delta_a_coupled if "delta_a_coupled" in sweep else sweep.delta_a
    dr0 = res.delta_r_coupled if "delta_r_coupled" in res else res.delta_r
    da0 = res.delta_a_coupled if "delta_a_coupled" in res else res.delta_a
    stops = {"δr": aircraft.vtail.rudder_max_deflection,
             "δa": aircraft.wing.aileron.max_deflection}
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.4))
    kmh = speeds * 3.6
    for ax, y, y0, name, ls in ((axes[0], dr, dr0, "δr", "-"), (axes[1], da, da0, "δa", "--")):
        ax.plot(kmh, np.degrees(y), linestyle=ls, color="0.1", linewidth=1.8, label=name)
        ax.plot([V0 * 3.6], [np.degrees(y0)], marker="*", markersize=13, color="k",
                linestyle="none", label=f"V∗ = {V0 * 3.6:.0f} km/h: {np.degrees(y0):.2f}°")
        if stops[name]:
            for sgn in (1, -1):
                ax.axhline(sgn * np.degrees(stops[name]), color="0.3", linestyle=":",
                           linewidth=1.2, label="stop" if sgn == 1 else None)
        ax.axhline(0.0, color="0.5", linewidth=0.7)
        ax.grid(True, linewidth=0.4, alpha=0.6)
        ax.set_xlabel("V [km/h]")
        ax.set_ylabel(f"{name} [deg]")
        ax.set_title(f"{'Rudder' if name == 'δr' else 'Aileron'} deflection, "
                     f"{c['dead_engine']} engine out", fontsize=10)
        ax.legend(fontsize=8)
    return fig


def plot_result(res: Result, path: Path, aircraft=None) -> list[Path]:
    """Draw the figure of ``res`` into ``path``; returns the files written."""
    path = Path(path)
    check_target(path, getattr(aircraft, "source", ""))
    plt = _plt()
    if res.command == "trim":
        fig = _trim(res, plt)
    elif res.command == "neutral-point":
        fig = _neutral(res, plt)
    elif res.command == "flaps":
        fig = _flaps(res, plt)
    elif res.command == "oei":
        fig = _oei(res, plt, aircraft)
    else:  # pragma: no cover
        raise ValueError(res.command)
    fig.suptitle(f"{res.aircraft_name} — aerotrim {res.command}", fontsize=11)
    fig.tight_layout()
    try:
        save(fig, path)
    finally:
        plt.close(fig)
    return [path]
