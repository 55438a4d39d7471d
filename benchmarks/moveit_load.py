"""What a MoveIt world costs to load and to label: the UR5e among the manipulator scene's cabinet (environment
1) written as a planning scene, axis-aligned as it is, turned 30 degrees about z (rotated boxes), and turned
with a mesh crate on top (a 1280-triangle sphere). Per variant, in CPU seconds of the process (so that a
busy machine does not count; OMP_NUM_THREADS=1 for one thread): the scene's load (the sdf grid at 5 mm, the
balls, fcl), a second load with the grid cache, the fast distance (configurations/s) and fcl's validity test
(configurations/s). Prints JSON lines:
    python benchmarks/moveit_load.py [--n 100000] [--n-exact 2000]
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

import numpy as np
import trimesh
import yaml
from scipy.spatial.transform import Rotation

SCENE = """name: ur5e-moveit
dim: 6
robot: {urdf: "airo-models:ur5e", allowed_collisions: [[wrist_1_link, wrist_3_link]], sdf_resolution: 0.005}
environments: [{moveit_scene: scene.yaml}]
d_max: 0.041666666666666664
speed_check: false
"""


def planning_scene(centers: np.ndarray, halves: np.ndarray, turn: float, crate: bool) -> dict:
    """The boxes turned by ``turn`` radians about the world z axis through (0.5, 0, 0), as collision objects."""
    spin = Rotation.from_euler("z", turn)
    pivot = np.array([0.5, 0.0, 0.0])
    objects = [{"id": f"panel{i}", "primitives": [{"type": "box", "dimensions": (2 * h).tolist()}],
                "primitive_poses": [{"position": (spin.apply(c - pivot) + pivot).tolist(), "orientation": spin.as_quat().tolist()}]}
               for i, (c, h) in enumerate(zip(centers, halves))]
    if crate:
        ball = trimesh.creation.icosphere(subdivisions=3, radius=0.08)
        objects.append({"id": "crate", "meshes": [{"vertices": ball.vertices.tolist(), "triangles": ball.faces.tolist()}],
                        "mesh_poses": [{"position": [0.55, 0.0, 0.95]}]})
    return {"world": {"collision_objects": objects}}


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--n", type=int, default=100_000)
    parser.add_argument("--n-exact", type=int, default=2000)
    args = parser.parse_args()
    from pnmp.scenes.scene import load_scene_file
    from pnmp_app.conf import load_scene

    cabinet = load_scene("manipulator").envs[1].obstacles
    rng = np.random.default_rng(0)
    q = rng.uniform(-0.5, 0.5, size=(args.n, 6))
    for name, turn, crate in (("aligned", 0.0, False), ("turned 30 deg", np.pi / 6, False), ("turned + mesh", np.pi / 6, True)):
        with tempfile.TemporaryDirectory() as tmp:
            folder = Path(tmp)
            (folder / "scene.yaml").write_text(yaml.safe_dump(planning_scene(cabinet.centers, cabinet.halves, turn, crate)))
            (folder / "world.yaml").write_text(SCENE)
            t0 = time.process_time()
            scene = load_scene_file(folder / "world.yaml", folder / "cache")
            load = time.process_time() - t0
            t0 = time.process_time()
            load_scene_file(folder / "world.yaml", folder / "cache")
            cached = time.process_time() - t0
        env = scene.envs[0]
        t0 = time.process_time()
        d = env.signed_distance(q)
        fast = args.n / (time.process_time() - t0)
        t0 = time.process_time()
        free = env.exact.is_free(q[: args.n_exact])
        exact = args.n_exact / (time.process_time() - t0)
        print(json.dumps({"variant": name, "grid_nodes": env.grid.grid.size, "load_s": round(load, 2),
                          "load_cached_s": round(cached, 2), "fast_per_s": round(fast), "fcl_is_free_per_s": round(exact),
                          "free_share": round(float(free.mean()), 3), "fast_below_zero_share": round(float((d <= 0).mean()), 3)}))


if __name__ == "__main__":
    main()
