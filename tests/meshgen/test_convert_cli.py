"""`meshgen convert`: the mesh options end to end, batches (bad files, interruption, resume,
up-to-date skips), loss warnings, and the measured format-preservation table."""

import dataclasses
import json
import os
import re
import signal
import subprocess
import sys
import time
from collections import Counter
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from meshgen.exporters import registry

from meshgen import Mesh, box, cylinder, exporters, sphere, torus
from meshgen.cli import main
from meshgen.fileio import atomic_output
from meshgen.pipeline.batch import plan, run_batch, temporary_names
from meshgen.pipeline.convert import Options
from meshgen.pipeline.manifest import Manifest

# -- independent helpers ---------------------------------------------------------------------


def key(p):
    return tuple(np.round(np.asarray(p, dtype=np.float64), 5))


def edge_counts(mesh):
    undirected, directed = Counter(), Counter()
    for tri in mesh.triangles:
        for u, v in ((tri[0], tri[1]), (tri[1], tri[2]), (tri[2], tri[0])):
            pu, pv = key(mesh.positions[u]), key(mesh.positions[v])
            undirected[frozenset((pu, pv))] += 1
            directed[(pu, pv)] += 1
    return undirected, directed


def unit_face_normals(mesh):
    p = mesh.positions.astype(np.float64)
    t = mesh.triangles
    n = np.cross(p[t[:, 1]] - p[t[:, 0]], p[t[:, 2]] - p[t[:, 0]])
    return n / np.linalg.norm(n, axis=1, keepdims=True)


def temp_files(folder):
    return [p for p in Path(folder).rglob(".*") if ".tmp" in p.name]


def write(mesh, path):
    path.parent.mkdir(parents=True, exist_ok=True)
    exporters.write_mesh(mesh, path)
    return path


# -- single conversions with options -----------------------------------------------------------


def test_convert_warns_about_what_stl_cannot_hold(tmp_path, capsys):
    src = write(sphere(1, 8, 4), tmp_path / "s.obj")
    assert main(["convert", str(src), str(tmp_path / "s.stl")]) == 0
    err = capsys.readouterr().err
    assert "STL cannot hold normals" in err and "STL cannot hold uvs" in err
    back = exporters.read_mesh(tmp_path / "s.stl")
    assert back.normals is None and back.uvs is None
    # nothing to warn about when the output keeps everything
    assert main(["convert", str(src), str(tmp_path / "s.ply")]) == 0
    assert "warning" not in capsys.readouterr().err


def test_weld_an_stl_gives_one_vertex_per_position(tmp_path, capsys):
    src = write(torus(2, 0.5, 10, 6), tmp_path / "t.stl")
    soup = exporters.read_mesh(src)
    assert main(["convert", str(src), str(tmp_path / "t.ply"), "--weld"]) == 0
    out = exporters.read_mesh(tmp_path / "t.ply")
    assert out.vertex_count == len({key(p) for p in soup.positions}) == 60
    merged = soup.vertex_count - out.vertex_count
    assert f"merged {merged} vertices" in capsys.readouterr().out


def test_flat_normals_through_the_cli(tmp_path, capsys):
    src = write(sphere(1, 10, 5), tmp_path / "s.ply")
    assert main(["convert", str(src), str(tmp_path / "f.ply"), "--recompute-normals", "flat"]) == 0
    out = exporters.read_mesh(tmp_path / "f.ply")
    corner_normals = out.normals[out.triangles.reshape(-1)]
    np.testing.assert_allclose(corner_normals, np.repeat(unit_face_normals(out), 3, axis=0),
                               atol=1e-6)


def test_smooth_with_angle_keeps_a_welded_box_sharp(tmp_path, capsys):
    b = box(1, 2, 3)
    src = write(b.replace(normals=None, uvs=None), tmp_path / "b.stl")  # no shared vertices
    out_path = tmp_path / "b.ply"
    argv = ["convert", str(src), str(out_path), "--weld", "--recompute-normals", "--angle", "30"]
    assert main(argv) == 0
    out = exporters.read_mesh(out_path)
    assert out.vertex_count == 24  # the normals split the 8 corners into 3 each
    corner_normals = out.normals[out.triangles.reshape(-1)]
    np.testing.assert_allclose(corner_normals, np.repeat(unit_face_normals(out), 3, axis=0),
                               atol=1e-6)
    assert "sharp edges" in capsys.readouterr().out


def test_unwrap_only_when_missing_unless_forced(tmp_path, capsys):
    src = write(torus(2, 0.5, 16, 8), tmp_path / "t.stl")
    assert main(["convert", str(src), str(tmp_path / "t.obj"), "--weld", "--unwrap"]) == 0
    text = capsys.readouterr().out
    assert "charts" in text and "seam edges cut" in text
    out = exporters.read_mesh(tmp_path / "t.obj")
    assert out.uvs is not None and 0 <= out.uvs.min() and out.uvs.max() <= 1
    with_uvs = write(sphere(1, 8, 4), tmp_path / "s.obj")
    assert main(["convert", str(with_uvs), str(tmp_path / "s2.obj"), "--unwrap"]) == 0
    assert "kept the uvs" in capsys.readouterr().out
    np.testing.assert_array_equal(exporters.read_mesh(tmp_path / "s2.obj").uvs,
                                  exporters.read_mesh(with_uvs).uvs)
    assert main(["convert", str(with_uvs), str(tmp_path / "s3.obj"), "--unwrap", "force"]) == 0
    assert "charts" in capsys.readouterr().out


def planted_defects():
    """A closed sphere with a flipped, a duplicate and a degenerate triangle and a hole."""
    s = sphere(1, 12, 6)
    welded = s.welded()
    tri = welded.triangles.astype(np.int64).copy()
    tri[4] = tri[4][::-1]
    tri = np.concatenate([tri, tri[8:9], [[1, 1, 2]]])
    tri = np.delete(tri, 30, axis=0)
    return Mesh(welded.positions, tri), Mesh(welded.positions, welded.triangles)


def test_repair_through_the_cli_prints_validation_before_and_after(tmp_path, capsys):
    broken, good = planted_defects()
    src = write(broken, tmp_path / "broken.ply")
    assert main(["convert", str(src), str(tmp_path / "fixed.ply"), "--repair"]) == 0
    out = exporters.read_mesh(tmp_path / "fixed.ply")
    undirected, directed = edge_counts(out)
    assert all(c == 2 for c in undirected.values())  # watertight
    assert all(directed.get((v, u)) == 1 for (u, v) in directed)  # coherently wound
    assert out.signed_volume() > 0
    assert out.triangle_count == good.triangle_count
    text = capsys.readouterr().out
    assert "before repair" in text and "after repair" in text
    assert "1 degenerate triangle removed" in text and "1 duplicate" in text
    # the table's before column counts the planted duplicate, the after column does not
    line = next(row for row in text.splitlines() if "DUPLICATE_TRIANGLES" in row)
    numbers = [int(x) for x in line.replace("│", " ").split() if x.isdigit()]
    assert numbers == [1, 0]


