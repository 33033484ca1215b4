"""Hostile manifests: a line whose fields have the wrong types is refused naming the file and
the line (as any other line that is not a manifest line), never an internal error; a FIFO or
a device is refused by name before anything waits on it or reads it whole."""

from __future__ import annotations

import json
import os
import resource
import subprocess
import sys
from pathlib import Path

import pytest

from meshgen import exporters, torus
from meshgen.cli import main
from meshgen.errors import MeshgenError
from meshgen.pipeline import manifest as manifest_module
from meshgen.pipeline.batch import Job, JobResult
from meshgen.pipeline.manifest import read_entries, reusable
from meshgen.pipeline.summary import file_row


@pytest.fixture
def validated(tmp_path, capsys):
    """A folder of one mesh validated with a manifest: (folder, manifest, its one line)."""
    (tmp_path / "d").mkdir()
    exporters.write_mesh(torus(2, 0.5, 8, 6), tmp_path / "d" / "t.obj")
    path = tmp_path / "m.jsonl"
    assert main(["validate", str(tmp_path / "d"), "-o", f"{tmp_path / 'v'}/",
                 "--manifest", str(path)]) == 0
    capsys.readouterr()
    (entry,) = read_entries(path)
    assert entry["status"] == "ok" and entry["outputs"]
    return tmp_path / "d", path, entry


BAD_FIELDS = [
    {"outputs": 5},
    {"outputs": [None]},
    {"outputs": "/etc/passwd"},
    {"size": "8542"},
    {"size": True},
    {"sha256": ["x"]},
    {"status": "skipped", "validation": {"errors": "many", "warnings": 0, "codes": {}}},
    {"status": "skipped", "validation": {"errors": 0, "warnings": 0, "codes": {"X": "y"}}},
    {"status": "skipped", "validation": [1, 2]},
    {"error": {"why": 1}},
    {"seconds": float("nan")},
    {"seconds": -1},
    {"peak_memory": -5},
    {"status": "skipped", "validation": {"errors": -1, "warnings": 0, "codes": {}}},
    {"status": "skipped", "validation": {"errors": 0, "warnings": 0, "codes": {"X": -2}}},
    {"stamps": "12 34"},
    {"stamps": [[12]]},
    {"stamps": [[-1, 12, 5]]},
    {"stamps": [[12, 3.5, 7]]},
    {"stamps": [[12, 3, -7]]},
]


def test_a_line_with_stamps_of_an_earlier_meshgen_is_read_and_done_again(validated, capsys):
    # (size and time, no inode: read, so that the manifest is not refused, but not reused)
    folder, path, entry = validated
    (output,) = entry["outputs"]
    info = Path(output).stat()
    path.write_text(json.dumps({**entry, "stamps": [[info.st_size, info.st_mtime_ns]]}) + "\n")
    assert main(["batch", "status", str(path)]) == 0
    assert main(["validate", str(folder), "-o", f"{Path(output).parent}/", "--manifest",
                 str(path)]) == 0
    assert "1 validated, 0 up to date" in capsys.readouterr().out


def test_a_stamp_before_1970_is_taken(validated):
    folder, path, entry = validated
    path.write_text(json.dumps({**entry, "stamps": [[12, -10**18, 5]]}) + "\n")
    assert read_entries(path)[0]["stamps"] == [[12, -10**18, 5]]


@pytest.mark.parametrize("fields", BAD_FIELDS, ids=lambda f: json.dumps(f)[:40])
def test_a_line_with_a_field_of_the_wrong_type_is_refused_naming_the_line(
        validated, fields, capsys):
    folder, path, entry = validated
    bad = {**entry, **fields}
    path.write_text(json.dumps(entry) + "\n" + json.dumps(bad) + "\n")
    name = next(iter(set(fields) - {"status"}))
    with pytest.raises(MeshgenError, match=rf"m\.jsonl:2: not a manifest line: \"{name}\""):
        read_entries(path)
    for argv in (["validate", str(folder), "-o", f"{folder.parent / 'v'}/", "--manifest",
                  str(path)], ["batch", "status", str(path)]):
        assert main(argv) != 0
        err = capsys.readouterr().err
        assert "internal error" not in err
        assert f"{path}:2: not a manifest line" in err
    assert path.read_text().count("\n") == 2  # nothing appended


