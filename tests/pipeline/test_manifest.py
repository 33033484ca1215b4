"""The batch manifest on its own: whole lines only (a torn last line ignored and cut off), a
bad line named by its number, an interrupted batch's lines, and `meshgen batch status`."""

from __future__ import annotations

import contextlib
import dataclasses
import json
import os
from pathlib import Path

import pytest
from meshgen.exporters import registry

from meshgen import exporters, torus
from meshgen.cli import main
from meshgen.errors import MeshgenError
from meshgen.fileio import atomic_output
from meshgen.pipeline.batch import Interrupted, plan, run_batch
from meshgen.pipeline.convert import Options
from meshgen.pipeline.manifest import Manifest, read_entries, summary
from meshgen.pipeline.tasks import ConvertTask, RenderTask, ValidateTask


def line(name, status="ok", **fields):
    return json.dumps({"input": name, "status": status, **fields}) + "\n"


def kept_batch(tmp_path, task, outdir, count=1):
    """The jobs of `count` small meshes into tmp_path/outdir, and a function that runs
    them with the manifest tmp_path/m.jsonl and returns their statuses."""
    (tmp_path / "in").mkdir()
    for i in range(count):
        exporters.write_mesh(torus(2, 0.5, 6 + i, 4), tmp_path / "in" / f"t{i}.obj")
    jobs = plan([str(tmp_path / "in")], tmp_path / outdir, task.extension)

    def run():
        with Manifest(tmp_path / "m.jsonl") as manifest:
            return [r.status for r in run_batch(jobs, task, manifest=manifest)]

    return jobs, run


def test_a_torn_last_line_is_ignored_by_readers_and_cut_off_by_the_next_writer(tmp_path):
    path = tmp_path / "m.jsonl"
    path.write_text(line("/a") + line("/b", "failed", error="bad") + '{"input": "/c", "sta')
    assert [e["input"] for e in read_entries(path)] == ["/a", "/b"]
    with Manifest(path) as manifest:
        assert set(manifest.previous) == {"/a", "/b"}
        manifest.append({"input": "/c", "status": "ok"})
    text = path.read_text()
    assert text.endswith("\n") and text.count("\n") == 3
    assert [json.loads(x)["input"] for x in text.splitlines()] == ["/a", "/b", "/c"]


@pytest.mark.parametrize("text", ["my notes", '{"asset":{"version":"2.0"}}',
                                  '{"input": 5, "status": "ok"}'])
def test_a_file_that_is_no_manifest_is_refused_and_left_as_it_was(tmp_path, text, capsys):
    # (one line without a newline was taken for a torn line, and cut off: the file named
    # by mistake was emptied)
    path = tmp_path / "notes.txt"
    path.write_text(text)
    source = tmp_path / "t.obj"
    exporters.write_mesh(torus(2, 0.5, 6, 4), source)
    assert main(["convert", str(source), "-o", str(tmp_path / "out"), "--to", "ply",
                 "--manifest", str(path)]) != 0
    assert "notes.txt:1: not a manifest line" in capsys.readouterr().err
    assert path.read_text() == text
    assert not (tmp_path / "out").exists()  # (nothing made for a batch that never ran)
    assert main(["batch", "status", str(path)]) == 2
    with pytest.raises(MeshgenError, match=r"notes\.txt:1: not a manifest line"):
        read_entries(path)


def test_a_whole_last_line_without_its_newline_is_kept(tmp_path):
    # (a line edited by hand, saved without the newline at the end)
    path = tmp_path / "m.jsonl"
    path.write_text(line("/a") + line("/b", "failed", error="bad").rstrip("\n"))
    assert [e["input"] for e in read_entries(path)] == ["/a", "/b"]
    with Manifest(path) as manifest:
        manifest.append({"input": "/c", "status": "ok"})
    assert [json.loads(x)["input"] for x in path.read_text().splitlines()] == ["/a", "/b", "/c"]


