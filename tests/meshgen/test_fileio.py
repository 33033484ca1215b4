"""Atomic outputs: all or nothing, and the file mode a plain open() would give."""

import os
import stat

import pytest

from meshgen.errors import MeshgenError
from meshgen.fileio import atomic_output, atomic_path


def test_output_has_the_usual_mode(tmp_path):
    mask = os.umask(0o022)
    try:
        with atomic_output(tmp_path / "a.txt") as handle:
            handle.write("x")
        with atomic_path(tmp_path / "b.bin") as tmp:
            tmp.write_bytes(b"y")
    finally:
        os.umask(mask)
    for name in ("a.txt", "b.bin"):
        assert stat.S_IMODE((tmp_path / name).stat().st_mode) == 0o644


def test_failure_keeps_the_old_file_and_leaves_nothing(tmp_path):
    target = tmp_path / "a.txt"
    target.write_text("old")
    with pytest.raises(RuntimeError):
        with atomic_output(target) as handle:
            handle.write("new, half")
            raise RuntimeError("disk on fire")
    with pytest.raises(RuntimeError):
        with atomic_path(target) as tmp:
            tmp.write_text("new")
            raise RuntimeError("disk on fire")
    assert target.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["a.txt"]


def test_missing_folder_is_named(tmp_path):
    with pytest.raises(MeshgenError, match="does not exist"):
        with atomic_output(tmp_path / "no" / "a.txt"):
            pass


@pytest.mark.parametrize("kind", ["output", "path"])
def test_both_writers_flush_the_file_to_disk_before_renaming(tmp_path, monkeypatch, kind):
    target = tmp_path / "out.bin"
    synced: list[bool] = []
    real_fsync = os.fsync

    def fsync(fd: int) -> None:
        synced.append(not target.exists())  # before the rename
        real_fsync(fd)

    monkeypatch.setattr(os, "fsync", fsync)
    if kind == "output":
        with atomic_output(target, "wb") as handle:
            handle.write(b"data")
    else:
        with atomic_path(target) as tmp:
            tmp.write_bytes(b"data")
    assert synced == [True] and target.read_bytes() == b"data"
