"""aerotrim: static stability and trim of conventional aircraft, from TOML aircraft files.

>>> import aerotrim
>>> ac = aerotrim.load_aircraft("twin")
>>> r = aerotrim.trim(ac)
>>> round(float(r.alpha_B), 4)
0.0805

The public names are imported on first use, so that each command loads only what it needs.
"""

from __future__ import annotations

import importlib

__version__ = "0.1.0"

_PUBLIC = {
    "Aircraft": "aerotrim.model",
    "Quantity": "aerotrim.result",
    "Result": "aerotrim.result",
    "load_aircraft": "aerotrim.loader",
    "loads_aircraft": "aerotrim.loader",
    "trim": "aerotrim.analyses.trim",
    "neutral_point": "aerotrim.analyses.neutral",
    "flaps": "aerotrim.analyses.flaps",
    "oei": "aerotrim.analyses.oei",
}

__all__ = [*_PUBLIC, "__version__"]


def __getattr__(name: str):
    if name in _PUBLIC:
        value = getattr(importlib.import_module(_PUBLIC[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'aerotrim' has no attribute {name!r}")


def __dir__():
    return sorted(__all__)
