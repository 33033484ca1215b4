"""`meshgen validate`: exit codes, formats, several files in one report, atomic output."""

import json
import subprocess
import sys

import pytest
import validation_corpus as corpus

from meshgen import exporters
from meshgen.cli import main
from meshgen.shapes import cylinder, plane, sphere

# A regular tetrahedron in the course's .3d layout, written by hand: indices (each followed
# by a comma), then positions, normals (the corners' directions) and texture coordinates,
# each list after its count. Edge 2 sqrt 2, so its volume is a^3 / (6 sqrt 2) = 8/3; each
# normal is arccos(1/3) = 70.5 degrees from the faces around it. Two of the four
# triangles wind clockwise in texture space (worked out by hand from the four uvs).
TETRA = """0,1,2,0,3,1,0,2,3,1,3,2,
4
1 1 1
1 -1 -1
-1 1 -1
-1 -1 1
4
0.57735 0.57735 0.57735
0.57735 -0.57735 -0.57735
-0.57735 0.57735 -0.57735
-0.57735 -0.57735 0.57735
4
0 0
1 0
0 1
1 1
"""


@pytest.fixture
def files(tmp_path):
    def write(name, mesh=None, text=None):
        path = tmp_path / name
        if text is not None:
            path.write_text(text)
        else:
            exporters.write_mesh(mesh, path)
        return str(path)

    return write


def run(argv, capsys):
    code = main(["validate", *argv])
    out, err = capsys.readouterr()
    return code, out, err


def test_clean_file_exits_0_with_markdown_on_stdout(files, capsys):
    code, out, err = run([files("sphere.3d", sphere(1.0, 16, 8))], capsys)
    assert code == 0
    assert out.startswith("# Mesh validation report") and "## sphere.3d" in out
    assert "1 mesh passed" in err


def test_hand_written_tetrahedron(files, capsys):
    path = files("tetra.3d", text=TETRA)
    code, out, _ = run(["--format", "json", path], capsys)
    assert code == 0
    report = json.loads(out)
    stats = report["info"]["meshes"][0]["statistics"]
    assert (stats["vertices"], stats["triangles"], stats["edges"]) == (4, 4, 6)
    assert stats["volume"] == pytest.approx(8 / 3, rel=1e-6)
    assert stats["genus"] == 0 and stats["closed"]
    warnings = {m["code"]: m["count"] for m in report["issues"]["messages"] if m["severity"] == 1}
    assert warnings == {"UV_WINDING_FLIPPED": 2}
    assert report["issues"]["numErrors"] == 0
    assert run(["--strict", path], capsys)[0] == 1


def test_errors_exit_1(files, capsys):
    code, out, _ = run([files("hole.3d", corpus.hole().mesh)], capsys)
    assert code == 1
    assert "BOUNDARY_EDGES" in out


def test_strict_fails_on_warnings(files, capsys):
    path = files("stray.3d", corpus.unreferenced_vertex().mesh)
    assert run([path], capsys)[0] == 0
    code, out, _ = run(["--strict", path], capsys)
    assert code == 1 and "UNREFERENCED_VERTICES" in out


def test_expectation(files, capsys):
    path = files("plane.3d", plane(1.0, 3))
    assert run([path], capsys)[0] == 1
    assert run(["--expect", "open", path], capsys)[0] == 0
    tube = files("tube.3d", cylinder(1.0, 2.0, 8, open_ended=True))
    assert run(["--expect", "open", "--strict", tube], capsys)[0] == 0


def test_several_files_one_report(files, capsys, tmp_path):
    paths = [files("a.3d", sphere(1.0, 8, 4)), files("b.3d", corpus.inside_out().mesh),
             files("c.obj", plane(1.0))]
    out_path = tmp_path / "report.json"
    code, out, err = run(["--expect", "closed", "-o", str(out_path), *paths], capsys)
    assert code == 1
    assert out == "" and str(out_path) in err
    report = json.loads(out_path.read_text())
    assert [m["name"] for m in report["info"]["meshes"]] == ["a.3d", "b.3d", "c.obj"]
    codes = {(m["pointer"].split("/")[2], m["code"]) for m in report["issues"]["messages"]
             if m["severity"] == 0}
    assert codes == {("1", "INWARD_FACING"), ("2", "BOUNDARY_EDGES")}


