"""One conversion, IN to OUT, as a value: read, apply the mesh operations, write, and say what
was done and what the output format could not keep. Prints nothing (the CLI does).

`convert_file` converts a mesh or a scene file to any format the registry writes;
`convert_scene_to_folder` writes a scene as a folder of .3d files and its XML.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from meshgen import ops
from meshgen.errors import MeshgenError, ParameterError
from meshgen.fileio import require_file
from meshgen.mesh import Mesh, concatenate
from meshgen.ops.normals import MODES as NORMAL_MODES
from meshgen.ops.repair import MAX_HOLE_EDGES
from meshgen.ops.transform import UP_AXES
from meshgen.words import plural

SCENE_FORMATS = ("xml", "scene")
#: the scene formats whose animation the options shape, and the writer keywords they take
ANIMATED_FORMATS = {"gltf": ("animation", "tolerance", "duration"),
                    "usd": ("tolerance", "duration")}
#: --animation's choices (exporters.gltf.ANIMATIONS, without importing the glTF writer)
ANIMATIONS = ("sampled", "cubic")


@dataclass(frozen=True)
class Options:
    """What `convert` does between reading and writing (all off by default)."""

    from_format: str | None = None
    to_format: str | None = None
    repair: bool = False
    max_hole_edges: int = MAX_HOLE_EDGES
    scale: float | None = None
    up_axis: str | None = None
    normals: str | None = None
    angle: float | None = None
    unwrap: str | None = None
    weld: bool = False
    weld_tolerance: float | None = None
    allow_outside: bool = False
    generate_missing: bool = False
    #: glTF outputs: KHR_draco_mesh_compression, with these bits (None: DracoOptions')
    draco: bool = False
    draco_position_bits: int | None = None
    draco_normal_bits: int | None = None
    draco_uv_bits: int | None = None
    animation: str | None = None
    tolerance: float | None = None
    duration: float | None = None

    def check(self) -> Options:
        """Refuse impossible combinations early (a ParameterError: a usage error)."""
        if self.normals not in (None, *NORMAL_MODES):
            raise ParameterError(f"--recompute-normals must be smooth or flat, got {self.normals}")
        if self.angle is not None and self.normals != "smooth":
            raise ParameterError("--angle needs --recompute-normals smooth")
        if self.angle is not None and not (0 < self.angle <= 180):
            raise ParameterError(f"--angle must be in (0, 180] degrees, got {self.angle:g}")
        if self.unwrap not in (None, "auto", "force"):
            raise ParameterError(f"--unwrap takes auto or force, got {self.unwrap}")
        if self.up_axis not in (None, *UP_AXES):
            raise ParameterError(f"--up-axis must be y or z, got {self.up_axis}")
        if self.scale is not None and not (np.isfinite(self.scale) and self.scale > 0):
            raise ParameterError(f"--scale must be a finite number > 0, got {self.scale:g}")
        if self.weld_tolerance is not None and not (
            np.isfinite(self.weld_tolerance) and self.weld_tolerance > 0
        ):
            raise ParameterError(
                f"--weld-tolerance must be a finite number > 0, got {self.weld_tolerance:g}"
            )
        if self.max_hole_edges < 0:
            raise ParameterError(f"--max-hole-edges must be >= 0, got {self.max_hole_edges}")
        if self.animation not in (None, *ANIMATIONS):
            raise ParameterError(f"--animation takes sampled or cubic, got {self.animation}")
        for name, value in (("tolerance", self.tolerance), ("duration", self.duration)):
            if value is not None and not (np.isfinite(value) and value > 0):
                raise ParameterError(f"--{name} must be a finite number > 0, got {value:g}")
        self.draco_options()
        return self

    def draco_options(self) -> Any:
        """The DracoOptions --draco and its bits ask for (checked), or None without --draco."""
        bits = {"position_bits": self.draco_position_bits, "normal_bits": self.draco_normal_bits,
                "uv_bits": self.draco_uv_bits}
        given = {key: value for key, value in bits.items() if value is not None}
        if not self.draco:
            if given:
                raise ParameterError(f"--draco-{next(iter(given)).replace('_', '-')} needs "
                                     "--draco")
            return None
        from meshgen.exporters._gltf_draco import DracoOptions

        return DracoOptions(**given).check()

    def animation_options(self, fmt_name: str, target: Path) -> dict[str, Any]:
        """The keywords of a scene writer that --animation, --tolerance and --duration ask
        for; a usage error when the output format keeps no animation they could shape."""
        given = {name: value for name, value in (("animation", self.animation),
                 ("tolerance", self.tolerance), ("duration", self.duration)) if value is not None}
        takes = ANIMATED_FORMATS.get(fmt_name, ())
        for name in given:
            if name not in takes:
                where = "glTF" if name == "animation" else "glTF and USD"
                raise ParameterError(
                    f"--{name} shapes the animation of a scene written as {where}, not as "
                    f"{fmt_name}", file=target)
        return given

    @property
    def changes_meshes(self) -> bool:
        """True when any mesh operation is asked for."""
        return bool(self.repair or self.scale is not None or self.up_axis or self.normals
                    or self.unwrap or self.weld)


@dataclass
class Outcome:
    """What one conversion did: counts of the written geometry, op notes, warnings, reports.

    `reports` holds the validation of each repaired mesh before and after --repair.
    """

    source: Path
    target: Path
    vertices: int = 0
    triangles: int = 0
    meshes: int = 0
    notes: list[str] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    reports: list[Validation] = field(default_factory=list)
    written: list[Path] = field(default_factory=list)
    seconds: float = 0.0


# -- mesh operations --------------------------------------------------------------------------


@dataclass(frozen=True)
class Validation:
    """The gist of a validation report: its label, expectation and (code, severity, count)."""

    label: str
    expect: str
    errors: int
    warnings: int
    findings: tuple[tuple[str, str, int], ...]

    def count(self, code: str) -> int:
        """How many elements the finding `code` counts (0 when absent)."""
        return next((n for c, _, n in self.findings if c == code), 0)


def _writer_options(options: Options, fmt: Any, target: Path) -> dict[str, Any]:
    """Keywords for the writer: draco for a glTF output with --draco (else a usage error)."""
    if not options.draco:
        return {}
    if fmt.name != "gltf":
        raise ParameterError(f"--draco compresses glTF (.glb, .gltf) outputs, not "
                             f"{fmt.name.upper()}", file=target)
    return {"draco": options.draco_options()}


def _reader_options(options: Options) -> dict[str, bool]:
    """Keywords for the mesh readers: allow_outside only when the user lifted the rule, so
    that a reader which follows no references need not take it."""
    return {"allow_outside": True} if options.allow_outside else {}


def validate(mesh: Mesh, label: str, expect: str) -> Validation:
    """Validate a mesh with validation.validate and keep the gist (picklable, printable)."""
    from meshgen import validation
    report = validation.validate(mesh, expect=expect)
    findings = tuple(
        (f.code, f.severity.label, int(f.count)) for section in report.meshes
        for f in section.findings
    )
    return Validation(label, expect, int(report.errors), int(report.warnings), findings)


def _closed(mesh: Mesh) -> bool:
    from meshgen.topology import closed

    return closed(mesh.welded().triangles)


def process_mesh(mesh: Mesh, options: Options, label: str = "") -> tuple[Mesh, list[str],
                                                                        list[Validation]]:
    """Apply the requested operations in a fixed order; return the mesh, notes and reports.

    Order: repair (on the raw topology), scale, up axis, normals, unwrap (which reads the
    normals to split vertices), weld last (it merges whatever the others left equal).
    """
    notes: list[str] = []
    reports: list[Validation] = []
    prefix = f"{label}: " if label else ""
    if options.repair:
        result = ops.repair(mesh, max_hole_edges=options.max_hole_edges)
        # judge both by what the repaired mesh is: closed if repair could close it
        expect = "closed" if _closed(result.mesh) else "open"
        reports.append(validate(mesh, f"{prefix}before repair", expect))
        notes.append(prefix + describe_repair(result))
        notes.extend(f"{prefix}repair: {note}" for note in result.notes)
        mesh = result.mesh
        reports.append(validate(mesh, f"{prefix}after repair", expect))
    if options.scale is not None:
        mesh = ops.scaled(mesh, options.scale)
    if options.up_axis:
        mesh = ops.change_up_axis(mesh, options.up_axis)
    if options.normals:
        result_n = ops.recompute_normals(mesh, options.normals, options.angle)
        mesh = result_n.mesh
        angle = "" if result_n.angle is None else f", split above {result_n.angle:g} degrees"
        notes.append(
            f"{prefix}normals: {result_n.mode}{angle}, {result_n.vertices_before} -> "
            f"{result_n.vertices_after} vertices"
            + (f", {result_n.sharp_edges} sharp edges" if result_n.mode == "smooth" else "")
        )
    if options.unwrap:
        result_u = ops.unwrap(mesh, force=options.unwrap == "force")
        mesh = result_u.mesh
        if result_u.unwrapped:
            notes.append(prefix + describe_unwrap(result_u))
        else:
            notes.append(f"{prefix}unwrap: kept the uvs it has (--unwrap force to replace them)")
    if options.weld:
        result_w = ops.weld(mesh, options.weld_tolerance)
        mesh = result_w.mesh
        notes.append(f"{prefix}weld: merged {result_w.merged} vertices "
                     f"({mesh.vertex_count} left)")
    return mesh, notes, reports


def describe_unwrap(result: ops.UnwrapResult) -> str:
    """What --unwrap did, in a user's words: charts, where the texture is cut, vertex counts."""
    cut = (f"{plural(result.seam_edges, 'seam edge')} cut where the surface was whole "
           f"(the chart borders follow {result.border_edges} edges in all)")
    split = (f"{plural(result.seam_vertices, 'point')} on the chart borders "
             f"{'get' if result.seam_vertices != 1 else 'gets'} one vertex per chart")
    return (f"unwrap: the surface is laid flat in {plural(result.charts, 'uv chart')}; "
            f"{cut}; {split}; {result.vertices_before} -> {result.vertices_after} vertices "
            "(corners with the same position, normal and uv are one vertex)")


