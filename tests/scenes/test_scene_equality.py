"""Read, write, read gives an equal scene with `==` (the README's promise), in both dialects."""

from __future__ import annotations

import shutil

import pytest
from meshgen.scenes import demos, read_scene, write_scene_xml

WORLD = """<world>
  <camera><position x="0" y="0" z="5" /><lookAt x="0" y="0" z="0" /></camera>
  <group>
    <transform><translate x="1" y="0" z="0" /></transform>
    <models><model file="m.3d"><color><diffuse R="255" G="0" B="0" /></color></model></models>
  </group>
</world>
"""


@pytest.mark.parametrize("name", ["solar_system", "teapot"])
def test_read_write_read_is_equal(name, tmp_path):
    source = demos.path(name)
    copy = tmp_path / source.name
    shutil.copyfile(source, copy)
    first = read_scene(copy, mesh_loader=None)
    again = tmp_path / "again.xml"
    write_scene_xml(first, again)
    second = read_scene(again, mesh_loader=None)
    assert first.path != second.path
    assert second == first


def test_a_world_file_written_as_a_scene_file_is_equal(tmp_path):
    path = tmp_path / "w.xml"
    path.write_text(WORLD)
    first = read_scene(path, mesh_loader=None)
    again = tmp_path / "again.xml"
    write_scene_xml(first, again)
    second = read_scene(again, mesh_loader=None)
    assert (first.dialect, second.dialect) == ("world", "scene")
    assert second == first
    second.root.children[0].transforms.clear()
    assert second != first  # what is drawn still counts
