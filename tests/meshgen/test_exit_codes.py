"""Exit codes the README promises: a usage error is 2 wherever it is found (SIGTERM's 143 is
tested with the killed batch in test_convert_cli.py)."""

from __future__ import annotations

import subprocess
import sys

import pytest

from meshgen import exporters
from meshgen.cli import main
from meshgen.shapes import sphere


def test_an_unknown_gl_platform_is_a_usage_error(tmp_path):
    src = tmp_path / "s.3d"
    exporters.write_mesh(sphere(1.0, 8, 4), src)
    done = subprocess.run([sys.executable, "-m", "meshgen", "render", str(src),
                           str(tmp_path / "x.png")], capture_output=True, text=True,
                          env={"MESHGEN_GL": "bogus", "PATH": "/usr/bin:/bin"}, check=False)
    assert done.returncode == 2, done.stderr
    assert "meshgen: error:" in done.stderr and "'bogus'" in done.stderr
    assert not (tmp_path / "x.png").exists()



@pytest.mark.parametrize("argv", [
    [],                                             # no command
    ["scene"],                                      # no sub-command
    ["bogus"],                                      # argparse: invalid choice
    ["--bogus"],                                    # argparse: unknown option, top level
    ["box", "1", "--to", "obj"],                   # a sub-command's unknown option
    ["scene", "info"],                              # a nested sub-command's missing argument
    ["convert"],                                    # a missing argument
    ["convert", "a.3d", "b.obj", "--to"],           # an option without its value
    ["validate", "--format", "xx", "a.3d"],         # an invalid choice of an option
    ["sphere", "1", "8", "8", "--max-vertices", "many", "s.3d"],  # not an int
    ["convert", "a.3d"],                            # meshgen's own check
    ["sphere", "1", "2", "10", "s.3d"],            # a parameter out of range
])
def test_every_usage_error_says_error_and_exits_2(argv, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(argv) == 2
    last = capsys.readouterr().err.rstrip().splitlines()[-1]
    assert last.startswith("meshgen: error: "), last
    assert list(tmp_path.iterdir()) == []


def test_a_nested_sub_command_names_itself_in_its_error(capsys):
    assert main(["scene", "demos", "extra"]) == 2
    assert capsys.readouterr().err.strip() == (
        "meshgen: error: scene demos: unrecognized arguments: extra")
