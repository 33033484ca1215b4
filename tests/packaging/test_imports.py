"""The import structure, read from the source with ast: no two modules import each other
(directly or round a longer loop), and the packages keep the one-way flow

    meshgen core -> meshgen.scenes -> meshgen.validation / meshgen.exporters
                 -> meshgen.pipeline -> meshgen.cli

(each may import what is left of it, never what is right of it). Every import counts:
module level, inside functions, under TYPE_CHECKING, and in a module that calls
importlib.import_module, every string literal naming a project module (the CLI's list of
commands). `from package import name` is an import of the submodule when `name` is one,
else of the package; the implicit import of a package by its own submodules is not an edge.
"""

from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

#: source folder -> the package it is installed as (pyproject's package-dir)
FOLDERS = {
    "meshgen": "meshgen",
    "scenes": "meshgen.scenes",
    "exporters": "meshgen.exporters",
    "validation": "meshgen.validation",
}

#: Import cycles known in code other parts of issue 18 are changing; each entry is a set of
#: modules that import one another. Remove an entry once its cycle is gone (the test says
#: so when one is).
ALLOWED_CYCLES: list[set[str]] = []

#: layer -> the layers it must not import
FORBIDDEN = {
    "core": {"scenes", "validation", "exporters", "pipeline", "cli"},
    "scenes": {"validation", "exporters", "pipeline", "cli"},
    "validation": {"pipeline", "cli"},
    "exporters": {"pipeline", "cli"},
    "pipeline": {"cli"},
    "cli": set(),
}


def modules() -> dict[str, Path]:
    """Every module of the four folders by its installed dotted name."""
    found: dict[str, Path] = {}
    for folder, package in FOLDERS.items():
        for path in sorted((ROOT / folder).rglob("*.py")):
            parts = list(path.relative_to(ROOT / folder).with_suffix("").parts)
            if parts[-1] == "__init__":
                parts.pop()
            found[".".join([package, *parts])] = path
    return found


MODULES = modules()


def _known(name: str) -> str | None:
    """The project module `name` is, or is inside (None for other libraries)."""
    while name and name not in MODULES:
        name = name.rpartition(".")[0]
    return name or None


def imports_of(name: str) -> set[str]:
    """The project modules that module `name` imports, anywhere in its body."""
    path = MODULES[name]
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found: set[str] = set()
    literals: set[str] = set()
    imports_by_name = False
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), str(path))):
        if isinstance(node, ast.Import):
            found.update(filter(None, (_known(alias.name) for alias in node.names)))
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                parts = package.split(".")[: len(package.split(".")) - (node.level - 1)]
                base = ".".join(parts + ([base] if base else []))
            for alias in node.names:
                sub = f"{base}.{alias.name}"
                target = sub if sub in MODULES else _known(base)
                if target:
                    found.add(target)
        elif isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and (
            node.func.attr == "import_module"
        ):
            imports_by_name = True
        elif isinstance(node, ast.Constant) and isinstance(node.value, str):
            literals.add(node.value)
    if imports_by_name:  # the names it may import: every literal that names a module
        found.update(literal for literal in literals if literal in MODULES)
    found.discard(name)
    return found


GRAPH = {name: imports_of(name) for name in MODULES}


