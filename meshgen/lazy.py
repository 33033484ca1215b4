"""A package's public names imported on first use (PEP 562), not with the package.

`import meshgen.scenes.model` runs `meshgen/scenes/__init__.py` first; if that imported
every submodule, reading one glTF file would load the XML reader too. A package lists
where each of its names lives, and `exports` gives it the module `__getattr__` and
`__dir__` that import a name's module the first time the name is asked for, so that
`from meshgen.scenes import Scene` works as ever.
"""

from __future__ import annotations

import importlib
import sys
from collections.abc import Callable, Mapping, Sequence
from typing import Any


def exports(
    package: str, homes: Mapping[str, Sequence[str]]
) -> tuple[Callable[[str], Any], Callable[[], list[str]]]:
    """(__getattr__, __dir__) for `package`, whose names `homes` lists by module."""
    home_of = {name: module for module, names in homes.items() for name in names}
    namespace = sys.modules[package].__dict__

    def get(name: str) -> Any:
        module = home_of.get(name)
        if module is None:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(importlib.import_module(module), name)
        namespace[name] = value
        return value

    def names() -> list[str]:
        return sorted({*namespace, *home_of})

    return get, names