def describe_repair(result: ops.RepairResult) -> str:
    """One line of what repair changed."""
    if not result.changed:
        return "repair: nothing to repair"
    parts = [
        (result.degenerate_removed, "degenerate triangle", "removed"),
        (result.duplicates_removed, "duplicate triangle", "removed"),
        (result.flipped, "triangle", "re-wound"),
        (result.shells_inverted, "inside-out shell", "turned"),
        (result.holes_filled, "hole", f"closed ({plural(result.triangles_added, 'triangle')})"),
        (result.vertices_removed, "unused vertex", "removed"),
    ]
    return "repair: " + ", ".join(
        f"{plural(count, noun, 'unused vertices' if noun == 'unused vertex' else None)} {text}"
        for count, noun, text in parts if count)


# -- what an input has, what an output keeps ---------------------------------------------------


def mesh_attributes(mesh: Mesh) -> set[str]:
    """The attributes a mesh carries."""
    have = {"positions"}
    if mesh.normals is not None:
        have.add("normals")
    if mesh.uvs is not None:
        have.add("uvs")
    return have


def scene_attributes(scene: Any) -> set[str]:
    """The attributes a scene carries (its meshes' and its own)."""
    from meshgen.scenes import Material

    have: set[str] = set()
    for mesh in scene.meshes():
        have |= mesh_attributes(mesh)
    if len(scene.nodes()) > 1 or scene.root.transforms:
        have.add("hierarchy")
    if scene.animations():
        have.add("animations")
    models = [model for _, model in scene.models()]
    if any(model.material != Material() for model in models):
        have.add("materials")
    if any(model.texture is not None for model in models):
        have.add("textures")
    if scene.lights():
        have.add("lights")
    return have


