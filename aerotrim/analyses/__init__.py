"""The analyses, one per question of the seed: each takes an :class:`Aircraft` and returns a
:class:`Result`. Imported on demand, so that a command loads only its own."""

from __future__ import annotations

import importlib

#: command name -> (module, function)
ANALYSES = {
    "trim": ("aerotrim.analyses.trim", "trim"),
    "flaps": ("aerotrim.analyses.flaps", "flaps"),
    "neutral-point": ("aerotrim.analyses.neutral", "neutral_point"),
    "oei": ("aerotrim.analyses.oei", "oei"),
}


def run(command: str, aircraft, **options):
    """Run the analysis of ``command`` on ``aircraft`` with the file's operating conditions."""
    module, name = ANALYSES[command]
    return getattr(importlib.import_module(module), name)(aircraft, **options)
