"""Which files a scene may name: paths resolved in the scene's folder and confined to it.

One rule for model files and textures alike: a name is read with forward slashes (a
backslash counts as one, with a warning), relative to the scene's folder, symlinks
followed; the file it names must lie inside that folder unless the caller allows
outside paths. `Confinement.resolve` is the whole API.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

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

    def resolve(self, name: str, what: str) -> Resolved:
        """The file `name` stands for; OutsideFolderError when it leaves the folder unallowed.

        `what` ("model file", "texture") starts the messages.
        """
        warning = None
        if "\\" in name:
            warning = f"{what} {name!r} uses backslashes; read as forward slashes"
            name = name.replace("\\", "/")
        target = Path(name)
        if not target.is_absolute():
            target = self.folder / target
        target = target.resolve()
        if not self.allow_outside and not target.is_relative_to(self.folder):
            raise OutsideFolderError(
                f"{what} {name!r} is outside the scene's folder {self.folder}; allow it "
                "with --allow-outside (allow_outside=True) if you trust this scene"
            )
        return Resolved(target, warning)