def loss_warnings(have: set[str], keeps: frozenset[str], format_name: str) -> list[str]:
    """One warning per attribute the input has that the output format cannot hold."""
    from meshgen.exporters.registry import ATTRIBUTES

    lost = [a for a in ATTRIBUTES if a in have and a not in keeps]
    return [f"{format_name.upper()} cannot hold {attribute}: dropped" for attribute in lost]


# -- scenes -------------------------------------------------------------------------------------


def flatten_scene(scene: Any) -> Mesh:
    """Every model of the scene placed by its world matrix at t = 0, as one mesh.

    Merged by `meshgen.mesh.concatenate` (normals when any mesh has them, uvs when all do).
    """
    placed: list[Mesh] = []
    for node, matrix in zip(scene.nodes(), scene.world_matrices(0.0)):
        for model in node.models:
            if model.mesh is not None:
                placed.append(model.mesh.transformed(matrix))
    if not placed:
        raise MeshgenError("the scene has no models to convert", file=scene.path)
    return concatenate(placed, name=scene.path.stem if scene.path else "scene")


def is_scene_input(source: Path, options: Options) -> bool:
    """True when the input is read as a scene (by --from or by extension)."""
    kind = (options.from_format or source.suffix).lower().lstrip(".")
    return kind in SCENE_FORMATS


