"""The `meshgen` command line: exit codes, one-line errors, course forms."""

import subprocess
import sys

import numpy as np
import pytest

from meshgen import exporters
from meshgen.cli import build_parser, main


def commands():
    parser = build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    return sorted(sub.choices)


@pytest.mark.parametrize("command", commands())
def test_every_command_has_help(command, capsys):
    with pytest.raises(SystemExit) as exit_info:
        main([command, "--help"])
    assert exit_info.value.code == 0
    assert "usage: meshgen" in capsys.readouterr().out


def test_no_command_is_a_usage_error(capsys):
    assert main([]) == 2


@pytest.mark.parametrize(
    "argv, needle",
    [
        (["sphere", "1", "2", "10", "out.3d"], "slices must be at least 3, got 2"),
        (["sphere", "x", "10", "10", "out.3d"], "radius must be a number, got 'x'"),
        (["sphere", "1", "10", "out.3d"], "sphere takes radius slices stacks"),
        (["torus", "1", "2", "8", "8", "out.3d"], "minor_radius must be smaller"),
        (["box", "0", "3", "out.3d"], "size must be a finite number > 0, got 0.0"),
        (["cone", "1", "2", "4", "0", "out.3d"], "stacks must be at least 1"),
        (["generate", "sphere", "1", "10", "10", "out.unknown"], "no format for extension"),
        (["generate", "cube", "1", "out.3d"], "invalid choice"),
        (["sphere", "1", "100", "100", "--max-vertices", "10", "out.3d"], "over the cap of 10"),
        (["sphere", "1", "10", "10", "--max-vertices", "-1", "out.3d"],
         "max_vertices must be at least 1, got -1"),
        (["sphere", "1e40", "10", "10", "out.3d"], "radius must be at most 1e+36"),
        (["sphere", "1", "10", "10"], "the last argument is the output file"),
    ],
)
def test_bad_arguments_exit_2_with_one_line(argv, needle, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert needle in err
    assert len(err.splitlines()) == 1
    assert list(tmp_path.iterdir()) == []  # nothing written


def test_missing_input_is_a_failure_exit_1(capsys, tmp_path):
    assert main(["info", str(tmp_path / "nope.3d")]) == 1
    err = capsys.readouterr().err
    assert "nope.3d" in err and "no such file" in err


@pytest.mark.parametrize(
    "argv, vertices, triangles",
    [
        (["sphere", "1", "10", "10"], 2 * 10 + 9 * 11, 2 * 10 * 9),
        (["box", "2", "3"], 6 * 16, 6 * 2 * 9),  # 2021/22 form: size 2, 3 divisions
        (["box", "1", "2", "3"], 24, 12),
        (["plane", "1", "3"], 16, 18),
        (["cone", "1", "2", "4", "3"], 5 + 3 * 5 + 4, 2 * 4 * 3),
        (["cylinder", "1", "2", "8"], 2 * 9 + 2 * 9, 2 * 8 + 2 * 8),
        (["torus", "2", "0.5", "8", "6"], 9 * 7, 2 * 8 * 6),
    ],
)
def test_course_form_writes_the_mesh(argv, vertices, triangles, tmp_path, capsys):
    out = tmp_path / "out.3d"
    assert main([*argv, str(out)]) == 0
    mesh = exporters.read_mesh(out)
    assert (mesh.vertex_count, mesh.triangle_count) == (vertices, triangles)
    # `generate` is the same command under another name
    out2 = tmp_path / "out2.3d"
    assert main(["generate", *argv, str(out2)]) == 0
    assert out.read_bytes() == out2.read_bytes()


def test_box_forms_differ_in_meaning(tmp_path, capsys):
    main(["box", "2", "3", str(tmp_path / "a.3d")])
    main(["box", "2", "3", "4", str(tmp_path / "b.3d")])
    a = exporters.read_mesh(tmp_path / "a.3d")
    b = exporters.read_mesh(tmp_path / "b.3d")
    assert np.allclose(a.bounds()[1] - a.bounds()[0], [2, 2, 2])
    assert np.allclose(b.bounds()[1] - b.bounds()[0], [2, 3, 4])


def test_info_reports_counts_and_volume(tmp_path, capsys):
    out = tmp_path / "box.3d"
    main(["box", "1", "2", "3", str(out)])
    capsys.readouterr()
    assert main(["info", str(out)]) == 0
    text = capsys.readouterr().out
    assert "triangles" in text and "12" in text
    assert main(["info", "--json", str(out)]) == 0
    import json

    info = json.loads(capsys.readouterr().out)[str(out)]
    assert info["triangles"] == 12
    assert info["volume"] == pytest.approx(6.0)
    assert info["area"] == pytest.approx(2 * (2 + 3 + 6))


def test_python_dash_m_and_console_script(tmp_path):
    out = tmp_path / "s.3d"
    done = subprocess.run(
        [sys.executable, "-m", "meshgen", "sphere", "1", "8", "4", str(out)],
        capture_output=True, text=True,
    )
    assert done.returncode == 0, done.stderr
    assert out.is_file()
    bad = subprocess.run(
        [sys.executable, "-m", "meshgen", "sphere", "-1", "8", "4", str(out)],
        capture_output=True, text=True,
    )
    assert bad.returncode == 2
    assert "Traceback" not in bad.stderr


@pytest.mark.parametrize("command", [["info"], ["validate"], ["convert", "IN", "x.obj"],
                                     ["render", "IN", "x.png"]])
def test_a_folder_as_input_is_named_as_a_folder(command, tmp_path, capsys):
    folder = tmp_path / "adir.3d"
    folder.mkdir()
    argv = [str(folder) if a == "IN" else a for a in command]
    if argv == command:
        argv = [*command, str(folder)]
    assert main(argv) == 1
    lines = capsys.readouterr().err.strip().splitlines()
    # validate goes on past an unreadable file and ends with its verdict line
    said = [line for line in lines if line.endswith("adir.3d: is a folder, not a file")]
    assert len(said) == 1 and said[0].startswith("meshgen: error: "), lines
    if command == ["validate"]:
        assert lines[-1].startswith("meshgen validate: 0 meshes (1 file not read) FAILED"), lines
    else:
        assert lines[-1] == said[0], lines
