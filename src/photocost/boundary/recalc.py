"""Recompute a workbook without Excel: with the ``formulas`` package, or with real LibreOffice.

Both engines read the workbook's own formulas, so what they compute is the spreadsheet
encoding of the model; the harness compares it with the Python reference.
"""

from __future__ import annotations

import contextlib
import datetime
import os
import shutil
import signal
import subprocess
import tempfile
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path
from typing import Any

from ..core.errors import PhotocostError
from .formulas_package import formulas_package

try:
    import resource  # POSIX: the memory ceiling of the programs run (none on Windows)
except ImportError:  # pragma: no cover - Windows
    resource = None  # type: ignore[assignment]

__all__ = [
    "FormulasEngine",
    "GnumericError",
    "LibreOfficeError",
    "Ref",
    "find_soffice",
    "gnumeric_recalculate",
    "libreoffice_recalculate",
    "read_values",
    "recalculating_profile",
    "recalculation_command",
    "stop_session",
]


class LibreOfficeError(PhotocostError, RuntimeError):
    """LibreOffice is missing, or did not recalculate a file."""

    engine = "LibreOffice"

    def __init__(self, reason: str) -> None:
        self.reason = reason
        super().__init__(self.message)

    @property
    def message(self) -> str:
        return f"{self.engine}: {self.reason}"


class GnumericError(LibreOfficeError):
    """Gnumeric's ssconvert is missing, or did not recalculate a file."""

    engine = "Gnumeric"


#: a cell by its sheet and address, e.g. ("Model", "F36"): what the engines read, verify compares
Ref = tuple[str, str]


def _plain(value: Any) -> Any:
    """A cell value as Python: numbers as float (a date as its serial), empty text as None,
    errors as their text."""
    if hasattr(value, "value"):  # a formulas Ranges object
        value = value.value
    if hasattr(value, "ravel"):
        value = value.ravel()[0]
    if isinstance(value, bool):
        return value
    if isinstance(value, (int, float)):
        return float(value)
    if isinstance(value, (datetime.datetime, datetime.date, datetime.time)):
        from openpyxl.utils.datetime import to_excel  # only where a date was read

        return float(to_excel(value))  # a date-formatted number, read as a date: its serial
    if value is None or value == "":
        return None
    return value if isinstance(value, str) else str(value)


class FormulasEngine:
    """A workbook loaded once by the ``formulas`` package, then evaluated for many inputs.

    :meth:`evaluate_as_saved` calculates the file as it is (once; later calls read the same
    solution); :meth:`evaluate` calls the workbook compiled into a function of ``inputs``, and
    :meth:`function` compiles it for other inputs and outputs. Loading is what costs (seconds
    for the cost model's 5,000 formulas), so one engine serves every question about one file.

    Given ``outputs``, the engine reads only the cells they depend on (for the model's results:
    a fifth of the workbook's formulas, not the tornado or the add-in's sheet), and answers
    questions about those outputs only; without, it reads the whole workbook.
    """

    def __init__(self, path: Path, inputs: Sequence[Ref] = (), outputs: Sequence[Ref] = ()) -> None:
        formulas = formulas_package()
        self.path = Path(path)
        self.inputs = list(inputs)
        self.outputs = list(outputs)
        book = self.path.name
        self._key = lambda ref: f"'[{book}]{ref[0].upper()}'!{ref[1].upper()}"
        model = formulas.ExcelModel()
        if self.outputs:  # the outputs' precedents only, found by following their references
            model.add_book(str(self.path))
            model.complete([self._key(r) for r in self.outputs])
        else:
            model.loads(str(self.path))
        self._model = model.finish()
        self._compiled: dict[tuple, Any] = {}
        self._solution: Any = None

    def _answerable(self, outputs: Sequence[Ref]) -> None:
        """An engine loaded for some outputs knows nothing of other cells: refuse, never guess."""
        if self.outputs:
            known = set(self.outputs)
            unknown = [ref for ref in outputs if ref not in known]
            if unknown:
                raise ValueError(
                    f"{self.path.name}: this engine was loaded for other cells than {unknown[:3]}"
                )

    def function(
        self, inputs: Sequence[Ref], outputs: Sequence[Ref]
    ) -> Callable[..., dict[Ref, Any]]:
        """The workbook as a function of the ``inputs`` cells' values, giving ``outputs``."""
        self._answerable(outputs)
        key = (tuple(inputs), tuple(outputs))
        if key not in self._compiled:
            self._compiled[key] = self._model.compile(
                inputs=[self._key(r) for r in inputs], outputs=[self._key(r) for r in outputs]
            )
        compiled = self._compiled[key]

        def call(*values: float) -> dict[Ref, Any]:
            results = compiled(*values)
            if len(outputs) == 1:  # formulas returns a lone output as itself, not in a tuple
                results = (results,)
            return {ref: _plain(v) for ref, v in zip(outputs, results, strict=True)}

        return call

    def evaluate(self, values: Sequence[float]) -> dict[Ref, Any]:
        """The outputs for these input values (in the order of ``inputs``)."""
        return self.function(self.inputs, self.outputs)(*values)

    def evaluate_as_saved(self, refs: Sequence[Ref] | None = None) -> dict[Ref, Any]:
        """The cells ``refs`` (the outputs by default) for the input values stored in the file."""
        refs = self.outputs if refs is None else refs
        self._answerable(refs)
        if self._solution is None:
            self._solution = self._model.calculate()
        return {ref: _plain(self._solution.get(self._key(ref))) for ref in refs}


