"""Report views: glTF-Validator-shaped JSON, Markdown and a self-contained HTML page."""

import base64
import datetime
import json
from html.parser import HTMLParser

import validation_corpus as corpus
from meshgen.validation import Severity, validate, validate_meshes

from meshgen.shapes import box, sphere

# a 1 x 1 PNG (signature, IHDR, IDAT, IEND) for the picture hook
PNG = base64.b64decode(
    "iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mP8z8DwHwAFBQIAX8jx0gAAAABJRU5ErkJggg=="
)


def mixed_report(images=None):
    items = [("clean box", box(1.0)), ("hole", corpus.hole().mesh),
             ("inside-out", corpus.inside_out().mesh)]
    return validate_meshes(items, sources=["box.3d", "hole.3d", "inside.3d"], images=images)


def test_json_has_the_gltf_validator_shape():
    report = json.loads(mixed_report().to_json())
    # top level of glTF-Validator's validation.schema.json: these four are required
    assert isinstance(report["uri"], str)
    assert report["mimeType"] is None
    assert isinstance(report["validatorVersion"], str)
    datetime.datetime.fromisoformat(report["validatedAt"])
    issues = report["issues"]
    messages = issues["messages"]
    for key, severity in (("numErrors", 0), ("numWarnings", 1), ("numInfos", 2),
                          ("numHints", 3)):
        assert issues[key] == sum(1 for m in messages if m["severity"] == severity)
    assert issues["truncated"] is False
    assert issues["numErrors"] == 2  # the hole and the inward shell
    for message in messages:
        assert isinstance(message["code"], str) and isinstance(message["message"], str)
        assert message["severity"] in (0, 1, 2, 3)
        # the pointer is a JSON pointer into info.meshes
        parts = message["pointer"].split("/")
        assert parts[0] == "" and parts[1] == "meshes"
        assert 0 <= int(parts[2]) < len(report["info"]["meshes"])
    meshes = report["info"]["meshes"]
    assert [m["name"] for m in meshes] == ["clean box", "hole", "inside-out"]
    assert [m["source"] for m in meshes] == ["box.3d", "hole.3d", "inside.3d"]
    assert meshes[0]["statistics"]["volume"] == 1.0
    assert meshes[1]["statistics"]["holes"] == 1
    assert report["info"]["totalTriangleCount"] == sum(
        m["statistics"]["triangles"] for m in meshes
    )


def test_json_message_points_at_the_element():
    report = json.loads(validate(corpus.duplicated_triangle().mesh).to_json())
    (message,) = [m for m in report["issues"]["messages"] if m["code"] == "DUPLICATE_TRIANGLES"]
    last = report["info"]["meshes"][0]["statistics"]["triangles"] - 1
    assert message["pointer"] == f"/meshes/0/triangles/{last}"
    assert message["count"] == 1 and message["sample"] == [last]


def test_exit_codes_follow_severity():
    clean = validate(sphere(1.0, 8, 6))
    assert clean.passed() and clean.exit_code() == 0
    warned = validate(corpus.unreferenced_vertex().mesh)
    assert warned.warnings == 1 and warned.errors == 0
    assert warned.exit_code() == 0 and warned.exit_code(strict=True) == 1
    assert validate(corpus.hole().mesh).exit_code() == 1


def test_markdown_has_a_section_per_mesh():
    text = mixed_report().to_markdown()
    assert text.startswith("# Mesh validation report")
    for name in ("clean box", "hole", "inside-out"):
        assert f"\n## {name}\n" in text
    assert "`BOUNDARY_EDGES`" in text and "`INWARD_FACING`" in text
    assert "**failed**" in text
    assert "No findings." not in text  # the box has its seams as a note


class Structure(HTMLParser):
    """Collects tags, checks they nest, and notes anything that would load from outside."""

    VOID = {"meta", "img", "br", "hr", "link", "input"}

    def __init__(self):
        super().__init__()
        self.stack, self.ids, self.images, self.external = [], set(), [], []

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if "id" in attrs:
            self.ids.add(attrs["id"])
        for key in ("src", "href"):
            value = attrs.get(key) or ""
            if value and not value.startswith(("#", "data:")):
                self.external.append(value)
        if tag == "img":
            self.images.append(attrs["src"])
        if tag in ("script", "link"):
            self.external.append(tag)
        if tag not in self.VOID:
            self.stack.append(tag)

    def handle_endtag(self, tag):
        assert self.stack and self.stack[-1] == tag, (tag, self.stack[-3:])
        self.stack.pop()


def parse(page):
    parser = Structure()
    parser.feed(page)
    parser.close()
    assert parser.stack == []
    return parser


def test_html_is_self_contained_and_works_without_pictures():
    page = mixed_report().to_html()
    assert page.startswith("<!DOCTYPE html>")
    parsed = parse(page)
    assert parsed.external == []
    assert parsed.images == []
    assert {"mesh-0", "mesh-1", "mesh-2"} <= parsed.ids
    assert "No picture" in page
    assert "BOUNDARY_EDGES" in page and "INWARD_FACING" in page


def test_html_embeds_pictures_as_data_uris():
    page = mixed_report(images=[PNG, None, PNG]).to_html()
    parsed = parse(page)
    assert parsed.external == []
    assert len(parsed.images) == 2
    for src in parsed.images:
        assert src.startswith("data:image/png;base64,")
        assert base64.b64decode(src.split(",", 1)[1]) == PNG


def test_html_escapes_names():
    page = validate(box(1.0), name="<b>&box</b>").to_html()
    assert "<b>&box" not in page and "&lt;b&gt;&amp;box&lt;/b&gt;" in page
    parse(page)


def test_findings_are_ordered_by_severity():
    section = validate(corpus.flipped_triangle_shaded().mesh).meshes[0]
    severities = [f.severity for f in section.findings]
    assert severities == sorted(severities)
    assert severities[0] == Severity.ERROR


def test_memory_reuse_is_reentrant_and_can_be_switched_off(monkeypatch):
    from meshgen import memory as _memory

    with _memory.reuse_freed_memory(), _memory.reuse_freed_memory():
        inner = validate(sphere(1.0, 8, 4))
    assert _memory._depth == 0
    monkeypatch.setattr(_memory, "ENABLED", False)
    assert validate(sphere(1.0, 8, 4)).to_dict()["issues"] == inner.to_dict()["issues"]


def test_json_text_is_the_dict_exactly():
    report = validate_meshes([(c.name, c.mesh) for c in corpus.all_cases()])
    assert json.loads(report.to_json()) == json.loads(json.dumps(report.to_dict()))
    assert json.loads(report.to_json(indent=None)) == json.loads(report.to_json())
