"""The wheel as a pip user gets it: built from this tree, installed with plain `pip install`
into a fresh venv (the lock's versions as constraints, so the test does not move with
tomorrow's releases), then used from outside the source tree.
"""

from __future__ import annotations

import csv
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

ROOT = Path(__file__).resolve().parents[2]
UV = ROOT / ".tools" / "uv" / "bin" / "uv"


def run(*command: str | Path, cwd: Path, timeout: float = 600) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items()
           if k not in ("PYTHONPATH", "PYOPENGL_PLATFORM", "MESHGEN_GL", "VIRTUAL_ENV")}
    done = subprocess.run([str(c) for c in command], cwd=cwd, env=env, capture_output=True,
                          text=True, timeout=timeout)
    assert done.returncode == 0, f"{command}:\n{done.stdout}\n{done.stderr}"
    return done


@pytest.fixture(scope="module")
def installed(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A fresh venv with the wheel built from this tree; returns its bin/ folder."""
    assert UV.exists(), "make venv installs uv under .tools/uv"
    work = tmp_path_factory.mktemp("wheel")
    source = work / "source"
    # build from a copy of the tracked files, so nothing the tests wrote gets in
    tracked = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True,
                             check=True).stdout.decode().split("\0")
    for name in filter(None, tracked):
        if (ROOT / name).is_file():
            (source / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / name, source / name)
    run(UV, "build", "--wheel", "--quiet", "--out-dir", work / "dist", "--python", sys.executable,
        source, cwd=work)
    wheel = next((work / "dist").glob("meshgen-*.whl"))
    constraints = work / "constraints.txt"
    exported = run(UV, "export", "--locked", "--no-hashes", "--no-emit-project", "--no-header",
                   "--no-annotate", "--python", sys.executable, cwd=ROOT).stdout
    constraints.write_text(exported)
    run(sys.executable, "-m", "venv", work / "venv", cwd=work)
    pip = work / "venv" / "bin" / "pip"
    run(pip, "install", "--quiet", "--disable-pip-version-check", "-c", constraints, wheel,
        cwd=work)
    return work / "venv" / "bin"


def test_the_only_top_level_name_installed_is_meshgen(installed):
    site = Path(run(installed / "python", "-c", "import sysconfig; print(sysconfig.get_paths()"
                    "['purelib'])", cwd=installed).stdout.strip())
    record = next(site.glob("meshgen-*.dist-info")) / "RECORD"
    with record.open(newline="") as rows:
        paths = [row[0] for row in csv.reader(rows) if row]
    tops = {p.split("/")[0] for p in paths if not p.startswith("../")}
    tops = {t for t in tops if not t.endswith(".dist-info")}
    assert tops == {"meshgen"}
    for package in ("meshgen/scenes/__init__.py", "meshgen/exporters/__init__.py",
                    "meshgen/validation/__init__.py", "meshgen/scenes/demos/solar_system.xml"):
        assert package in paths


def test_installed_package_ignores_a_scenes_folder_in_the_working_directory(installed, tmp_path):
    # a folder of the user's called scenes/ (or exporters/, validation/) must not shadow ours
    for name in ("scenes", "exporters", "validation"):
        (tmp_path / name).mkdir()
        (tmp_path / name / "__init__.py").write_text("raise ImportError('the wrong package')\n")
    done = run(installed / "python", "-c",
               "import meshgen.cli, meshgen.scenes, meshgen.exporters, meshgen.validation, sys;"
               "print(meshgen.scenes.CatmullRomPath.__name__, 'scenes' in sys.modules)",
               cwd=tmp_path)
    assert done.stdout.split() == ["CatmullRomPath", "False"]


def test_pip_installed_meshgen_renders_a_picture(installed, tmp_path):
    run(installed / "meshgen", "sphere", "1", "24", "12", "ball.3d", cwd=tmp_path)
    run(installed / "meshgen", "render", "ball.3d", "ball.png", "--size", "64x48", cwd=tmp_path)
    picture = np.asarray(Image.open(tmp_path / "ball.png").convert("RGB")).astype(int)
    assert picture.shape == (48, 64, 3)
    corner = picture[0, 0]
    lit = np.abs(picture - corner).sum(axis=2) > 30
    assert 0.1 < lit.mean() < 0.9  # a sphere in the middle of the background


def test_demo_scenes_build_from_the_installed_package(installed, tmp_path):
    solar = Path(run(installed / "meshgen", "scene", "demos", "--path", "solar_system",
                     cwd=tmp_path).stdout.strip())
    assert "site-packages" in solar.parts and solar.is_file()
    run(installed / "meshgen", "build", solar, "-o", tmp_path / "built", "--generate-missing",
        cwd=tmp_path)
    built = tmp_path / "built"
    assert (built / "solar_system.xml").stat().st_size > 0
    assert len(list(built.glob("*.3d"))) >= 5
    assert list((built / "textures").glob("*.png"))


def test_installed_meshgen_writes_the_interactive_report(installed, tmp_path):
    # three.js comes from the package's data, not from a tools/ folder the user lacks
    run(installed / "meshgen", "sphere", "1", "12", "6", "ball.3d", cwd=tmp_path)
    run(installed / "meshgen", "validate", "ball.3d", "-o", "ball.html", "--interactive",
        "--no-pictures", cwd=tmp_path)
    page = (tmp_path / "ball.html").read_text(encoding="utf-8")
    assert 'id="meshgen-js-three.core.js"' in page and "window.meshgenView" in page
    core = (ROOT / "validation" / "assets" / "three.core.js").read_text(encoding="utf-8")
    assert core in page
