"""Read an aircraft TOML file, validate it, convert it once to SI: a frozen :class:`Aircraft`.

All problems of a file are collected and reported together in one :class:`InputError`, each with
the key path, what was found, what was expected and how to fix it.
"""

from __future__ import annotations

import dataclasses
import math
import tomllib
from importlib.util import find_spec
from pathlib import Path
from typing import Any

from . import units as u
from .equations import OVERRIDABLE
from .errors import InputError, Problem
from .model import Aircraft, TOP_LEVEL_NON_SPEC

BUNDLED_PACKAGE = "aerotrim.bundled"


# ---------------------------------------------------------------------------------------------
# Finding the file


def bundled_dir() -> Path:
    """The folder of the bundled aircraft files (installed as package data).

    Found through the import system, so that it works for regular and editable installs
    (importlib.resources would do the same at several milliseconds of start-up).
    """
    spec = find_spec(BUNDLED_PACKAGE)
    return Path(list(spec.submodule_search_locations)[0])


def bundled_aircraft() -> list[Path]:
    return sorted(p for p in bundled_dir().glob("*.toml"))


def resolve(arg: str | Path) -> Path:
    """An existing path as given, else a bundled aircraft by name (with or without ``.toml``)."""
    p = Path(arg)
    if p.exists():
        return p
    name = p.name if p.suffix == ".toml" else p.name + ".toml"
    if len(p.parts) == 1:
        candidate = bundled_dir() / name
        if candidate.is_file():
            return candidate
    names = [b.stem for b in bundled_aircraft()]
    near = _close(p.stem, names, n=3)
    hint = f" Did you mean {', '.join(near)}?" if near else ""
    raise InputError([Problem(
        str(arg), "no such file, and no bundled aircraft of that name",
        "the path of an aircraft TOML file, or a bundled aircraft name "
        f"({', '.join(names) or 'none installed'})",
        f"check the path, or run `aerotrim aircraft` for the bundled ones.{hint}")])


# ---------------------------------------------------------------------------------------------
# Reading


def load_aircraft(path: str | Path) -> Aircraft:
    """Load and validate an aircraft file (a path or a bundled name)."""
    p = resolve(path)
    src = str(path)
    if not Path(path).exists():  # found among the bundled aircraft
        src = f"{p.name} (bundled)"
    if p.is_dir():
        raise InputError([Problem(src, "a directory", "an aircraft TOML file",
                                  "give the path of a .toml file inside it")])
    try:
        data = p.read_bytes()
    except OSError as exc:
        raise InputError([Problem(src, f"a file that cannot be read ({exc.strerror})",
                                  "a readable TOML file", "check its permissions")]) from None
    return loads_aircraft(data, source=src, path=p)


def loads_aircraft(data: bytes | str, source: str = "<string>", path: Path | None = None
                   ) -> Aircraft:
    """Validate aircraft TOML text (bytes or str) and build the SI model."""
    if isinstance(data, bytes):
        if b"\x00" in data:
            raise InputError([Problem(source, "binary data (NUL bytes)", "a UTF-8 TOML text file",
                                      "pass the aircraft .toml file, not another file")])
        try:
            text = data.decode("utf-8")
        except UnicodeDecodeError as exc:
            raise InputError([Problem(source, f"bytes that are not UTF-8 text (at byte "
                                      f"{exc.start})", "a UTF-8 TOML text file",
                                      "save the file as UTF-8")]) from None
    else:
        text = data
    if not text.strip():
        raise InputError([Problem(source, "an empty file", "an aircraft description in TOML",
                                  "start from a bundled file: `aerotrim aircraft --show twin`")])
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise InputError([Problem(source, f"invalid TOML ({exc})", "valid TOML syntax",
                                  "correct the line and column named; strings with units need "
                                  'quotes: span = "13.8 m"')]) from None
    problems: list[Problem] = []
    kwargs = _read_table(Aircraft, doc, "", problems)
    overrides = _read_overrides(doc.get("overrides"), problems)
    if problems:
        raise InputError(problems, source)
    ac = Aircraft(**kwargs, overrides=overrides, source=source)
    _cross_checks(ac, problems)
    if problems:
        raise InputError(problems, source)
    return ac