def find_soffice() -> str | None:
    """The LibreOffice executable, or ``None`` when LibreOffice is not installed."""
    return shutil.which("soffice") or shutil.which("libreoffice")


RECALC_ALWAYS = """<?xml version="1.0" encoding="UTF-8"?>
<oor:items xmlns:oor="http://openoffice.org/2001/registry"
 xmlns:xs="http://www.w3.org/2001/XMLSchema" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
<item oor:path="/org.openoffice.Office.Calc/Formula/Load"><prop oor:name="OOXMLRecalcMode"
 oor:op="fuse"><value>0</value></prop></item>
<item oor:path="/org.openoffice.Office.Calc/Formula/Load"><prop oor:name="ODFRecalcMode"
 oor:op="fuse"><value>0</value></prop></item>
</oor:items>
"""


#: seconds LibreOffice or Gnumeric may take over one file (the default workbook: about 2)
TIMEOUT_PER_FILE = 60.0
#: the address space LibreOffice or Gnumeric may take, in bytes (the default workbook runs
#: in under 1.5 GB; a hostile file that would take more makes the program fail, not the machine)
MEMORY_LIMIT = 3 * 2**30

_FILTERS = {
    "xlsx": "xlsx:Calc MS Excel 2007 XML",
    "pdf": "pdf:calc_pdf_Export",
    "ods": "ods:calc8",
}


def recalculating_profile(folder: Path) -> Path:
    """``folder`` made a LibreOffice profile that recalculates every file on load."""
    user = Path(folder) / "user"
    user.mkdir(parents=True, exist_ok=True)
    (user / "registrymodifications.xcu").write_text(RECALC_ALWAYS, encoding="utf-8")
    return Path(folder)


def recalculation_command(
    soffice: str, profile: Path, outdir: Path, paths: Iterable[Path], to: str = "xlsx"
) -> list[str]:
    """The headless LibreOffice run, on ``profile`` (:func:`recalculating_profile`), that
    opens each of ``paths``, recalculates it and saves it as ``to`` in ``outdir``."""
    return [
        soffice,
        f"-env:UserInstallation={Path(profile).as_uri()}",
        "--headless",
        "--norestore",
        "--nologo",
        "--convert-to",
        _FILTERS[to],
        "--outdir",
        str(Path(outdir).resolve()),
        *map(str, paths),
    ]