def read_scene(source: Path, options: Options, notes: list[str],
               reports: list[Validation]) -> Any:
    """Read a scene, applying the mesh operations to each distinct mesh file once.

    --scale and --up-axis are left out: they move the whole scene (place_scene, which the
    caller applies after taking stock of what the scene has), since applied to each mesh
    in its own frame they would scale and turn the models but not where they are.
    """
    import dataclasses

    from meshgen import exporters
    from meshgen.scenes import read_scene as read
    from meshgen.scenes.generators import course_mesh

    per_mesh = dataclasses.replace(options, scale=None, up_axis=None)

    def processed(mesh: Mesh, path: Path) -> Mesh:
        if per_mesh.changes_meshes:
            mesh, more_notes, more_reports = process_mesh(mesh, per_mesh, Path(path).name)
            notes.extend(more_notes)
            reports.extend(more_reports)
        return mesh

    def loader(path: Path) -> Mesh:
        return processed(exporters.read_mesh(path, **_reader_options(options)), path)

    def generator(args: list[str], path: Path) -> Mesh:
        return processed(course_mesh(args, path), path)

    return read(source, mesh_loader=loader, allow_outside=options.allow_outside,
                generate_missing=options.generate_missing, generator=generator)


def place_scene(scene: Any, options: Options) -> None:
    """Apply --scale and --up-axis to a whole scene, in place.

    Everything under the root moves into one new group whose transforms are the up-axis
    rotation then the scale (p' = R S p, the order the mesh operations use), so every
    scene writer keeps it; the camera, in world coordinates, is moved the same way.
    """
    from meshgen.scenes import Node, Rotate, Scale

    transforms: list[Any] = []
    if options.up_axis:
        source = "z" if options.up_axis == "y" else "y"
        angle = -90.0 if (source, options.up_axis) == ("z", "y") else 90.0
        transforms.append(Rotate(angle, (1.0, 0.0, 0.0)))
    if options.scale is not None:
        transforms.append(Scale((options.scale,) * 3))
    if not transforms:
        return
    old = scene.root
    group = Node(name="convert", transforms=transforms, models=old.models, lights=old.lights,
                 children=old.children)
    scene.root = Node(name=old.name, transforms=old.transforms, children=[group])
    if scene.camera is not None:
        matrix = group.local_matrix()
        camera = scene.camera

        def point(p: Any) -> tuple[float, float, float]:
            return tuple(float(v) for v in matrix[:3, :3] @ np.asarray(p) + matrix[:3, 3])

        def vector(v: Any) -> tuple[float, float, float]:
            w = matrix[:3, :3] @ np.asarray(v, dtype=np.float64)
            return tuple(float(x) for x in w / np.linalg.norm(w))

        camera.position, camera.look_at, camera.up = (
            point(camera.position), point(camera.look_at), vector(camera.up))


def convert_scene_to_folder(source: str | Path, folder: str | Path,
                            options: Options | None = None) -> Outcome:
    """A scene XML to a folder: every distinct mesh as .3d, textures copied, the scene XML,
    laid out as `meshgen build` lays it out (meshgen.pipeline.build: files keep their
    places relative to the scene, `textures/` stays `textures/`; files from outside the
    scene's folder get their bare names).

    The XML keeps the scene's name and is written last, so a folder with the XML in it
    is complete. Models naming the same file still share one .3d file.
    """
    from meshgen import exporters
    from meshgen.pipeline.build import build_scene

    options = (options or Options()).check()
    start = time.perf_counter()
    source, folder = Path(source), Path(folder)
    _writer_options(options, exporters.format_for(folder / "x.3d"), folder)
    require_file(source)
    folder.mkdir(parents=True, exist_ok=True)
    xml_target = folder / (source.stem + ".xml")
    if folder.resolve() == source.parent.resolve():
        raise MeshgenError("refusing to write into the scene's own folder (it would overwrite "
                           "the scene and its model files)", file=folder)
    outcome = Outcome(source, xml_target)
    scene = read_scene(source, options, outcome.notes, outcome.reports)
    outcome.warnings.extend(scene.warnings)
    place_scene(scene, options)
    for _, model in scene.models():
        if model.mesh is None:
            raise MeshgenError(f"model {model.file} has no mesh to write", file=source)
    built = build_scene(scene, source, folder, mesh_format="3d", rewrite=True)
    meshes = scene.meshes()
    outcome.vertices = sum(m.vertex_count for m in meshes)
    outcome.triangles = sum(m.triangle_count for m in meshes)
    outcome.meshes = len(meshes)
    outcome.written = [xml_target, *(folder / p.relative_to(built.folder)
                                     for p in [*built.written, *built.copied])]
    outcome.seconds = time.perf_counter() - start
    return outcome