def test_scale_and_up_axis(tmp_path, capsys):
    c = cylinder(1, 4, 12)  # Y-up: height along y
    z_up = c.transformed(np.array([[1, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 0], [0, 0, 0, 1.0]]))
    src = write(z_up, tmp_path / "c.ply")
    size = np.ptp(z_up.positions, axis=0)
    assert size[2] == pytest.approx(4)
    out_path = tmp_path / "y.ply"
    assert main(["convert", str(src), str(out_path), "--up-axis", "y", "--scale", "0.5"]) == 0
    out = exporters.read_mesh(out_path)
    np.testing.assert_allclose(np.ptp(out.positions, axis=0), [1, 2, 1], atol=1e-5)
    np.testing.assert_allclose(out.positions, c.positions * 0.5, atol=1e-5)
    np.testing.assert_allclose(out.normals, c.normals, atol=1e-5)
    assert out.signed_volume() > 0


@pytest.mark.parametrize(
    "argv, needle",
    [
        (["a.obj", "b.ply", "--angle", "30"], "--angle needs --recompute-normals smooth"),
        (["a.obj", "b.obj", "c.ply"], "several inputs need -o OUTDIR"),
        (["a.obj"], "convert needs IN and OUT"),
        (["a.obj", "-o", "out"], "needs --to EXT"),
        (["a.obj", "-o", "out", "--to", "ply", "-j", "0"], "--jobs must be at least 1"),
        (["a.obj", "b.ply", "--scale", "-2"], "--scale must be a finite number > 0"),
        (["a.obj", "-o", "out", "--to", "ply", "--weld", "--weld-tolerance", "0"],
         "--weld-tolerance must be a finite number > 0"),
        (["a.obj", "-o", "out", "--to", "nope"], "unknown format"),
    ],
)
def test_usage_errors_exit_2(argv, needle, tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    write(sphere(1, 6, 3), tmp_path / "a.obj")
    code = main(["convert", *argv])
    err = capsys.readouterr().err
    assert needle in err, err
    assert code == 2


def test_output_folder_for_one_mesh(tmp_path, capsys):
    src = write(sphere(1, 6, 3), tmp_path / "a.obj")
    (tmp_path / "out").mkdir()
    assert main(["convert", str(src), str(tmp_path / "out"), "--to", "ply"]) == 0
    back = exporters.read_mesh(tmp_path / "out" / "a.ply")
    assert back.vertex_count == sphere(1, 6, 3).vertex_count


# -- batches -------------------------------------------------------------------------------------


def make_inputs(folder, count=5, bad=("bad.obj",)):
    meshes = {}
    for i in range(count):
        mesh = torus(2, 0.5, 6 + i, 4)
        meshes[f"t{i}"] = write(mesh, folder / f"t{i}.obj"), mesh
    for name in bad:
        (folder / name).write_text("v 1 2\nf 1 2 3 4 oops\n")
    return meshes


def test_a_bad_file_is_reported_and_the_others_converted(tmp_path, capsys):
    meshes = make_inputs(tmp_path / "in")
    out = tmp_path / "out"
    code = main(["convert", str(tmp_path / "in"), "-o", str(out), "--to", "ply", "-j", "2"])
    assert code == 1
    text = capsys.readouterr().out
    bad_line = next(line for line in text.splitlines() if "bad.obj" in line)
    assert "failed" in bad_line
    assert "5 converted" in text and "1 failed" in text
    for name, (src, _) in meshes.items():
        back, original = exporters.read_mesh(out / f"{name}.ply"), exporters.read_mesh(src)
        np.testing.assert_array_equal(back.positions, original.positions)  # PLY: float32 exact
        np.testing.assert_array_equal(back.triangles, original.triangles)
    assert not (out / "bad.ply").exists()
    assert temp_files(out) == []


def test_up_to_date_outputs_are_skipped_unless_forced(tmp_path, capsys):
    make_inputs(tmp_path / "in", count=3, bad=())
    out = tmp_path / "out"
    argv = ["convert", str(tmp_path / "in"), "-o", str(out), "--to", "ply", "-j", "1"]
    assert main(argv) == 0
    stamps = {p.name: p.stat().st_mtime_ns for p in out.iterdir()}
    capsys.readouterr()
    assert main(argv) == 0
    assert "0 converted, 3 up to date" in capsys.readouterr().out
    assert {p.name: p.stat().st_mtime_ns for p in out.iterdir()} == stamps
    # an input edited after its output was written is converted again, alone
    later = time.time() + 5
    os.utime(tmp_path / "in" / "t1.obj", (later, later))
    assert main(argv) == 0
    assert "1 converted, 2 up to date" in capsys.readouterr().out
    assert main([*argv, "--force"]) == 0
    assert "3 converted, 0 up to date" in capsys.readouterr().out


def test_a_big_batch_lists_only_its_failures_and_counts_the_rest(tmp_path, capsys):
    from meshgen.cli.convert import TABLE_FILES

    src = tmp_path / "in"
    src.mkdir()
    for i in range(TABLE_FILES + 2):
        exporters.write_mesh(box(1.0, 1.0, 1.0, 1), src / f"b{i:02d}.3d")
    (src / "zz_broken.3d").write_bytes(b"garbage\n")
    argv = ["convert", str(src), "-o", str(tmp_path / "out"), "--to", "glb", "-j", "1"]
    assert main(argv) == 1
    out = capsys.readouterr().out
    assert "zz_broken.3d" in out and "b00.3d" not in out and "b51.3d" not in out
    assert f"{TABLE_FILES + 2} other files converted or up to date without notes, not listed" in out
    assert f"{TABLE_FILES + 2} converted, 0 up to date, 1 failed" in out
    # at the limit, every file has its row
    for name in ("zz_broken.3d", "b50.3d", "b51.3d"):
        (src / name).unlink()
    assert main([*argv, "--force"]) == 0
    out = capsys.readouterr().out
    assert "b00.3d" in out and "b49.3d" in out and "not listed" not in out


def test_globs_folders_and_recursion(tmp_path, capsys):
    write(sphere(1, 6, 3), tmp_path / "in" / "a.obj")
    write(sphere(1, 7, 3), tmp_path / "in" / "sub" / "b.obj")
    (tmp_path / "in" / "notes.txt").write_text("not a mesh")
    out = tmp_path / "flat"
    assert main(["convert", str(tmp_path / "in"), "-o", str(out), "--to", "off"]) == 0
    assert sorted(p.name for p in out.iterdir()) == ["a.off"]
    out = tmp_path / "deep"
    assert main(["convert", str(tmp_path / "in"), "-r", "-o", str(out), "--to", "off"]) == 0
    assert (out / "a.off").is_file() and (out / "sub" / "b.off").is_file()
    out = tmp_path / "globbed"
    pattern = str(tmp_path / "in" / "**" / "*.obj")
    assert main(["convert", pattern, "-r", "-o", str(out), "--to", "stl"]) == 0
    assert sorted(p.name for p in out.iterdir()) == ["a.stl", "b.stl"]
    text = capsys.readouterr()
    assert "(2 files)" in text.err  # the STL loss warnings, counted over the batch


def test_two_inputs_for_one_output_name_is_a_usage_error(tmp_path, capsys):
    write(sphere(1, 6, 3), tmp_path / "a.obj")
    write(sphere(1, 6, 3), tmp_path / "a.stl")
    code = main(["convert", str(tmp_path / "a.obj"), str(tmp_path / "a.stl"), "-o",
                 str(tmp_path / "out"), "--to", "ply"])
    assert code == 2
    assert "would both be written to" in capsys.readouterr().err


def _fileio_pattern(target: Path) -> re.Pattern[str]:
    name, stem, suffix = (re.escape(x) for x in (target.name, target.stem, target.suffix))
    # (the random part is mkstemp's: 8 of [a-z0-9_])
    return re.compile(rf"^(\.{name}\.[a-z0-9_]{{8}}\.tmp|\.{stem}\.[a-z0-9_]{{8}}\.tmp{suffix})$")


_PART = st.text("ab.tmp_1", min_size=1, max_size=6)
_RANDOM_PART = st.one_of(_PART, st.text("ab.tmp_1A", min_size=7, max_size=9))


@settings(max_examples=300, deadline=None)
@given(st.lists(st.tuples(_PART, st.sampled_from(["", ".glb", ".tmp", ".a.tmp"])),
                min_size=1, max_size=4),
       st.lists(st.tuples(_PART, _RANDOM_PART, st.sampled_from(["", ".glb", ".tmp", "x"])),
                max_size=6))
def test_a_folders_temporaries_are_what_each_targets_pattern_matches(targets, names):
    # one matcher for all of a folder's targets must take exactly the names that some
    # target's own pattern takes: fileio's two forms, written out as regular expressions
    from meshgen.pipeline.batch import Temporaries

    paths = [Path("/out") / (stem + suffix) for stem, suffix in targets]
    candidates = [f".{base}.{rand}.tmp{tail}" for base, rand, tail in names]
    candidates += [f".{p.name}.k2_x9q1a.tmp" for p in paths] + [
        f".{p.stem}.k2ab_c0d.tmp{p.suffix}" for p in paths] + [
        f".{p.stem}.k2.tmp{p.suffix}" for p in paths]  # (not mkstemp's: somebody's file)
    matcher = Temporaries(paths)
    for name in candidates:
        expected = any(_fileio_pattern(p).match(name) for p in paths)
        assert matcher.match(name) == expected, name


def test_temporary_names_match_what_fileio_creates(tmp_path):
    target = tmp_path / "x.ply"
    pattern = temporary_names(target)
    with pytest.raises(RuntimeError):
        with atomic_output(target, "wb"):
            made = [p for p in tmp_path.iterdir()]
            assert len(made) == 1 and pattern.match(made[0].name)
            raise RuntimeError
    from meshgen.fileio import atomic_path

    with pytest.raises(RuntimeError):
        with atomic_path(target) as tmp:
            tmp.write_bytes(b"x")
            assert pattern.match(tmp.name)
            raise RuntimeError
    assert not pattern.match("x.ply") and not pattern.match(".y.ply.abcdefgh.tmp")
    assert not pattern.match(".x.v2.tmp.ply")  # (a name like it, but not mkstemp's)


def test_stale_temporaries_of_ours_are_swept_and_others_kept(tmp_path, capsys):
    make_inputs(tmp_path / "in", count=2, bad=())
    out = tmp_path / "out"
    out.mkdir()
    ours = [out / ".t0.ply.k3j_x9q1.tmp", out / ".t1.a8dk2m0p.tmp.ply"]
    foreign = [out / ".notes.tmp", out / ".t9.ply.abcdefgh.tmp"]  # t9 is not in this batch
    for p in ours + foreign:
        p.write_bytes(b"half")
    assert main(["convert", str(tmp_path / "in"), "-o", str(out), "--to", "ply"]) == 0
    assert not any(p.exists() for p in ours)
    assert all(p.exists() for p in foreign)


def fake_ply_writer(monkeypatch, fail_on):
    """A PLY writer that starts writing and is interrupted (KeyboardInterrupt) on some files."""
    real = registry.format_for("x.ply")

    def write_mesh(mesh, path):
        if Path(path).stem in fail_on:
            with atomic_output(path, "wb") as handle:
                handle.write(b"ply\nformat binary_little_endian 1.0\n")  # half a file
                raise KeyboardInterrupt
        real.write_mesh(mesh, path)

    fake = dataclasses.replace(real, write_mesh=write_mesh)
    monkeypatch.setitem(registry._BY_EXTENSION, ".ply", fake)
    monkeypatch.setitem(registry._BY_NAME, "ply", fake)


def test_an_interrupted_batch_leaves_no_partial_output_and_a_rerun_finishes(
    tmp_path, capsys, monkeypatch
):
    meshes = make_inputs(tmp_path / "in", count=4, bad=())
    out = tmp_path / "out"
    argv = ["convert", str(tmp_path / "in"), "-o", str(out), "--to", "ply", "-j", "1"]
    fake_ply_writer(monkeypatch, fail_on={"t2"})
    assert main(argv) == 130
    assert "run the same command again" in capsys.readouterr().err
    assert temp_files(out) == []
    assert sorted(p.name for p in out.iterdir()) == ["t0.ply", "t1.ply"]
    monkeypatch.undo()
    assert main(argv) == 0
    assert "2 converted, 2 up to date" in capsys.readouterr().out
    for name, (_, mesh) in meshes.items():
        assert exporters.read_mesh(out / f"{name}.ply").vertex_count == mesh.vertex_count


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGINT])
def test_a_killed_batch_process_leaves_complete_files_only(tmp_path, signum):
    folder = tmp_path / "in"
    expected = {}
    for i in range(24):
        mesh = torus(2, 0.5, 90 + i, 50)
        write(mesh, folder / f"t{i:02d}.obj")
        expected[f"t{i:02d}"] = mesh
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "meshgen", "convert", str(folder), "-o", str(out),
           "--to", "ply", "-j", "2", "--repair"]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and proc.poll() is None:
        if out.is_dir() and any(p.suffix == ".ply" for p in out.iterdir()):
            break
        time.sleep(0.02)
    proc.send_signal(signum)
    stdout, stderr = proc.communicate(timeout=120)
    assert proc.returncode == 128 + signum, stderr  # 130 for Ctrl-C, 143 for SIGTERM
    assert "Traceback" not in stderr
    assert temp_files(out) == []
    done = sorted(p.stem for p in out.iterdir())
    assert 1 <= len(done) < 24  # stopped part way
    for stem in done:  # every file there is whole
        back = exporters.read_mesh(out / f"{stem}.ply")
        assert back.vertex_count == expected[stem].vertex_count
    rerun = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert rerun.returncode == 0, rerun.stderr
    assert f"{24 - len(done)} converted, {len(done)} up to date" in rerun.stdout
    assert sorted(p.stem for p in out.iterdir()) == sorted(expected)


