"""Files aerotrim writes (figures, reports, exported TOML): atomically, never over the input."""

from __future__ import annotations

import os
import tempfile
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator

from .errors import InputError, Problem


def check_output(path: Path, option: str, protect: str | Path = "",
                 suffixes: tuple[str, ...] = ()) -> None:
    """The checks of an output path, before any work: suffix, folder, not the input file."""
    if suffixes and path.suffix.lower() not in suffixes:
        raise InputError([Problem(option, str(path), "a file name ending in "
                                  + " or ".join(suffixes), f"e.g. {option} out{suffixes[0]}")])
    folder = path.parent if str(path.parent) else Path(".")
    if not folder.is_dir():
        raise InputError([Problem(option, str(path), "a file in an existing folder",
                                  f"create {folder} first")])
    if protect and path.exists() and Path(protect).exists() \
            and path.resolve() == Path(protect).resolve():
        raise InputError([Problem(option, str(path), "a file other than the aircraft file",
                                  "choose another output name")])


@contextmanager
def atomic_path(path: Path) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; on success rename it over ``path``.

    On any failure the temporary file is removed and ``path`` is left as it was.
    """
    path = Path(path)
    folder = path.parent if str(path.parent) else Path(".")
    fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}-", suffix=path.suffix, dir=folder)
    os.close(fd)
    try:
        yield Path(tmp)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes the file private; give it a normal mode
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_text(path: Path, text: str) -> None:
    with atomic_path(path) as tmp:
        tmp.write_text(text, encoding="utf-8")
