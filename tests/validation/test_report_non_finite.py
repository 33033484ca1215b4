"""A report is writable for every mesh the readers accept: a measurement that is not a finite
number (the area of a triangle too large for float32) is null in the JSON, "—" for people."""

from __future__ import annotations

import json

import numpy as np
import pytest
from meshgen.validation import validate
from meshgen.validation.findings import Finding, Severity
from meshgen.validation.report import MeshReport, Report

from meshgen.cli import main
from meshgen.mesh import Mesh

# (NumPy says so when the cross product overflows; the report must still be written)
pytestmark = pytest.mark.filterwarnings("ignore:overflow:RuntimeWarning",
                                        "ignore:invalid value:RuntimeWarning")

#: three corners that an OBJ reader accepts (float32), whose triangle's area overflows
HUGE_OBJ = "v 0 0 0\nv 3e38 0 0\nv 0 3e38 0\nf 1 2 3\n"


def huge_triangle() -> Mesh:
    return Mesh(np.array([[0, 0, 0], [3e38, 0, 0], [0, 3e38, 0]], dtype=np.float32),
                np.array([[0, 1, 2]], dtype=np.uint32))


def test_an_area_that_overflows_is_null_in_the_json_and_a_dash_for_people():
    report = validate(huge_triangle(), name="huge")
    assert report.meshes[0].statistics["area"] is None
    data = json.loads(report.to_json())
    stats = data["info"]["meshes"][0]["statistics"]
    assert stats["area"] is None and stats["triangles"] == 1
    assert "| surface area | — |" in report.to_markdown()
    assert "<tr><td>surface area</td><td class=num>—</td></tr>" in report.to_html()


def test_no_non_finite_value_anywhere_reaches_the_json():
    finding = Finding("DEGENERATE_TRIANGLES", Severity.WARNING, "odd", count=1,
                      element="triangle", sample=[float("nan")],
                      details={"height": float("inf"), "ok": 1.5})
    section = MeshReport("odd", [finding], {"vertices": 3, "triangles": 1,
                                           "weld_tolerance": float("inf")})
    data = json.loads(Report([section]).to_json())
    assert data["info"]["meshes"][0]["statistics"]["weld_tolerance"] is None
    assert data["issues"]["messages"][0]["sample"] == [None]
    assert json.loads(Report([section]).to_json(indent=None))["issues"]["numWarnings"] == 1


@pytest.mark.parametrize("name", ["r.json", "r.md", "r.html"])
def test_the_cli_writes_the_report_of_a_huge_triangle(name, tmp_path, capsys):
    source = tmp_path / "t.obj"
    source.write_text(HUGE_OBJ)
    target = tmp_path / name
    assert main(["validate", str(source), "-o", str(target)]) == 1  # (its hole: an error)
    err = capsys.readouterr().err
    assert "internal error" not in err and "1 mesh FAILED" in err
    text = target.read_text()
    if name.endswith(".json"):
        assert json.loads(text)["info"]["meshes"][0]["statistics"]["area"] is None
    elif name.endswith(".md"):
        assert "| surface area | — |" in text
    else:
        assert "<tr><td>surface area</td><td class=num>—</td></tr>" in text


def test_a_batch_validates_a_huge_triangle(tmp_path, capsys):
    (tmp_path / "h").mkdir()
    (tmp_path / "h" / "t.obj").write_text(HUGE_OBJ)
    out = tmp_path / "v"
    assert main(["validate", str(tmp_path / "h"), "-o", f"{out}/"]) == 1
    printed = capsys.readouterr()
    assert "internal error" not in printed.out + printed.err
    report = json.loads((out / "t.json").read_text())
    assert report["info"]["meshes"][0]["statistics"]["area"] is None
    summary = json.loads((out / "summary.json").read_text())
    assert summary["unreadable"] == 0
