"""``aerotrim explain``: one equation of the registry, with its dependencies and, given an
aircraft, its numbers."""

from __future__ import annotations

from .display import fmt
from .equations import REGISTRY, Equation, lookup
from .errors import InputError, Problem
from .model import Aircraft
from .report import cell_len


def _near(term: str) -> list[str]:
    import difflib

    names = sorted({e.label for e in REGISTRY.values()} | set(REGISTRY)
                   | {e.symbol for e in REGISTRY.values()})
    return difflib.get_close_matches(term, names, n=5, cutoff=0.5)


def _columns(rows: list[list[str]]) -> list[str]:
    widths = [max(cell_len(r[i]) for r in rows) for i in range(len(rows[0]))]
    out = []
    for r in rows:
        cells = [c + " " * (w - cell_len(c)) for c, w in zip(r[:-1], widths)]
        last = r[-1]
        if len(r) == 4:  # numbers right-aligned
            last = " " * (widths[-1] - cell_len(last)) + last
        out.append("  ".join(cells + [last]).rstrip())
    return out


def explain(term: str, aircraft: Aircraft | None = None) -> str:
    """The explanation of ``term`` (a label, key or symbol) as text."""
    found = lookup(term)
    if not found:
        near = _near(term)
        raise InputError([Problem(f"explain {term}", "no equation label, quantity key or "
                                  "symbol of that name",
                                  "a label such as 44 or 42a, a key such as alpha_B, or a "
                                  "symbol such as x_N",
                                  f"near matches: {', '.join(near)}" if near else
                                  "see docs/equations.md for the list")])
    return "".join(_one(eq, aircraft) for eq in found)


def _one(eq: Equation, aircraft: Aircraft | None) -> str:
    from .analyses.common import get

    from .analyses import run

    res = run(eq.commands[0], aircraft) if aircraft is not None else None
    lines = [f"({eq.label}) {eq.symbol} — {eq.name}",
             f"  formula   {eq.formula}",
             f"  unit      {eq.unit or 'dimensionless'} (SI; key {eq.key})",
             f"  source    {eq.source}"]
    if eq.func is not None:
        lines.append(f"  function  aerotrim.formulas.{eq.func.__name__}")
    lines.append("  command   " + ", ".join(f"aerotrim {c}" for c in eq.commands))
    if res is not None and eq.key in res:
        q = res[eq.key]
        lines.append(f"  value     {fmt(q.value, eq.dim)}  ({q.origin}, {aircraft.name})")
    elif res is not None:
        lines.append(f"  value     not computed for {aircraft.name}: the notes of "
                     f"`aerotrim {eq.commands[0]}` say why")
    if eq.depends:
        lines.append("  depends on" + (" (file data in SI):" if res is not None else ":"))
        rows = []
        for dep in eq.depends:
            if dep in REGISTRY:
                d = REGISTRY[dep]
                row = [f"({d.label})", d.symbol, d.name]
                if res is not None:
                    row.append(fmt(res[dep].value, d.dim) if dep in res else "—")
            else:
                row = ["file", dep, "aircraft-file input"]
                if res is not None:
                    v = get(aircraft, dep)
                    row.append("—" if v is None else f"{v:.6g}" if isinstance(v, float)
                               else str(v))
            rows.append(row)
        lines += ["    " + line for line in _columns(rows)]
    return "\n".join(lines) + "\n\n"
