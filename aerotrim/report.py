"""The terminal report: a worked solution rendered from a :class:`Result` with rich.

Nothing here computes physics: every number comes from a recorded quantity.
"""

from __future__ import annotations

from rich import box
from rich.console import Console
from rich.panel import Panel
from rich.table import Table
from rich.text import Text

from . import units as u
from .display import fmt, sig
from .result import Result

TITLES = {
    "trim": "Question 2 — cruise trim",
    "neutral-point": "Question 4 — neutral points and static margins",
    "flaps": "Question 3 — flaps",
    "oei": "Question 5 — one engine inoperative",
}

COND_LABELS = {
    "speed": ("V", u.SPEED), "altitude": ("h", u.LENGTH), "density": ("ρ", u.DENSITY),
    "gravity": ("g", u.ACCELERATION), "cg": ("x̂_cg", u.DIMENSIONLESS),
    "shaft_power": ("Π_a per engine", u.POWER), "rpm": ("Ω_p", "rpm"),
    "sideslip": ("β", u.ANGLE), "delta_alpha0": ("Δα0L", u.ANGLE),
    "propulsive_efficiency": ("η_p,∗", u.DIMENSIONLESS),
}


def conditions_text(res: Result) -> str:
    parts = []
    for key, value in res.conditions.items():
        if key == "dead_engine":
            parts.append(f"{value} engine inoperative")
            continue
        label, dim = COND_LABELS.get(key, (key, u.DIMENSIONLESS))
        if isinstance(dim, str):  # already in the display unit named
            parts.append(f"{label} = {sig(value, 4)} {dim}")
        else:
            parts.append(f"{label} = {fmt(value, dim, 4, False)}")
    return ", ".join(parts)


def render(res: Result, console: Console) -> None:
    """Print the whole report of one result on ``console``."""
    title = TITLES.get(res.command, res.command)
    console.print(Panel(Text.assemble((f"{title}\n", "bold"), f"{res.aircraft_name}",
                                      (f"  ({res.aircraft_file})", "dim")),
                        box=box.ROUNDED, expand=False))
    console.print(Text("Conditions: ", style="bold") + Text(conditions_text(res)))
    for name, value in res.options.items():
        console.print(Text(f"Option {name}: ", style="bold") + Text(value))
    groups = res.groups()
    rows = [(f"({q.eq})", q.symbol, q.description, _value(q.value, q.equation.dim, q.key),
             "*" if q.origin == "given" else "") for _, qs in groups for q in qs]
    widths = [max(len(r[i]) for r in rows) for i in (0, 1, 3)]
    it = iter(rows)
    for i, (group, quantities) in enumerate(groups):
        table = Table(title=group, title_justify="left", title_style="bold cyan",
                      box=box.SIMPLE_HEAD, pad_edge=False, show_header=i == 0,
                      show_edge=False, expand=True)
        table.add_column("Eq.", justify="right", style="bold", no_wrap=True, min_width=widths[0])
        table.add_column("Symbol", no_wrap=True, min_width=widths[1])
        table.add_column("Quantity", ratio=1, min_width=16)
        table.add_column("Value", justify="right", no_wrap=True, min_width=widths[2])
        table.add_column("", no_wrap=True, style="dim", min_width=1)
        for _ in quantities:
            table.add_row(*next(it))
        console.print(table)
    console.print(Text("  * given in the aircraft file or the options; all other values are "
                       "estimated by the equation named", style="dim"))
    if res.answers:
        table = Table(title="Answers", title_justify="left", title_style="bold green",
                      box=box.SIMPLE_HEAD, show_header=False, pad_edge=False)
        table.add_column("", style="bold green", no_wrap=True)
        table.add_column("", ratio=1)
        for a in res.answers:
            table.add_row(a.item, a.text)
        console.print(table)
    for title, items, style in (("Warnings", res.warnings, "bold yellow"),
                                ("Notes", res.notes, "bold")):
        if items:
            grid = Table.grid(padding=(0, 1))
            grid.add_column(no_wrap=True)
            grid.add_column(ratio=1)
            for item in items:
                grid.add_row("  •", item)
            console.print(Text(title, style=style))
            console.print(grid)


def _value(value, dim, key: str) -> str:
    if key in ("L_H_ratio", "SM", "SM_free", "x_N_error", "x_Nfree_error", "S_flap_diff",
               "dx_N_Np"):
        if not hasattr(value, "__len__"):
            return f"{sig(value, 4)}  ({sig(100 * value, 3)}%)"
    return fmt(value, dim, 4)

