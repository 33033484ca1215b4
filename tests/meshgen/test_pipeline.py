"""meshgen.pipeline from Python, without the CLI: one conversion and a batch as values (nothing
printed, progress through a callback), scenes placed by --scale/--up-axis, and the measured
format-preservation table behind the README."""

import itertools
from pathlib import Path

import numpy as np
import pytest
from meshgen.exporters import registry

from meshgen import exporters, sphere, torus
from meshgen.pipeline import Job, Options, convert_file, plan, run_batch
from meshgen.pipeline.preservation import extension_for, measure

# -- one conversion and a batch, called from Python -------------------------------------------


def test_a_conversion_returns_what_it_did_and_prints_nothing(tmp_path, capsys):
    source = tmp_path / "s.obj"
    exporters.write_mesh(sphere(1, 8, 4), source)
    outcome = convert_file(source, tmp_path / "s.stl", Options(weld=True))
    assert outcome.written == [tmp_path / "s.stl"]
    assert outcome.warnings == ["STL cannot hold normals: dropped", "STL cannot hold uvs: dropped"]
    assert len(outcome.notes) == 1 and outcome.notes[0].startswith("weld: merged ")
    back = exporters.read_mesh(tmp_path / "s.stl")
    assert (outcome.triangles, outcome.meshes) == (back.triangle_count, 1)
    assert capsys.readouterr() == ("", "")


def test_bad_options_are_refused_before_anything_is_read(tmp_path):
    from meshgen.errors import ParameterError

    with pytest.raises(ParameterError, match="--angle needs --recompute-normals smooth"):
        convert_file(tmp_path / "absent.obj", tmp_path / "x.ply", Options(angle=30.0))
    assert list(tmp_path.iterdir()) == []


def test_a_batch_reports_each_job_through_the_callback_and_prints_nothing(tmp_path, capsys):
    (tmp_path / "in").mkdir()
    for i in range(3):
        exporters.write_mesh(torus(2, 0.5, 6 + i, 4), tmp_path / "in" / f"t{i}.obj")
    (tmp_path / "in" / "bad.obj").write_text("v 1 2\nf 1 2 3 4 oops\n")
    jobs = plan([str(tmp_path / "in")], tmp_path / "out", "ply")
    assert [job.source.name for job in jobs] == ["bad.obj", "t0.obj", "t1.obj", "t2.obj"]
    assert jobs[1] == Job(tmp_path / "in" / "t0.obj", tmp_path / "out" / "t0.ply")
    seen = []
    results = run_batch(jobs, Options(), progress=seen.append)
    assert [r.status for r in results] == ["failed", "converted", "converted", "converted"]
    assert sorted(r.job.source.name for r in seen) == sorted(j.source.name for j in jobs)
    assert results[0].error and "\n" not in results[0].error
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["t0.ply", "t1.ply", "t2.ply"]
    # a second run finds the outputs up to date (the bad file fails again)
    again = run_batch(jobs, Options(), progress=seen.append)
    assert [r.status for r in again] == ["failed", "skipped", "skipped", "skipped"]
    assert len(seen) == 8
    assert capsys.readouterr() == ("", "")


# -- what survives a conversion --------------------------------------------------------------


def mesh_formats():
    return [f for f in exporters.formats() if f.read_mesh and f.write_mesh]


@pytest.mark.parametrize(
    "source, target",
    [(a.name, b.name) for a, b in itertools.product(mesh_formats(), repeat=2)],
)
def test_measured_preservation_agrees_with_what_formats_declare(source, target, tmp_path):
    src, dst = exporters.format_for("x", source), exporters.format_for("x", target)
    result = measure(source, target, tmp_path)
    for attr in ("positions", "normals", "uvs"):
        if attr in src.keeps:
            assert result.kept[attr] is (attr in dst.keeps), (attr, result.kept)
        else:
            assert result.kept[attr] is None, (attr, result.kept)
    # and convert warns about exactly the measured losses
    outcome = convert_file(tmp_path / "source" / f"reference{extension_for(source)}",
                           tmp_path / f"again{extension_for(target)}", Options())
    warned = {a for a in ("positions", "normals", "uvs")
              if any(f"cannot hold {a}" in w for w in outcome.warnings)}
    assert warned == set(result.lost())


def all_extensions():
    # formats whose files can be read back (pictures and videos cannot be measured)
    return [ext.lstrip(".") for f in exporters.formats()
            if f.read_mesh and (f.write_mesh or f.write_scene)
            for ext in f.extensions if ext != ".usd"]


@pytest.mark.parametrize("target", all_extensions() + ["xml"])
def test_a_scene_keeps_what_the_target_format_declares(target, tmp_path):
    result = measure("xml", target, tmp_path)
    keeps = (registry.ATTRIBUTES if target == "xml"
             else exporters.format_for("x." + target).keeps)
    assert {a for a, kept in result.kept.items() if kept} == set(keeps)
    assert set(result.kept) == set(registry.ATTRIBUTES)
    assert None not in result.kept.values()  # the reference scene has everything


