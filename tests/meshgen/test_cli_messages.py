"""Messages for people: no abbreviated options, the closest option suggested, options that
do not apply refused, long values cut, library warnings kept off the terminal, and no
"internal error" for any hostile input of issue 13 handled outside the mesh readers."""

import os

import pytest
from meshgen.exporters.threed import write_threed

from meshgen import shapes
from meshgen.cli import LONGEST_WORD, main


def _run(capsys, *argv):
    capsys.readouterr()
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def test_an_abbreviated_option_is_an_error_with_the_full_one_suggested(tmp_path, capsys):
    code, _, err = _run(capsys, "box", "1", "--max-vertice", "5", tmp_path / "o.3d")
    assert code == 2
    assert "unrecognized arguments: --max-vertice" in err
    assert err.rstrip().endswith("did you mean --max-vertices?")
    assert not (tmp_path / "o.3d").exists()


def test_a_misspelt_command_suggests_the_closest(tmp_path, capsys):
    code, _, err = _run(capsys, "sphear", "1", "8", "8", tmp_path / "o.3d")
    assert code == 2 and "invalid choice: 'sphear'" in err
    assert err.rstrip().endswith("did you mean sphere?")


def test_a_misspelt_convert_option_suggests_the_closest(tmp_path, capsys):
    write_threed(shapes.cube(1.0), tmp_path / "a.3d")
    code, _, err = _run(capsys, "convert", tmp_path / "a.3d", tmp_path / "b.obj", "--foce")
    assert code == 2 and err.rstrip().endswith("did you mean --force?")
    assert not (tmp_path / "b.obj").exists()


@pytest.mark.parametrize("argv, message", [
    (["sphere", "1", "8", "8", "--two-sided"], "--two-sided applies to plane only, not to sphere"),
    (["box", "1", "--open-ended"], "--open-ended applies to cylinder only, not to box"),
])
def test_an_option_that_does_not_apply_to_the_primitive_is_an_error(
    tmp_path, capsys, argv, message
):
    code, _, err = _run(capsys, *argv, tmp_path / "o.3d")
    assert code == 2 and message in err
    assert not (tmp_path / "o.3d").exists()


def test_options_that_apply_are_still_taken(tmp_path, capsys):
    assert _run(capsys, "plane", "1", "--two-sided", tmp_path / "p.3d")[0] == 0
    assert _run(capsys, "cylinder", "1", "2", "8", "--open-ended", tmp_path / "c.3d")[0] == 0


@pytest.mark.parametrize("argv", [
    ["box", "x" * 100_000, "{out}"],
    ["box", "1", "--max-vertices", "9" * 100_000, "{out}"],
    ["convert", "{dir}/" + "a" * 100_000 + ".3d", "{out}"],
])
def test_a_100_kb_argument_is_cut_in_the_message(tmp_path, capsys, argv):
    argv = [a.format(out=tmp_path / "o.3d", dir=tmp_path) for a in argv]
    code, _, err = _run(capsys, *argv)
    assert code in (1, 2)
    assert "more characters)" in err and len(err) < 4 * LONGEST_WORD + 1000
    assert "internal error" not in err


def _overflowing_scene(tmp_path):
    write_threed(shapes.cube(1.0), tmp_path / "a.3d")
    scale = "<scale x='1e300' y='1e300' z='1e300'/>"
    path = tmp_path / "s.xml"
    path.write_text(f"<scene><group>{scale}{scale}<models><model file='a.3d'/></models>"
                    "</group></scene>")
    return path


def test_library_warnings_are_shown_only_at_verbose(tmp_path, capsys):
    scene = _overflowing_scene(tmp_path)
    code, _, err = _run(capsys, "convert", scene, tmp_path / "o.gltf")
    assert code == 1 and "RuntimeWarning" not in err and "overflow" not in err
    code, _, err = _run(capsys, "--verbose", "convert", scene, tmp_path / "o.gltf")
    assert code == 1
    assert "meshgen: RuntimeWarning from _gltf_chain.py" in err and "overflow" in err
    assert "/" not in err.split("RuntimeWarning from ")[1].split(":")[0]  # no source path


