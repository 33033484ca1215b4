"""Node names: a group's `name` attribute as written, else one derived from its comments or
its first model, unique among its siblings.

A group's `name` attribute (a meshgen extension, accepted silently) is kept as written.
Otherwise the name comes from the group's first child comment (before any element:
`<group> <!-- Sun -->`), else the comment right before the group (`<!-- SUN --> <group>`),
else the file stem of the group's first model, else "group"; derived names are reduced to
ASCII letters, digits, `_` and `-`, and made unique among siblings by appending `_2`,
`_3`, ... The root node is named "scene".
"""

from __future__ import annotations

import re
import unicodedata
from pathlib import Path

from meshgen.scenes._xml import Comment, Element
from meshgen.scenes.model import Node


def comment_label(text: str) -> str | None:
    """A node name made from a comment or a file stem, or None if it does not make one."""
    text = text.strip()
    if not text or "\n" in text or len(text) > 40 or "<" in text:
        return None
    if text.lower().startswith("generator"):
        return None
    ascii_text = unicodedata.normalize("NFKD", text).encode("ascii", "ignore").decode()
    name = re.sub(r"[^A-Za-z0-9_-]+", "_", ascii_text).strip("_")
    return name or None


def derived_name(el: Element, before: Comment | None, node: Node) -> str | None:
    """The name a group without name= gets from its comments or models (None: none)."""
    for child in el.children:
        if isinstance(child, Element):
            break
        label = comment_label(child.text)
        if label:
            return label
    if before is not None:
        label = comment_label(before.text)
        if label:
            return label
    for model in node.models:
        label = comment_label(Path(model.file).stem)
        if label:
            return label
    return None


def name_groups(parent: Element, groups: list[Element], nodes: list[Node]) -> None:
    """Name the nodes read from `groups`, the <group> children of `parent`, in place."""
    taken = {g.attrib["name"] for g in groups if "name" in g.attrib}
    suffix: dict[str, int] = {}
    previous: dict[int, Comment | None] = {}
    last: Element | Comment | None = None
    for child in parent.children:
        if isinstance(child, Element) and child.tag == "group":
            previous[id(child)] = last if isinstance(last, Comment) else None
        last = child
    for g, node in zip(groups, nodes):
        if "name" in g.attrib:
            node.name = g.attrib["name"]
            continue
        base = derived_name(g, previous.get(id(g)), node) or "group"
        # the search for a free suffix resumes where the last one for this base stopped
        # (names are only ever added), so n siblings of one base take O(n), not O(n^2)
        k = suffix.get(base, 1)
        name = base if k == 1 else f"{base}_{k}"
        while name in taken:
            k += 1
            name = f"{base}_{k}"
        suffix[base] = k
        taken.add(name)
        node.name = name
