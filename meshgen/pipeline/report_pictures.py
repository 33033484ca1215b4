"""The HTML report's pictures: each mesh with its findings drawn where they are.

For a section whose mesh has errors or warnings with drawable elements
(`validation.highlights`): an overview from the usual framing camera, then one close-up
per code, aimed at that code's elements; each with the elements drawn over the render
and a legend (colour, code, count) below it. A mesh without such findings gets the one
wireframe picture it always had. Notes (information findings, such as a sphere's UV
seam) are not drawn: they are not defects, and they would bury the ones that are.

A model of a scene is drawn where the scene places it at t = 0, among the scene's other
models, with its findings on every placement.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from meshgen.exporters._compositing import draw_marks, png_bytes, with_legend
from meshgen.exporters._framing import framing_camera
from meshgen.exporters.preview import Previewer
from meshgen.mesh import Mesh
from meshgen.scenes.model import Scene
from meshgen.scenes.transforms import FrameState
from meshgen.validation.highlights import Highlight, Occluders, View, close_up_codes, placed
from meshgen.validation.report import MeshReport, Picture, Report

#: pixel size of the rendered part of each picture (the legend strip goes below it)
PICTURE_SIZE = (360, 270)
#: the pictures' background: dark, so the marks' bright colours stand out
BACKGROUND = "#20252d"

#: what a section is drawn from: its mesh alone, or (the scene, the model's mesh)
Subject = Mesh | tuple[Scene, Mesh]
Progress = Callable[[int, int, str], None]


def drawn(found: Sequence[Highlight] | None) -> list[Highlight]:
    """The highlights the pictures draw: errors and warnings with something to draw."""
    return close_up_codes(found or [])


def _picture(previewer: Previewer, marks: Sequence[Highlight], caption: str,
             code: str | None) -> Picture:
    frame = previewer.render(0.0)
    pixels = draw_marks(frame.color, frame.depth, previewer.camera, marks)
    pixels = with_legend(pixels, [(h.color, h.label) for h in marks])
    return Picture(png=png_bytes(pixels), caption=caption, code=code,
                   view=View.of(previewer.camera))


#: close-ups whose views are this close (target apart by this fraction of the viewing
#: distance, directions within about 18 degrees) are one picture
SAME_VIEW = 0.2
SAME_DIRECTION = 0.95


def close_ups(marks: Sequence[Highlight]) -> list[list[Highlight]]:
    """The highlights with a view, grouped where their views show the same place.

    One flipped triangle is three findings (its edges, its vertex normals, its texture
    winding) aimed at the same spot: they share one close-up.
    """
    groups: list[list[Highlight]] = []
    for mark in marks:
        if mark.view is None:
            continue
        for group in groups:
            if _same_view(group[0], mark):
                group.append(mark)
                break
        else:
            groups.append([mark])
    return groups


def _same_view(a: Highlight, b: Highlight) -> bool:
    ta, tb = np.asarray(a.view.target), np.asarray(b.view.target)
    da, db = np.asarray(a.view.eye) - ta, np.asarray(b.view.eye) - tb
    distance = max(float(np.linalg.norm(da)), float(np.linalg.norm(db)), 1e-30)
    facing = float(np.dot(da, db)) / max(float(np.linalg.norm(da) * np.linalg.norm(db)), 1e-30)
    return float(np.linalg.norm(ta - tb)) <= SAME_VIEW * distance and facing >= SAME_DIRECTION


def pictures(previewer: Previewer, marks: Sequence[Highlight]) -> list[Picture]:
    """The overview (the previewer's camera), then a close-up per code (or group of codes
    seen from the same place) with a view."""
    shots = [_picture(previewer, marks, "overview: the findings drawn on the whole mesh", None)]
    overview = previewer.camera
    for group in close_ups(marks):
        previewer.look_through(group[0].view.camera())
        caption = "close-up: " + ", ".join(h.label for h in group)
        shots.append(_picture(previewer, marks, caption, " ".join(h.code for h in group)))
    previewer.look_through(overview)
    return shots


def _placements(scene: Scene, mesh: Mesh) -> list[np.ndarray]:
    """World matrices at t = 0 of every model of `scene` showing `mesh`."""
    worlds = scene.world_matrices(0.0, FrameState())
    index = {id(node): i for i, node in enumerate(scene.nodes())}
    return [worlds[index[id(node)]] for node, model in scene.models() if model.mesh is mesh]


def _occluders(scene: Scene) -> Occluders:
    """The scene's triangles where they are at t = 0."""
    worlds = scene.world_matrices(0.0, FrameState())
    index = {id(node): i for i, node in enumerate(scene.nodes())}
    parts = []
    for node, model in scene.models():
        if model.mesh is None or model.mesh.triangle_count == 0:
            continue
        m = worlds[index[id(node)]]
        pos = model.mesh.positions.astype(np.float64) @ m[:3, :3].T + m[:3, 3]
        parts.append((pos, model.mesh.triangles))
    return Occluders.joined(parts)


def section_pictures(section: MeshReport, subject: Subject, *,
                     size: tuple[int, int] = PICTURE_SIZE,
                     scene_cache: dict[int, Any] | None = None) -> list[Picture]:
    """The pictures of one report section (see the module docstring)."""
    marks = drawn(section.highlights)
    if isinstance(subject, tuple):
        scene, mesh = subject
        cache = scene_cache if scene_cache is not None else {}
        if id(scene) not in cache:
            cache[id(scene)] = (_occluders(scene), Previewer(
                scene, size=size, wireframe=True, background=BACKGROUND,
                camera=framing_camera(scene, size[0] / size[1])))
        occluders, previewer = cache[id(scene)]
        marks = placed([(marks, m) for m in _placements(scene, mesh)], occluders)
        caption = "the scene at t = 0"
    else:
        previewer = Previewer(subject, size=size, wireframe=True, background=BACKGROUND)
        caption = "the mesh"
    if not marks:
        frame = previewer.render(0.0)
        return [Picture(png=frame.png_bytes(), caption=f"{caption}: no findings to draw",
                        view=View.of(previewer.camera))]
    return pictures(previewer, marks)


def add_pictures(report: Report, subjects: Sequence[Subject], *,
                 size: tuple[int, int] = PICTURE_SIZE,
                 progress: Progress | None = None) -> Report:
    """Give every section of `report` its pictures (subjects: one per section, in order).

    The sections must have been validated with highlight=True for their findings to be
    drawn; without highlights a section gets the plain picture.
    """
    cache: dict[int, Any] = {}
    for i, (section, subject) in enumerate(zip(report.meshes, subjects, strict=True)):
        if progress is not None:
            progress(i, len(report.meshes), section.name)
        section.pictures = section_pictures(section, subject, size=size, scene_cache=cache)
    return report
