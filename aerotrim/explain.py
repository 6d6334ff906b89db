"""``aerotrim explain``: one equation of the registry, with its dependencies and, given an
aircraft, its numbers."""

from __future__ import annotations

import difflib

from rich.console import Console
from rich.table import Table
from rich.text import Text

from .display import fmt
from .equations import REGISTRY, Equation, lookup
from .errors import InputError, Problem
from .model import Aircraft


def _near(term: str) -> list[str]:
    names = sorted({e.label for e in REGISTRY.values()} | set(REGISTRY)
                   | {e.symbol for e in REGISTRY.values()})
    return difflib.get_close_matches(term, names, n=5, cutoff=0.5)


def run_command(command: str, ac: Aircraft):
    from .analyses.flaps import flaps
    from .analyses.neutral import neutral_point
    from .analyses.oei import oei
    from .analyses.trim import trim

    return {"trim": trim, "neutral-point": neutral_point, "flaps": flaps, "oei": oei}[command](ac)


def _file_value(ac: Aircraft, path: str):
    from .analyses.common import get

    return get(ac, path)


def explain(term: str, console: Console, aircraft: Aircraft | None = None) -> list[Equation]:
    found = lookup(term)
    if not found:
        near = _near(term)
        raise InputError([Problem(f"explain {term}", "no equation label, quantity key or "
                                  "symbol of that name",
                                  "a label such as 44 or 42a, a key such as alpha_B, or a "
                                  "symbol such as x_N",
                                  f"near matches: {', '.join(near)}" if near else
                                  "see docs/equations.md for the list")])
    for eq in found:
        res = run_command(eq.commands[0], aircraft) if aircraft is not None else None
        console.print(Text.assemble((f"({eq.label}) {eq.symbol}", "bold"), f" — {eq.name}"))
        console.print(Text.assemble(("  formula  ", "dim"), eq.formula))
        console.print(Text.assemble(("  unit     ", "dim"), eq.unit or "dimensionless",
                                    f"  (key: {eq.key})"))
        console.print(Text.assemble(("  source   ", "dim"), eq.source))
        if eq.func is not None:
            console.print(Text.assemble(("  function ", "dim"),
                                        f"aerotrim.formulas.{eq.func.__name__}"))
        console.print(Text.assemble(("  command  ", "dim"),
                                    ", ".join(f"aerotrim {c}" for c in eq.commands)))
        if res is not None and eq.key in res:
            q = res[eq.key]
            console.print(Text.assemble(("  value    ", "dim"), (fmt(q.value, eq.dim), "bold"),
                                        f"  ({q.origin}, {aircraft.name})"))
        if eq.depends:
            table = Table(box=None, pad_edge=False, show_header=False, padding=(0, 1))
            table.add_column(no_wrap=True)
            table.add_column(no_wrap=True)
            table.add_column()
            if res is not None:
                table.add_column(justify="right", no_wrap=True)
            for dep in eq.depends:
                if dep in REGISTRY:
                    d = REGISTRY[dep]
                    row = [f"    ({d.label})", d.symbol, d.name]
                    if res is not None:
                        row.append(fmt(res[dep].value, d.dim) if dep in res else "—")
                else:
                    row = ["    file", dep, "input"]
                    if res is not None:
                        v = _file_value(aircraft, dep)
                        row.append("—" if v is None else f"{v:.6g}" if isinstance(v, float)
                                   else str(v))
                table.add_row(*row)
            console.print(Text("  depends on (SI values for file data):" if res is not None
                               else "  depends on:", style="dim"))
            console.print(table)
        console.print()
    return found
