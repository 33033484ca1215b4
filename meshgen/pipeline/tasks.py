"""The three kinds of batch work, one input file each: convert, render a thumbnail, validate.

A task is a small frozen (picklable) value: what to do with one input and where the
output goes. meshgen.pipeline.batch plans the jobs and runs a task's `perform` on each
of them, in local worker processes or on a Dask cluster; this module knows nothing of
either. Every `perform` writes its outputs atomically and returns what it wrote.
"""

from __future__ import annotations

import hashlib
import json
import threading
from concurrent.futures import ThreadPoolExecutor
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, ClassVar

from meshgen.errors import MeshgenError, ParameterError
from meshgen.fileio import atomic_output, require_file
from meshgen.pipeline.convert import Options, Outcome, convert_file
from meshgen.pipeline.inputs import is_scene_file, read_mesh_file, read_scene_file
from meshgen.pipeline.validate import ValidateOptions, validate_files


@dataclass
class Performed:
    """What one task did to one input: the files written, and what it found on the way."""

    outputs: list[Path]
    outcome: Outcome | None = None
    #: {"errors": n, "warnings": n, "codes": {code: count}} when the input was validated
    validation: dict | None = None


def _fingerprint(kind: str, settings: dict) -> str:
    """A short stable digest of a task's settings (a manifest entry is reused only when they
    are the same: a thumbnail of another size is not the one asked for)."""
    text = json.dumps({"kind": kind, **settings}, sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


@dataclass(frozen=True)
class ConvertTask:
    """`meshgen convert`: each input to OUTDIR/<name>.<to_format> (convert_file)."""

    options: Options
    kind = "convert"
    done = "converted"

    def check(self) -> ConvertTask:
        """Refuse impossible options before any file is read (ParameterError), a --to
        that names a picture among them (each job would fail alike)."""
        self.options.check()
        if self.options.to_format:
            from meshgen.exporters import registry  # (the table only: no format imported)

            for name in sorted(registry.WRITE_ONLY):
                if self.extension in registry.BUILT_IN[name][1]:
                    raise ParameterError(
                        f"--to {self.options.to_format}: {name.upper()} is a picture, not a "
                        "mesh or scene format; `meshgen render IN... -o OUTDIR` draws "
                        "thumbnails")
        return self

    @property
    def extension(self) -> str:
        """The suffix of the outputs planned (each job's target suffix picks the format)."""
        if not self.options.to_format:
            raise ParameterError("a batch needs --to EXT for its outputs")
        return "." + str(self.options.to_format).lower().lstrip(".")

    def settings(self) -> str:
        """Digest of what changes the output (see _fingerprint)."""
        return _fingerprint(self.kind, asdict(self.options))

    def preload(self) -> list[str]:
        """Modules every worker needs (imported once in a parent that forks its workers)."""
        names = ["meshgen.exporters", "meshgen.ops"]
        if self.options.repair:
            names += ["pymeshlab", "trimesh", "meshgen.validation"]
        if self.options.unwrap:
            names.append("xatlas")
        if self.options.draco:
            names.append("DracoPy")
        return names

    def perform(self, source: Path, target: Path) -> Performed:
        """Convert one file."""
        outcome = convert_file(source, target, self.options)
        validation = None
        if outcome.reports:  # --repair: what the mesh has after it
            last = outcome.reports[-1]
            validation = {"errors": last.errors, "warnings": last.warnings,
                          "codes": {code: count for code, _, count in last.findings}}
        return Performed(list(outcome.written), outcome, validation)


# -- render ----------------------------------------------------------------------------------

#: one thread per process does all OpenGL work: a context is current in the thread that made
#: it, and a Dask worker runs its tasks in a pool of threads
_GL_THREAD: list[ThreadPoolExecutor] = []
_GL_LOCK = threading.Lock()


def _in_gl_thread(fn: Any, *args: Any, **kwargs: Any) -> Any:
    if threading.current_thread() is threading.main_thread():
        return fn(*args, **kwargs)
    with _GL_LOCK:
        if not _GL_THREAD:
            _GL_THREAD.append(ThreadPoolExecutor(1, thread_name_prefix="meshgen-gl"))
    return _GL_THREAD[0].submit(fn, *args, **kwargs).result()


@dataclass(frozen=True)
class RenderTask:
    """`meshgen render -o OUTDIR`: one PNG thumbnail per input, seen by the framing camera
    (exporters/_framing.py) unless a scene has a camera of its own."""

    #: its workers draw with OpenGL (meshgen.pipeline.batch starts them fresh, not forked)
    uses_gl: ClassVar[bool] = True
    size: tuple[int, int] = (256, 256)
    background: tuple[float, ...] | str = "black"
    wireframe: bool = False
    axes: bool = False
    platform: str | None = None
    allow_outside: bool = False
    generate_missing: bool = False
    kind = "render"
    done = "rendered"
    extension = ".png"

    def check(self) -> RenderTask:
        """Refuse impossible settings before any file is read (ParameterError)."""
        from meshgen.exporters.preview import parse_color, parse_size

        parse_size(f"{self.size[0]}x{self.size[1]}")
        parse_color(self.background)
        return self

    def settings(self) -> str:
        """Digest of what changes the output (see _fingerprint)."""
        return _fingerprint(self.kind, asdict(self))

    def preload(self) -> list[str]:
        """Modules every worker needs (no OpenGL: a context must not be made before a fork)."""
        return ["meshgen.exporters"]

    def perform(self, source: Path, target: Path) -> Performed:
        """Render one input to a PNG."""
        from meshgen.exporters import preview

        require_file(source)
        if is_scene_file(source):
            subject = read_scene_file(source, allow_outside=self.allow_outside,
                                      generate_missing=self.generate_missing)
        else:
            subject = read_mesh_file(source, allow_outside=self.allow_outside)
        _in_gl_thread(preview.write_png, subject, target, size=self.size,
                      background=preview.parse_color(self.background),
                      wireframe=self.wireframe, axes=self.axes, platform=self.platform)
        return Performed([target])


# -- validate --------------------------------------------------------------------------------


class UnreadableInputError(MeshgenError):
    """A validated input that could not be read: its job fails with the reader's message,
    and counts as the one UNREADABLE error a report of it would hold."""

    @staticmethod
    def counts() -> dict:
        """The counts of such a job ({"errors", "warnings", "codes"}), as a report's."""
        return {"errors": 1, "warnings": 0, "codes": {"UNREADABLE": 1}}


@dataclass(frozen=True)
class ValidateTask:
    """`meshgen validate -o OUTDIR`: one JSON report per input (meshgen.pipeline.validate)."""

    options: ValidateOptions = field(default_factory=ValidateOptions)
    kind = "validate"
    done = "validated"
    extension = ".json"

    def check(self) -> ValidateTask:
        """Refuse impossible settings before any file is read (ParameterError)."""
        self.options.check()
        return self

    def settings(self) -> str:
        """Digest of what changes the output (see _fingerprint)."""
        return _fingerprint(self.kind, asdict(self.options))

    def preload(self) -> list[str]:
        """Modules every worker needs."""
        return ["meshgen.exporters", "meshgen.validation"]

    def perform(self, source: Path, target: Path) -> Performed:
        """Validate one input and write its report as JSON (none for an unreadable input:
        it fails, with the reader's message)."""
        report = validate_files([source], self.options)
        for section in report.meshes:
            if not section.readable:
                raise UnreadableInputError(section.findings[0].message)
        with atomic_output(target, "w", encoding="utf-8") as handle:
            handle.write(report.to_json())
        codes: dict[str, int] = {}
        for section in report.meshes:
            for finding in section.findings:
                codes[finding.code] = codes.get(finding.code, 0) + int(finding.count)
        return Performed([target], validation={"errors": int(report.errors),
                                               "warnings": int(report.warnings),
                                               "codes": codes})


Task = ConvertTask | RenderTask | ValidateTask
