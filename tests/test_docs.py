"""The project's documentation lives in the repo: nothing cites notes kept outside it, and
every `docs/*.md` a docstring, a comment or the README names exists (with its section)."""

from __future__ import annotations

import ast
import io
import re
import subprocess
import tokenize
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SELF = Path(__file__).resolve().relative_to(ROOT).as_posix()

#: Citations of the team's notes outside the repo: the folder beside the checkout, or the
#: notes' file names (the repo's own pages are lower case under docs/).
OUTSIDE = re.compile(rb"\.\./shared\b|\bshared/spec/|\b(?:FORMATS|EXPORT|DESIGN)\.md\b")
#: A docs page named in text, with an optional section: "docs/formats.md section 3.1".
DOCS_CITATION = re.compile(r"\bdocs/([\w.-]+\.md)(?:'s)?(?:,? (?:section )?(\d+(?:\.\d+)*))?")
#: A relative Markdown link or image target: [text](target) or ![alt](target).
MARKDOWN_LINK = re.compile(r"\]\(([^)\s#]+)(?:#[^)]*)?\)")


def tracked_files() -> list[str]:
    done = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True, check=True)
    names = [name for name in done.stdout.decode().split("\0") if name]
    assert "README.md" in names and "tests/test_docs.py" in names  # the listing is the repo's
    return names


def outside_citations(name: str, data: bytes) -> list[str]:
    """`name:line: text` for each line of `data` that cites notes outside the repo."""
    return [
        f"{name}:{number}: {line.decode('utf-8', 'replace').strip()}"
        for number, line in enumerate(data.splitlines(), start=1)
        if OUTSIDE.search(line)
    ]


def python_prose(source: str) -> list[tuple[int, str]]:
    """(line, text) of every docstring and comment of a Python module."""
    out: list[tuple[int, str]] = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
            body = node.body
            if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant):
                if isinstance(body[0].value.value, str):
                    out.append((body[0].lineno, body[0].value.value))
    for token in tokenize.generate_tokens(io.StringIO(source).readline):
        if token.type == tokenize.COMMENT:
            out.append((token.start[0], token.string))
    return out


def headings(page: Path) -> set[str]:
    """Section numbers of a docs page's headings ("## 3. Scene XML", "### 3.1 ...")."""
    found = re.findall(r"^#+ (\d+(?:\.\d+)*)\.? ", page.read_text(encoding="utf-8"), re.M)
    return set(found)


def broken_docs_citations(where: str, text: str) -> list[str]:
    """Citations in `text` of a docs page or a section of it that does not exist."""
    problems = []
    for match in DOCS_CITATION.finditer(re.sub(r"\s+", " ", text)):
        page, section = ROOT / "docs" / match.group(1), match.group(2)
        if not page.is_file():
            problems.append(f"{where}: {match.group(0)!r}: no such file")
        elif section is not None and section not in headings(page):
            problems.append(f"{where}: {match.group(0)!r}: no section {section} in {page.name}")
    return problems


def test_the_checks_recognise_what_they_look_for():
    """The patterns are not vacuous: they catch real citations and pass the repo's own."""
    assert OUTSIDE.search(b"see ../shared/DESIGN.md for the design")
    assert OUTSIDE.search(b"The mapping follows shared/spec/EXPORT.md;")
    assert OUTSIDE.search(b"(FORMATS.md section 2)")
    assert not OUTSIDE.search(b"docs/formats.md, docs/export.md and docs/design.md")
    assert not OUTSIDE.search(b"SCENE_FORMATS = ('xml', 'scene')")
    assert broken_docs_citations("x", "docs/formats.md section 3.1") == []
    assert broken_docs_citations("x", "(docs/export.md's mapping)") == []
    assert len(broken_docs_citations("x", "docs/formats.md section 9")) == 1
    assert len(broken_docs_citations("x", "docs/no-such-page.md")) == 1
    prose = python_prose('"""Module (docs/a.md)."""\nx = "docs/b.md"  # docs/c.md\n')
    assert [text for _, text in prose] == ["Module (docs/a.md).", "# docs/c.md"]


def test_nothing_tracked_cites_notes_outside_the_repo():
    found = []
    for name in tracked_files():
        # course data keeps its provenance notes; this file spells out what it forbids
        if name.startswith("tests/data/") or name == SELF or not (ROOT / name).is_file():
            continue
        found += outside_citations(name, (ROOT / name).read_bytes())
    assert found == [], "cite docs/ instead:\n" + "\n".join(found)


@pytest.mark.parametrize("page", ["formats.md", "export.md", "design.md"])
def test_the_docs_pages_are_tracked(page):
    assert f"docs/{page}" in tracked_files()


def test_formats_has_the_numbered_sections_the_code_cites():
    assert {"1", "2", "3", "3.1", "3.2", "3.3", "3.4", "4", "5"} <= headings(
        ROOT / "docs" / "formats.md"
    )


def test_every_docs_citation_in_docstrings_and_comments_exists():
    problems = []
    cited = 0
    for name in tracked_files():
        if not name.endswith(".py") or not (ROOT / name).is_file():
            continue
        source = (ROOT / name).read_text(encoding="utf-8")
        for line, text in python_prose(source):
            cited += len(DOCS_CITATION.findall(text))
            problems += broken_docs_citations(f"{name}:{line}", text)
    assert problems == [], "\n".join(problems)
    assert cited >= 15  # the modules that used to cite the outside notes cite docs/ now


def test_every_docs_link_in_the_readme_and_the_docs_exists():
    pages = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
    problems = []
    for page in pages:
        text = page.read_text(encoding="utf-8")
        problems += broken_docs_citations(page.name, text)
        for target in MARKDOWN_LINK.findall(text):
            if "://" not in target and not (page.parent / target).is_file():
                problems.append(f"{page.name}: link to {target} does not exist")
    assert problems == [], "\n".join(problems)
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    assert "docs/export.md" in readme and "docs/design.md" in readme