def test_a_line_is_reused_only_for_its_own_outdir(tmp_path):
    # (the same manifest with another -o: the outputs it names are the other folder's)
    (tmp_path / "in").mkdir()
    exporters.write_mesh(torus(2, 0.5, 6, 4), tmp_path / "in" / "t.obj")
    path = tmp_path / "m.jsonl"
    task = ConvertTask(Options())
    for outdir, expected in [("o1", "converted"), ("o1", "skipped"), ("o2", "converted"),
                             ("o2", "skipped")]:
        jobs = plan([str(tmp_path / "in")], tmp_path / outdir, ".ply")
        with Manifest(path) as manifest:
            assert [r.status for r in run_batch(jobs, task, manifest=manifest)] == [expected]
        assert (tmp_path / outdir / "t.ply").is_file()


def test_a_bad_line_in_the_middle_is_an_error_naming_the_line(tmp_path):
    path = tmp_path / "m.jsonl"
    path.write_text(line("/a") + "not json\n" + line("/b"))
    with pytest.raises(MeshgenError, match=r"m\.jsonl:2: not a manifest line"):
        read_entries(path)
    path.write_text(line("/a") + json.dumps({"input": "/b", "status": "maybe"}) + "\n")
    with pytest.raises(MeshgenError, match=r"m\.jsonl:2: .*ok, failed, skipped"):
        Manifest(path)


def test_the_status_of_the_last_line_of_each_input_counts(tmp_path, capsys):
    path = tmp_path / "m.jsonl"
    path.write_text(line("/a", "failed", error="first try") + line("/b") + line("/a")
                    + line("/c", "failed", error="cannot read it") + line("/b", "skipped"))
    found = summary(read_entries(path))
    assert found["totals"] == {"ok": 2, "skipped": 1, "failed": 1}
    assert found["failures"] == [("/c", "cannot read it")]
    assert main(["batch", "status", str(path)]) == 1
    out = capsys.readouterr().out.splitlines()
    assert out == [f"{path}: 3 inputs (5 lines): 2 ok (1 found done before), 1 failed",
                   "failed: /c: cannot read it"]
    path.write_text(line("/a"))
    assert main(["batch", "status", str(path)]) == 0
    assert main(["batch", "status", str(tmp_path / "none.jsonl")]) == 2
    assert "no such manifest" in capsys.readouterr().err


def test_settings_decide_whether_an_entry_is_reused(tmp_path):
    (tmp_path / "in").mkdir()
    for i in range(2):
        exporters.write_mesh(torus(2, 0.5, 6 + i, 4), tmp_path / "in" / f"t{i}.obj")
    path = tmp_path / "m.jsonl"
    for task, expected in [(RenderTask(size=(16, 16)), "rendered"),
                           (RenderTask(size=(16, 16)), "skipped"),
                           (RenderTask(size=(24, 16)), "rendered"),  # another size: redone
                           (ValidateTask(), "validated")]:
        jobs = plan([str(tmp_path / "in")], tmp_path / task.kind, task.extension)
        with Manifest(path) as manifest:
            results = run_batch(jobs, task, manifest=manifest)
        assert [r.status for r in results] == [expected] * 2, task
    assert len(read_entries(path)) == 8


def test_an_output_replaced_since_its_line_is_done_again(tmp_path):
    # (a cluster's chunk cut short by Ctrl-C writes outputs whose lines never come: the
    # line before them, with the old settings' output, must not be taken for them)
    path = tmp_path / "m.jsonl"
    jobs, run = kept_batch(tmp_path, RenderTask(size=(16, 16)), "png", count=3)
    assert run() == ["rendered"] * 3
    (first,) = [e for e in read_entries(path) if e["input"].endswith("t0.obj")]
    info = jobs[0].target.stat()
    assert first["stamps"] == [[info.st_size, info.st_mtime_ns, info.st_ino]]
    assert run() == ["skipped"] * 3
    # t0's output rewritten by another run (its own size), t1's touched, t2's dated
    # before 1970
    run_batch(jobs[:1], RenderTask(size=(24, 16)), force=True)
    jobs[1].target.touch()
    os.utime(jobs[2].target, ns=(-10**18, -10**18))
    assert run() == ["rendered", "rendered", "rendered"]
    assert run() == ["skipped"] * 3


