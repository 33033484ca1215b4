"""Write the bytecode of the modules meshgen's commands import, once, at set-up.

Python compiles a module's source on every import when it has no cached bytecode, and
it caches none where PYTHONDONTWRITEBYTECODE is set (as on some CI machines). Each
`meshgen` call then compiles about a thousand modules again, which costs it more than
its own work on a small mesh. The Makefile runs this with that variable unset, so the
cache is written into the project's .venv (and the source tree's __pycache__ folders,
which git ignores), and later calls load the bytecode whatever the variable says.
Run: python scripts/warm_bytecode.py
"""

from __future__ import annotations

import importlib
import os
import pkgutil
import sys

# imported inside functions, so importing meshgen's modules does not reach them
LAZY = [
    "scipy.sparse", "scipy.sparse.csgraph", "scipy.spatial", "scipy.spatial.transform",
    "trimesh", "trimesh.exchange.load", "pygltflib", "pymeshlab", "xatlas",
    "pxr.Usd", "pxr.UsdGeom", "pxr.UsdShade", "pxr.UsdLux", "pxr.UsdUtils", "pxr.Sdf", "pxr.Gf",
    "pyrender", "pyrender.platforms.egl", "pyrender.platforms.osmesa", "OpenGL.GL", "OpenGL.EGL",
    "PIL.Image", "PIL.ImageDraw", "PIL.ImageFont", "imageio.v3", "pyarrow", "pyarrow.csv",
    "rich.console", "rich.progress", "rich.table",
    # --scheduler's client, and the `dask scheduler` / `dask worker` commands (the cluster
    # extra: left uncached where it is not installed)
    "distributed", "distributed.cli.dask_scheduler", "distributed.cli.dask_worker",
]


def main() -> int:
    """Import every meshgen module and the libraries it loads lazily; report what failed."""
    # the headless platform, as the renderer picks it; importing OpenGL needs one
    os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    import meshgen

    names = [info.name for info in pkgutil.walk_packages(meshgen.__path__, "meshgen.")
             if not info.name.endswith("__main__")]  # that one runs the command
    failed = []
    for name in ["meshgen", *names, *LAZY]:
        try:
            importlib.import_module(name)
        except Exception as error:  # a module that cannot load here only stays uncached
            failed.append(f"{name} ({type(error).__name__})")
    if failed:
        print("bytecode not cached for: " + ", ".join(failed), file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
