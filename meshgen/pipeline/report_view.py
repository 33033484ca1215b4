"""The HTML report's interactive 3D view: each section's data, a scene's models placed.

A mesh file's section gets a view of its mesh with its highlights. The models of one
scene share one view, in the first of their sections: the whole scene where it is at
t = 0, each model's findings on every placement of its mesh (moved and aimed again as
the pictures do, `meshgen.pipeline.report_pictures`), so that a row of any of those
sections frames its elements in place. A view over `interactive.TRIANGLE_LIMIT` drawn
triangles is left out with a note (the pictures show the mesh).
"""

from __future__ import annotations

from collections.abc import Sequence

from meshgen.pipeline.convert import flatten_scene
from meshgen.pipeline.report_pictures import Subject, _occluders, _placements
from meshgen.validation import interactive
from meshgen.validation.highlights import placed
from meshgen.validation.report import Report


def add_views(report: Report, subjects: Sequence[Subject], *, start: int = 0) -> Report:
    """Give every section of `report` its 3D view (subjects: one per section, in order).

    The sections must have been validated with highlight=True for their findings to be
    drawn in the view; without highlights the view shows the surface alone. `start`: the
    place of the report's first section in the page it will join (a scene model's section
    names the section holding its scene's view by that place).
    """
    scenes: dict[int, list[int]] = {}
    for i, (section, subject) in enumerate(zip(report.meshes, subjects, strict=True)):
        if isinstance(subject, tuple):
            scenes.setdefault(id(subject[0]), []).append(i)
            continue
        if subject.triangle_count > interactive.TRIANGLE_LIMIT:
            section.view = {"omitted": subject.triangle_count}
            continue
        section.view = interactive.view_data(subject.positions, subject.triangles,
                                             {i: section.highlights or []})
    for members in scenes.values():
        scene = subjects[members[0]][0]
        first = report.meshes[members[0]]
        for i in members[1:]:
            report.meshes[i].view = {"in": start + members[0]}
        surface = flatten_scene(scene)
        if surface.triangle_count > interactive.TRIANGLE_LIMIT:
            first.view = {"omitted": surface.triangle_count}
            continue
        occluders = _occluders(scene)
        groups = {}
        for i in members:
            section, mesh = report.meshes[i], subjects[i][1]
            groups[i] = placed([(section.highlights or [], m) for m in _placements(scene, mesh)],
                               occluders)
        first.view = interactive.view_data(
            surface.positions, surface.triangles, groups,
            caption="The whole scene at t = 0: each model's findings where the scene places it.")
    return report
