"""Exit codes the README promises: a usage error is 2 wherever it is found (SIGTERM's 143 is
tested with the killed batch in test_convert_cli.py)."""

from __future__ import annotations

import subprocess
import sys

from meshgen import exporters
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

