"""Every command in README.md's `sh` blocks runs as written (scripts/readme_commands.py).

The inputs the commands name are made first in a scratch folder; the `make` lines are left
out (they are this suite and its setup), and `meshgen view` runs without a display, where
the README says it stops at once naming `meshgen render` (no window is opened)."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def _script():
    spec = importlib.util.spec_from_file_location("readme_commands",
                                                  ROOT / "scripts" / "readme_commands.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules.setdefault("readme_commands", module)  # its dataclass looks itself up there
    spec.loader.exec_module(module)
    return module


def test_the_blocks_are_found():
    script = _script()
    found = script.commands((ROOT / "README.md").read_text(encoding="utf-8"))
    texts = [c.text for c in found]
    assert any(t.startswith("make demo") for t in texts)
    assert any(t.startswith("meshgen sphere 1 10 10 sphere.3d") for t in texts)
    assert any(t.startswith("meshgen view") for t in texts)
    assert not any(t.startswith("#") or "+------" in t for t in texts)  # not the atlas block
    sample = "text\n```sh\nmeshgen a  # note\n\n# only a comment\n```\n```\nnot sh\n```\n"
    assert [(c.line, c.text) for c in script.commands(sample)] == [(3, "meshgen a  # note")]
    continued = "```sh\nmeshgen b \\\n  --x 1 \\\n  --y 2\nmeshgen c\n```\n"
    assert [(c.line, c.text) for c in script.commands(continued)] == [
        (2, "meshgen b --x 1 --y 2"), (5, "meshgen c")]


def test_every_readme_command_runs_as_documented(tmp_path):
    script = _script()
    results = script.run(ROOT / "README.md", tmp_path)
    assert len(results) >= 25  # every meshgen line of the README, the make lines left out
    bad = [f"README.md:{c.line}: {c.text} -> exit {code}\n{output}"
           for c, code, output, ok in results if not ok]
    assert not bad, "\n".join(bad)