def test_a_line_without_stamps_is_done_again(tmp_path):
    # (as written by meshgen before lines had them: what its outputs were is not known)
    path = tmp_path / "m.jsonl"
    _, run = kept_batch(tmp_path, ValidateTask(), "v")
    assert run() == ["validated"]
    (entry,) = read_entries(path)
    path.write_text(json.dumps({k: v for k, v in entry.items() if k != "stamps"}) + "\n")
    assert run() == ["validated"]


def test_an_interrupted_batch_leaves_whole_lines_and_a_rerun_finishes(tmp_path, monkeypatch):
    (tmp_path / "in").mkdir()
    for i in range(4):
        exporters.write_mesh(torus(2, 0.5, 6 + i, 4), tmp_path / "in" / f"t{i}.obj")
    real = registry.format_for("x.ply")

    def write_mesh(mesh, path):
        if Path(path).stem == "t2":
            with atomic_output(path, "wb") as handle:
                handle.write(b"ply\n")  # half a file, then Ctrl-C
                raise KeyboardInterrupt
        real.write_mesh(mesh, path)

    fake = dataclasses.replace(real, write_mesh=write_mesh)
    monkeypatch.setitem(registry._BY_EXTENSION, ".ply", fake)
    monkeypatch.setitem(registry._BY_NAME, "ply", fake)
    path = tmp_path / "m.jsonl"
    task = ConvertTask(Options(to_format="ply"))
    jobs = plan([str(tmp_path / "in")], tmp_path / "out", task.extension)
    with pytest.raises(Interrupted) as stopped, Manifest(path) as manifest:
        run_batch(jobs, task, manifest=manifest)
    assert stopped.value.leftovers == []
    assert path.read_text().endswith("\n")
    assert [Path(e["input"]).name for e in read_entries(path)] == ["t0.obj", "t1.obj"]
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["t0.ply", "t1.ply"]
    monkeypatch.undo()
    with Manifest(path) as manifest:
        again = run_batch(jobs, task, manifest=manifest)
    assert [r.status for r in again] == ["skipped", "skipped", "converted", "converted"]


def test_a_gltf_output_is_its_files_and_a_missing_buffer_is_done_again(tmp_path):
    # (only the .gltf was an output: with its .bin deleted, the broken .gltf was kept)
    jobs, run = kept_batch(tmp_path, ConvertTask(Options(to_format="gltf")), "g")
    assert run() == ["converted"]
    outputs = read_entries(tmp_path / "m.jsonl")[-1]["outputs"]
    assert [Path(p).name for p in outputs] == ["t0.gltf", "t0.bin"]
    assert run() == ["skipped"]
    (tmp_path / "g" / "t0.bin").unlink()
    assert run() == ["converted"]
    assert (tmp_path / "g" / "t0.bin").is_file()


def test_batch_status_prints_a_lines_text_escaped(tmp_path, capsys):
    # (a line's input or error is anybody's text: an escape sequence reached the
    # terminal, and a newline forged a "failed:" line of its own)
    path = tmp_path / "m.jsonl"
    path.write_text(line("x\x1b]0;pwned\x07\nfailed: fake", "failed", error="e\x1b[2J"))
    assert main(["batch", "status", str(path)]) == 1
    out = capsys.readouterr().out
    assert "\x1b" not in out and "\x07" not in out
    assert out.splitlines()[1] == "failed: x\\x1b]0;pwned\\x07\\nfailed: fake: e\\x1b[2J"
    assert len(out.splitlines()) == 2