def libreoffice_recalculate(
    paths: Iterable[Path],
    outdir: Path,
    timeout: float = TIMEOUT_PER_FILE,
    to: str = "xlsx",
    memory: int = MEMORY_LIMIT,
    started: Callable[[subprocess.Popen], None] | None = None,
) -> list[Path]:
    """Open each workbook in headless LibreOffice, recalculate everything, save it as ``to``.

    ``to`` is ``xlsx`` (the recalculated workbook), ``ods`` (as LibreOffice's own format) or
    ``pdf`` (its visible sheets, printed). LibreOffice gets ``timeout`` seconds a file; past
    that it is killed with every process it started (soffice.bin outlived its parent).
    It may take ``memory`` bytes of address space at most. ``started`` is given the process
    as soon as it runs (so another thread may stop it: :func:`stop_session`).
    The originals are not touched: the results go to ``outdir`` under the same names. A
    private LibreOffice profile forces recalculation on load (LibreOffice otherwise trusts the
    values cached in the file).
    """
    soffice = find_soffice()
    if soffice is None:
        raise LibreOfficeError("soffice was not found; install LibreOffice (libreoffice-calc)")
    paths = [Path(p).resolve() for p in paths]
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="photocost-lo-") as profile:
        command = recalculation_command(
            soffice, recalculating_profile(Path(profile)), outdir, paths, to
        )
        env = dict(os.environ, HOME=profile)
        done = _run_killable(
            command, env, timeout * max(1, len(paths)), LibreOfficeError, memory, started
        )
    results = [outdir / f"{p.stem}.{to}" for p in paths]
    missing = [p.name for p in results if not p.exists()]
    if done.returncode != 0 or missing:
        detail = (done.stderr or done.stdout).strip()[-500:]
        raise LibreOfficeError(f"did not convert {', '.join(missing) or 'the files'}: {detail}")
    return results


def _run_killable(
    command: list[str],
    env: dict | None,
    timeout: float,
    error: type[LibreOfficeError],
    memory: int = MEMORY_LIMIT,
    started: Callable[[subprocess.Popen], None] | None = None,
) -> subprocess.CompletedProcess:
    """Run ``command`` in a session of its own, within ``memory`` bytes of address space;
    past ``timeout`` kill the whole session. ``started`` is given the process once it runs."""

    def limit() -> None:  # in the child, before it runs the program
        resource.setrlimit(resource.RLIMIT_AS, (memory, memory))

    with subprocess.Popen(
        command,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
        start_new_session=True,
        preexec_fn=limit if memory and resource is not None else None,
    ) as process:
        if started is not None:
            started(process)
        try:
            stdout, stderr = process.communicate(timeout=timeout)
        except subprocess.TimeoutExpired:
            stop_session(process)
            process.communicate()
            raise error(f"no answer within {timeout:.0f} s; stopped") from None
    return subprocess.CompletedProcess(command, process.returncode, stdout, stderr)


def stop_session(process: subprocess.Popen) -> None:
    """Kill a process run by :func:`_run_killable` and every process it started (its session);
    one already gone is no error."""
    with contextlib.suppress(ProcessLookupError):
        os.killpg(process.pid, signal.SIGKILL)


def gnumeric_recalculate(path: Path, outdir: Path, timeout: float = TIMEOUT_PER_FILE) -> Path:
    """Recalculate a workbook with Gnumeric (``ssconvert --recalc``) into ``outdir``.

    A third, independent engine beside ``formulas`` and LibreOffice; the original is not
    touched.
    """
    ssconvert = shutil.which("ssconvert")
    if ssconvert is None:
        raise GnumericError("ssconvert was not found; install Gnumeric (gnumeric)")
    path, outdir = Path(path), Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    out = outdir / path.name
    done = _run_killable([ssconvert, "--recalc", str(path), str(out)], None, timeout, GnumericError)
    if done.returncode != 0 or not out.exists():
        raise GnumericError(f"did not convert {path.name}: {done.stderr.strip()[-500:]}")
    return out


def read_values(path: Path, refs: Iterable[Ref]) -> dict[Ref, Any]:
    """The cached values of ``refs`` in a saved workbook (as LibreOffice or Excel computed them),
    plain (:func:`_plain`: numbers as float, empty text as None, anything else as text); a
    cell of a sheet the file lacks, or beyond its last row, is None."""
    from .open_workbook import saved_values

    found = saved_values(Path(path).read_bytes(), refs, str(path))
    return {ref: _plain(found.get(ref)) for ref in refs}
