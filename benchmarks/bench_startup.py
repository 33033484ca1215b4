"""Start-up: whole `meshgen` commands on small files against `python -c "import numpy"`.

Every number is the wall time of a fresh process (interpreter start included), all the
commands interleaved round by round, the same warm-up and repeats for each. Targets (the
issue's): --version within 1.5x of importing NumPy, `meshgen sphere 1 10 10` within 2x,
`convert small.3d small.glb` and `validate small.3d` within 3x; the peak memory of
--version under 60 MB.
"""

from __future__ import annotations

import shutil
import sys
import tempfile
from pathlib import Path

from benchmarks.harness import Result, peak_rss, time_commands

MEMORY_BUDGET = 60 * 2**20


def meshgen_command() -> str:
    """The `meshgen` script installed beside this interpreter (else the one on PATH)."""
    here = Path(sys.executable).parent / "meshgen"
    return str(here) if here.exists() else shutil.which("meshgen") or "meshgen"


def run() -> list[Result]:
    meshgen = meshgen_command()
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        small = folder / "small.3d"
        commands = {
            "python -c 'import numpy'": [sys.executable, "-c", "import numpy"],
            "meshgen --version": [meshgen, "--version"],
            "meshgen sphere 1 10 10 s.3d": [meshgen, "sphere", "1", "10", "10",
                                            str(folder / "s.3d")],
            "meshgen convert small.3d small.glb": [meshgen, "convert", str(small),
                                                   str(folder / "small.glb")],
            "meshgen validate small.3d": [meshgen, "validate", str(small)],
        }
        time_commands([commands["meshgen sphere 1 10 10 s.3d"]], repeat=1, warmup=0)
        shutil.copy(folder / "s.3d", small)
        times = dict(zip(commands, time_commands(list(commands.values()), repeat=7)))
        memory = peak_rss([meshgen, "--version"])
    numpy_name, numpy_time = "python -c 'import numpy'", times["python -c 'import numpy'"]
    targets = {"meshgen --version": 1 / 1.5, "meshgen sphere 1 10 10 s.3d": 1 / 2,
               "meshgen convert small.3d small.glb": 1 / 3, "meshgen validate small.3d": 1 / 3}
    rows = [Result("startup", name, times[name], numpy_name, numpy_time, target=target)
            for name, target in targets.items()]
    rows.append(Result.budget("startup", "meshgen --version peak memory (RSS)", memory,
                              MEMORY_BUDGET, unit="B"))
    return rows
