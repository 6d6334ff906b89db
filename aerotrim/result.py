"""Results: the ordered, labelled quantities an analysis computed, and the recorder that makes them.

A :class:`Result` is what every output renders: the terminal report, the JSON document and the
plots. An analysis never prints; it records each quantity once, under its registry key, through
a :class:`Recorder`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np

from .equations import REGISTRY, Equation
from .errors import AnalysisError


@dataclass(frozen=True)
class Quantity:
    key: str
    value: Any  # float or numpy array, SI
    origin: str  # "given" or "estimated"
    group: str

    @property
    def equation(self) -> Equation:
        return REGISTRY[self.key]

    @property
    def eq(self) -> str:
        return self.equation.label

    @property
    def symbol(self) -> str:
        return self.equation.symbol

    @property
    def unit(self) -> str:
        return self.equation.unit

    @property
    def description(self) -> str:
        return self.equation.name


@dataclass(frozen=True)
class Answer:
    item: str  # "2(a)"
    text: str
    keys: tuple[str, ...] = ()


@dataclass
class Result:
    """Everything one command computed, in the order it was computed.

    Quantities are reachable as attributes (``result.alpha_B``, SI values) and through
    :attr:`quantities` (ordered dict of :class:`Quantity`).
    """

    command: str
    aircraft_name: str
    aircraft_file: str
    conditions: dict[str, Any] = field(default_factory=dict)
    quantities: dict[str, Quantity] = field(default_factory=dict)
    answers: list[Answer] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    #: data of the figures, computed once by the analysis (e.g. C_M vs α_B lines)
    series: dict[str, dict[str, Any]] = field(default_factory=dict)
    #: options that change the method, shown in the report (e.g. the hinge-moment form)
    options: dict[str, str] = field(default_factory=dict)

    def __getattr__(self, name: str):
        q = self.__dict__.get("quantities", {})
        if name in q:
            return q[name].value
        raise AttributeError(f"{type(self).__name__} has no quantity {name!r}")

    def __contains__(self, key: str) -> bool:
        return key in self.quantities

    def __getitem__(self, key: str) -> Quantity:
        return self.quantities[key]

    def groups(self) -> list[tuple[str, list[Quantity]]]:
        out: dict[str, list[Quantity]] = {}
        for q in self.quantities.values():
            out.setdefault(q.group, []).append(q)
        return list(out.items())


class Recorder:
    """Records quantities into a :class:`Result`, taking given overrides into account."""

    def __init__(self, result: Result, overrides: dict[str, float] | None = None):
        self.result = result
        self.overrides = overrides or {}
        self._group = ""

    def group(self, name: str) -> None:
        self._group = name

    def calc(self, key: str, func: Callable[..., Any], *args) -> Any:
        """Record ``key``: the file's override if it has one, else ``func(*args)``."""
        if key in self.overrides:
            return self.given(key, self.overrides[key])
        return self.put(key, func(*args))

    def put(self, key: str, value: Any, origin: str = "estimated") -> Any:
        if key not in REGISTRY:
            raise KeyError(f"quantity {key!r} is not in the equation registry")
        value = _clean(value)
        if not np.all(np.isfinite(value)):
            eq = REGISTRY[key]
            raise AnalysisError(
                f"({eq.label}) {eq.symbol} is not a finite number ({value}): the data make "
                f"'{eq.name}' undefined. Check the inputs it depends on: "
                f"{', '.join(eq.depends)}."
            )
        self.result.quantities[key] = Quantity(key, value, origin, self._group)
        return value

    def given(self, key: str, value: Any) -> Any:
        return self.put(key, value, origin="given")

    def warn(self, text: str) -> None:
        self.result.warnings.append(text)

    def note(self, text: str) -> None:
        self.result.notes.append(text)


def _clean(value):
    if isinstance(value, np.ndarray):
        return float(value) if value.ndim == 0 else value
    if isinstance(value, (np.floating, np.integer)):
        return float(value)
    return value