def _read_table(cls, table: dict, prefix: str, problems: list[Problem]) -> dict[str, Any]:
    fields = {f.name: f for f in dataclasses.fields(cls) if f.name not in TOP_LEVEL_NON_SPEC}
    allowed = list(fields) + (["overrides"] if cls is Aircraft else [])
    for key in table:
        if key not in allowed:
            near = _close(key, allowed, n=1, cutoff=0.6)
            fix = f"did you mean '{near[0]}'?" if near else (
                "remove it; the keys allowed here are: " + ", ".join(allowed))
            problems.append(Problem(_join(prefix, key), "an unknown key",
                                    f"one of the keys of [{prefix or 'top level'}]", fix))
    out: dict[str, Any] = {}
    for name, fld in fields.items():
        meta = fld.metadata
        path = _join(prefix, name)
        present = name in table
        if "section" in meta:
            if not present:
                if meta["required"]:
                    problems.append(Problem(f"[{path}]", "no such table",
                                            f"a table [{path}] ({meta['doc']})",
                                            "add it; see docs/aircraft-format.md"))
                continue
            sub = table[name]
            if not isinstance(sub, dict):
                problems.append(Problem(path, f"a value ({_show(sub)})", f"a table [{path}]",
                                        f"write it as a [{path}] table with its keys"))
                continue
            out[name] = meta["section"](**_read_table(meta["section"], sub, path, problems))
            continue
        if not present:
            if meta["required"]:
                doc = meta["doc"].split(";")[0]
                problems.append(Problem(path, "nothing (the key is missing)",
                                        f"{doc} ({_kind(meta)})",
                                        f"add {name} = {_example(meta, path)}"))
            continue
        value = _read_value(table[name], meta, path, problems)
        if value is not None:
            out[name] = value
    return out


def _read_value(raw: Any, meta: dict, path: str, problems: list[Problem]) -> Any:
    dim = meta["dim"]
    if isinstance(raw, dict):
        problems.append(Problem(path, "a table", f"a single value, {_expect(meta)}",
                                f"write {path.rsplit('.', 1)[-1]} = {_example(meta, path)}"))
        return None
    if isinstance(raw, list):
        problems.append(Problem(path, f"a list ({_show(raw)})", f"a single value, {_expect(meta)}",
                                f"write {path.rsplit('.', 1)[-1]} = {_example(meta, path)}"))
        return None
    if meta.get("text"):
        if not isinstance(raw, str):
            problems.append(Problem(path, _show(raw), _expect(meta),
                                    f"write {path.rsplit('.', 1)[-1]} = {_example(meta, path)}"))
            return None
        if meta["choices"] and raw not in meta["choices"]:
            near = _close(raw, meta["choices"], n=1)
            problems.append(Problem(path, _show(raw), "one of " + ", ".join(meta["choices"]),
                                    f"did you mean '{near[0]}'?" if near else
                                    "use one of the values listed"))
            return None
        return raw
    if meta["integer"]:
        if isinstance(raw, bool) or not isinstance(raw, int):
            problems.append(Problem(path, _show(raw), "a whole number",
                                    f"write {path.rsplit('.', 1)[-1]} = {_example(meta, path)}"))
            return None
        value: float = raw
    else:
        try:
            value = u.to_si(raw, dim)
        except u.UnitError as exc:
            problems.append(Problem(path, f"{_show(raw)} ({exc})", _expect(meta),
                                    _unit_fix(raw, meta, path)))
            return None
        if not math.isfinite(value):
            problems.append(Problem(path, _show(raw), "a finite number",
                                    "NaN and infinity are not data; give the real value"))
            return None
    bad = _range_violation(value, meta)
    if bad:
        problems.append(Problem(path, _show(raw), bad, "check the value and its unit"))
        return None
    return value


def _read_overrides(table: Any, problems: list[Problem]) -> dict[str, float]:
    if table is None:
        return {}
    if not isinstance(table, dict):
        problems.append(Problem("overrides", _show(table), "a table [overrides]",
                                "write [overrides] followed by key = value lines"))
        return {}
    out: dict[str, float] = {}
    for key, raw in table.items():
        path = f"overrides.{key}"
        if key not in OVERRIDABLE:
            near = _close(key, list(OVERRIDABLE), n=1, cutoff=0.6)
            problems.append(Problem(path, "an unknown quantity",
                                    "the key of an estimated quantity that may be given "
                                    "(docs/aircraft-format.md lists them)",
                                    f"did you mean '{near[0]}'?" if near else
                                    "see the list of overridable quantities"))
            continue
        eq = OVERRIDABLE[key]
        meta = dict(dim=eq.dim, gt=None, ge=None, lt=None, le=None, choices=None,
                    integer=False, example=None, doc=eq.name, symbol=eq.symbol)
        value = _read_value(raw, meta, path, problems)
        if value is not None:
            out[key] = value
    return out


