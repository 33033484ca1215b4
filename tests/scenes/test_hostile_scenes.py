"""Hostile scenes: generator comments, model files and textures the scene must not trust."""

import io
import os
import struct
import zlib

import pytest
from meshgen.scenes import read_scene

from meshgen import shapes
from meshgen.errors import MeshgenError


def _loader(path):
    return shapes.cube(1.0)


def _patch_scene(write_xml, patch: str):
    return write_xml("<scene>\n<models>\n<model file='teapot.3d'/>"
                     f" <!-- generator patch {patch} 2 teapot.3d -->\n</models>\n</scene>",
                     name="scene/scene.xml")


@pytest.mark.parametrize("patch", ["../../elsewhere/teapot.patch", "/etc/passwd"])
def test_a_generator_comment_naming_a_patch_outside_is_refused(write_xml, tmp_path, patch):
    path = _patch_scene(write_xml, patch)
    with pytest.raises(MeshgenError) as caught:
        read_scene(path, mesh_loader=_loader, generate_missing=True)
    text = str(caught.value)
    assert text.startswith(f"{path}:3 <model>: patch file {patch!r} is outside the scene's")
    assert "--allow-outside" in text and "root:" not in text


def test_the_patch_rule_is_lifted_only_by_allow_outside(write_xml, tmp_path):
    from meshgen.bezier import teapot

    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    path = _patch_scene(write_xml, "../elsewhere/teapot.patch")
    calls = []

    def generator(args, target):
        calls.append(args)
        return teapot(2)

    read_scene(path, mesh_loader=_loader, generate_missing=True, generator=generator,
               allow_outside=True)
    assert calls == [["patch", str(elsewhere.resolve() / "teapot.patch"), "2"]]


def test_a_patch_inside_the_folder_is_resolved_beside_the_model(write_xml, tmp_path):
    path = write_xml("<scene><models><model file='m/teapot.3d'/>"
                     " <!-- generator patch t.patch 2 m/teapot.3d --></models></scene>",
                     name="scene/scene.xml")
    calls = []

    def generator(args, target):
        calls.append(args)
        return shapes.cube(1.0)

    read_scene(path, mesh_loader=_loader, generate_missing=True, generator=generator)
    assert calls == [["patch", str(tmp_path.resolve() / "scene" / "m" / "t.patch"), "2"]]


def test_a_patch_file_that_is_a_fifo_is_named(write_xml, tmp_path):
    path = _patch_scene(write_xml, "pipe.patch")
    os.mkfifo(tmp_path / "scene" / "pipe.patch")
    with pytest.raises(MeshgenError, match=r":3 <model>: patch file 'pipe.patch' is a FIFO"):
        read_scene(path, mesh_loader=_loader, generate_missing=True)


@pytest.mark.parametrize("kind", ["FIFO", "folder"])
def test_a_model_file_that_is_no_regular_file_is_named(write_xml, tmp_path, kind):
    target = tmp_path / "m.3d"
    os.mkfifo(target) if kind == "FIFO" else target.mkdir()
    path = write_xml("<scene>\n<models>\n<model file='m.3d'/>\n</models>\n</scene>")
    with pytest.raises(MeshgenError) as caught:
        read_scene(path, mesh_loader=_loader)
    assert f":3 <model>: model file 'm.3d' is a {kind}" in str(caught.value)
    assert "no such model file" not in str(caught.value)


def test_a_texture_that_is_a_fifo_is_named_not_missing(write_xml, tmp_path):
    (tmp_path / "a.3d").write_bytes(b"")
    os.mkfifo(tmp_path / "t.png")
    path = write_xml("<scene>\n<models>\n<model file='a.3d' texture='t.png'/>\n</models>\n"
                     "</scene>")
    for policy in ("error", "warn"):
        with pytest.raises(MeshgenError, match=r":3 <model>: texture 't.png' is a FIFO"):
            read_scene(path, mesh_loader=_loader, missing_textures=policy)


def _png() -> bytes:
    from PIL import Image

    buffer = io.BytesIO()
    Image.effect_noise((64, 64), 40).convert("RGB").save(buffer, "PNG")
    return buffer.getvalue()


def _corrupt_pixels(png: bytes) -> bytes:
    """The PNG with its compressed pixels garbled but every chunk CRC right (a check of the
    chunks alone passes it; only decoding the pixels finds it)."""
    at = png.index(b"IDAT") - 4
    size = struct.unpack(">I", png[at:at + 4])[0]
    data = bytearray(png[at + 8:at + 8 + size])
    data[10:40] = bytes(30)
    chunk = b"IDAT" + bytes(data)
    fixed = struct.pack(">I", size) + chunk + struct.pack(">I", zlib.crc32(chunk))
    return png[:at] + fixed + png[at + 12 + size:]


@pytest.mark.parametrize("damage", ["truncated", "garbled pixels"])
def test_a_corrupt_png_texture_fails_when_the_scene_is_read(write_xml, tmp_path, damage):
    whole = _png()
    bad = whole[: len(whole) // 2] if damage == "truncated" else _corrupt_pixels(whole)
    (tmp_path / "a.3d").write_bytes(b"")
    (tmp_path / "t.png").write_bytes(bad)
    path = write_xml("<scene>\n<models>\n<model file='a.3d' texture='t.png'/>\n</models>\n"
                     "</scene>")
    with pytest.raises(MeshgenError, match=r":3 <model>: texture 't.png' is not a readable"):
        read_scene(path, mesh_loader=_loader)
    (tmp_path / "t.png").write_bytes(whole)
    read_scene(path, mesh_loader=_loader)  # the whole image is accepted
