"""Generators on hostile sizes and files: refused at once, before memory is allocated."""

from __future__ import annotations

import os

import pytest

from meshgen import bezier, parameters
from meshgen.cli import main
from meshgen.errors import MeshgenError, ParameterError
from meshgen.shapes import _grid, sphere


@pytest.fixture
def four_gb(monkeypatch):
    """A machine with 4 GB available, where any allocation of mesh arrays fails the test."""
    monkeypatch.setattr(parameters, "available_memory", lambda: 4 * 10**9)

    def no_allocation(*_args, **_kwargs):
        raise AssertionError("the arrays were allocated before the size was refused")

    monkeypatch.setattr(_grid, "mesh_arrays", no_allocation)


def test_sphere_5000_5000_is_refused_with_its_size_and_the_option(four_gb, tmp_path, capsys):
    out = tmp_path / "o.3d"
    assert main(["sphere", "1", "5000", "5000", str(out)]) == 2
    err = capsys.readouterr().err
    # 25,010,001 vertices * 56 bytes * 8 = 11.2 GB
    assert "11.2 GB" in err and "4.0 GB" in err
    assert "--max-vertices" in err
    assert not out.exists()


def test_an_explicit_cap_still_refuses_arrays_that_cannot_fit(four_gb):
    with pytest.raises(ParameterError, match=r"arrays alone would need 5\.6 GB"):
        sphere(1.0, 10_000, 10_000, max_vertices=200_000_000)


def test_an_explicit_cap_lets_a_mesh_whose_arrays_fit_through(monkeypatch):
    monkeypatch.setattr(parameters, "available_memory", lambda: 10**6)
    with pytest.raises(ParameterError, match="GB"):
        sphere(1.0, 100, 100)  # 10,201 vertices * 56 * 8 = 4.6 MB > 1 MB
    assert sphere(1.0, 100, 100, max_vertices=20_000).vertex_count > 10_000


def test_available_memory_is_read_from_the_system():
    free = parameters.available_memory()
    assert free is None or free > 0


def test_patch_from_dev_zero_is_refused_at_once(tmp_path, capsys):
    out = tmp_path / "o.3d"
    assert main(["patch", "/dev/zero", "2", str(out)]) == 1
    err = capsys.readouterr().err
    assert "/dev/zero" in err and "device" in err
    assert not out.exists()


def test_a_fifo_patch_is_refused_without_waiting(tmp_path):
    fifo = tmp_path / "p.patch"
    os.mkfifo(fifo)
    with pytest.raises(MeshgenError, match="FIFO"):
        bezier.read_patch(fifo)


def test_a_patch_over_the_size_limit_is_refused(tmp_path):
    path = tmp_path / "big.patch"
    path.write_bytes(b"1\n" + b" " * 2000)
    with pytest.raises(MeshgenError, match="over the limit of 1,000"):
        bezier.read_patch(path, max_bytes=1000)


def test_a_file_that_is_no_patch_is_not_quoted(tmp_path, capsys):
    secret = tmp_path / "passwd"
    secret.write_text("root:x:0:0:root:/root:/bin/bash\nbin:x:1:1::/:/sbin/nologin\n")
    assert main(["patch", str(secret), "4", str(tmp_path / "o.3d")]) == 1
    err = capsys.readouterr().err
    assert f"{secret}:1" in err and "patch count" in err
    assert "root" not in err.replace(str(tmp_path), "")
