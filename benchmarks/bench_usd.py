"""USD export speed: meshgen's .usdc writer against bare usd-core authoring of the same arrays."""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np
from meshgen.exporters import usd
from pxr import Sdf, Usd, UsdGeom, Vt

from benchmarks.harness import Result, compare, scaled
from meshgen.shapes import sphere

#: the issue's target: meshgen within 1.3x of the bare authoring (ratio = bare / meshgen).
TARGET = 1 / 1.3


def _bare_usdc(positions, triangles, normals, uvs, path: Path) -> None:
    """The same prim, attributes and metadata authored directly with usd-core."""
    stage = Usd.Stage.CreateNew(str(path))
    UsdGeom.SetStageUpAxis(stage, UsdGeom.Tokens.y)
    UsdGeom.SetStageMetersPerUnit(stage, 1.0)
    root = UsdGeom.Xform.Define(stage, "/mesh")
    stage.SetDefaultPrim(root.GetPrim())
    mesh = UsdGeom.Mesh.Define(stage, "/mesh/mesh")
    mesh.CreatePointsAttr(Vt.Vec3fArray.FromNumpy(positions))
    mesh.CreateFaceVertexCountsAttr(Vt.IntArray.FromNumpy(np.full(len(triangles), 3, np.int32)))
    mesh.CreateFaceVertexIndicesAttr(Vt.IntArray.FromNumpy(triangles.reshape(-1).view(np.int32)))
    mesh.CreateExtentAttr(
        Vt.Vec3fArray.FromNumpy(np.stack([positions.min(axis=0), positions.max(axis=0)]))
    )
    mesh.CreateSubdivisionSchemeAttr(UsdGeom.Tokens.none)
    mesh.CreateOrientationAttr(UsdGeom.Tokens.rightHanded)
    primvars = UsdGeom.PrimvarsAPI(mesh)
    primvars.CreatePrimvar(
        "normals", Sdf.ValueTypeNames.Normal3fArray, UsdGeom.Tokens.vertex
    ).Set(Vt.Vec3fArray.FromNumpy(normals))
    primvars.CreatePrimvar(
        "st", Sdf.ValueTypeNames.TexCoord2fArray, UsdGeom.Tokens.vertex
    ).Set(Vt.Vec2fArray.FromNumpy(uvs))
    stage.GetRootLayer().Save()


def run() -> list[Result]:
    # 2*slices + (stacks-1)*(slices+1) vertices: 999 x 1000 gives 1,000,999
    mesh = sphere(1.0, scaled(999, 19), scaled(1000, 20), max_vertices=2_000_000)
    with tempfile.TemporaryDirectory() as folder:
        counter = iter(range(10**6))

        def ours() -> None:
            usd.write_mesh(mesh, Path(folder) / f"ours{next(counter)}.usdc")

        def bare() -> None:
            _bare_usdc(
                mesh.positions, mesh.triangles, mesh.normals, mesh.uvs,
                Path(folder) / f"bare{next(counter)}.usdc",
            )

        ours_time, bare_time = compare(ours, bare, repeat=5)
    return [
        Result(
            topic="usd",
            subject=f"usd.write_mesh {mesh.vertex_count:,} vertices -> .usdc",
            subject_value=ours_time,
            baseline="bare usd-core authoring of the same arrays",
            baseline_value=bare_time,
            target=TARGET,
        )
    ]