def _cross_checks(ac: Aircraft, problems: list[Problem]) -> None:
    w = ac.wing
    for name, sec in (("wing.aileron", w.aileron), ("wing.flap", w.flap)):
        if sec is not None and not sec.eta_inner < sec.eta_outer:
            problems.append(Problem(f"{name}.eta_inner", f"{sec.eta_inner:g} (outer "
                                    f"{sec.eta_outer:g})", "eta_inner < eta_outer",
                                    "swap or correct the spanwise stations"))
    p = ac.propulsion
    if p.type == "none":
        if p.engines not in (0, 2):  # 2 is the default when the key is absent
            problems.append(Problem("propulsion.engines", str(p.engines),
                                    "0 (or no key) for propulsion type 'none'",
                                    "remove propulsion.engines or set the type"))
    else:
        if p.engines < 1 or (p.engines > 1 and p.engines % 2):
            problems.append(Problem("propulsion.engines", str(p.engines),
                                    "1 (on the centreline) or an even number (symmetric pairs)",
                                    "give the number of engines"))
    if p.type == "propeller" and p.normal_force_slope and p.propeller_diameter is None:
        problems.append(Problem("propulsion.propeller_diameter", "nothing (the key is missing)",
                                "the propeller diameter, needed with normal_force_slope",
                                'add propeller_diameter = "2.2 m"'))
    if p.type != "propeller" and (p.normal_force_slope or p.propeller_diameter):
        key = "normal_force_slope" if p.normal_force_slope else "propeller_diameter"
        problems.append(Problem(f"propulsion.{key}", "a propeller datum",
                                f"no propeller data for propulsion type '{p.type}'",
                                "remove it, or set type = \"propeller\""))


# ---------------------------------------------------------------------------------------------
# Message helpers


def _close(word: str, candidates, n: int = 1, cutoff: float = 0.6) -> list[str]:
    import difflib  # only on the error path

    return difflib.get_close_matches(word, list(candidates), n=n, cutoff=cutoff)


def _join(prefix: str, key: str) -> str:
    return f"{prefix}.{key}" if prefix else key


def _show(raw: Any) -> str:
    if isinstance(raw, str):
        return repr(raw) if len(raw) < 60 else repr(raw[:57] + "...")
    if isinstance(raw, bool):
        return "true" if raw else "false"
    if isinstance(raw, float) and math.isnan(raw):
        return "nan"
    text = repr(raw)
    return text if len(text) < 60 else text[:57] + "..."


def _expect(meta: dict) -> str:
    """What a value should be, with examples of its units."""
    kind = _kind(meta)
    if meta["choices"] or meta.get("text") or meta["integer"]:
        return kind
    return f"{kind}, e.g. {u.DIM_EXAMPLES.get(meta['dim'], u.dim_name(meta['dim']))}"


def _kind(meta: dict) -> str:
    if meta["choices"]:
        return "one of " + ", ".join(meta["choices"])
    if meta.get("text"):
        return "a string"
    if meta["integer"]:
        return "a whole number"
    if meta["dim"] == u.DIMENSIONLESS:
        return "a number"
    return f"a {u.dim_name(meta['dim'])} with its unit"


def _example(meta: dict, path: str = "") -> str:
    """A value to show in a fix: the bundled seed twin's own value for this key when it has
    one, so the example carries a real unit and magnitude; else a generic one."""
    seed = _seed_value(path) if path else None
    if seed is not None:
        return f'"{seed}"' if isinstance(seed, str) else repr(seed)
    if meta.get("example") is not None:
        ex = meta["example"]
        return f'"{ex}"' if isinstance(ex, str) else str(ex)
    if meta["integer"]:
        return "2"
    dim = meta["dim"]
    if dim == u.DIMENSIONLESS:
        return "0.5"
    return u.DIM_EXAMPLES.get(dim, '"1 m"').split(" (")[0]


_SEED_DOC: dict | None = None


def _seed_value(path: str):
    global _SEED_DOC
    if _SEED_DOC is None:
        try:
            _SEED_DOC = tomllib.loads((bundled_dir() / "twin.toml").read_text(encoding="utf-8"))
        except (OSError, tomllib.TOMLDecodeError, TypeError):
            _SEED_DOC = {}
    node: Any = _SEED_DOC
    for part in path.split("."):
        if not isinstance(node, dict) or part not in node:
            return None
        node = node[part]
    return None if isinstance(node, (dict, list)) else node


def _unit_fix(raw: Any, meta: dict, path: str) -> str:
    key = path.rsplit(".", 1)[-1]
    if meta["dim"] == u.DIMENSIONLESS and isinstance(raw, str):
        number = raw.split()[0] if raw.split() else "0.5"
        return f"a dimensionless value is a bare number: {key} = {number}"
    if isinstance(raw, (int, float)) and not isinstance(raw, bool):
        example = _example(meta, path).strip('"').split()
        unit = example[1] if len(example) > 1 else ""
        return f'write the unit in a string: {key} = "{raw:g} {unit}"'
    return f"write {key} = {_example(meta, path)}"


def _range_violation(v: float, meta: dict) -> str:
    unit = u.message_unit(meta["dim"])

    def show(x):
        return f"{u.from_si(x, unit) if unit else x:g}" + (f" {unit}" if unit else "")

    if meta["gt"] is not None and not v > meta["gt"]:
        return f"a value greater than {show(meta['gt'])}"
    if meta["ge"] is not None and not v >= meta["ge"]:
        return f"a value of at least {show(meta['ge'])}"
    if meta["lt"] is not None and not v < meta["lt"]:
        return f"a value less than {show(meta['lt'])}"
    if meta["le"] is not None and not v <= meta["le"]:
        return f"a value of at most {show(meta['le'])}"
    return ""
