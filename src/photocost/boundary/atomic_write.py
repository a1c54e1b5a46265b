"""Writing files safely: atomically, and never over something the user made (without force)."""

from __future__ import annotations

import os
import signal
import tempfile
import threading
from collections.abc import Callable, Iterable, Iterator
from contextlib import contextmanager
from pathlib import Path

from ..core.errors import LocatedError

__all__ = [
    "OutputExistsError",
    "atomic_write",
    "check_target",
    "write_bytes",
    "write_text",
]


class OutputExistsError(LocatedError, FileExistsError):
    """The output file exists and holds something else: overwriting it needs ``--force``."""

    template = "{where} exists and {reason}; use --force to overwrite it"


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
    inputs: Iterable[Path] = (),
) -> Path:
    """Write ``path`` through a temporary file in the same folder and an atomic rename.

    ``write(tmp_path)`` produces the file. An existing ``path`` is replaced only with ``force``
    (keeping its permissions), never when it is one of the run's ``inputs`` or a symbolic
    link; when ``same(existing, new)`` says it already holds the same content it is left
    untouched. A new file is created exclusively, so two runs racing for one name cannot both
    write it. A failure, Ctrl+C or a SIGTERM leaves no partial or temporary file behind, and
    a folder that cannot be written is a clear error.
    """
    path = Path(path)
    check_target(path, True, inputs)
    if path.is_symlink():
        raise LocatedError(str(path), "is a symbolic link: write to its target, or elsewhere")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        # the temporary name keeps the extension: readers such as openpyxl go by it
        fd, tmp_name = tempfile.mkstemp(
            prefix=f".{path.stem}.", suffix=f".tmp{path.suffix}", dir=path.parent
        )
    except OSError as exc:
        raise LocatedError(str(path), f"cannot be written ({exc.strerror or exc})") from exc
    os.close(fd)
    tmp = Path(tmp_name)
    try:
        with _cleanup_on_sigterm():
            write(tmp)
            exists = path.exists()
            if exists and not force:
                if same is None or not same(path, tmp):
                    raise OutputExistsError(str(path), "differs from what would be written")
                return path  # it already holds exactly this: leave the file as it is
            os.chmod(tmp, path.stat().st_mode & 0o7777 if exists else 0o666 & ~_umask())
            if exists:  # replacing was asked for (--force)
                os.replace(tmp, path)
            else:  # a new file: whoever took the name meanwhile keeps it
                _create_exclusively(tmp, path)
    except OSError as exc:
        if isinstance(exc, LocatedError):
            raise
        raise LocatedError(str(path), f"cannot be written ({exc.strerror or exc})") from exc
    finally:
        tmp.unlink(missing_ok=True)
    return path


def _create_exclusively(tmp: Path, path: Path) -> None:
    """Give ``tmp`` the name ``path`` only if nothing holds that name (a hard link fails then)."""
    try:
        os.link(tmp, path)
    except FileExistsError as exc:
        raise OutputExistsError(str(path), "appeared while this was being written") from exc
    except OSError:  # a file system without hard links: the rename, almost as safe
        if path.exists():
            raise OutputExistsError(str(path), "appeared while this was being written") from None
        os.replace(tmp, path)


@contextmanager
def _cleanup_on_sigterm() -> Iterator[None]:
    """A SIGTERM becomes SystemExit while writing, so ``finally`` removes the temporary file."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def stop(signum: int, frame: object) -> None:
        raise SystemExit(128 + signum)

    previous = signal.signal(signal.SIGTERM, stop)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def write_bytes(
    path: Path,
    data: bytes,
    force: bool = False,
    same: Callable[[Path, bytes], bool] | None = None,
    inputs: Iterable[Path] = (),
) -> Path:
    """Write ``data`` as :func:`atomic_write` does; an existing file that ``same(path, data)``
    says already holds it is left untouched before anything is written (byte equality when
    ``same`` is not given)."""
    path = Path(path)
    holds = same or (lambda old, new: old.read_bytes() == new)
    check_target(path, True, inputs)
    if not force and path.is_file() and not path.is_symlink():
        if holds(path, data):  # compared once, before anything is written
            return path  # it already holds exactly this: nothing is written
        raise OutputExistsError(str(path), "differs from what would be written")
    # a new file (or --force): one that appears meanwhile is refused by atomic_write
    return atomic_write(path, lambda tmp: tmp.write_bytes(data), force, None, inputs)


def write_text(path: Path, text: str, force: bool = False, inputs: Iterable[Path] = ()) -> Path:
    """Write ``text`` atomically; an existing file with the very same text is left as it is."""
    return write_bytes(path, text.encode("utf-8"), force, inputs=inputs)
