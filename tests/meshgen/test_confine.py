"""The one confinement rule: references stay in the referrer's folder; only regular files."""

from __future__ import annotations

import os
import threading
from pathlib import Path

import pytest

from meshgen.confine import Confinement, check_regular, read_regular, shorten
from meshgen.errors import MeshgenError


@pytest.fixture
def tree(tmp_path: Path) -> Path:
    (tmp_path / "asset").mkdir()
    (tmp_path / "asset" / "sub").mkdir()
    (tmp_path / "asset" / "model.gltf").write_text("{}")
    (tmp_path / "asset" / "sub" / "data.bin").write_bytes(b"inside")
    (tmp_path / "secret.txt").write_text("root:x:0:0")
    return tmp_path


def test_a_reference_inside_the_folder_resolves(tree):
    rule = Confinement(tree / "asset" / "model.gltf")
    assert rule.resolve("sub/data.bin") == (tree / "asset" / "sub" / "data.bin").resolve()
    assert rule.resolve("sub%2Fdata.bin") == (tree / "asset" / "sub" / "data.bin").resolve()
    assert rule.read_bytes("./sub/../sub/data.bin", "buffer") == b"inside"


@pytest.mark.parametrize("reference", ["../secret.txt", "sub/../../secret.txt",
                                       "%2E%2E/secret.txt", "file:../secret.txt"])
def test_a_reference_leaving_the_folder_is_refused_without_its_content(tree, reference):
    rule = Confinement(tree / "asset" / "model.gltf")
    with pytest.raises(MeshgenError) as caught:
        rule.read_bytes(reference, "buffer")
    text = str(caught.value)
    assert "outside the folder" in text and "--allow-outside" in text
    assert "model.gltf" in text and "buffer" in text
    assert "root:x" not in text


def test_absolute_paths_and_symlinks_out_are_outside(tree):
    rule = Confinement(tree / "asset" / "model.gltf")
    with pytest.raises(MeshgenError, match="outside"):
        rule.resolve(str(tree / "secret.txt"))
    (tree / "asset" / "link.bin").symlink_to(tree / "secret.txt")
    with pytest.raises(MeshgenError, match="outside"):
        rule.read_bytes("link.bin")
    # a symlink that stays inside is fine
    (tree / "asset" / "inner.bin").symlink_to(tree / "asset" / "sub" / "data.bin")
    assert rule.read_bytes("inner.bin") == b"inside"


def test_allow_outside_lifts_the_folder_rule_only(tree):
    rule = Confinement(tree / "asset" / "model.gltf", allow_outside=True)
    assert rule.read_bytes("../secret.txt") == b"root:x:0:0"
    with pytest.raises(MeshgenError, match="is a folder"):
        rule.read_bytes("..")


@pytest.mark.parametrize("reference", ["http://example.invalid/a.bin", "ftp://x/y", ""])
def test_other_uri_schemes_and_empty_references_are_refused(tree, reference):
    with pytest.raises(MeshgenError):
        Confinement(tree / "asset" / "model.gltf").resolve(reference)


def test_a_fifo_is_refused_at_once_without_waiting_for_a_writer(tree):
    fifo = tree / "asset" / "pipe.bin"
    os.mkfifo(fifo)
    outcome = []

    def attempt() -> None:
        try:
            Confinement(tree / "asset" / "model.gltf").read_bytes("pipe.bin", "buffer")
        except MeshgenError as exc:
            outcome.append(str(exc))

    worker = threading.Thread(target=attempt, daemon=True)
    worker.start()
    worker.join(10)
    assert not worker.is_alive(), "reading a FIFO hung"
    assert outcome and "FIFO" in outcome[0] and "not a regular file" in outcome[0]


def test_devices_and_size_limits(tree):
    with pytest.raises(MeshgenError, match="device"):
        check_regular("/dev/zero")
    with pytest.raises(MeshgenError, match="device"):
        read_regular("/dev/zero", max_bytes=10)
    big = tree / "asset" / "big.bin"
    big.write_bytes(b"x" * 1000)
    assert check_regular(big, max_bytes=1000) == 1000
    with pytest.raises(MeshgenError, match="over the limit of 999"):
        read_regular(big, max_bytes=999)
    with pytest.raises(MeshgenError, match="no such file"):
        read_regular(tree / "nothing.bin")


def test_long_values_are_cut_in_messages():
    assert shorten("abc") == "'abc'"
    cut = shorten("x" * 100_000)
    assert len(cut) < 120 and "more characters" in cut
