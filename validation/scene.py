"""`validate_scene`: every distinct mesh of a scene checked into one report, a section each."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

from meshgen.validation.report import Progress, Report, validate_meshes

#: course generator calls whose surfaces are open (boundary edges expected)
OPEN_GENERATORS = {"plane", "patch", "bezier"}


def expectation(model: Any) -> str:
    """"open" for a model made by an open primitive (plane, Bezier patches), else "closed"."""
    call = getattr(model, "generator", None) or ()
    if call and (call[0].lower() in OPEN_GENERATORS
                 or any("open" in str(token).lower() for token in call[1:])):
        return "open"
    return "closed"


def recorded_expectation(model: Any) -> str:
    """The model's own `expect=` from its scene, else `expectation(model)`."""
    return getattr(model, "expect", None) or expectation(model)


def checked_known(scene: Any, model: Any) -> tuple[str, ...]:
    """The model's `known=` codes; a code validation does not have is an error naming the scene."""
    from meshgen.validation.findings import CODES

    from meshgen.errors import MeshgenError

    known = tuple(getattr(model, "known", ()))
    unknown = [code for code in known if code not in CODES]
    if unknown:
        raise MeshgenError(f"model {model.file}: known= names no validation code "
                           f"{', '.join(unknown)}; known codes: {', '.join(CODES)}",
                           file=scene.path)
    return known


def scene_models(scene: Any) -> list[Any]:
    """The models of `scene` with a loaded mesh, the first of each distinct mesh."""
    chosen: dict[int, Any] = {}
    for _, model in scene.models():
        if model.mesh is not None and id(model.mesh) not in chosen:
            chosen[id(model.mesh)] = model
    return list(chosen.values())


def validate_scene(
    scene: Any,
    expect: str | Mapping[str, str] | Callable[[Any], str] | None = None,
    *,
    images: Mapping[str, bytes] | None = None,
    tolerance: float | None = None,
    progress: Progress | None = None,
    **thresholds: float,
) -> Report:
    """Check each distinct loaded mesh of `scene` (a scenes.Scene); models share sections.

    A section is named by the model's file as the scene writes it. expect: one
    expectation for all, a {file: expectation} mapping, or a function of the Model;
    by default the model's own `expect=` in the scene, else `expectation(model)`. Codes a
    model's `known=` lists are reported as notes (validation.report.validate_mesh).
    images: {file: PNG bytes} for the HTML page.
    Models whose mesh was not loaded are left out.
    """
    models = scene_models(scene)
    known = [checked_known(scene, model) for model in models]

    def expected(model: Any) -> str:
        if expect is None:
            return recorded_expectation(model)
        if isinstance(expect, str):
            return expect
        if isinstance(expect, Mapping):
            return expect.get(model.file, recorded_expectation(model))
        return expect(model)

    return validate_meshes(
        [(model.file, model.mesh) for model in models],
        [expected(model) for model in models],
        sources=[str(model.path) if model.path else model.file for model in models],
        images=[(images or {}).get(model.file) for model in models],
        tolerance=tolerance,
        progress=progress,
        known=known,
        **thresholds,
    )
