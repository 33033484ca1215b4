""".gltf outputs written at the same time into one folder (a batch with -j N, threads, two
commands): each names its own images and buffer, never another writer's file of other
bytes, and shares a file only when it holds the same bytes.

The race: a writer chooses its file names while it builds its document, from what the
folder holds then, and writes the files afterwards; another writer that places a file
under the same name in between must not end up with its picture (or buffer) replaced,
nor leave the first one pointing at it. `_interleaved` runs a whole second export at
exactly that moment, so the tests below do not depend on timing.
"""

from __future__ import annotations

import io
import json
import os
import re
import subprocess
import sys
import threading
from pathlib import Path
from urllib.parse import unquote

import pytest
from meshgen.exporters import gltf
from meshgen.scenes import Model, Node, Scale, Scene
from PIL import Image

from meshgen.errors import MeshgenError
from meshgen.shapes import box, cube

TEMPORARY = re.compile(r"^\..*\.tmp(\.\w+)?$")


def _png(colour: tuple[int, int, int], size: int = 4) -> bytes:
    out = io.BytesIO()
    Image.new("RGB", (size, size), colour).save(out, format="PNG")
    return out.getvalue()


def _texture(folder: Path, colour: tuple[int, int, int], name: str = "w.png") -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / name
    path.write_bytes(_png(colour))
    return path


def _scene(texture: Path, size: float = 1.0) -> Scene:
    return Scene(root=Node("scene", children=[
        Node("a", models=[Model("box.3d", box(size), texture=texture)])
    ]))


def _images(path: Path) -> list[str]:
    return [unquote(i["uri"]) for i in json.loads(path.read_text()).get("images", [])]


def _buffer(path: Path) -> dict:
    (buffer,) = json.loads(path.read_text())["buffers"]
    return buffer


def _check(path: Path, *textures: Path) -> None:
    """The .gltf at `path` names image files beside it that hold its textures' bytes, and a
    buffer of the length it says."""
    names = _images(path)
    assert [(path.parent / n).read_bytes() for n in names] == [t.read_bytes() for t in textures]
    buffer = _buffer(path)
    assert (path.parent / unquote(buffer["uri"])).stat().st_size == buffer["byteLength"]


def _files(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir())


def _interleaved(monkeypatch: pytest.MonkeyPatch, first, second) -> None:
    """Run `first()`, and all of `second()` after `first` has named its files (its
    document is built) but before it has written any of them."""
    real = gltf.scene_document
    done: list[bool] = []

    def built_then_other(*args, **kwargs):
        document = real(*args, **kwargs)
        if not done:
            done.append(True)
            second()
        return document

    monkeypatch.setattr(gltf, "scene_document", built_then_other)
    first()
    assert done


@pytest.fixture
def two(tmp_path):
    """Two different pictures, both named w.png, and an empty output folder."""
    out = tmp_path / "out"
    out.mkdir()
    return (_texture(tmp_path / "a", (255, 0, 0)), _texture(tmp_path / "b", (0, 0, 255)), out)


def test_a_name_taken_while_the_document_was_built_is_not_shared_or_replaced(monkeypatch, two):
    red, blue, out = two
    _interleaved(monkeypatch,
                 lambda: gltf.write_scene(_scene(red), out / "one.gltf"),
                 lambda: gltf.write_scene(_scene(blue), out / "two.gltf"))
    _check(out / "one.gltf", red)
    _check(out / "two.gltf", blue)
    assert _images(out / "two.gltf") == ["w.png"]  # the first in place keeps the plain name
    assert _images(out / "one.gltf") == ["w_1.png"]
    assert _files(out) == ["one.bin", "one.gltf", "two.bin", "two.gltf", "w.png", "w_1.png"]


def test_the_same_picture_claimed_meanwhile_is_shared(monkeypatch, tmp_path, two):
    red, _, out = two
    also_red = _texture(tmp_path / "c", (255, 0, 0))
    _interleaved(monkeypatch,
                 lambda: gltf.write_scene(_scene(red), out / "one.gltf"),
                 lambda: gltf.write_scene(_scene(also_red), out / "two.gltf"))
    _check(out / "one.gltf", red)
    _check(out / "two.gltf", also_red)
    assert _images(out / "one.gltf") == _images(out / "two.gltf") == ["w.png"]
    assert _files(out) == ["one.bin", "one.gltf", "two.bin", "two.gltf", "w.png"]


