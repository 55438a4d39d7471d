"""Floor plans, and a user's mesh or point cloud as a scene: errors, signs, grid error."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
import trimesh
from scipy import ndimage
from typer.testing import CliRunner

from pnmp_app.cli import app
from pnmp.boxes import box_signed_distance
from pnmp.scenes.generators.floor_plan import floor_plan_layout, to_environment
from pnmp_app.conf import load_scene

# Two 3 m rooms: end walls at x = 0 and 3 m, a 0.36 m divider at x = 1.5 m with a 0.9 m full-height door.
ROOMS = [((0, 0, 0), (0.2, 3, 3)), ((2.8, 0, 0), (3, 3, 3)),
         ((1.32, 0, 0), (1.68, 1.05, 3)), ((1.32, 1.95, 0), (1.68, 3, 3))]


def rooms_mesh() -> trimesh.Trimesh:
    return trimesh.util.concatenate([trimesh.creation.box(bounds=np.array(b, float)) for b in ROOMS])


def rooms_truth(q: np.ndarray) -> np.ndarray:
    """The analytic signed distance of ROOMS in the workspace (metres / 3 - 0.5)."""
    lo, hi = (np.array([b[i] for b in ROOMS], float) / 3 - 0.5 for i in (0, 1))
    return box_signed_distance(q, (lo + hi) / 2, (hi - lo) / 2)


def write_scene(tmp_path, geometry: str, name: str = "rooms") -> str:
    path = tmp_path / f"{name}.yaml"
    path.write_text(f"name: {name}\ndim: 3\nd_max: 0.1\n{geometry}\nplanner: {{beta: 0.03, d_g: 0.05, max_iters: 300}}\n")
    return str(path)


# ------------------------------------------------------------------------------------------ floor plans
def free_extents(env) -> np.ndarray:
    q = np.random.default_rng(0).uniform(-0.5, 0.5, (400_000, 3))
    free = q[env.signed_distance(q) > 0]
    return free.max(0) - free.min(0)


def test_floor_plan_keeps_aspect_ratio_and_is_seeded():
    plan = floor_plan_layout(np.random.default_rng([0, 0]), size=(10.0, 8.0, 2.6), splits=2)
    env = to_environment(plan)
    extents = free_extents(env)
    np.testing.assert_allclose(extents / extents[0], np.array([10, 8, 2.6]) / 10, atol=0.01)
    again = to_environment(floor_plan_layout(np.random.default_rng([0, 0]), splits=2))
    np.testing.assert_array_equal(env.centers, again.centers)
    other = to_environment(floor_plan_layout(np.random.default_rng([0, 1]), splits=2))
    assert env.centers.shape != other.centers.shape or not np.allclose(env.centers, other.centers)
    squashed = free_extents(to_environment(plan, squash_axes=True))     # each axis fills the cube
    np.testing.assert_allclose(squashed, plan.size / (plan.size + 2 * plan.wall), atol=0.01)


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_floor_plan_rooms_are_joined_by_passable_doors(seed):
    """At mid-height, every free cell with clearance d_max = 1/24 is reachable from every other through
    cells with clearance > 0.03 (a door half-width is 0.048)."""
    plan = floor_plan_layout(np.random.default_rng([0, seed]), splits=2)
    env = to_environment(plan)
    axis = np.linspace(-0.5, 0.5, 241)
    gx, gy = np.meshgrid(axis, axis, indexing="ij")
    d = env.signed_distance(np.stack([gx.ravel(), gy.ravel(), np.zeros(gx.size)], 1)).reshape(gx.shape)
    labels, _ = ndimage.label(d > 0.03)
    assert len(plan.doors) >= 2
    assert len(np.unique(labels[d >= 1 / 24])) == 1


# ------------------------------------------------------------------------------------------ mesh errors
def _error_line(scene: str) -> str:
    result = CliRunner().invoke(app, ["sample", "--scene", scene, "--preset", "smoke"])
    out = (result.stderr or "") + (result.stdout or "")
    lines = [ln for ln in out.strip().splitlines() if ln.strip()]
    assert result.exit_code == 2 and len(lines) == 1 and lines[0].startswith("error: "), out
    return lines[0]


@pytest.mark.parametrize("name, content, key, needle", [
    ("missing.obj", None, "mesh", "not found"),
    ("empty.stl", b"", "mesh", "empty"),
    ("junk.glb", b"this is not a mesh", "mesh", "cannot read the mesh"),
    ("rooms.dae", b"<x/>", "mesh", "unsupported mesh format"),
    ("flat.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "mesh", "no volume"),
    ("cloud.npy", "wrong-shape", "points", "expected points of shape (N, 3)"),
    ("cloud.xyz", b"x y z\n", "points", "cannot read the point cloud"),
])
def test_unreadable_geometry_is_one_line_error(tmp_path, name, content, key, needle):
    if content == "wrong-shape":
        np.save(tmp_path / name, np.zeros((5, 2)))
    elif content is not None:
        (tmp_path / name).write_bytes(content)
    line = _error_line(write_scene(tmp_path, f"{key}: {{path: {name}}}"))
    assert name in line and needle in line, line
    assert not (tmp_path / "data").exists()


def test_geometry_source_is_exactly_one(tmp_path):
    line = _error_line(write_scene(tmp_path, "mesh: {path: a.obj}\npoints: {path: b.npy}"))
    assert "exactly one of" in line


# ------------------------------------------------------------------------------------------ distances
def test_watertight_mesh_matches_the_analytic_distance(tmp_path):
    rooms_mesh().export(tmp_path / "rooms.ply")
    scene = load_scene(write_scene(tmp_path, "mesh: {path: rooms.ply, grid: 64}"), tmp_path / "cache")
    q = np.random.default_rng(0).uniform(-0.5, 0.5, (20_000, 3))
    truth, env = rooms_truth(q), scene.envs[0]
    exact = env.clearance(q)
    assert np.array_equal(exact > 0, truth > 0)                     # the sign, everywhere
    assert np.abs(exact - truth)[np.abs(truth) < 0.02].max() < 1e-3  # exact near the surface
    assert np.abs(exact - truth).max() < 0.01                        # sample distance further away
    spacing = 1 / 63
    assert np.abs(env.signed_distance(q) - truth).max() <= spacing / 2 + 1e-3   # trilinear grid
    assert list((tmp_path / "cache").glob("rooms-*.npz"))            # the grid is cached where the caller says


def test_open_mesh_warns_and_uses_the_chosen_inside_test(tmp_path):
    box = trimesh.creation.box(extents=(1.0, 0.8, 0.6))
    open_box = trimesh.Trimesh(box.vertices, box.faces[:-1])         # one triangle missing: a hole
    open_box.export(tmp_path / "open.obj")
    q = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 0.45]])               # centre of the box, and above it
    for inside in ("winding", "parity"):
        with pytest.warns(UserWarning, match="not watertight"):
            scene = load_scene(write_scene(tmp_path, f"mesh: {{path: open.obj, inside: {inside}, grid: 16}}",
                                           f"open_{inside}"))
        d = scene.clearance(0, q)
        assert d[0] < 0 < d[1], (inside, d)


def test_point_cloud_distance_is_to_the_points_minus_radius(tmp_path):
    pts = np.random.default_rng(1).uniform(-1, 1, (500, 3)) * [2.0, 1.0, 1.0]
    np.savetxt(tmp_path / "cloud.xyz", pts)
    scene = load_scene(write_scene(tmp_path, "points: {path: cloud.xyz, radius: 0.02, grid: 32}"), tmp_path / "cache")
    centre, scale = (pts.min(0) + pts.max(0)) / 2, 1 / (pts.max(0) - pts.min(0)).max()
    q = np.random.default_rng(2).uniform(-0.5, 0.5, (200, 3))
    truth = np.linalg.norm(q[:, None] - (pts - centre)[None] * scale, axis=-1).min(1) - 0.02
    np.testing.assert_allclose(scene.clearance(0, q), truth, atol=1e-9)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        load_scene(write_scene(tmp_path, "points: {path: cloud.xyz, radius: 0.02, grid: 32}"), tmp_path / "cache")


def test_parity_inside_is_the_winding_numbers_verdict_for_rays_through_vertices_and_edges():
    """The exact ray parity against the winding number on closed meshes, at random points and at points
    whose ray along +z passes exactly through a vertex or the middle of an edge (counted once)."""
    from pnmp.geometry.surface import parity_inside, winding_number

    rng = np.random.default_rng(0)
    for mesh in (trimesh.creation.box(extents=(0.4, 0.3, 0.2)), trimesh.creation.icosphere(2, 0.3),
                 trimesh.creation.annulus(0.1, 0.3, 0.2)):
        triangles = np.asarray(mesh.triangles)
        through = np.concatenate([mesh.vertices[:, :2], mesh.vertices[mesh.edges_unique].mean(1)[:, :2]])
        heights = rng.uniform(*mesh.bounds[:, 2] * 1.2, (len(through), 1))
        q = np.concatenate([rng.uniform(*mesh.bounds * 1.2, (2000, 3)), np.hstack([through, heights])])
        q = q[np.abs(mesh.nearest.signed_distance(q)) > 1e-6]   # none on the surface
        assert np.array_equal(parity_inside(triangles, q), winding_number(triangles, q) > 0.5)
