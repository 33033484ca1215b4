"""Preview rendering: a 512 x 512 picture of a 100k-triangle mesh, against pyrender directly.

Both sides draw the same mesh from the same camera with one light, off-screen, in the
same process and on the same platform, after a warm-up (steady state: contexts made and
shaders compiled). Two comparisons:

- one picture: meshgen's render() (scene translation, upload, draw, read back) against
  pyrender.Mesh.from_trimesh + a pyrender.Scene + OffscreenRenderer.render;
- one animation frame of an already translated scene (poses only, then draw) against
  re-rendering an already built pyrender scene.
"""

from __future__ import annotations

import numpy as np

from benchmarks.harness import Result, compare, scaled

SIZE = scaled((512, 512), (64, 64))
# sphere triangles = 2 * slices * (stacks - 1) = 2 * 250 * 200 = 100,000
SLICES, STACKS = scaled((250, 201), (10, 6))


def run() -> list[Result]:
    import trimesh
    from meshgen.exporters import _pyrender, preview
    from meshgen.scenes import Light, Model, Node, Scene

    from meshgen.shapes import sphere

    mesh = sphere(1.0, SLICES, STACKS)
    assert mesh.triangle_count == 2 * SLICES * (STACKS - 1)
    light = Light("directional", direction=(0.3, 0.5, 1.0))
    scene = Scene(root=Node(lights=[light], models=[Model(file="sphere", mesh=mesh)]))
    camera = preview.framing_camera(scene, SIZE[0] / SIZE[1])

    pyrender = _pyrender.load()
    direct_renderer = pyrender.OffscreenRenderer(*SIZE)  # pyrender's own, unpatched shaders
    tm = trimesh.Trimesh(
        vertices=mesh.positions, faces=mesh.triangles, vertex_normals=mesh.normals, process=False
    )
    light_pose = preview.Previewer.light_pose(light, np.eye(4))

    def direct_scene():
        pscene = pyrender.Scene(ambient_light=[0.04, 0.04, 0.04])
        pscene.add(pyrender.Mesh.from_trimesh(tm))
        pscene.add(
            pyrender.PerspectiveCamera(
                yfov=np.radians(camera.fov), znear=camera.near, zfar=camera.far
            ),
            pose=camera.matrix(),
        )
        pscene.add(pyrender.DirectionalLight(intensity=np.pi), pose=light_pose)
        return pscene

    def direct_picture():
        return direct_renderer.render(direct_scene())

    def meshgen_picture():
        return preview.render(scene, size=SIZE, camera=camera)

    built = direct_scene()
    previewer = preview.Previewer(scene, size=SIZE, camera=camera)

    def direct_frame():
        return direct_renderer.render(built)

    def meshgen_frame():
        return previewer.render(0.0)

    picture, direct = compare(meshgen_picture, direct_picture, repeat=5, warmup=2)
    frame, rerender = compare(meshgen_frame, direct_frame, repeat=7, warmup=2)
    results = [
        Result(
            topic="preview",
            subject=f"meshgen render(), {mesh.triangle_count:,} triangles, "
            f"{SIZE[0]}x{SIZE[1]}",
            subject_value=picture,
            baseline="pyrender from_trimesh + render",
            baseline_value=direct,
            target=0.8,
        ),
        Result(
            topic="preview",
            subject="meshgen animation frame (scene translated once)",
            subject_value=frame,
            baseline="pyrender re-render of a built scene",
            baseline_value=rerender,
            target=0.8,
        ),
    ]
    direct_renderer.delete()
    return results
