"""Distance throughput of each back end for a mesh scene of at least 100k triangles, and the grid's error.

The mesh is the indoor floor plan (conf/scenes/indoor.yaml, environment 0): its boxes united into one
watertight surface (manifold3d), subdivided to >= 100k triangles, written as PLY and loaded as a user's
mesh scene. The truth is the analytic box distance (exact in free space). Back ends, in points per second
on the building's inside: trimesh ``proximity.signed_distance``, python-fcl (a BVH of the mesh against a
point), the scene's exact clearance (k-d tree over surface samples, exact triangles near the surface,
embree ray parity for the sign) and the precomputed grid (trilinear). Prints one JSON line.
Usage: python benchmarks/mesh_distance.py [--grid 128] [--points 200000]
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

import numpy as np
import torch
import trimesh


def building_mesh(min_faces: int) -> tuple[trimesh.Trimesh, object]:
    from pnmp.scenes import load_scene

    boxes = load_scene("indoor").envs[0]
    parts = [trimesh.creation.box(bounds=np.stack([c - h, c + h])) for c, h in zip(boxes.centers, boxes.halves)]
    mesh = trimesh.boolean.union(parts, engine="manifold")
    while len(mesh.faces) < min_faces:
        mesh = mesh.subdivide()
    return mesh, boxes


def rate(fn, q: np.ndarray) -> tuple[float, np.ndarray]:
    t0 = time.perf_counter()
    out = fn(q)
    return len(q) / (time.perf_counter() - t0), np.asarray(out)


def fcl_distance(mesh: trimesh.Trimesh):
    import fcl

    bvh = fcl.BVHModel()
    bvh.beginModel(len(mesh.vertices), len(mesh.faces))
    bvh.addSubModel(np.asarray(mesh.vertices), np.asarray(mesh.faces))
    bvh.endModel()
    obj, probe = fcl.CollisionObject(bvh, fcl.Transform()), fcl.CollisionObject(fcl.Sphere(1e-9), fcl.Transform())

    def fn(q: np.ndarray) -> np.ndarray:
        out = np.empty(len(q))
        for i, p in enumerate(q):
            probe.setTranslation(p)
            out[i] = fcl.distance(obj, probe, fcl.DistanceRequest(), fcl.DistanceResult())
        return out
    return fn


def main() -> None:
    from pnmp.scenes import load_scene

    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--grid", type=int, default=128)
    parser.add_argument("--points", type=int, default=200_000)
    parser.add_argument("--slow-points", type=int, default=2_000, help="points for the per-point back ends")
    args = parser.parse_args()
    torch.set_num_threads(2)
    mesh, boxes = building_mesh(100_000)
    rng = np.random.default_rng(0)
    q = rng.uniform(-0.5, 0.5, (20 * args.points, 3))
    q = q[boxes.signed_distance(q) > 0][: args.points]        # the building's inside
    truth = boxes.signed_distance(q)
    with tempfile.TemporaryDirectory() as tmp:
        mesh.export(Path(tmp) / "building.ply")
        (Path(tmp) / "building.yaml").write_text(
            f"name: building\ndim: 3\nd_max: 0.041666667\nmesh: {{path: building.ply, grid: {args.grid}}}\n")
        t0 = time.perf_counter()
        env = load_scene(str(Path(tmp) / "building.yaml")).envs[0]
        build_s = time.perf_counter() - t0
    few = q[: args.slow_points]
    rates, errors = {}, {}
    for name, fn, pts in (
        ("trimesh_signed_distance", lambda p: -trimesh.proximity.signed_distance(mesh, p), few),
        ("fcl_bvh_unsigned", fcl_distance(mesh), few),
        ("exact_clearance", env.clearance, q),
        ("grid_trilinear", env.signed_distance, q),
    ):
        rates[name], out = rate(fn, pts)
        errors[name] = float(np.abs(out - truth[: len(pts)]).max())
    near = np.abs(truth) < 1 / 24
    print(json.dumps({
        "benchmark": "mesh_distance", "triangles": len(mesh.faces), "watertight": bool(mesh.is_watertight),
        "threads": 2, "grid_resolution": args.grid, "grid_spacing": round(1 / (args.grid - 1), 5),
        "scene_build_s (samples + grid)": round(build_s, 1),
        "points_per_s": {k: round(v) for k, v in rates.items()},
        "max_abs_error": {k: round(v, 5) for k, v in errors.items()},
        "grid_error_within_d_max": round(float(np.abs(env.signed_distance(q) - truth)[near].max()), 5),
        "grid_error_mean": round(float(np.abs(env.signed_distance(q) - truth).mean()), 6),
    }))


if __name__ == "__main__":
    main()
