"""The meshes of a scene's models: each model file loaded once, a missing one made from its
generator comment (with `generate_missing`) or refused.

Without a loader and without `generate_missing` no model file is opened (meshes stay None).
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from meshgen.scenes._xml import Element
from meshgen.scenes.generators import course_mesh, guess_primitive
from meshgen.scenes.model import Model
from meshgen.scenes.values import ElementReader

from meshgen.errors import MeshgenError
from meshgen.mesh import Mesh

MeshLoader = Callable[[Path], Mesh]
Generator = Callable[[list[str], Path], Mesh]


class ModelMeshes:
    """The meshes of one scene's model files, by resolved path (models naming the same file
    share one Mesh); errors and warnings go through `messages`."""

    def __init__(
        self,
        messages: ElementReader,
        loader: MeshLoader | None,
        generate_missing: bool,
        generator: Generator | None,
    ) -> None:
        self.messages = messages
        self.loader = loader
        self.generate_missing = generate_missing
        self.generator = generator or course_mesh
        self.meshes: dict[Path, Mesh | None] = {}
        self.generated: dict[Path, tuple[str, ...]] = {}

    def mesh(self, el: Element, model: Model) -> Mesh | None:
        """The mesh of `model` (its element `el`): loaded, shared, generated or None."""
        path = model.path
        assert path is not None
        if path in self.meshes:
            if model.generator and path in self.generated and self.generated[path] != (
                model.generator
            ):
                self.messages.warn(
                    el, f"{model.file!r} was already made by another generator call"
                )
            return self.meshes[path]
        if self.loader is None and not self.generate_missing:
            return None
        exists = path.is_file()
        mesh: Mesh | None
        if exists:
            mesh = self.loader(path) if self.loader is not None else None
        elif self.generate_missing and model.generator:
            mesh = self.generate(el, model)
        elif model.generator:
            raise self.messages.error(
                el,
                f"no such model file {model.file!r} (looked for {path}); the scene says how "
                f"to make it ('generator {' '.join(model.generator)}'): add --generate-missing "
                "to make it in memory (generate_missing=True), or write the files once with "
                "`meshgen build SCENE -o DIR --generate-missing`",
            )
        elif self.loader is None:
            mesh = None
        else:
            hint = (
                "; it has no generator comment to make it from" if self.generate_missing else ""
            )
            raise self.messages.error(
                el, f"no such model file {model.file!r} (looked for {path}){hint}"
            )
        self.meshes[path] = mesh
        return mesh

    def generate(self, el: Element, model: Model) -> Mesh:
        """Make the missing file of `model` from its generator comment."""
        assert model.generator is not None and model.path is not None
        args = list(model.generator)
        guess = guess_primitive(args, model.file)
        if guess is not None:
            self.messages.warn(
                el,
                f"generator comment 'generator {' '.join(args)}' names no primitive; "
                f"using {guess!r} from the file name {model.file!r}",
            )
            args = [guess, *args]
        try:
            mesh = self.generator(args, model.path)
        except MeshgenError as exc:
            raise self.messages.error(
                el, f"cannot make {model.file!r} from 'generator {' '.join(args)}': {exc}"
            ) from None
        self.generated[model.path] = model.generator
        return mesh.replace(name=model.path.stem)
