"""glTF materials, textures and images: a model's Phong material and texture as glTF writes them."""

from __future__ import annotations

import io
from pathlib import Path
from typing import Any
from urllib.parse import quote

import pygltflib as g
from meshgen.exporters._gltf_document import (
    LINEAR_FILTER,
    REPEAT,
    Document,
    ImageFile,
    floats,
    unit01,
)
from meshgen.scenes.model import Material, Model

from meshgen.errors import MeshgenError


def image(doc: Document, path: Path) -> int:
    """An image (PNG or JPEG as it is, anything else converted to PNG), once per file."""
    key = str(path)
    if key in doc.images:
        return doc.images[key]
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise MeshgenError(f"cannot read texture: {exc.strerror}", file=path) from None
    mime = _image_mime(data)
    if mime is None:
        data, mime = _to_png(data, path), "image/png"
    if doc.embed_images:
        view = doc.buffer_view(data)
        doc.gltf.images.append(g.Image(name=path.stem, bufferView=view, mimeType=mime))
    else:
        suffix = ".png" if mime == "image/png" else ".jpg"
        wanted = path.stem + (path.suffix if _image_mime_for(path.suffix) == mime else suffix)
        file_name = doc.name_image(wanted, data) if doc.name_image else wanted
        doc.image_files.append(ImageFile(file_name, data))
        doc.gltf.images.append(g.Image(name=path.stem, uri=quote(file_name), mimeType=mime))
    doc.images[key] = len(doc.gltf.images) - 1
    return doc.images[key]


def texture(doc: Document, path: Path) -> int:
    """A texture of the image at `path` with the one REPEAT/LINEAR sampler."""
    if doc.sampler is None:
        doc.gltf.samplers.append(
            g.Sampler(
                magFilter=LINEAR_FILTER, minFilter=LINEAR_FILTER, wrapS=REPEAT, wrapT=REPEAT
            )
        )
        doc.sampler = len(doc.gltf.samplers) - 1
    source = image(doc, path)
    for index, existing in enumerate(doc.gltf.textures):
        if existing.source == source:
            return index
    doc.gltf.textures.append(g.Texture(sampler=doc.sampler, source=source))
    return len(doc.gltf.textures) - 1


def material(doc: Document, model: Model) -> int:
    """The glTF material of a model's Phong material and texture (docs/export.md), shared."""
    mat: Material = model.material
    key = (mat, None if model.texture is None else str(model.texture))
    if key in doc.materials:
        return doc.materials[key]
    pbr = g.PbrMetallicRoughness(
        baseColorFactor=[*unit01(mat.diffuse), 1.0],
        metallicFactor=0.0,
        roughnessFactor=mat.roughness(),
    )
    extras: dict[str, Any] = {}
    if model.texture is not None:
        if Path(model.texture).is_file():
            pbr.baseColorTexture = g.TextureInfo(index=texture(doc, Path(model.texture)))
        else:
            # the scene reader already warned; the file name is kept, not the picture
            extras["missing_texture"] = str(model.texture)
    doc.use_extension("KHR_materials_specular")
    written = g.Material(
        name=f"material{len(doc.gltf.materials)}",
        pbrMetallicRoughness=pbr,
        emissiveFactor=unit01(mat.emissive),
        extensions={
            "KHR_materials_specular": {
                "specularColorFactor": [max(v, 0.0) for v in floats(mat.specular)]
            }
        },
        # Phong has terms PBR has not: the whole material is kept for readers that want it
        extras={
            **extras,
            "phong": {
                "ambient": floats(mat.ambient),
                "diffuse": floats(mat.diffuse),
                "specular": floats(mat.specular),
                "emissive": floats(mat.emissive),
                "shininess": float(mat.shininess),
            }
        },
    )
    doc.gltf.materials.append(written)
    doc.materials[key] = len(doc.gltf.materials) - 1
    return doc.materials[key]


def _image_mime(data: bytes) -> str | None:
    # PNG and JPEG signatures (PNG spec 5.2; JPEG SOI marker FF D8 followed by a marker FF)
    if data.startswith(b"\x89PNG\r\n\x1a\n"):
        return "image/png"
    if data.startswith(b"\xff\xd8\xff"):
        return "image/jpeg"
    return None


def _image_mime_for(suffix: str) -> str | None:
    return {".png": "image/png", ".jpg": "image/jpeg", ".jpeg": "image/jpeg"}.get(suffix.lower())


def _to_png(data: bytes, path: Path) -> bytes:
    from PIL import Image, UnidentifiedImageError

    try:
        with Image.open(io.BytesIO(data)) as image:
            out = io.BytesIO()
            image.save(out, format="PNG")
    except (UnidentifiedImageError, OSError, ValueError) as exc:
        raise MeshgenError(f"texture is not an image meshgen can read: {exc}", file=path) from None
    return out.getvalue()