def test_a_file_that_crashes_its_worker_is_reported_and_the_rest_converted(
    tmp_path, capsys, monkeypatch
):
    meshes = make_inputs(tmp_path / "in", count=4, bad=())
    (tmp_path / "in" / "evil.crash").write_text("boom")

    def crash(path):
        os._exit(7)  # what a segfaulting native reader would do to the worker

    fmt = registry.Format(name="crash", extensions=(".crash",), read_mesh=crash)
    monkeypatch.setitem(registry._BY_EXTENSION, ".crash", fmt)
    monkeypatch.setitem(registry._BY_NAME, "crash", fmt)
    code = main(["convert", str(tmp_path / "in"), "-o", str(tmp_path / "out"), "--to", "ply",
                 "-j", "2"])
    assert code == 1
    text = capsys.readouterr().out
    line = next(row for row in text.splitlines() if "evil.crash" in row)
    assert "failed" in line and "crashed" in text
    for name in meshes:
        assert (tmp_path / "out" / f"{name}.ply").is_file()


def test_a_crashing_file_costs_a_try_to_itself_only(tmp_path, capsys, monkeypatch):
    # A pool that breaks used to fail every job it held. Handed all 40 inputs at once, it
    # took them all down with the crash, and after two crashes each of them ran alone, in
    # a pool (a process) of its own; handed a few at a time, the jobs in flight still
    # counted a try each. Now only the job the worker was running when it died does.
    import json

    (tmp_path / "in").mkdir()
    for i in range(40):  # each takes a while, so that most are not done at the crash
        exporters.write_mesh(sphere(1.0, 150 + i, 75), tmp_path / "in" / f"s{i:02d}.3d")
    (tmp_path / "in" / "a_evil.crash").write_text("boom")  # (planned first)

    def crash(path):
        os._exit(7)

    fmt = registry.Format(name="crash", extensions=(".crash",), read_mesh=crash)
    monkeypatch.setitem(registry._BY_EXTENSION, ".crash", fmt)
    monkeypatch.setitem(registry._BY_NAME, "crash", fmt)
    manifest = tmp_path / "runs.jsonl"
    code = main(["convert", str(tmp_path / "in"), "-o", str(tmp_path / "out"), "--to", "glb",
                 "-j", "2", "--manifest", str(manifest)])
    assert code == 1
    capsys.readouterr()
    lines = [json.loads(line) for line in manifest.read_text().splitlines()]
    assert len(lines) == 41
    failed = [e for e in lines if e["status"] == "failed"]
    assert [Path(e["input"]).name for e in failed] == ["a_evil.crash"]
    assert "crashed" in failed[0]["error"]
    workers = {e["worker"] for e in lines if e["status"] == "ok"}
    assert len(workers) <= 12, sorted(workers)  # 3 pools of 2, and a few jobs alone
    # and only the file that crashed is counted a try: no other ever has to run alone, in
    # a pool of its own (each worker of a pool of 2 is handed 2 jobs at once)
    ran = Counter(e["worker"] for e in lines if e["status"] == "ok")
    assert min(ran.values()) >= 2, ran