# -- every case of issue 13 outside the mesh readers: a clear error or success, never an
#    internal error (the readers' cases are the part-1 hostile and fuzz tests)

def _scene(tmp_path, body):
    path = tmp_path / "scene" / "s.xml"
    path.parent.mkdir(exist_ok=True)
    path.write_text(f"<scene>\n{body}\n</scene>")
    return path


def _case(name, tmp_path):
    """The argv of one hostile case, its files made in tmp_path; the expected exit code."""
    out = tmp_path / "o.gltf"
    if name == "500 nested groups":
        return ["convert", _scene(tmp_path, "<group>" * 500 + "</group>" * 500), out], 1
    if name == "rotate 1e308 to glTF":
        scene = _scene(tmp_path, "<group><rotate angle='1e308' axisY='1'/><models>"
                       "<model file='a.3d'/></models></group>")
        write_threed(shapes.cube(1.0), scene.parent / "a.3d")
        return ["convert", scene, out], 0
    if name == "scale 1e300 squared to glTF":
        return ["convert", _overflowing_scene(tmp_path), out], 1
    if name in ("patch outside in a generator comment", "patch /etc/passwd"):
        patch = "../../elsewhere/teapot.patch" if "outside" in name else "/etc/passwd"
        return ["build", _scene(tmp_path, f"<models><model file='t.3d'/> <!-- generator patch "
                                f"{patch} 4 t.3d --></models>"), "--generate-missing",
                "-o", tmp_path / "built"], 1
    if name in ("FIFO model", "folder model"):
        scene = _scene(tmp_path, "<models><model file='m.3d'/></models>")
        target = tmp_path / "scene" / "m.3d"
        os.mkfifo(target) if name == "FIFO model" else target.mkdir()
        return ["validate", scene], 1
    if name == "10^5 sibling models":
        body = "<group><models>" + "<model file='a.3d'/>" * 100_000 + "</models></group>"
        return ["scene", "info", _scene(tmp_path, body)], 0
    raise AssertionError(name)


CASES = ["500 nested groups", "rotate 1e308 to glTF", "scale 1e300 squared to glTF",
         "patch outside in a generator comment", "patch /etc/passwd", "FIFO model",
         "folder model", "10^5 sibling models"]


@pytest.mark.parametrize("name", CASES)
def test_no_internal_error_for_the_issue_cases(tmp_path, capsys, name):
    argv, expected = _case(name, tmp_path)
    code, out, err = _run(capsys, *argv)
    assert code == expected, err
    assert "internal error" not in err and "Traceback" not in err
    assert "root:" not in out + err  # no refused file's content, ever
    if expected:
        assert err.startswith("meshgen") and str(tmp_path) in err  # names the file


def test_repeated_warnings_are_grouped_with_their_count_and_lines():
    import pickle

    from meshgen.errors import LocatedWarning, group_warnings

    colour = "<colour> in a group is an extension"
    warnings = [LocatedWarning(colour, file="s.xml", line=n, element="colour")
                for n in (5, 16, 25, 34, 45, 54, 63)]
    warnings.insert(2, LocatedWarning("a bad number", file="s.xml", line=9, element="translate"))
    warnings += [LocatedWarning(colour, file="other.xml", line=3, element="colour"),
                 "uvs dropped", "uvs dropped"]
    assert group_warnings(warnings) == [
        "s.xml <colour>: <colour> in a group is an extension "
        "(7 times, lines 5, 16, 25, 34, 45 and 2 more)",
        "s.xml:9 <translate>: a bad number",
        "other.xml:3 <colour>: <colour> in a group is an extension",
        "uvs dropped (2 times)",
    ]
    assert group_warnings(warnings[:2], lines_shown=1) == [
        "s.xml <colour>: <colour> in a group is an extension (2 times, lines 5 and 1 more)"]
    # a warning keeps its parts when it crosses to another process (a batch's workers)
    back = pickle.loads(pickle.dumps(warnings[0]))
    assert (back, back.file, back.line, back.element) == (warnings[0], "s.xml", 5, "colour")


