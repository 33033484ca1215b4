"""Which files a scene may name: meshgen.confine's one rule, with the scene's wording.

A name is read with forward slashes (a backslash counts as one, with a warning), relative
to the scene's folder (or to a model file's folder, for a generator comment's `.patch`
file), symlinks followed; the file it names must lie inside the scene's folder unless the
caller allows outside paths. meshgen.confine decides (the same rule every reader keeps);
this module only words its refusals for a scene, leaving file and element to the reader.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

from meshgen import confine
from meshgen.errors import MeshgenError


class OutsideFolderError(MeshgenError):
    """A name resolves outside the confining folder (the caller adds file and element)."""


@dataclass(frozen=True)
class Resolved:
    """A resolved name: the absolute path, and a warning about how it was written, if any."""

    path: Path
    warning: str | None = None


@dataclass(frozen=True)
class Confinement:
    """The folder a scene's names are resolved in, and whether they may leave it."""

    folder: Path
    allow_outside: bool = False

    @classmethod
    def beside(cls, file: Path, allow_outside: bool = False) -> Confinement:
        """The confinement of the names in `file`: the folder it is in (resolved)."""
        return cls(Path(file).parent.resolve(), allow_outside)

    def resolve(self, name: str, what: str, base: Path | None = None) -> Resolved:
        """The file `name` stands for; OutsideFolderError when it leaves the folder unallowed.

        `what` ("model file", "texture") starts the messages; `base` is the folder a
        relative name starts in when that is not the scene's (it must be inside it).
        """
        warning = None
        if "\\" in name:
            warning = f"{what} {name!r} uses backslashes; read as forward slashes"
            name = name.replace("\\", "/")
        reference = name
        if base is not None and not Path(name).is_absolute():
            reference = os.path.relpath(Path(base) / name, self.folder)
        reference = reference.replace("%", "%25")  # a scene names files, not URIs
        rule = confine.Confinement(self.folder / "scene", self.allow_outside)
        try:
            target = rule.resolve(reference, what)
        except confine.OutsideError:
            raise OutsideFolderError(
                f"{what} {confine.shorten(name)} is outside the scene's folder {self.folder}; "
                "allow it with --allow-outside (allow_outside=True) if you trust this scene"
            ) from None
        except MeshgenError as exc:
            raise MeshgenError(exc.message) from None
        return Resolved(target, warning)


def place(path: Path, folder: Path | None, out: Path, used: dict[Path, Path],
          suffix: str | None = None) -> Path:
    """Where a file of a scene read from `folder` goes when the scene is put in `out`: its
    place relative to `folder` when it is inside it (so `textures/` stays `textures/`),
    else its bare name; with `suffix` (".3d") under that suffix; made unique against the
    places taken so far (`name_2.ext`, ...; letter case ignored). `used` maps the files
    placed so far to their places, and gets this one."""
    if path in used:
        return used[path]
    inside = folder is not None and path.is_relative_to(folder)
    target = out / (path.relative_to(folder) if inside else path.name)
    if suffix is not None:
        target = target.with_suffix(suffix)
    taken = {p.as_posix().lower() for p in used.values()}
    base, k = target, 1
    while target.as_posix().lower() in taken:
        k += 1
        target = base.with_name(f"{base.stem}_{k}{base.suffix}")
    used[path] = target
    return target