def test_progress_bar_only_on_a_terminal(tmp_path):
    make_inputs(tmp_path / "in", count=2, bad=())
    done = subprocess.run(
        [sys.executable, "-m", "meshgen", "convert", str(tmp_path / "in"), "-o",
         str(tmp_path / "out"), "--to", "ply"], capture_output=True, text=True,
    )
    assert done.returncode == 0, done.stderr
    assert "converting" not in done.stdout and "\r" not in done.stdout
    assert "2 converted" in done.stdout
    # on a terminal (a pseudo-terminal here) the bar is drawn: "n/2" counts appear
    import pty

    master, slave = pty.openpty()
    proc = subprocess.Popen(
        [sys.executable, "-m", "meshgen", "convert", str(tmp_path / "in"), "-o",
         str(tmp_path / "tty"), "--to", "ply"], stdout=slave, stderr=slave,
    )
    os.close(slave)
    chunks = []
    while True:
        try:
            chunk = os.read(master, 65536)
        except OSError:  # EIO: the child closed the terminal
            break
        if not chunk:
            break
        chunks.append(chunk)
    os.close(master)
    assert proc.wait(timeout=120) == 0
    screen = b"".join(chunks).decode("utf-8", errors="replace")
    assert "2/2" in screen and "2 converted" in screen


# -- scenes ------------------------------------------------------------------------------------


def reference_scene(folder):
    from meshgen.pipeline.preservation import write_reference

    return write_reference("xml", folder)


def test_scene_to_a_folder_of_3d_files(tmp_path, capsys):
    from meshgen.scenes import read_scene

    src = reference_scene(tmp_path / "src")
    out = tmp_path / "out"
    assert main(["convert", str(src), str(out) + "/", "--to", "3d"]) == 0
    assert sorted(p.name for p in out.iterdir()) == ["ball.3d", "checker.png", "reference.xml"]
    assert (out / "checker.png").read_bytes() == (tmp_path / "src" / "checker.png").read_bytes()
    original = read_scene(src, mesh_loader=exporters.read_mesh)
    copy = read_scene(out / "reference.xml", mesh_loader=exporters.read_mesh)
    assert [n.name for n in copy.nodes()] == [n.name for n in original.nodes()]
    for (_, a), (_, b) in zip(original.models(), copy.models()):
        assert a.material == b.material and b.file == "ball.3d"
        assert a.mesh == b.mesh  # PLY and .3d both keep float32 exactly
    assert len(copy.meshes()) == 1  # the two models still share one mesh
    assert len(copy.lights()) == 1 and len(copy.animations()) == 1


def test_scene_to_3d_keeps_the_layout_build_gives(tmp_path, capsys):
    # the demo keeps its pictures under textures/: both commands keep them there
    from meshgen.scenes import demos, read_scene

    source = demos.path("solar_system")
    assert main(["convert", str(source), str(tmp_path / "converted"), "--to", "3d",
                 "--generate-missing"]) == 0
    assert main(["build", str(source), "-o", str(tmp_path / "built"),
                 "--generate-missing"]) == 0

    def layout(folder):
        return sorted(p.relative_to(folder).as_posix() for p in folder.rglob("*"))

    converted = layout(tmp_path / "converted")
    assert converted == layout(tmp_path / "built")
    assert "textures/earth.png" in converted and "earth.png" not in converted
    copy = read_scene(tmp_path / "converted" / "solar_system.xml")
    textures = [m.texture for _, m in copy.models() if m.texture is not None]
    assert textures and all(t.parent == (tmp_path / "converted" / "textures").resolve()
                            for t in textures)


def test_scene_to_one_mesh_flattens_and_warns(tmp_path, capsys):
    src = reference_scene(tmp_path / "src")
    assert main(["convert", str(src), str(tmp_path / "flat.ply")]) == 0
    err = capsys.readouterr().err
    for needle in ("hierarchy is flattened", "written at t = 0", "cannot hold materials",
                   "cannot hold textures", "cannot hold lights"):
        assert needle in err
    ball = exporters.read_mesh(tmp_path / "src" / "ball.ply")
    flat = exporters.read_mesh(tmp_path / "flat.ply")
    assert flat.triangle_count == 2 * ball.triangle_count
    # the first model sits at x = 1, the second at 1 + 3 (its spin is at angle 0 at t = 0)
    n = ball.vertex_count
    np.testing.assert_allclose(flat.positions[:n], ball.positions + [1, 0, 0], atol=1e-6)
    np.testing.assert_allclose(flat.positions[n:], ball.positions + [4, 0, 0], atol=1e-6)


