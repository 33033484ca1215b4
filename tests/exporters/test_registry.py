"""The format registry: built-in formats are known by extension before their module loads."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest
from meshgen.exporters import registry

from meshgen.errors import ParameterError


def test_format_modules_do_not_import_the_registry():
    # the registry imports them; they only define FORMATS (no import back)
    from pathlib import Path

    folder = Path(registry.__file__).parent
    for module, _ in set(registry.BUILT_IN.values()):
        text = (folder / (module.rsplit(".", 1)[1] + ".py")).read_text()
        assert "exporters.registry" not in text and "FORMATS" in text, module


def test_every_built_in_format_registers_what_the_registry_lists():
    listed = {name: set(exts) for name, (_, exts) in registry.BUILT_IN.items()}
    found = {fmt.name: set(fmt.extensions) for fmt in registry.formats()}
    assert found == listed
    for name, (module, _) in registry.BUILT_IN.items():
        fmt = registry.format_for("x", name)
        assert sys.modules[module].__name__ == module
        assert fmt.read_mesh is not None or fmt.write_mesh is not None or fmt.write_scene


def _in_fresh_python(probe, folder):
    """What `probe` prints as JSON, run in a new interpreter in `folder`."""
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                          cwd=folder, timeout=60)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


def test_looking_up_an_extension_imports_only_that_format_module(tmp_path):
    probe = (
        "import json, sys\n"
        "from meshgen.exporters import format_for\n"
        "fmt = format_for('a/b.3D')\n"
        "print(json.dumps([fmt.name, sorted(m for m in sys.modules "
        "if m.startswith('meshgen.exporters.'))]))\n"
    )
    name, modules = _in_fresh_python(probe, tmp_path)
    assert name == "3d"
    assert modules == ["meshgen.exporters._decimal", "meshgen.exporters.format",
                       "meshgen.exporters.registry", "meshgen.exporters.threed"]


def test_an_unknown_extension_names_every_known_one():
    with pytest.raises(ParameterError) as caught:
        registry.format_for("model.xyz")
    text = str(caught.value)
    assert "'.xyz'" in text and "model.xyz" in text
    for exts in (e for _, e in registry.BUILT_IN.values()):
        assert all(ext in text for ext in exts)


def test_a_format_cannot_take_a_built_in_extension():
    with pytest.raises(ValueError, match="already belongs to gltf"):
        registry.register(registry.Format(name="mine", extensions=(".glb",)))
    assert "mine" not in registry._BY_NAME


def test_readable_extensions_are_known_without_loading_the_format_modules(tmp_path):
    # a folder scan (meshgen convert DIR -o OUT) must not pay for usd-core and trimesh; and
    # what the registry knows before loading a module is what the module then registers
    probe = (
        "import json, sys\n"
        "from meshgen.exporters import registry\n"
        "before = sorted(registry.readable_extensions())\n"
        "loaded = sorted(m for m in sys.modules "
        "if m.split('.')[0] in ('pxr', 'trimesh', 'pygltflib', 'pyarrow') "
        "or m.startswith('meshgen.exporters.') and m.rsplit('.', 1)[1] in "
        "('threed', 'gltf', 'usd', 'preview', 'trimesh_io'))\n"
        "found = sorted({e for f in registry.formats() if f.read_mesh for e in f.extensions})\n"
        "after = sorted(registry.readable_extensions())\n"
        "print(json.dumps([before, loaded, found, after]))\n"
    )
    before, loaded, found, after = _in_fresh_python(probe, tmp_path)
    assert loaded == []
    assert before == found == after
    assert ".usdz" in before and ".obj" in before and ".3d" in before
    assert not {".png", ".gif", ".mp4"} & set(before)


@pytest.mark.parametrize(("name", "wanted", "not_wanted"), [
    ("a.3d", ["meshgen.exporters.threed"], ["trimesh", "pyarrow"]),
    ("a.OBJ", ["meshgen.exporters.trimesh_io", "trimesh"], ["pyarrow"]),
    ("a.glb", ["meshgen.exporters.gltf"], ["trimesh", "pyarrow"]),
])
def test_modules_for_names_the_format_module_and_the_libraries_it_loads_later(name, wanted,
                                                                              not_wanted):
    modules = registry.modules_for(name)
    assert modules[0] == wanted[0]
    assert set(wanted) <= set(modules) and not set(not_wanted) & set(modules)
    assert registry.modules_for("notes.txt") == []


def test_checking_a_format_name_imports_no_format_module(tmp_path):
    # a batch's client (--scheduler) checks --to without loading the writer it never uses
    probe = (
        "import json, sys\n"
        "from meshgen.exporters import registry\n"
        "for name in ('glb', '.GLB', 'usd', 'obj', '3d'):\n"
        "    registry.check_format(name)\n"
        "try:\n"
        "    registry.check_format('xyz')\n"
        "    refused = False\n"
        "except Exception as exc:\n"
        "    refused = 'unknown format' in str(exc)\n"
        "print(json.dumps([refused, sorted(m for m in sys.modules\n"
        "                                  if m.startswith('meshgen.exporters.'))]))\n"
    )
    refused, modules = _in_fresh_python(probe, tmp_path)
    assert refused
    assert modules == ["meshgen.exporters.format", "meshgen.exporters.registry"]