COLOURED_SCENE = """<world>
{groups}</world>
"""
GROUP = """  <group><colour R="255" G="0" B="0"/><models><model file="s.3d"/></models></group>
"""


@pytest.mark.parametrize("command", ["validate", "scene info", "convert"])
def test_every_command_prints_a_repeated_reader_warning_once(tmp_path, capsys, command):
    write_threed(shapes.sphere(1.0, 8, 4), tmp_path / "s.3d")
    scene = tmp_path / "colours.xml"
    scene.write_text(COLOURED_SCENE.format(groups=GROUP * 8))
    argv = {"validate": ["validate", scene], "scene info": ["scene", "info", scene],
            "convert": ["convert", scene, tmp_path / "out.obj"]}[command]
    code, _, err = _run(capsys, *argv)
    assert code == 0, err
    (line,) = [w for w in err.splitlines() if "<colour>" in w]
    assert line == (f"meshgen: warning: {scene} <colour>: <colour> in a group is an extension; "
                    "used as the diffuse colour of the group's models (0..255 values scaled to "
                    "0..1) (8 times, lines 2, 3, 4, 5, 6 and 3 more)")


def _bracketed_batch(tmp_path):
    """A folder "in[" holding a good mesh "good].3d" (its path reads "in[/good]") and a file
    whose error quotes "[/x]" from its second line: markup to rich, text to a user."""
    folder = tmp_path / "in["
    folder.mkdir()
    write_threed(shapes.cube(1.0), folder / "good].3d")
    (folder / "bad.3d").write_bytes(b"0,1,2,\n[/x]\n")
    return folder


@pytest.mark.parametrize("command", ["convert", "validate"])
def test_a_batch_summary_shows_brackets_in_names_and_errors_as_they_are(tmp_path, capsys,
                                                                        command):
    folder = _bracketed_batch(tmp_path)
    out_dir = tmp_path / "out"
    extra = ["--to", "glb"] if command == "convert" else []
    # (validate takes -o for a folder when it ends in "/")
    code, out, err = _run(capsys, command, folder, "-o", f"{out_dir}/", *extra, "-j", "1")
    assert code == 1, err
    assert "internal error" not in err
    assert f"{folder}/bad.3d" in out and "found '[/x]'" in out
    if command == "convert":  # (validate lists only the files it could not validate)
        assert f"{folder}/good].3d" in out
        assert (out_dir / "good].glb").stat().st_size > 0
    assert "1 failed" in out


_NO_RICH_PROBE = """
import json, sys
from meshgen.cli import main
code = main(sys.argv[1:])
print(json.dumps({"code": code, "rich": any(m.split(".")[0] == "rich" for m in sys.modules)}))
"""


def test_a_batch_into_a_pipe_with_no_table_to_print_does_not_load_rich(tmp_path):
    """Over TABLE_FILES files, with none failed, a batch prints two lines: without rich,
    whose import and first line take a tenth of a second (its progress bar is for
    terminals only)."""
    import json
    import subprocess
    import sys

    from meshgen.cli.convert import TABLE_FILES

    folder = tmp_path / "in"
    folder.mkdir()
    for k in range(TABLE_FILES + 1):
        write_threed(shapes.cube(1.0 + k), folder / f"m{k}.3d")
    done = subprocess.run([sys.executable, "-c", _NO_RICH_PROBE, "convert", str(folder), "-o",
                           str(tmp_path / "out"), "--to", "obj", "-j", "1"],
                          capture_output=True, text=True, timeout=300)
    *printed, last = done.stdout.strip().splitlines()
    assert json.loads(last) == {"code": 0, "rich": False}, done.stderr
    assert printed[-1] == f"{TABLE_FILES + 1} converted, 0 up to date, 0 failed"
    assert printed[0].startswith(f"{TABLE_FILES + 1} files converted or up to date")