def cycles(graph: dict[str, set[str]]) -> list[set[str]]:
    """The strongly connected components with more than one module (Tarjan's algorithm,
    iterative so that deep chains do not hit the recursion limit)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[set[str]] = []
    for start in graph:
        if start in index:
            continue
        work = [(start, iter(sorted(graph[start])))]
        index[start] = low[start] = len(index)
        stack.append(start)
        on_stack.add(start)
        while work:
            node, targets = work[-1]
            step = next(targets, None)
            if step is not None:
                if step not in index:
                    index[step] = low[step] = len(index)
                    stack.append(step)
                    on_stack.add(step)
                    work.append((step, iter(sorted(graph[step]))))
                elif step in on_stack:
                    low[node] = min(low[node], index[step])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                component = set()
                while True:
                    member = stack.pop()
                    on_stack.discard(member)
                    component.add(member)
                    if member == node:
                        break
                if len(component) > 1:
                    found.append(component)
    return found


def layer(name: str) -> str:
    """The layer of the one-way flow a module belongs to."""
    if name == "meshgen.__main__" or name.split(".")[:2] == ["meshgen", "cli"]:
        return "cli"  # `python -m meshgen` is the command line
    second = name.split(".")[1] if "." in name else ""
    return second if second in ("scenes", "validation", "exporters", "pipeline") else "core"


# -- the checker itself ------------------------------------------------------------------------


def test_the_cycle_finder_finds_loops_and_only_loops():
    graph = {"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a", "e"}, "e": set(), "f": {"f"}}
    assert cycles(graph) == [{"a", "b", "c"}]
    assert cycles({"a": {"b"}, "b": set()}) == []


def test_every_kind_of_import_is_seen():
    # module level, inside a function, TYPE_CHECKING-only and importlib.import_module
    assert "meshgen.errors" in GRAPH["meshgen.pipeline.convert"]
    assert "meshgen.exporters" in GRAPH["meshgen.pipeline.convert"]  # inside functions
    assert "meshgen.pipeline.batch" in GRAPH["meshgen.cli.convert"]  # under TYPE_CHECKING
    assert "meshgen.cli.generate" in GRAPH["meshgen.cli"]  # import_module("meshgen.cli.…")
    assert "meshgen.scenes.generators" in GRAPH["meshgen.scenes.reader"]  # from pkg import sub
    assert layer("meshgen.mesh") == "core" and layer("meshgen.__main__") == "cli"
    assert layer("meshgen.scenes.demos.solar") == "scenes"


# -- the structure -----------------------------------------------------------------------------


def test_no_module_imports_one_that_imports_it_back():
    allowed = [frozenset(c) for c in ALLOWED_CYCLES]
    found = cycles(GRAPH)
    unexpected = [sorted(c) for c in found if frozenset(c) not in allowed]
    assert unexpected == [], f"import cycles: {unexpected}"
    gone = [sorted(c) for c in allowed if c not in map(frozenset, found)]
    assert gone == [], f"these cycles are gone: remove them from ALLOWED_CYCLES: {gone}"


def test_the_packages_import_one_way():
    wrong = sorted(
        f"{name} ({layer(name)}) imports {target} ({layer(target)})"
        for name, targets in GRAPH.items()
        for target in targets
        if layer(target) in FORBIDDEN[layer(name)]
    )
    assert wrong == []


def test_only_the_cli_uses_rich_and_prints():
    """Library code returns values; the terminal (rich, print) is the CLI's. A module may
    still print under `if __name__ == "__main__":` (a script's own output)."""
    wrong = []
    for name, path in MODULES.items():
        if layer(name) == "cli":
            continue
        tree = ast.parse(path.read_text(encoding="utf-8"))
        main_blocks = [n for n in tree.body if isinstance(n, ast.If)
                       and ast.unparse(n.test).replace("'", '"') == '__name__ == "__main__"']
        in_main = {id(n) for block in main_blocks for n in ast.walk(block)}
        for node in ast.walk(tree):
            if isinstance(node, (ast.Import, ast.ImportFrom)):
                names = [a.name for a in node.names] if isinstance(node, ast.Import) else [
                    node.module or ""]
                if any(n == "rich" or n.startswith("rich.") for n in names):
                    wrong.append(f"{name}:{node.lineno} imports rich")
            elif (isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
                  and node.func.id == "print" and id(node) not in in_main):
                wrong.append(f"{name}:{node.lineno} prints")
    assert wrong == []


def test_every_package_folder_is_installed():
    """pyproject lists packages one by one: a new folder with an __init__.py must be there."""
    import re

    text = (ROOT / "pyproject.toml").read_text(encoding="utf-8")
    listed = re.search(r"\[tool\.setuptools\]\s*packages\s*=\s*\[(.*?)\]", text, re.S)
    assert listed is not None
    installed = set(re.findall(r'"([\w.]+)"', listed.group(1)))
    packages = {name for name, path in MODULES.items() if path.name == "__init__.py"}
    assert "meshgen.pipeline" in packages
    assert packages == installed
