"""Mesh operations, each a function Mesh -> result (the new mesh plus what changed)."""

from meshgen.ops.normals import NormalsResult, flat_normals, recompute_normals, smooth_normals
from meshgen.ops.repair import RepairResult, repair
from meshgen.ops.transform import change_up_axis, scaled, up_axis_matrix
from meshgen.ops.unwrap import UnwrapResult, unwrap
from meshgen.ops.weld import WeldResult, vertex_classes, weld

__all__ = [
    "NormalsResult",
    "RepairResult",
    "UnwrapResult",
    "WeldResult",
    "change_up_axis",
    "flat_normals",
    "recompute_normals",
    "repair",
    "scaled",
    "smooth_normals",
    "unwrap",
    "up_axis_matrix",
    "vertex_classes",
    "weld",
]