def test_an_input_of_the_wrong_type_is_named_as_such(tmp_path):
    path = tmp_path / "m.jsonl"
    path.write_text(line("/a") + json.dumps({"input": 5, "status": "ok"}) + "\n")
    with pytest.raises(MeshgenError, match=r'm\.jsonl:2: not a manifest line: "input" is 5, '
                                           r"not a path"):
        read_entries(path)


def test_a_manifest_that_cannot_be_written_is_one_error_naming_it(tmp_path, capsys):
    (tmp_path / "in").mkdir()
    exporters.write_mesh(torus(2, 0.5, 6, 4), tmp_path / "in" / "t.obj")
    (tmp_path / "dangling.jsonl").symlink_to(tmp_path / "nowhere" / "m.jsonl")
    assert main(["convert", str(tmp_path / "in"), "-o", str(tmp_path / "out"), "--to", "ply",
                 "--manifest", str(tmp_path / "dangling.jsonl")]) == 1
    err = capsys.readouterr().err
    assert "dangling.jsonl: cannot write the manifest (No such file or directory)" in err
    assert "Errno" not in err and not (tmp_path / "out").exists()


def test_a_glb_output_is_one_file(tmp_path):
    _, run = kept_batch(tmp_path, ConvertTask(Options(to_format="glb")), "g")
    assert run() == ["converted"]
    assert [Path(p).name for p in read_entries(tmp_path / "m.jsonl")[-1]["outputs"]] == [
        "t0.glb"]


def test_an_output_replaced_within_its_times_tick_is_done_again(tmp_path):
    # (where times are coarse, a rewrite of the same size can keep the time: the rename
    # that placed it gave it another inode)
    jobs, run = kept_batch(tmp_path, ValidateTask(), "v")
    assert run() == ["validated"]
    before = jobs[0].target.stat()
    copy = jobs[0].target.with_name("copy")
    copy.write_bytes(jobs[0].target.read_bytes())
    os.utime(copy, ns=(before.st_atime_ns, before.st_mtime_ns))
    os.replace(copy, jobs[0].target)  # (same size, same time, another inode)
    assert run() == ["validated"]


def test_blanks_at_the_end_are_no_torn_line(tmp_path):
    path = tmp_path / "m.jsonl"
    path.write_text(line("/a") + "   ")
    with Manifest(path) as manifest:
        manifest.append({"status": "ok", "input": "/b"})  # ("input" need not come first)
    assert [e["input"] for e in read_entries(path)] == ["/a", "/b"]
    assert path.read_text().splitlines()[-1].startswith('{"input":')


def test_a_validated_input_refused_before_it_is_read_counts_as_unreadable(tmp_path):
    # (with a manifest, a missing or oversized input failed while it was hashed, before
    # validation: it was counted "failed", not UNREADABLE as without a manifest)
    from meshgen.confine import DEFAULT_MAX_BYTES
    from meshgen.pipeline.summary import write_summary

    folder = tmp_path / "in"
    folder.mkdir()
    exporters.write_mesh(torus(2, 0.5, 6, 4), folder / "t.obj")
    with open(folder / "huge.stl", "wb") as handle:
        handle.truncate(DEFAULT_MAX_BYTES + 1)
    for manifest in (None, tmp_path / "m.jsonl"):
        out = tmp_path / ("with" if manifest else "without")
        jobs = plan([str(folder)], out, ".json")
        with Manifest(manifest) if manifest else contextlib.nullcontext() as kept:
            results = run_batch(jobs, ValidateTask(), manifest=kept)
        summary, _ = write_summary(results, out)
        data = summary.to_dict()
        assert (data["unreadable"], data["failed"]) == (1, 0), manifest
        (row,) = [r for r in data["worst"] if r["input"].endswith("huge.stl")]
        assert row["codes"] == {"UNREADABLE": 1} and "huge.stl" in row["failure"]
