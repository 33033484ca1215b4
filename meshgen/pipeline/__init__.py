"""The engines between the formats and the command line: conversions and batches as values.

The layer above `meshgen.exporters`, `meshgen.validation` and `meshgen.scenes`, below
`meshgen.cli`: everything `meshgen convert` does is here, callable from Python. It returns
values and raises MeshgenError; it never prints (a batch reports progress through a
callback the caller supplies).

- `convert`: one conversion, IN to OUT: read, mesh operations, write, warnings as values;
- `batch`: many inputs into a folder, one task each, in worker processes, resumable;
- `tasks`: what a batch does to one input: convert, render a thumbnail, validate;
- `manifest`: the JSON Lines record of a batch (docs/batch.md);
- `cluster`: the same jobs on a Dask scheduler's workers (`distributed`, imported lazily);
- `summary`: the summary report of a validated batch;
- `build`: a scene's models written as mesh files into a folder (`meshgen build`);
- `validate`: files and scenes read and checked into one Report (`meshgen validate`),
  an unreadable file a finding of its own;
- `inputs`: a mesh file or a scene read as every command reads them;
- `preservation`: what a conversion between two formats keeps, measured (`python -m
  meshgen.pipeline.preservation` prints the README's table).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from meshgen import lazy

#: the module of each public name, imported on first use: `meshgen convert a.3d a.glb`
#: needs `convert` but neither the worker processes of `batch` nor the scene XML of `build`
_HOMES = {
    "meshgen.pipeline.batch": ("Job", "JobResult", "plan", "run_batch"),
    "meshgen.pipeline.build": ("Built", "build_scene"),
    "meshgen.pipeline.convert": ("Options", "Outcome", "Validation", "convert_file",
                                 "convert_scene_to_folder"),
    "meshgen.pipeline.validate": ("ValidateOptions", "validate_files"),
}

__all__ = [
    "Built",
    "Job",
    "JobResult",
    "Options",
    "Outcome",
    "ValidateOptions",
    "Validation",
    "build_scene",
    "convert_file",
    "convert_scene_to_folder",
    "plan",
    "run_batch",
    "validate_files",
]

__getattr__, __dir__ = lazy.exports(__name__, _HOMES)

if TYPE_CHECKING:
    from meshgen.pipeline.batch import Job, JobResult, plan, run_batch
    from meshgen.pipeline.build import Built, build_scene
    from meshgen.pipeline.convert import (
        Options,
        Outcome,
        Validation,
        convert_file,
        convert_scene_to_folder,
    )
    from meshgen.pipeline.validate import ValidateOptions, validate_files