def test_a_file_that_appears_under_the_chosen_name_is_kept(monkeypatch, two):
    red, _, out = two
    _interleaved(monkeypatch,
                 lambda: gltf.write_scene(_scene(red), out / "one.gltf"),
                 lambda: (out / "w.png").write_bytes(b"someone else's picture"))
    assert (out / "w.png").read_bytes() == b"someone else's picture"
    _check(out / "one.gltf", red)
    assert _images(out / "one.gltf") == ["w_1.png"]


def test_a_buffer_name_taken_meanwhile_is_not_replaced(monkeypatch, tmp_path):
    """x.gltf beside someone's x.bin picks x_1.bin; x_1.gltf wants x_1.bin as well."""
    out = tmp_path / "out"
    out.mkdir()
    (out / "x.bin").write_bytes(b"someone else's data")
    small, large = _scene(tmp_path / "none.png", 1.0), Scene(root=Node("scene", children=[
        Node("b", models=[Model("c.3d", cube(2.0))])]))
    _interleaved(monkeypatch,
                 lambda: gltf.write_scene(small, out / "x.gltf"),
                 lambda: gltf.write_scene(large, out / "x_1.gltf"))
    assert (out / "x.bin").read_bytes() == b"someone else's data"
    assert _buffer(out / "x_1.gltf")["uri"] == "x_1.bin"
    assert _buffer(out / "x.gltf")["uri"] == "x_2.bin"
    for name in ("x.gltf", "x_1.gltf"):
        _check(out / name)
        assert gltf.read_mesh(out / name).triangle_count == 12


def test_without_hard_links_names_are_still_claimed_atomically(monkeypatch, two):
    red, blue, out = two

    def no_links(src, dst, **kwargs):
        raise PermissionError(1, "Operation not permitted")

    monkeypatch.setattr(os, "link", no_links)
    _interleaved(monkeypatch,
                 lambda: gltf.write_scene(_scene(red), out / "one.gltf"),
                 lambda: gltf.write_scene(_scene(blue), out / "two.gltf"))
    _check(out / "one.gltf", red)
    _check(out / "two.gltf", blue)
    assert _files(out) == ["one.bin", "one.gltf", "two.bin", "two.gltf", "w.png", "w_1.png"]


def test_running_again_reuses_its_own_files(monkeypatch, two):
    red, blue, out = two
    _interleaved(monkeypatch,
                 lambda: gltf.write_scene(_scene(red), out / "one.gltf"),
                 lambda: gltf.write_scene(_scene(blue), out / "two.gltf"))
    files = _files(out)
    monkeypatch.undo()
    for _ in range(2):  # (a batch run again with --force, one command twice)
        gltf.write_scene(_scene(red), out / "one.gltf")
        gltf.write_scene(_scene(blue), out / "two.gltf")
    assert _files(out) == files
    _check(out / "one.gltf", red)
    _check(out / "two.gltf", blue)


def _no_space_for_the_gltf(monkeypatch: pytest.MonkeyPatch) -> None:
    """Make putting a .gltf in place fail (the last step of a write), as a full disk would."""
    real = os.replace

    def failing(src, dst):
        if str(dst).endswith(".gltf"):
            raise OSError(28, "No space left on device")
        real(src, dst)

    monkeypatch.setattr(os, "replace", failing)


def test_one_output_that_fails_at_the_last_step_leaves_only_its_finished_picture(
        monkeypatch, two):
    red, _, out = two
    (out / "keep.png").write_bytes(b"x")
    _no_space_for_the_gltf(monkeypatch)
    with pytest.raises(OSError):
        gltf.write_scene(_scene(red), out / "one.gltf")
    # one.bin backed out, no temporaries; w.png, once placed, may be another's already
    assert _files(out) == ["keep.png", "w.png"]


def test_a_failed_output_leaves_the_picture_another_one_shared_in_the_meantime(
        monkeypatch, tmp_path):
    # one claims w.png, then fails at its .gltf; two, run in between, found w.png with
    # the same bytes and named it instead of writing its own: backing out one's w.png
    # would leave two pointing at nothing
    first = _texture(tmp_path / "a", (255, 0, 0))
    second = _texture(tmp_path / "b", (255, 0, 0))
    out = tmp_path / "out"
    out.mkdir()
    real = os.replace

    def failing(src, dst):
        if str(dst).endswith("one.gltf"):
            monkeypatch.setattr(os, "replace", real)
            gltf.write_scene(_scene(second), out / "two.gltf")
            raise OSError(28, "No space left on device")
        real(src, dst)

    monkeypatch.setattr(os, "replace", failing)
    with pytest.raises(OSError):
        gltf.write_scene(_scene(first), out / "one.gltf")
    assert _images(out / "two.gltf") == ["w.png"]
    assert (out / "w.png").read_bytes() == second.read_bytes()


