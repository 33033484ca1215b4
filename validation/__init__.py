"""Mesh validation: checks over welded and render topology, and reports for people and for CI."""

from meshgen.validation.checks import CHECKS, Options
from meshgen.validation.findings import CODES, Finding, Severity
from meshgen.validation.report import (
    MeshReport,
    Picture,
    Report,
    validate,
    validate_mesh,
    validate_meshes,
)
from meshgen.validation.scene import validate_scene

__all__ = [
    "CHECKS",
    "CODES",
    "Finding",
    "MeshReport",
    "Options",
    "Picture",
    "Report",
    "Severity",
    "validate",
    "validate_mesh",
    "validate_meshes",
    "validate_scene",
]
