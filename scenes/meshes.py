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

from meshgen.confine import check_regular, shorten
from meshgen.errors import MeshgenError
from meshgen.mesh import Mesh

MeshLoader = Callable[[Path], Mesh]
Generator = Callable[[list[str], Path], Mesh]
#: how the reader resolves a name a scene gives: (element, name, what, base folder) -> path
Resolver = Callable[[Element, str, str, "Path | None"], Path]

#: the primitives whose first generator argument is a file (a `.patch`)
_FILE_PRIMITIVES = ("patch", "bezier")


class ModelMeshes:
    """The meshes of one scene's model files, by resolved path (models naming the same file
    share one Mesh); errors and warnings go through `messages`."""

    def __init__(
        self,
        messages: ElementReader,
        loader: MeshLoader | None,
        generate_missing: bool,
        generator: Generator | None,
        resolve: Resolver | None = None,
    ) -> None:
        self.messages = messages
        self.resolve = resolve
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
        if not exists and path.exists():
            try:
                check_regular(path, f"model file {shorten(model.file)}")
            except MeshgenError as exc:
                raise self.messages.error(el, exc.message) from None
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
        if args[0].lower() in _FILE_PRIMITIVES and len(args) == 3 and self.resolve is not None:
            args[1] = str(self.patch_file(el, args[1], model.path.parent))
        try:
            mesh = self.generator(args, model.path)
        except MeshgenError as exc:
            raise self.messages.error(
                el, f"cannot make {model.file!r} from 'generator {' '.join(args)}': {exc}"
            ) from None
        self.generated[model.path] = model.generator
        return mesh.replace(name=model.path.stem)

    def patch_file(self, el: Element, name: str, base: Path) -> Path:
        """The `.patch` file a generator comment names, relative to the model file's folder
        and confined to the scene's like any name in it; only a regular file (or a missing
        `teapot.patch`, which means the shipped teapot) is passed on."""
        assert self.resolve is not None
        path = self.resolve(el, name, "patch file", base)
        if path.exists():
            try:
                check_regular(path, f"patch file {shorten(name)}")
            except MeshgenError as exc:
                raise self.messages.error(el, exc.message) from None
        return path