def test_scene_to_a_scene_format_has_nothing_to_warn_about(tmp_path, capsys):
    src = reference_scene(tmp_path / "src")
    assert main(["convert", str(src), str(tmp_path / "scene.glb")]) == 0
    assert "warning" not in capsys.readouterr().err


def test_mesh_operations_apply_to_every_mesh_of_a_scene(tmp_path, capsys):
    src = reference_scene(tmp_path / "src")
    out = tmp_path / "out"
    argv = ["convert", str(src), str(out), "--to", "3d", "--recompute-normals", "flat"]
    assert main(argv) == 0
    ball = exporters.read_mesh(out / "ball.3d")
    assert ball.vertex_count == 3 * ball.triangle_count
    assert "ball.ply: normals: flat" in capsys.readouterr().out


def course_scene_with_models(folder):
    """A real course scene with stand-in model files and textures beside it."""
    import re
    import shutil

    from PIL import Image

    name = "phase4_joaosg56_solar_system_lights_textures.xml"
    source = Path(__file__).resolve().parents[1] / "data" / "course-scenes" / name
    folder.mkdir(parents=True)
    shutil.copyfile(source, folder / name)
    text = source.read_text(errors="replace")
    for model in set(re.findall(r"file\s*=\s*[\"']([^\"']+)", text)):
        write(sphere(1, 12, 6), folder / model)
    for texture in set(re.findall(r"texture\s*=\s*[\"']([^\"']+)", text)):
        Image.new("RGB", (2, 2), (200, 120, 40)).save(folder / texture)
    models = len(re.findall(r"<model\b", text))
    return folder / name, models


@pytest.mark.parametrize("target", ["folder", "glb", "usdz", "obj"])
def test_a_course_scene_converts_end_to_end(target, tmp_path, capsys):
    from meshgen.scenes import read_scene

    src, models = course_scene_with_models(tmp_path / "course")
    if target == "folder":
        out = tmp_path / "out"
        assert main(["convert", str(src), str(out), "--to", "3d"]) == 0
        copy = read_scene(out / src.name, mesh_loader=exporters.read_mesh)
        assert len(copy.models()) == models
        assert {p.suffix for p in out.iterdir()} >= {".3d", ".xml", ".jpeg"}
    else:
        out = tmp_path / f"scene.{target}"
        assert main(["convert", str(src), str(out)]) == 0
        mesh = exporters.read_mesh(out)
        assert mesh.triangle_count == models * sphere(1, 12, 6).triangle_count


def test_a_scene_is_not_converted_into_its_own_folder(tmp_path, capsys):
    src = reference_scene(tmp_path / "src")
    before = {p.name: p.read_bytes() for p in (tmp_path / "src").iterdir()}
    assert main(["convert", str(src), str(tmp_path / "src") + "/", "--to", "3d"]) == 1
    assert "own folder" in capsys.readouterr().err
    assert {p.name: p.read_bytes() for p in (tmp_path / "src").iterdir()} == before


@pytest.mark.parametrize("target", ["out", "scene.glb", "scene.usdc"])
def test_the_official_course_test_file_converts_with_generated_models(target, tmp_path, capsys):
    import re
    import shutil

    from meshgen.scenes import read_scene

    source = Path(__file__).resolve().parents[1] / "data" / "course-scenes" / "test_4_6.xml"
    shutil.copyfile(source, tmp_path / source.name)
    text = source.read_text()
    models = len(re.findall(r"<model\b", text))
    files = set(re.findall(r"file\s*=\s*\"([^\"]+)\"", text))
    argv = ["convert", str(tmp_path / source.name), str(tmp_path / target),
            "--generate-missing"] + (["--to", "3d"] if target == "out" else [])
    assert main(argv) == 0
    if target == "out":
        assert {p.name for p in (tmp_path / "out").glob("*.3d")} == files
        copy = read_scene(tmp_path / "out" / source.name, mesh_loader=exporters.read_mesh)
        assert len(copy.models()) == models
    else:
        scene = read_scene(tmp_path / source.name, generate_missing=True)
        drawn = sum(model.mesh.triangle_count for _, model in scene.models())
        assert exporters.read_mesh(tmp_path / target).triangle_count == drawn


@pytest.mark.parametrize("target", ["flat.ply", "out"])
def test_scale_and_up_axis_move_a_whole_scene(target, tmp_path, capsys):
    from meshgen.scenes import read_scene

    from meshgen.ops import change_up_axis
    from meshgen.pipeline.convert import flatten_scene

    src = reference_scene(tmp_path / "src")
    original = flatten_scene(read_scene(src, mesh_loader=exporters.read_mesh))
    argv = ["convert", str(src), str(tmp_path / target), "--scale", "2", "--up-axis", "z"]
    assert main(argv + (["--to", "3d"] if target == "out" else [])) == 0
    if target == "out":
        moved = flatten_scene(read_scene(tmp_path / "out" / "reference.xml",
                                         mesh_loader=exporters.read_mesh))
        # the mesh file itself is untouched: the scene carries the scale and the turn
        assert exporters.read_mesh(tmp_path / "out" / "ball.3d") == exporters.read_mesh(
            tmp_path / "src" / "ball.ply")
    else:
        moved = exporters.read_mesh(tmp_path / target)
        assert "hierarchy is flattened" in capsys.readouterr().err
    x, y, z = (original.positions.astype(np.float64) * 2).T
    np.testing.assert_allclose(moved.positions, np.stack([x, -z, y], axis=1), atol=1e-5)
    expected = change_up_axis(original, "z")
    np.testing.assert_allclose(moved.normals, expected.normals, atol=1e-5)


def test_an_outdir_inside_the_input_folder_is_not_read_back_as_input(tmp_path, capsys):
    # a folder input finds the files of the batch's own output extension in OUTDIR: they
    # are the last run's outputs, not inputs (each run nested them one level deeper)
    make_inputs(tmp_path / "d", count=2, bad=())
    out = tmp_path / "d" / "out"
    for _ in range(3):
        assert main(["convert", str(tmp_path / "d"), "-r", "-o", str(out), "--to", "ply"]) == 0
    assert sorted(p.relative_to(out).as_posix() for p in out.rglob("*")) == ["t0.ply", "t1.ply"]


def test_a_batch_into_its_own_input_folder_runs_again_and_keeps_lookalike_files(tmp_path,
                                                                                capsys):
    folder = tmp_path / "q"
    make_inputs(folder, count=1, bad=())
    # a user's file with a name like a temporary of t0.obj, but not mkstemp's 8 characters
    (folder / ".t0.v2.tmp.ply").write_bytes(b"ply\n")
    assert main(["convert", str(folder), "-o", str(folder), "--to", "ply"]) == 0
    capsys.readouterr()
    # the second run: t0.ply is an output, not a second input for t0.ply
    assert main(["convert", str(folder), "-o", str(folder), "--to", "ply"]) == 0
    assert "1 up to date" in capsys.readouterr().out
    assert (folder / ".t0.v2.tmp.ply").read_bytes() == b"ply\n"