def test_missing_and_null_fields_are_still_a_manifest_line(tmp_path):
    path = tmp_path / "m.jsonl"
    path.write_text(json.dumps({"input": "/a", "status": "ok"}) + "\n"
                    + json.dumps({"input": "/b", "status": "failed", "size": None,
                                  "sha256": None, "outputs": [], "validation": None,
                                  "peak_memory": None, "error": "bad", "seconds": 0.5}) + "\n")
    assert [e["input"] for e in read_entries(path)] == ["/a", "/b"]


@pytest.mark.parametrize("outputs", [5, [None], [3], 2.5])
def test_reusable_is_false_for_outputs_that_are_not_paths(validated, outputs):
    _, _, entry = validated
    same = (entry["size"], entry["sha256"], entry["task"], entry["settings"])
    assert reusable(entry, *same)
    assert not reusable({**entry, "outputs": outputs}, *same)


def test_a_summary_row_does_not_trust_counts_of_the_wrong_shape(validated, tmp_path):
    folder, _, entry = validated
    report = Path(entry["outputs"][0])
    job = Job(folder / "t.obj", report)
    result = JobResult(job, "skipped", outputs=[report],
                       validation={"errors": "many", "warnings": 0, "codes": {}})
    row = file_row(result, report.parent)
    assert row.failure is None and row.errors == 0 and row.report == report.name
    report.write_text('{"issues": {"numErrors": 0, "numWarnings": 0, '
                      '"messages": [{"code": "X", "count": 1e999}]}}')
    assert file_row(result, report.parent).failure == "not validated"


def _meshgen(*argv: str, cwd: Path) -> subprocess.CompletedProcess:
    """`meshgen ARGV...` in a child held to 2 GiB of memory and 60 seconds (a hang fails)."""
    def limit() -> None:
        resource.setrlimit(resource.RLIMIT_AS, (2 << 30, 2 << 30))

    return subprocess.run([sys.executable, "-m", "meshgen", *argv], cwd=cwd,
                          capture_output=True, text=True, timeout=60, preexec_fn=limit)


def test_a_fifo_is_refused_without_waiting_for_a_writer(tmp_path):
    os.mkfifo(tmp_path / "mf")
    done = _meshgen("batch", "status", "mf", cwd=tmp_path)
    assert done.returncode == 2  # (not 1, "some input failed")
    assert done.stderr.strip() == "meshgen: error: mf: is a FIFO (named pipe), not a regular file"


@pytest.mark.skipif(not os.path.exists("/dev/zero"), reason="needs /dev/zero")
def test_a_device_is_refused_without_reading_it(tmp_path):
    done = _meshgen("batch", "status", "/dev/zero", cwd=tmp_path)
    assert done.returncode == 2
    assert "internal error" not in done.stderr
    assert "/dev/zero: is a device, not a regular file" in done.stderr


def test_a_fifo_manifest_of_a_batch_is_refused(validated):
    folder, path, _ = validated
    os.mkfifo(path.parent / "mf")
    done = _meshgen("validate", str(folder), "-o", "v2/", "--manifest", "mf", cwd=path.parent)
    assert done.returncode != 0
    assert "mf: is a FIFO (named pipe), not a regular file" in done.stderr
    out = path.parent / "v2"
    assert not out.exists() or not any(out.iterdir())  # (cli/_batch.py makes the folder first)


def test_a_line_over_the_limit_is_refused_not_read_whole(tmp_path, monkeypatch):
    monkeypatch.setattr(manifest_module, "MAX_LINE", 100)
    path = tmp_path / "m.jsonl"
    path.write_text(json.dumps({"input": "/a", "status": "ok"}) + "\n"
                    + json.dumps({"input": "/b" * 100, "status": "ok"}) + "\n")
    with pytest.raises(MeshgenError, match=r"m\.jsonl:2: not a manifest line: longer than 100"):
        read_entries(path)
    path.write_text(json.dumps({"input": "/a", "status": "ok"}) + "\n"
                    + '{"input": "/' + "x" * 60)  # torn
    assert [e["input"] for e in read_entries(path)] == ["/a"]
    path.write_text(json.dumps({"input": "/a", "status": "ok"}) + "\n" + "x" * 60)  # not ours
    with pytest.raises(MeshgenError, match=r"m\.jsonl:2: not a manifest line"):
        read_entries(path)
