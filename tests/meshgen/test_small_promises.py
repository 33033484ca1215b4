"""Smaller README promises: info on open meshes and scenes, counted nouns, the view help."""

from __future__ import annotations

from meshgen.scenes import demos

from meshgen import exporters
from meshgen.cli import main
from meshgen.shapes import cylinder, sphere


def test_info_gives_no_volume_for_an_open_mesh(tmp_path, capsys):
    exporters.write_mesh(cylinder(1.0, 2.0, 8, open_ended=True), tmp_path / "c.3d")
    exporters.write_mesh(sphere(1.0, 8, 4), tmp_path / "s.3d")
    assert main(["info", str(tmp_path / "c.3d"), str(tmp_path / "s.3d")]) == 0
    out = capsys.readouterr().out
    assert "volume     — (open surface)" in out
    assert out.count("volume     —") == 1  # the closed sphere still has its volume
    assert main(["info", "--json", str(tmp_path / "c.3d")]) == 0
    assert '"volume": null' in capsys.readouterr().out


def test_info_on_a_scene_points_to_scene_info(capsys):
    assert main(["info", str(demos.path("box"))]) == 2
    assert "meshgen scene info" in capsys.readouterr().err


def test_one_error_is_one_error(tmp_path, capsys):
    exporters.write_mesh(cylinder(1.0, 2.0, 8, open_ended=True), tmp_path / "c.3d")
    assert main(["validate", str(tmp_path / "c.3d")]) == 1
    captured = capsys.readouterr()
    assert "FAILED: 1 error, 0 warnings" in captured.err
    assert "1 error, 0 warnings" in captured.out and "1 errors" not in captured.out


def test_scene_info_says_where_a_directional_light_comes_from(tmp_path, capsys):
    xml = tmp_path / "s.xml"
    xml.write_text('<scene><lights><light type="DIRECTIONAL" dirX="1" dirY="1" dirZ="1" />'
                   "</lights></scene>")
    assert main(["scene", "info", str(xml)]) == 0
    assert "coming from (1, 1, 1)" in capsys.readouterr().out


def test_the_view_summary_does_not_promise_keys_it_lacks(capsys):
    try:
        main(["--help"])
    except SystemExit:
        pass
    out = " ".join(capsys.readouterr().out.split())  # argparse wraps the summaries
    assert "keys below" not in out and "keys: meshgen view --help" in out
