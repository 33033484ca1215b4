"""Safe XML parsing into a small element tree that keeps line numbers and comments.

defusedxml's SAX driver refuses entity declarations and external references (so entity
expansion bombs and XXE never get expanded); the handlers here record, for every element,
the line of its start tag, and keep comments in document order among the children.
"""

from __future__ import annotations

import io
import xml.sax
import xml.sax.handler
from dataclasses import dataclass, field
from pathlib import Path

import defusedxml.expatreader
from defusedxml import DefusedXmlException, DTDForbidden, EntitiesForbidden
from defusedxml.common import ExternalReferenceForbidden

from meshgen.errors import MeshgenError


@dataclass
class Comment:
    """An XML comment with the line it starts on."""

    text: str
    line: int


@dataclass
class Element:
    """An element: tag, attributes in document order, line of its start tag, children.

    `children` holds Element and Comment objects in document order.
    """

    tag: str
    attrib: dict[str, str]
    line: int
    children: list[Element | Comment] = field(default_factory=list)

    def elements(self) -> list[Element]:
        """The child elements (comments left out)."""
        return [child for child in self.children if isinstance(child, Element)]


#: the deepest element nesting a scene may have (docs/formats.md section 3): far beyond any
#: real scene, and shallow enough that every reader, writer and walk over the tree can
#: recurse without reaching Python's recursion limit
MAX_DEPTH = 100


class _Builder(xml.sax.handler.ContentHandler, xml.sax.handler.LexicalHandler):
    def __init__(self) -> None:
        super().__init__()
        self.stack: list[Element] = []
        self.root: Element | None = None
        self.locator: xml.sax.xmlreader.Locator | None = None
        self.top_comments: list[Comment] = []

    def setDocumentLocator(self, locator: xml.sax.xmlreader.Locator) -> None:  # noqa: N802
        self.locator = locator

    def _line(self) -> int:
        return self.locator.getLineNumber() if self.locator is not None else 0

    def startElement(self, name: str, attrs: xml.sax.xmlreader.AttributesImpl) -> None:  # noqa: N802
        element = Element(name, {key: attrs[key] for key in attrs.getNames()}, self._line())
        if len(self.stack) >= MAX_DEPTH:
            raise MeshgenError(
                f"<{name}> is nested {len(self.stack) + 1} elements deep; scenes may nest at "
                f"most {MAX_DEPTH}", line=element.line, element=name)
        if self.stack:
            self.stack[-1].children.append(element)
        else:
            self.root = element
        self.stack.append(element)

    def endElement(self, name: str) -> None:  # noqa: N802
        self.stack.pop()

    def comment(self, content: str) -> None:
        item = Comment(content, self._line())
        if self.stack:
            self.stack[-1].children.append(item)
        else:
            self.top_comments.append(item)

    # the rest of LexicalHandler: nothing to keep
    def startDTD(self, name: str, public_id: str | None, system_id: str | None) -> None:  # noqa: N802
        pass

    def endDTD(self) -> None:  # noqa: N802
        pass

    def startCDATA(self) -> None:  # noqa: N802
        pass

    def endCDATA(self) -> None:  # noqa: N802
        pass


def parse_xml(path: Path, data: bytes | None = None) -> Element:
    """Parse an XML file safely; malformed XML and entity tricks raise MeshgenError with a line.

    `data` may give the bytes directly (then `path` only names the file in messages).
    """
    if data is None:
        try:
            data = Path(path).read_bytes()
        except FileNotFoundError:
            raise MeshgenError("no such scene file", file=path) from None
        except OSError as exc:
            raise MeshgenError(f"cannot read the scene file: {exc.strerror}", file=path) from None
    builder = _Builder()
    parser = defusedxml.expatreader.create_parser(
        forbid_dtd=False, forbid_entities=True, forbid_external=True
    )
    parser.setContentHandler(builder)
    parser.setProperty(xml.sax.handler.property_lexical_handler, builder)
    parser.setFeature(xml.sax.handler.feature_external_ges, False)
    parser.setFeature(xml.sax.handler.feature_external_pes, False)
    source = xml.sax.xmlreader.InputSource(str(path))
    source.setByteStream(io.BytesIO(data))
    try:
        parser.parse(source)
    except MeshgenError as exc:  # from the builder: it knows the line, not the file
        raise MeshgenError(exc.message, file=path, line=exc.line, element=exc.element) from None
    except xml.sax.SAXParseException as exc:
        raise MeshgenError(
            f"malformed XML: {exc.getMessage()}", file=path, line=exc.getLineNumber()
        ) from None
    except EntitiesForbidden as exc:
        raise MeshgenError(
            f"refusing an XML entity declaration ({exc.name!r}): scene files must not declare "
            "entities (they allow entity-expansion bombs and reading other files)",
            file=path,
            line=builder._line() or None,
        ) from None
    except DTDForbidden as exc:  # pragma: no cover - DTDs are allowed, their entities are not
        raise MeshgenError(f"refusing a DTD ({exc.name!r})", file=path) from None
    except ExternalReferenceForbidden as exc:
        raise MeshgenError(
            f"refusing an external XML reference to {exc.sysid!r}: scene files must not "
            "reference other documents",
            file=path,
            line=builder._line() or None,
        ) from None
    except DefusedXmlException as exc:  # pragma: no cover - any other defusedxml refusal
        raise MeshgenError(
            f"refusing unsafe XML: {exc}",
            file=path,
            line=builder._line() or None,
        ) from None
    if builder.root is None:  # pragma: no cover - expat reports "no element found" first
        raise MeshgenError("the scene file has no root element", file=path)
    return builder.root