def test_a_document_its_json_cannot_hold_writes_nothing(two):
    """The images are named by then; the JSON fails (infinity) before any is claimed."""
    red, _, out = two
    huge = [Scale((1e300, 1e300, 1e300))] * 2
    scene = Scene(root=Node("scene", children=[
        Node("a", transforms=huge, models=[Model("box.3d", box(1.0), texture=red)])]))
    with pytest.raises(MeshgenError, match="not a finite number"):
        gltf.write_scene(scene, out / "one.gltf")
    assert _files(out) == []


def test_threads_writing_into_one_folder_keep_their_own_pictures(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    count, rounds = 6, 8
    textures = [[_texture(tmp_path / f"in{i}", (40 * i, 7 * r, 255 - 9 * r), f"w{r}.png")
                 for r in range(rounds)] for i in range(count)]
    barrier = threading.Barrier(count)
    errors: list[BaseException] = []

    def run(i: int) -> None:
        try:
            for r in range(rounds):
                barrier.wait()
                gltf.write_scene(_scene(textures[i][r]), out / f"s{i}_{r}.gltf")
        except BaseException as exc:  # (reported by the test, not lost in the thread)
            errors.append(exc)
            barrier.abort()

    threads = [threading.Thread(target=run, args=(i,)) for i in range(count)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert errors == []
    for i in range(count):
        for r in range(rounds):
            _check(out / f"s{i}_{r}.gltf", textures[i][r])
    images = [p for p in out.iterdir() if p.suffix == ".png"]
    assert len(images) == count * rounds  # every picture once: none lost, none doubled
    assert not [p for p in out.iterdir() if TEMPORARY.match(p.name)]


CHILD = """
import sys, time
from pathlib import Path
from meshgen.exporters import gltf
from meshgen.scenes import Model, Node, Scale, Scene
from meshgen.shapes import box

folder, me, rounds, go = Path(sys.argv[1]), sys.argv[2], int(sys.argv[3]), Path(sys.argv[4])
while not go.exists():
    time.sleep(0.001)
for r in range(rounds):
    scene = Scene(root=Node("scene", children=[
        Node("a", models=[Model("box.3d", box(1.0), texture=folder / me / str(r) / "w.png")])]))
    gltf.write_scene(scene, folder / "out" / f"{me}_{r}.gltf")
"""


def test_processes_writing_into_one_folder_keep_their_own_pictures(tmp_path):
    """Every picture is a different w.png: each export wants the lowest free w_K.png, the
    one the others want too."""
    (tmp_path / "out").mkdir()
    count, rounds = 3, 40
    for i in range(count):
        for r in range(rounds):
            _texture(tmp_path / f"p{i}" / str(r), (80 * i, 6 * r, 0))
    go = tmp_path / "go"
    children = [subprocess.Popen([sys.executable, "-c", CHILD, str(tmp_path), f"p{i}",
                                  str(rounds), str(go)]) for i in range(count)]
    go.touch()
    assert [child.wait(timeout=120) for child in children] == [0] * count
    for i in range(count):
        for r in range(rounds):
            _check(tmp_path / "out" / f"p{i}_{r}.gltf", tmp_path / f"p{i}" / str(r) / "w.png")
    assert len(list((tmp_path / "out").glob("*.png"))) == count * rounds


def test_a_failed_export_over_an_old_one_gives_the_old_buffer_its_bytes_back(monkeypatch,
                                                                            tmp_path):
    # the buffer the old .gltf names is replaced in place; when the new .gltf then could
    # not be put in place, the backing out removed that buffer and left the old .gltf
    # naming nothing
    gltf.write_mesh(box(1.0), tmp_path / "one.gltf")
    before = {p.name: p.read_bytes() for p in tmp_path.iterdir()}
    _no_space_for_the_gltf(monkeypatch)
    with pytest.raises(OSError):
        gltf.write_mesh(box(2.0), tmp_path / "one.gltf")
    monkeypatch.undo()
    assert {p.name: p.read_bytes() for p in tmp_path.iterdir()} == before
    assert gltf.read_mesh(tmp_path / "one.gltf") == box(1.0)
