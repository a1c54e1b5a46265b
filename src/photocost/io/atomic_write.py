"""Writing files safely: atomically, and never over something the user made (without force)."""

from __future__ import annotations

import os
import tempfile
from collections.abc import Callable, Iterable
from pathlib import Path

from ..core.errors import LocatedError, OutputExistsError

__all__ = ["atomic_write", "check_target", "write_text"]


def check_target(path: Path, force: bool = False, inputs: Iterable[Path] = ()) -> None:
    """Refuse an output before any work: one of the run's ``inputs`` always, and an existing
    file without ``force`` (which :func:`atomic_write` would refuse at the end anyway)."""
    target = Path(path).resolve()
    if any(target == Path(p).resolve() for p in inputs):
        raise LocatedError(str(path), "is an input of this run: write the output elsewhere")
    if Path(path).exists() and not force:
        raise OutputExistsError(str(path), "holds something else")


def atomic_write(
    path: Path,
    write: Callable[[Path], object],
    force: bool = False,
    same: Callable[[Path, Path], bool] | None = None,
) -> Path:
    """Write ``path`` through a temporary file in the same folder and an atomic rename.

    ``write(tmp_path)`` produces the file. An existing ``path`` is replaced only with ``force``;
    when ``same(existing, new)`` says it already holds the same content it is left untouched.
    A failure leaves no partial file behind.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    # the temporary name keeps the extension: readers such as openpyxl go by it
    fd, tmp_name = tempfile.mkstemp(
        prefix=f".{path.stem}.", suffix=f".tmp{path.suffix}", dir=path.parent
    )
    os.close(fd)
    tmp = Path(tmp_name)
    try:
        write(tmp)
        os.chmod(tmp, 0o666 & ~_umask())
        if path.exists() and not force:
            if same is None or not same(path, tmp):
                raise OutputExistsError(str(path), "differs from what would be written")
            return path  # it already holds exactly this: leave the file as it is
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
    return path


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def write_text(path: Path, text: str, force: bool = False) -> Path:
    """Write ``text`` atomically; an existing file with the very same text may be replaced."""
    return atomic_write(
        path,
        lambda tmp: tmp.write_text(text, encoding="utf-8", newline=""),
        force,
        lambda old, _new: old.read_bytes() == text.encode("utf-8"),
    )