def test_format_from_the_output_suffix(files, capsys, tmp_path):
    path = files("s.3d", sphere(1.0, 8, 4))
    for suffix, start in ((".html", "<!DOCTYPE html>"), (".md", "# Mesh"), (".json", "{")):
        target = tmp_path / f"report{suffix}"
        assert run(["-o", str(target), path], capsys)[0] == 0
        assert target.read_text().startswith(start)
    target = tmp_path / "report.markdown"
    assert run(["-o", str(target), path], capsys)[0] == 0
    assert target.read_text().startswith("# Mesh")
    # --format wins over the suffix, as --to does for convert
    for name, fmt, start in (("report.txt", "html", "<!DOCTYPE html>"),
                             ("report.html", "json", "{"), ("report.pdf", "md", "# Mesh")):
        target = tmp_path / name
        assert run(["--format", fmt, "-o", str(target), path], capsys)[0] == 0
        assert target.read_text().startswith(start)


@pytest.mark.parametrize("name", ["report.pdf", "report", "report.HTML.txt"])
def test_an_output_suffix_that_is_no_report_format_is_a_usage_error(name, files, capsys,
                                                                     tmp_path):
    path = files("s.3d", sphere(1.0, 8, 4))
    target = tmp_path / name
    code, out, err = run(["-o", str(target), path], capsys)
    assert code == 2 and out == ""
    assert str(target) in err and "not a report format" in err
    for fmt in ("json (.json)", "md (.md .markdown)", "html (.html .htm)", "--format"):
        assert fmt in err
    assert not target.exists() and sorted(p.name for p in tmp_path.iterdir()) == ["s.3d"]


def test_same_file_names_in_different_folders_keep_their_paths(files, capsys, tmp_path):
    (tmp_path / "x").mkdir()
    (tmp_path / "y").mkdir()
    paths = [files("x/m.3d", sphere(1.0, 8, 4)), files("y/m.3d", sphere(2.0, 8, 4))]
    _, out, _ = run(["--format", "json", *paths], capsys)
    assert [m["name"] for m in json.loads(out)["info"]["meshes"]] == paths


@pytest.mark.parametrize("argv", [
    [],
    ["--format", "pdf", "x.3d"],
    ["--expect", "sometimes", "x.3d"],
    ["--tolerance", "-1", "x.3d"],
    ["--tolerance", "abc", "x.3d"],
])
def test_usage_errors_exit_2(argv, capsys, files):
    files("x.3d", sphere(1.0, 8, 4))
    code, _, err = run(argv, capsys)
    assert code == 2
    assert "Traceback" not in err


def test_a_file_that_cannot_be_read_is_a_finding_and_the_others_are_checked(files, capsys,
                                                                            tmp_path):
    good = files("good.3d", sphere(1.0, 8, 4))
    hole = files("hole.3d", corpus.hole().mesh)
    corrupt = files("corrupt.3d", text="0,1,\n")
    unknown = files("notes.xyz", text="1 2 3\n")
    missing = str(tmp_path / "nope.3d")
    broken_scene = files("broken.xml", text="<world><group><models>\n")
    target = tmp_path / "report.json"
    code, out, err = run(["-o", str(target), missing, good, corrupt, unknown, broken_scene,
                          hole], capsys)
    assert code == 1 and out == ""
    report = json.loads(target.read_text())
    meshes = report["info"]["meshes"]
    assert [m["name"] for m in meshes] == ["nope.3d", "good.3d", "corrupt.3d", "notes.xyz",
                                           "broken.xml", "hole.3d"]
    by_mesh = {}
    for message in report["issues"]["messages"]:
        by_mesh.setdefault(meshes[int(message["pointer"].split("/")[2])]["name"],
                           []).append(message)
    # each unreadable file: one error, its reader's message naming the file
    for name, says in (("nope.3d", "no such file"), ("corrupt.3d", "corrupt.3d"),
                       ("notes.xyz", ".xyz"), ("broken.xml", "broken.xml")):
        (only,) = by_mesh[name]
        assert only["code"] == "UNREADABLE" and only["severity"] == 0
        assert name in only["message"] and says in only["message"]
        assert meshes[[m["name"] for m in meshes].index(name)]["statistics"] == {}
        assert f"meshgen: error: {only['message']}" in err
    # the files after them were still read and checked
    assert meshes[1]["statistics"]["triangles"] == sphere(1.0, 8, 4).triangle_count
    assert all(m["severity"] > 0 for m in by_mesh.get("good.3d", []))
    assert {m["code"] for m in by_mesh["hole.3d"]} >= {"BOUNDARY_EDGES"}
    assert meshes[-1]["statistics"]["triangles"] == corpus.hole().mesh.triangle_count
    assert "2 meshes (4 files not read) FAILED" in err
    assert "Traceback" not in err and "internal error" not in err


