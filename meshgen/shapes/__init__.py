"""The primitive generators, one small module each, all vectorized NumPy."""

from meshgen.parameters import MAX_VERTICES
from meshgen.shapes.box import ATLAS, box, cube
from meshgen.shapes.cone import cone
from meshgen.shapes.cylinder import cylinder
from meshgen.shapes.plane import plane
from meshgen.shapes.sphere import sphere
from meshgen.shapes.torus import torus

__all__ = ["ATLAS", "MAX_VERTICES", "box", "cone", "cube", "cylinder", "plane", "sphere", "torus"]
