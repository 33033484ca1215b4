"""What each attribute of the two course dialects means, and which spellings deserve a warning.

Every spelling real course files use maps to one meaning (`posX` and `posx` both to
`posx`); a spelling of the other dialect, or a meshgen extension, carries the note the
reader warns with. `<scene>` (2020/21) writes X/Y/Z, `<world>` (2021/22) x/y/z.
"""

from __future__ import annotations

import functools

#: {attribute: (meaning, warning note or None)}
Table = dict[str, tuple[str, str | None]]

_LOWER = "lowercase x/y/z is the 2021/22 spelling; 2020/21 files write X/Y/Z"
_UPPER = "uppercase X/Y/Z is the 2020/21 spelling; 2021/22 files write x/y/z"


def _vector(prefix: str, meaning: str, letters: str, note: str | None) -> Table:
    """{prefix+X: (meaning+"x", note), ...} for the three letters given."""
    return {f"{prefix}{c}": (f"{meaning}{'xyz'[i]}", note) for i, c in enumerate(letters)}


def _attribute_tables() -> dict[tuple[str, str], Table]:
    """(dialect, element) -> {attribute: (meaning, warning note or None)}."""
    axis_scene = "X/Y/Z on <rotate> is an extension; the course writes axisX/axisY/axisZ"
    axis_world = "axisX/axisY/axisZ is the 2020/21 spelling; 2021/22 files write x/y/z"
    scale_alias = "scaleX/scaleY/scaleZ is an extension; the course writes X/Y/Z"
    clockwise = (
        "clockwise= is an extension (the course's rotations are counter-clockwise); "
        "CW is honoured by reversing the axis"
    )
    closed = "closed= is an extension; Catmull-Rom paths in the course are always closed loops"
    tables: dict[tuple[str, str], Table] = {}
    for dialect in ("scene", "world"):
        own, other = ("XYZ", "xyz") if dialect == "scene" else ("xyz", "XYZ")
        other_note = _LOWER if dialect == "scene" else _UPPER
        vec = {**_vector("", "", own, None), **_vector("", "", other, other_note)}
        tables[dialect, "translate"] = {
            **vec,
            "time": ("time", None),
            "align": ("align", None),
            "closed": ("closed", closed),
        }
        tables[dialect, "point"] = dict(vec)
        # the camera is 2021/22's; in a <scene> file it is meshgen's extension, same form
        tables[dialect, "camera-vector"] = {
            **_vector("", "", "xyz", None),
            **_vector("", "", "XYZ", _UPPER if dialect == "world" else None),
        }
        tables[dialect, "scale"] = {**vec, **_vector("scale", "", "XYZ", scale_alias)}
        if dialect == "scene":
            rotate = {
                **_vector("axis", "axis", "XYZ", None),
                **_vector("", "axis", "XYZ", axis_scene),
                **_vector("", "axis", "xyz", axis_scene),
            }
        else:
            rotate = {
                **_vector("", "axis", "xyz", None),
                **_vector("", "axis", "XYZ", _UPPER),
                **_vector("axis", "axis", "XYZ", axis_world),
            }
        rotate["angle"] = ("angle", None)
        rotate["time"] = ("time", None)
        rotate["clockwise"] = ("clockwise", clockwise)
        tables[dialect, "rotate"] = rotate
        light = {"type": ("type", None), "cutoff": ("cutoff", None), "angle": ("cutoff", None)}
        for prefix in ("pos", "dir"):
            light.update(_vector(prefix, prefix, own, None))
            light.update(_vector(prefix, prefix, other, other_note))
        light.update(_colour_attributes(None))
        tables[dialect, "light"] = light
    return tables


def _colour_attributes(note: str | None) -> Table:
    """Material / light colour attributes with every spelling real course files use."""
    out: Table = {}
    spellings = {
        "diffuse": ("diff",),
        "ambient": ("amb", "ambi"),
        "specular": ("spec",),
        "emissive": ("emis", "emi", "emiss", "em"),
    }
    for meaning, prefixes in spellings.items():
        for prefix in prefixes:
            for i, channel in enumerate("RGB"):
                out[f"{prefix}{channel}"] = (f"{meaning}{i}", note)
    return out


#: (dialect, element) -> {attribute: (meaning, warning note or None)}
TABLES = _attribute_tables()
_MATERIAL_NOTE_WORLD = (
    "material attributes on <model> are the 2020/21 spelling; 2021/22 files use <color>"
)


@functools.cache
def model_table(dialect: str) -> Table:
    """The attributes of <model>: file, texture, material colours and shininess (one table
    per dialect, made once: a scene of many models reads each against the same table)."""
    note = None if dialect == "scene" else _MATERIAL_NOTE_WORLD
    table = {"file": ("file", None)}
    table["texture"] = (
        "texture",
        None if dialect == "scene" else "texture= is the 2020/21 spelling; 2021/22 files use "
        "<texture file=...>",
    )
    table.update(_colour_attributes(note))
    for spelling in ("shininess", "shine", "shin"):
        table[spelling] = ("shininess", note)
    table["expect"] = ("expect", None)  # meshgen's validation expectations, both dialects
    table["known"] = ("known", None)
    return table
