"""Which packages in a venv differ from uv.lock: `python scripts/lock_diff.py VENV_PYTHON`.

`make test-latest` runs it on the venv it built from the newest releases, so that a
failure there can be traced to the releases that changed since the lock was made.
Prints one line per package whose version differs (or that only one side has); exit 0.
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def normal(name: str) -> str:
    """A distribution name as PEP 503 compares them."""
    return re.sub(r"[-_.]+", "-", name).lower()


def locked(python: str) -> dict[str, str]:
    """The versions uv.lock gives for the interpreter `python` (its markers evaluated there)."""
    exported = subprocess.run(
        [str(ROOT / ".tools/uv/bin/uv"), "export", "--locked", "--no-hashes", "--extra", "test",
         "--no-emit-project", "--no-header", "--no-annotate"],
        cwd=ROOT, capture_output=True, text=True, check=True,
    ).stdout
    rows = []
    for line in exported.splitlines():
        match = re.match(r"^([A-Za-z0-9_.-]+)==([^ ;]+)\s*(?:;\s*(.*))?$", line.strip())
        if match:
            rows.append([normal(match[1]), match[2], match[3] or ""])
    # the lock is universal: keep the rows whose environment marker holds for `python`
    code = (
        "import json, sys; from packaging.markers import Marker; "
        "rows = json.load(sys.stdin); "
        "print(json.dumps({n: v for n, v, m in rows if not m or Marker(m).evaluate()}))"
    )
    return json.loads(subprocess.run([python, "-c", code], input=json.dumps(rows),
                                     capture_output=True, text=True, check=True).stdout)


def installed(python: str) -> dict[str, str]:
    """The distributions installed in the venv of `python`."""
    code = (
        "import json, importlib.metadata as m; "
        "print(json.dumps({d.metadata['Name']: d.version for d in m.distributions()}))"
    )
    found = json.loads(subprocess.check_output([python, "-c", code], text=True))
    return {normal(name): version for name, version in found.items() if name}


def main() -> int:
    """Print the differences between uv.lock and the venv named on the command line."""
    python = sys.argv[1]
    want, have = locked(python), installed(python)
    have.pop("meshgen", None)
    rows = []
    for name in sorted(set(want) | set(have)):
        if want.get(name) != have.get(name):
            rows.append(f"  {name}: lock {want.get(name, '-')}, latest {have.get(name, '-')}")
    if rows:
        print(f"packages that differ from uv.lock ({len(rows)}):")
        print("\n".join(rows))
    else:
        print("every package is at its locked version")
    return 0


if __name__ == "__main__":
    sys.exit(main())