def test_preservation_markdown_table(tmp_path):
    from meshgen.pipeline.preservation import markdown_table

    rows = [measure("obj", "stl", tmp_path / "a"), measure("xml", "ply", tmp_path / "b")]
    table = markdown_table(rows).splitlines()
    assert table[0].startswith("| from | to | positions | normals | uvs | hierarchy")
    assert table[2] == "| obj | stl | yes | **no** | **no** | - | - | - | - | - |"
    assert table[3] == ("| xml | ply | yes | yes | yes | **no** | **no** | **no** | **no** "
                        "| **no** |")


def test_a_scene_builds_into_a_folder_from_python(tmp_path, capsys):
    from meshgen.scenes import demos, read_scene

    from meshgen.pipeline import build_scene

    source = demos.path("plane")
    scene = read_scene(source, mesh_loader=exporters.read_mesh, generate_missing=True)
    heard = []
    built = build_scene(scene, source, tmp_path / "out", progress=heard.append)
    out = (tmp_path / "out").resolve()
    assert built.written == heard == [out / "plane.3d"]
    assert (built.generated, built.kept, built.textures) == (1, 0, 1)
    assert built.scene_file == out / "plane.xml"
    assert built.scene_file.read_bytes() == source.read_bytes()
    assert exporters.read_mesh(out / "plane.3d") == scene.meshes()[0]
    (_, model), = scene.models()
    assert (out / model.texture.relative_to(source.parent)).read_bytes() == (
        model.texture.read_bytes())
    assert capsys.readouterr() == ("", "")


# -- scenes placed by --scale and --up-axis ---------------------------------------------------


def test_place_scene_moves_the_camera_with_the_scene():
    from meshgen.scenes import Camera, Node, Scene

    from meshgen.pipeline.convert import place_scene

    scene = Scene(root=Node(name="scene", children=[Node(name="a")]),
                  camera=Camera(position=(0.0, 1.0, 5.0), look_at=(0.0, 1.0, 0.0),
                                up=(0.0, 1.0, 0.0)))
    place_scene(scene, Options(scale=2.0, up_axis="z"))
    # Y-up to Z-up: (x, y, z) -> (x, -z, y), after doubling
    np.testing.assert_allclose(scene.camera.position, (0, -10, 2), atol=1e-12)
    np.testing.assert_allclose(scene.camera.look_at, (0, 0, 2), atol=1e-12)
    np.testing.assert_allclose(scene.camera.up, (0, 0, 1), atol=1e-12)
    assert [n.name for n in scene.nodes()] == ["scene", "convert", "a"]


def test_readme_preservation_table_is_what_is_measured(tmp_path):

    from meshgen.pipeline.preservation import readme_table

    readme = (Path(__file__).parents[2] / "README.md").read_text()
    start = readme.index("<!-- preservation:start -->\n") + len("<!-- preservation:start -->\n")
    end = readme.index("<!-- preservation:end -->")
    assert readme[start:end] == readme_table(tmp_path), (
        "README's table is stale: run `python -m meshgen.pipeline.preservation`"
    )


SCENE_WITH_TWO_COLOURS = """<world>
 <group><colour R="255" G="0" B="0"/><models><model file="s.3d"/></models></group>
 <group><colour R="255" G="0" B="0"/><models><model file="s.3d"/></models></group>
</world>
"""


def test_files_validate_from_python_into_one_report_and_print_nothing(tmp_path, capsys):
    from meshgen.errors import ParameterError
    from meshgen.pipeline import ValidateOptions, validate_files

    exporters.write_mesh(sphere(1.0, 8, 4), tmp_path / "s.3d")
    (tmp_path / "scene.xml").write_text(SCENE_WITH_TWO_COLOURS)
    paths = [tmp_path / "missing.obj", tmp_path / "scene.xml", tmp_path / "s.3d"]
    progress = []
    report = validate_files(paths, ValidateOptions(expect="open"),
                            progress=lambda i, n, path: progress.append((i, n, Path(path).name)))
    assert capsys.readouterr() == ("", "")
    assert progress == [(0, 3, "missing.obj"), (1, 3, "scene.xml"), (2, 3, "s.3d")]
    assert [(m.name, m.readable, m.expect) for m in report.meshes] == [
        ("missing.obj", False, "open"), ("scene.xml: s.3d", True, "open"), ("s.3d", True, "open")]
    assert [f.code for f in report.meshes[0].findings] == ["UNREADABLE"]
    assert report.errors == 1 and report.exit_code() == 1
    # the scene's reader warnings come back as values, one per <colour> line
    assert [w.split(" ")[0].rsplit(":", 1)[1] for w in report.reader_warnings] == ["2", "3"]
    with pytest.raises(ParameterError):
        validate_files(paths, ValidateOptions(tolerance=0))
