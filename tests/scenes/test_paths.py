"""scenes.paths: the one rule for which files a scene may name."""

import pytest
from meshgen.scenes.paths import Confinement, OutsideFolderError


def test_names_resolve_in_the_scene_folder(tmp_path):
    (tmp_path / "models").mkdir()
    rule = Confinement.beside(tmp_path / "scene.xml")
    assert rule.folder == tmp_path.resolve()
    resolved = rule.resolve("models/../models/a.3d", "model file")
    assert resolved.path == tmp_path.resolve() / "models" / "a.3d"
    assert resolved.warning is None


def test_backslashes_are_read_as_slashes_with_a_warning(tmp_path):
    resolved = Confinement.beside(tmp_path / "s.xml").resolve("textures\\a.png", "texture")
    assert resolved.path == tmp_path.resolve() / "textures" / "a.png"
    assert resolved.warning == (
        "texture 'textures\\\\a.png' uses backslashes; read as forward slashes")


@pytest.mark.parametrize("name", ["../a.3d", "/etc/hostname", "link/a.3d"])
def test_leaving_the_folder_is_refused_unless_allowed(tmp_path, name):
    (tmp_path / "scene").mkdir()
    (tmp_path / "scene" / "link").symlink_to(tmp_path)
    with pytest.raises(OutsideFolderError, match="is outside the scene's folder") as caught:
        Confinement.beside(tmp_path / "scene" / "s.xml").resolve(name, "model file")
    assert caught.value.file is None  # the reader adds file, line and element
    allowed = Confinement.beside(tmp_path / "scene" / "s.xml", allow_outside=True)
    path = allowed.resolve(name, "model file").path
    assert path.is_absolute() and not path.is_relative_to(tmp_path / "scene")