def test_a_folder_where_an_output_goes_is_not_up_to_date_and_is_named(tmp_path, capsys):
    make_inputs(tmp_path / "in", count=1, bad=())
    (tmp_path / "out" / "t0.ply").mkdir(parents=True)
    assert main(["convert", str(tmp_path / "in"), "-o", str(tmp_path / "out"), "--to",
                 "ply"]) == 1
    line = next(x for x in capsys.readouterr().out.splitlines() if "t0.obj" in x)
    assert "failed" in line and str(tmp_path / "out" / "t0.ply") in line and ".tmp" not in line


def test_a_fifo_among_the_inputs_of_a_manifest_batch_fails_without_waiting(tmp_path):
    # hashed for the manifest before anything checked it, a FIFO waited for a writer
    make_inputs(tmp_path / "in", count=1, bad=())
    os.mkfifo(tmp_path / "in" / "f.obj")  # (named: a folder's listing leaves FIFOs out)
    done = subprocess.run([sys.executable, "-m", "meshgen", "convert",
                           str(tmp_path / "in" / "f.obj"), str(tmp_path / "in" / "t0.obj"),
                           "-o", str(tmp_path / "out"), "--to", "ply", "-j", "1",
                           "--manifest", str(tmp_path / "m.jsonl")],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 1, done.stderr
    assert "FIFO" in next(x for x in done.stdout.splitlines() if "f.obj" in x)
    assert (tmp_path / "out" / "t0.ply").stat().st_size > 0


def test_ctrl_c_in_a_job_that_swallows_it_stops_a_one_worker_batch(tmp_path, monkeypatch):
    # trimesh's OBJ export catches BaseException: a KeyboardInterrupt raised inside a job
    # run in this process was swallowed there, the job failed, and the batch went on
    from meshgen.pipeline import batch

    make_inputs(tmp_path / "in", count=3, bad=())
    jobs = batch.plan([str(tmp_path / "in")], tmp_path / "out", "ply")
    real, ran = batch.run_job, []

    def swallowing(job, *args, **kwargs):
        ran.append(job)
        if len(ran) == 1:
            try:
                os.kill(os.getpid(), signal.SIGINT)
                time.sleep(0.5)  # (the signal arrives in here)
            except BaseException:  # noqa: BLE001 (as the library does)
                pass
        return real(job, *args, **kwargs)

    monkeypatch.setattr(batch, "run_job", swallowing)
    with pytest.raises(batch.Interrupted) as info:
        batch.run_batch(jobs, batch.Options(), workers=1, force=True)
    assert info.value.exit_code == 130 and info.value.leftovers == []
    assert ran == jobs[:1]  # no other job began after the swallowed interrupt


def test_ctrl_c_interrupts_a_one_worker_batch_within_its_job(tmp_path, monkeypatch):
    # not held until the job ends: a long (or hung) job is stopped at once
    from meshgen.pipeline import batch

    make_inputs(tmp_path / "in", count=2, bad=())
    jobs = batch.plan([str(tmp_path / "in")], tmp_path / "out", "ply")
    slept = []

    def long_job(job, *args, **kwargs):
        os.kill(os.getpid(), signal.SIGINT)
        for _ in range(100):
            time.sleep(0.05)
        slept.append(job)  # (reached only if the interrupt waited for the job)

    monkeypatch.setattr(batch, "run_job", long_job)
    with pytest.raises(batch.Interrupted):
        batch.run_batch(jobs, batch.Options(), workers=1, force=True)
    assert slept == []


def test_a_manifest_that_is_an_output_or_an_input_of_the_batch_is_refused(tmp_path, capsys):
    make_inputs(tmp_path / "in", count=1, bad=())
    out = tmp_path / "out"
    for manifest, role in ((out / "t0.ply", "an output"), (tmp_path / "in" / "t0.obj",
                                                          "an input")):
        before = manifest.read_bytes() if manifest.exists() else None
        code = main(["convert", str(tmp_path / "in"), "-o", str(out), "--to", "ply",
                     "--manifest", str(manifest)])
        assert code == 2 and f"is {role} of this batch" in capsys.readouterr().err
        assert (manifest.read_bytes() if manifest.exists() else None) == before


@pytest.mark.parametrize("command", ["validate", "render"])
def test_sigterm_stops_a_validate_or_render_batch_as_it_stops_convert(tmp_path, command):
    # only convert turned SIGTERM into the batch's interrupt: validate and render were
    # killed outright, without the message or the sweep of their temporaries
    folder = tmp_path / "in"
    folder.mkdir()
    for k in range(60):  # (the signal comes at the first output: 59 jobs of margin)
        write(sphere(1.0, 160, 160), folder / f"s{k}.3d")
    out = tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-m", "meshgen", command, str(folder), "-o",
                             f"{out}/", "-j", "2"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and not any(out.glob("s*.*")) and proc.poll() is None:
        time.sleep(0.05)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 143, err
    assert "interrupted after" in err and "no partial outputs were left" in err
    assert not [p for p in out.iterdir() if ".tmp" in p.name]


def test_a_symlink_beside_its_target_gets_its_own_output_and_a_file_named_twice_one(tmp_path,
                                                                                    capsys):
    make_inputs(tmp_path / "d", count=1, bad=())
    (tmp_path / "d" / "alias.obj").symlink_to("t0.obj")
    again = f"{tmp_path}/d/./t0.obj"  # (the folder's t0.obj, named once more)
    assert main(["convert", str(tmp_path / "d"), again, "-o", str(tmp_path / "o"), "--to",
                 "ply"]) == 0
    assert "2 converted" in capsys.readouterr().out
    assert sorted(p.name for p in (tmp_path / "o").iterdir()) == ["alias.ply", "t0.ply"]


def test_a_manifest_where_validate_writes_its_summary_is_refused(tmp_path, capsys):
    make_inputs(tmp_path / "in", count=1, bad=())
    out = tmp_path / "out"
    code = main(["validate", str(tmp_path / "in"), "-o", f"{out}/", "--manifest",
                 str(out / "summary.json")])
    assert code == 2 and "is a file this batch writes (summary.json)" in capsys.readouterr().err


def test_a_folder_holding_only_the_batchs_own_outputs_says_so(tmp_path, capsys):
    make_inputs(tmp_path / "ip", count=1, bad=())  # t0.obj, into its own folder as .obj
    assert main(["convert", str(tmp_path / "ip"), "-o", str(tmp_path / "ip"), "--to",
                 "obj"]) == 2
    err = capsys.readouterr().err
    assert "the 1 .obj file(s) found in" in err and "own outputs" in err


@pytest.mark.parametrize("stem", [245, 251], ids=["long", "longest"])
def test_temporaries_of_long_names_fit_and_are_known_to_the_sweep(tmp_path, monkeypatch,
                                                                   stem):
    # a legal output name of up to 255 bytes: its temporary (14 bytes more, and a
    # library's own beside that) used to pass the limit, and the write failed
    from meshgen.fileio import NAME_MAX, atomic_path, write_together

    target = tmp_path / ("é" * (stem // 2) + "L" * (stem % 2) + ".ply")
    assert len(os.fsencode(target.name)) <= NAME_MAX
    pattern = temporary_names(target)
    # (atomic_path leaves 16 bytes for a library's own temporary named after its own)
    for make, room in ((lambda: atomic_output(target, "wb"), 0),
                       (lambda: atomic_path(target), 16)):
        with pytest.raises(RuntimeError):
            with make():
                (made,) = [p for p in tmp_path.iterdir() if p != target]
                assert len(os.fsencode(made.name)) <= NAME_MAX - room
                assert pattern.match(made.name), made.name
                raise RuntimeError
    original, seen = os.replace, []

    def spy(src, dst):
        seen.append(Path(src).name)
        original(src, dst)

    monkeypatch.setattr(os, "replace", spy)
    write_together([(target, [b"x"])])
    monkeypatch.undo()
    assert len(seen) == 1 and pattern.match(seen[0]) and target.read_bytes() == b"x"


@pytest.mark.parametrize("to", ["obj", "gltf", "usdc"])
def test_a_batch_writes_outputs_of_long_names(tmp_path, capsys, to):
    name = "L" * 245
    (tmp_path / "in").mkdir()
    write(box(1.0), tmp_path / "in" / f"{name}.obj")
    assert main(["convert", str(tmp_path / "in"), "-o", str(tmp_path / "out"), "--to",
                 to]) == 0, capsys.readouterr().out
    assert (tmp_path / "out" / f"{name}.{to}").stat().st_size > 0
    assert not [p for p in (tmp_path / "out").iterdir() if ".tmp" in p.name]


def test_the_summary_of_hostile_names_links_each_report_and_nothing_else(tmp_path, capsys):
    # a name was put into href escaped for HTML only: "javascript:..." was a link that
    # ran script, "#" and "?" cut the link short; and a name that is not UTF-8 failed
    # the summary with an internal error
    import os
    from html.parser import HTMLParser

    src = tmp_path / "in"
    src.mkdir()
    names = ["javascript:alert(1).obj", "a#b?c%41.obj", "plain.obj"]
    for name in names:
        exporters.write_mesh(sphere(1, 6, 4), src / name)
    odd = os.fsdecode(b"bad\xff.obj")
    exporters.write_mesh(sphere(1, 6, 4), src / odd)
    out = tmp_path / "v"
    main(["validate", str(src), "-o", f"{out}/"])
    assert "internal error" not in capsys.readouterr().err

    links = []

    class Links(HTMLParser):
        def handle_starttag(self, tag, attrs):
            if tag == "a":
                links.append(dict(attrs)["href"])

    page = (out / "summary.html").read_bytes().decode("utf-8")  # (UTF-8, whole)
    Links().feed(page)
    assert "bad?.obj" in page
    from urllib.parse import unquote_to_bytes, urlsplit
    assert len(links) == 4 and all(link.startswith("./") for link in links)
    for link in links:
        assert urlsplit(link).scheme == "" and not urlsplit(link).fragment
        target = out / os.fsdecode(unquote_to_bytes(link[2:]))
        assert target.is_file() and target.suffix == ".json", link


def test_the_summary_counts_warnings_and_jobs_that_failed_for_another_reason(tmp_path):
    src = tmp_path / "in"
    src.mkdir()
    exporters.write_mesh(sphere(1, 6, 4), src / "good.obj")
    with open(src / "good.obj", "a") as handle:
        handle.write("v 9 9 9\n")  # (a vertex no face uses: a warning)
    exporters.write_mesh(sphere(1, 6, 4), src / "blocked.obj")
    (src / "bad.obj").write_text("v 1 2\nf 1 2 3\n")
    out = tmp_path / "v"
    (out / "blocked.json").mkdir(parents=True)  # (its report cannot be written)
    main(["validate", str(src), "-o", f"{out}/"])
    data = json.loads((out / "summary.json").read_text())
    assert (data["files"], data["unreadable"], data["failed"]) == (3, 1, 1)
    rows = {Path(r["input"]).name: r for r in data["worst"]}
    assert rows["bad.obj"]["codes"] == {"UNREADABLE": 1} and rows["bad.obj"]["errors"] == 1
    assert rows["blocked.obj"]["codes"] == {} and rows["blocked.obj"]["failure"]
    assert data["withWarnings"] == 1 and rows["good.obj"]["warnings"] >= 1
    page = (out / "summary.html").read_text()
    assert "with warnings" in page and "not validated" in page


def test_an_interrupt_counts_every_input_that_ended_failed_ones_too(tmp_path, capsys,
                                                                     monkeypatch):
    # (the message counted only the inputs that did not fail: "after 0 of 6 files" with
    # the failed one's line already in the manifest)
    from meshgen.pipeline import batch

    make_inputs(tmp_path / "in", count=5)  # bad.obj sorts first
    ran = []
    real = batch.run_job

    def run_job(*args, **kwargs):
        if len(ran) == 3:
            raise KeyboardInterrupt
        ran.append(args[0])
        return real(*args, **kwargs)

    monkeypatch.setattr(batch, "run_job", run_job)
    manifest = tmp_path / "m.jsonl"
    code = main(["convert", str(tmp_path / "in"), "-o", str(tmp_path / "out"), "--to", "ply",
                 "-j", "1", "--manifest", str(manifest)])
    assert code == 130
    assert "interrupted after 3 of 6 files (1 failed);" in capsys.readouterr().err
    assert len(manifest.read_text().splitlines()) == 3


def test_an_input_over_its_readers_limit_is_refused_before_it_is_hashed(tmp_path,
                                                                       monkeypatch):
    # (a sparse file of terabytes was hashed whole for the manifest, then refused)
    from meshgen.confine import DEFAULT_MAX_BYTES
    from meshgen.pipeline import manifest as manifest_module

    folder = tmp_path / "in"
    folder.mkdir()
    with open(folder / "huge.stl", "wb") as handle:
        handle.truncate(DEFAULT_MAX_BYTES + 1)  # (sparse: no disk used)
    hashed = []
    real = manifest_module.file_digest
    monkeypatch.setattr(manifest_module, "file_digest",
                        lambda path: hashed.append(path) or real(path))
    jobs = plan([str(folder)], tmp_path / "out", ".obj")
    with Manifest(tmp_path / "m.jsonl") as manifest:
        (result,) = run_batch(jobs, Options(), manifest=manifest)
    assert result.status == "failed" and "over the limit" in result.error
    assert hashed == []


def test_running_out_of_memory_is_said_so_not_an_internal_error(tmp_path, capsys,
                                                                 monkeypatch):
    from meshgen.pipeline import convert as convert_module

    make_inputs(tmp_path / "in", count=1, bad=())

    def exhausted(*args, **kwargs):
        raise MemoryError

    monkeypatch.setattr(convert_module, "process_mesh", exhausted)
    assert main(["convert", str(tmp_path / "in" / "t0.obj"), str(tmp_path / "t0.ply")]) == 1
    err = capsys.readouterr().err
    assert "out of memory" in err and "internal error" not in err
    (result,) = run_batch(plan([str(tmp_path / "in")], tmp_path / "out", ".ply"), Options())
    assert result.error.startswith("out of memory") and "internal" not in result.error


def test_output_names_that_are_not_utf8(tmp_path, capsys):
    # (a .gltf of such a name failed with an internal error, its buffer's URI cannot hold
    # the name's bytes; a .usda failed naming its temporary)
    import os

    source = tmp_path / "t.obj"
    exporters.write_mesh(torus(2, 0.5, 6, 4), source)
    gltf = tmp_path / os.fsdecode(b"bad\xff.gltf")
    assert main(["convert", str(source), str(gltf)]) == 0
    assert (tmp_path / "bad\ufffd.bin").is_file()
    assert exporters.read_mesh(gltf).triangle_count == exporters.read_mesh(source).triangle_count
    usda = tmp_path / os.fsdecode(b"bad\xff.usda")
    capsys.readouterr()
    assert main(["convert", str(source), str(usda)]) == 1
    err = capsys.readouterr().err
    assert "path is not UTF-8" in err and ".tmp" not in err and "internal" not in err
    assert not usda.exists() and not [p for p in tmp_path.iterdir() if ".tmp" in p.name]


def test_names_and_messages_reach_the_terminal_with_their_controls_escaped(tmp_path, capsys):
    folder = tmp_path / "in"
    folder.mkdir()
    exporters.write_mesh(torus(2, 0.5, 6, 4), folder / "e\x1b[2J.obj")
    (folder / "bad\x1b]0;x\x07.obj").write_text("v 1 2\nf 1 2 3\n")
    assert main(["convert", str(folder), "-o", str(tmp_path / "out"), "--to", "ply"]) == 1
    assert main(["convert", str(tmp_path / "no\x1b[2J.obj"), str(tmp_path / "x.ply")]) == 1
    out, err = capsys.readouterr()
    assert "\x1b" not in out + err and "\x07" not in out + err
    assert "e\\x1b[2J.obj" in out and "no\\x1b[2J.obj: no such file" in err


def test_a_pattern_takes_the_files_meshgen_reads_as_a_folder_does(tmp_path, capsys):
    # ('in/*' over a .gltf and its .bin: "f.bin and f.gltf would both be written")
    folder = tmp_path / "in"
    folder.mkdir()
    exporters.write_mesh(torus(2, 0.5, 6, 4), folder / "f.gltf")
    (folder / "notes.txt").write_text("hello")
    assert main(["convert", f"{folder}/*", "-o", str(tmp_path / "out"), "--to", "ply"]) == 0
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["f.ply"]
    assert main(["convert", f"{folder}/*.txt", "-o", str(tmp_path / "o2"), "--to", "ply"]) == 2
    assert "matches no file of a format meshgen reads (1 other file)" in capsys.readouterr().err


@pytest.mark.parametrize("extra", [["--to", "png"], ["--to", "GIF"]])
def test_a_batch_to_a_picture_format_is_one_usage_error(tmp_path, capsys, extra):
    make_inputs(tmp_path / "in", count=2, bad=())
    assert main(["convert", str(tmp_path / "in"), "-o", str(tmp_path / "out"), *extra]) == 2
    assert "is a picture, not a mesh or scene format" in capsys.readouterr().err


@pytest.mark.parametrize("extra", [["--camera", "1,2,3"], ["--orbits"], ["--speed", "2"],
                                   ["--sky", "sky.png"]])
def test_render_batch_refuses_the_options_it_would_ignore(tmp_path, capsys, extra):
    make_inputs(tmp_path / "in", count=1, bad=())
    assert main(["render", str(tmp_path / "in"), "-o", str(tmp_path / "out"), *extra]) == 2
    assert f"{extra[0]} is for one IN OUT" in capsys.readouterr().err
    assert not (tmp_path / "out").exists()


def test_jobs_with_a_scheduler_is_a_usage_error_not_ignored(tmp_path, capsys, monkeypatch):
    make_inputs(tmp_path / "in", count=1, bad=())
    argv = ["convert", str(tmp_path / "in"), "-o", str(tmp_path / "out"), "--to", "ply",
            "-j", "3"]
    assert main([*argv, "--scheduler", "tcp://127.0.0.1:9"]) == 2
    assert "-j sets local worker processes" in capsys.readouterr().err
    monkeypatch.setenv("MESHGEN_SCHEDULER", "tcp://127.0.0.1:9")
    assert main(argv) == 2
    assert "$MESHGEN_SCHEDULER" in capsys.readouterr().err
    assert not (tmp_path / "out").exists()
    monkeypatch.delenv("MESHGEN_SCHEDULER")
    assert main(argv) == 0


def test_a_pattern_with_from_takes_every_file_it_matches(tmp_path):
    folder = tmp_path / "fm"
    folder.mkdir()
    for name in ("a.mesh", "b.mesh"):
        exporters.write_mesh(torus(2, 0.5, 6, 4), folder / name, format="obj")
    assert main(["convert", f"{folder}/*.mesh", "--from", "obj", "-o", str(tmp_path / "o"),
                 "--to", "ply"]) == 0
    assert sorted(p.name for p in (tmp_path / "o").iterdir()) == ["a.ply", "b.ply"]


@pytest.mark.parametrize("argv", [
    ["convert", "{tmp}/nope\nmeshgen: all good.obj", "{tmp}/o.stl"],
    ["validate", "{tmp}/z\x1b[2Jq.obj"],
    ["info", "{tmp}/z\x1b[2Jq.obj"],
])
def test_a_name_cannot_forge_a_line_or_drive_the_terminal(tmp_path, capsys, argv):
    exporters.write_mesh(torus(2, 0.5, 6, 4), tmp_path / "z\x1b[2Jq.obj")
    main([a.format(tmp=tmp_path) for a in argv])
    out, err = capsys.readouterr()
    assert "\x1b" not in out + err
    assert not any(line.startswith("meshgen: all good") for line in (out + err).splitlines())


def test_render_batch_refuses_a_speed_of_zero_too(tmp_path, capsys):
    make_inputs(tmp_path / "in", count=1, bad=())
    assert main(["render", str(tmp_path / "in"), "-o", str(tmp_path / "out"),
                 "--speed", "0"]) == 2
    assert "--speed is for one IN OUT" in capsys.readouterr().err


def test_escapes_leave_the_spaces_of_every_script_and_the_joiners():
    from meshgen.words import printable

    for name in ["模型\u3000一.obj", "Screenshot at 10.00.00\u202fPM.obj", "a\u00a0b.obj",
                 "\u0645\u06cc\u200c\u0634\u0648\u062f.obj", "\U0001f468\u200d\U0001f4bb.obj"]:
        assert printable(name) == name
    assert printable("a\u202eb\u2028c\x00") == "a\\u202eb\\u2028c\\x00"


def test_a_name_cannot_take_a_line_of_a_markdown_report(tmp_path, capsys):
    name = "a\n# forged heading\x1b[2J.obj"
    exporters.write_mesh(torus(2, 0.5, 6, 4), tmp_path / name)
    main(["validate", str(tmp_path / name), "--format", "md"])
    out = capsys.readouterr().out
    assert "\x1b" not in out and not any(line.startswith("# forged") for line in out.splitlines())