@pytest.mark.parametrize("fmt", ["md", "html"])
def test_unreadable_sections_in_the_reports_for_people(fmt, files, capsys, tmp_path):
    good = files("good.3d", sphere(1.0, 8, 4))
    code, out, _ = run(["--format", fmt, "--no-pictures", str(tmp_path / "nope.3d"), good],
                       capsys)
    assert code == 1
    assert "1 mesh checked, 1 file not read" in out
    assert "UNREADABLE" in out and "no such file" in out
    # the unread file has no statistics table (no made-up zero counts), the good one has
    assert out.count("surface area") == 1


def test_report_file_is_left_alone_when_the_folder_is_missing(files, capsys, tmp_path):
    path = files("s.3d", sphere(1.0, 8, 4))
    code, _, err = run(["-o", str(tmp_path / "missing" / "r.json"), path], capsys)
    assert code == 1 and "does not exist" in err
    assert list(tmp_path.iterdir()) == [tmp_path / "s.3d"]


def test_the_installed_command_runs(files):
    path = files("s.3d", sphere(1.0, 8, 4))
    done = subprocess.run([sys.executable, "-m", "meshgen", "validate", "--format", "json", path],
                          capture_output=True, text=True, check=False)
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["issues"]["numErrors"] == 0


def test_scene_files_get_a_section_per_distinct_mesh(capsys, tmp_path):
    from meshgen.scenes import demos

    code, out, _ = run(["--format", "json", "--generate-missing", str(demos.path("solar_system"))],
                       capsys)
    report = json.loads(out)
    names = [m["name"] for m in report["info"]["meshes"]]
    assert all(name.startswith("solar_system.xml: ") for name in names)
    assert "solar_system.xml: sphere.3d" in names and len(names) == len(set(names))
    # the teapot comet is expected open; its handle touching the body is reported, as a
    # note, since the scene records it as known (issue 20: the demos pass their validator)
    assert code == 0
    errors = {(report["info"]["meshes"][int(m["pointer"].split("/")[2])]["name"], m["code"])
              for m in report["issues"]["messages"] if m["severity"] == 0}
    assert errors == set()
    notes = {(report["info"]["meshes"][int(m["pointer"].split("/")[2])]["name"], m["code"])
             for m in report["issues"]["messages"] if m["severity"] == 2}
    assert ("solar_system.xml: teapot.3d", "NON_MANIFOLD_VERTICES") in notes


def test_html_report_embeds_a_rendered_picture_of_each_mesh(files, tmp_path):
    import base64
    import io
    import re

    import numpy as np
    from PIL import Image

    a, b = files("a.3d", sphere(1.0, 16, 8)), files("b.3d", cylinder(1.0, 2.0, 12))
    out = tmp_path / "report.html"
    assert main(["validate", str(a), str(b), "--format", "html", "-o", str(out)]) == 0
    pictures = re.findall(r"data:image/png;base64,([A-Za-z0-9+/=]+)", out.read_text())
    assert len(pictures) == 2
    for data in pictures:
        image = np.asarray(Image.open(io.BytesIO(base64.b64decode(data))).convert("RGB"))
        background = image[0, 0]
        foreground = np.any(np.abs(image.astype(int) - background) > 30, axis=2).mean()
        assert 0.02 < foreground < 0.6  # a mesh is drawn, framed inside the picture
    plain = tmp_path / "plain.html"
    assert main(["validate", str(a), "--format", "html", "--no-pictures", "-o", str(plain)]) == 0
    assert "data:image/png" not in plain.read_text()
