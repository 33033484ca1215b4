"""Copy the three.js build the report's interactive view inlines: `python scripts/copy_three.py`.

The HTML report must work for a user who installed the wheel (no tools/ folder, no network),
so the files it inlines ship as package data in validation/assets/. They are copied
byte for byte from the npm install of tools/package-lock.json (`make node_tools`), with
three's LICENSE beside them; tests/validation/test_interactive.py checks that they still
equal the locked version. Run this after moving three in tools/package.json.
"""

from __future__ import annotations

import json
import shutil
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
THREE = ROOT / "tools" / "node_modules" / "three"
ASSETS = ROOT / "validation" / "assets"

#: asset name -> its path in the three package
FILES = {
    "three.core.js": "build/three.core.js",
    "three.module.js": "build/three.module.js",
    "OrbitControls.js": "examples/jsm/controls/OrbitControls.js",
    # wide lines (WebGL draws GL_LINES one pixel wide): boundary loops are drawn thick
    "LineMaterial.js": "examples/jsm/lines/LineMaterial.js",
    "LineSegmentsGeometry.js": "examples/jsm/lines/LineSegmentsGeometry.js",
    "LineSegments2.js": "examples/jsm/lines/LineSegments2.js",
    "three-LICENSE.txt": "LICENSE",
}


def locked_version() -> str:
    """The three version tools/package-lock.json installs."""
    lock = json.loads((ROOT / "tools" / "package-lock.json").read_text(encoding="utf-8"))
    return lock["packages"]["node_modules/three"]["version"]


def main() -> int:
    """Copy the files and write three's version beside them."""
    installed = json.loads((THREE / "package.json").read_text(encoding="utf-8"))["version"]
    if installed != locked_version():
        sys.exit(f"tools/node_modules has three {installed}, the lock {locked_version()}: "
                 "run make node_tools first")
    for name, source in FILES.items():
        shutil.copyfile(THREE / source, ASSETS / name)
    (ASSETS / "three-VERSION.txt").write_text(installed + "\n", encoding="utf-8")
    print(f"copied three {installed} into {ASSETS.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