# -- the conversion -----------------------------------------------------------------------------


#: registered formats that are pictures, made by `meshgen render`, not conversions
PICTURE_FORMATS = ("png", "gif", "mp4")


def target_format(target: Path, options: Options) -> Any:
    """The registry Format the output is written with: --to when given, else the extension.

    Pictures are refused (a usage error): a conversion keeps geometry, and `meshgen
    render` is the command that draws one, with its size, time and frame options.
    """
    from meshgen import exporters
    fmt = exporters.format_for(target, options.to_format)
    if fmt.name in PICTURE_FORMATS:
        raise ParameterError(
            f"{fmt.name.upper()} is a picture, not a mesh or scene format: use "
            f"`meshgen render IN {target.name}` to draw one", file=target)
    return fmt


def convert_file(source: str | Path, target: str | Path, options: Options | None = None) -> (
    Outcome
):
    """Convert one file; raises MeshgenError (naming the file) when it cannot."""
    from meshgen import exporters
    options = (options or Options()).check()
    start = time.perf_counter()
    source, target = Path(source), Path(target)
    require_file(source)
    if target.exists() and target.resolve() == source.resolve():
        raise MeshgenError("refusing to overwrite the input with the output", file=target)
    outcome = Outcome(source, target)
    fmt = target_format(target, options)
    _writer_options(options, fmt, target)  # a writer option the format lacks: before reading
    animation = options.animation_options(fmt.name, target)
    if is_scene_input(source, options):
        scene = read_scene(source, options, outcome.notes, outcome.reports)
        outcome.warnings.extend(scene.warnings)
        have = scene_attributes(scene)
        place_scene(scene, options)
        meshes = scene.meshes()
        if fmt.write_scene is not None:
            outcome.warnings.extend(loss_warnings(have, fmt.keeps, fmt.name))
            exporters.write_scene(scene, target, format=options.to_format,
                                  **_writer_options(options, fmt, target), **animation)
            outcome.vertices = sum(m.vertex_count for m in meshes)
            outcome.triangles = sum(m.triangle_count for m in meshes)
            outcome.meshes = len(meshes)
        else:
            flat = flatten_scene(scene)
            if "hierarchy" in have:
                outcome.warnings.append(
                    f"{fmt.name.upper()} holds one mesh: the scene's hierarchy is flattened"
                )
            if "animations" in have:
                outcome.warnings.append(
                    f"{fmt.name.upper()} cannot hold animations: the scene is written at t = 0"
                )
            scene_only = have & {"materials", "textures", "lights"}
            outcome.warnings.extend(loss_warnings(scene_only, fmt.keeps, fmt.name))
            outcome.warnings.extend(loss_warnings(mesh_attributes(flat), fmt.keeps, fmt.name))
            if "uvs" in have and flat.uvs is None:
                outcome.warnings.append("not every model has uvs: uvs dropped")
            _write_mesh(flat, target, options, fmt)
            outcome.vertices, outcome.triangles, outcome.meshes = (
                flat.vertex_count, flat.triangle_count, 1)
    else:
        if animation:
            raise ParameterError("--animation, --tolerance and --duration shape a scene's "
                                 "animation: the input is a mesh", file=source)
        mesh = exporters.read_mesh(source, format=options.from_format,
                                   **_reader_options(options))
        mesh, notes, reports = process_mesh(mesh, options)
        outcome.notes.extend(notes)
        outcome.reports.extend(reports)
        outcome.warnings.extend(loss_warnings(mesh_attributes(mesh), fmt.keeps, fmt.name))
        _write_mesh(mesh, target, options, fmt)
        outcome.vertices, outcome.triangles, outcome.meshes = (
            mesh.vertex_count, mesh.triangle_count, 1)
    outcome.written.append(target)
    if fmt.name == "gltf":  # (a .gltf's buffers and images are outputs too)
        from meshgen.exporters.gltf import local_files

        outcome.written.extend(local_files(target))
    outcome.seconds = time.perf_counter() - start
    return outcome


def _write_mesh(mesh: Mesh, target: Path, options: Options, fmt: Any) -> None:
    from meshgen import exporters
    if fmt.write_mesh is None:
        raise MeshgenError(f"meshgen cannot write meshes as {fmt.name}", file=target)
    exporters.write_mesh(mesh, target, format=options.to_format,
                         **_writer_options(options, fmt, target))
