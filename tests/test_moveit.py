"""A user's MoveIt world on disk: a 3-link arm (URDF with a ``package://`` STL mesh, a mimic finger, a fixed
tool frame), its SRDF, two planning scenes with a rotated box, a cylinder and a sphere (the second with a
mesh too, and with poses as maps), two motion-plan requests; loaded as a scene, checked against analytic
distances, run through the pipeline, and its paths written out as joint trajectories."""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import numpy as np
import pytest
import torch
import trimesh
import yaml
from typer.testing import CliRunner

from pnmp.errors import PnmpError
from pnmp.planning.user_queries import load_queries
from pnmp.planning.timing import Limits, timed_polyline
from pnmp.planning.trajectory import joint_trajectory, read_trajectory, write_trajectory
from pnmp.robots.arm import load_arm
from pnmp.robots.robot_config import RobotSpec
from pnmp.robots.urdf import mesh_path, read_mesh
from pnmp.scenes.scene import load_scene_file
from pnmp_app.cli import app

URDF = """<?xml version="1.0"?>
<robot name="arm3">
  <link name="base_link">
    <collision><origin xyz="0 0 0.05"/><geometry><box size="0.2 0.2 0.1"/></geometry></collision>
  </link>
  <link name="link1">
    <collision><origin xyz="0 0 0.15"/><geometry><cylinder radius="0.04" length="0.3"/></geometry></collision>
  </link>
  <link name="link2">
    <collision><origin xyz="0.15 0 0"/><geometry><box size="0.3 0.06 0.06"/></geometry></collision>
  </link>
  <link name="link3">
    <collision><geometry><mesh filename="package://arm3_description/meshes/link3.stl"/></geometry></collision>
  </link>
  <link name="finger">
    <collision><origin xyz="0.1 0 0"/><geometry><sphere radius="0.03"/></geometry></collision>
  </link>
  <link name="tool"/>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/><child link="link1"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" effort="1" velocity="1"/>
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="link1"/><child link="link2"/><origin xyz="0 0 0.3"/><axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="1" velocity="1"/>
  </joint>
  <joint name="joint3" type="revolute">
    <parent link="link2"/><child link="link3"/><origin xyz="0.3 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/>
  </joint>
  <joint name="finger_joint" type="revolute">
    <parent link="link3"/><child link="finger"/><origin xyz="0.2 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
    <mimic joint="joint3" multiplier="0.5" offset="0.1"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="finger"/><child link="tool"/><origin xyz="0.13 0 0"/>
  </joint>
</robot>
"""

SRDF = """<?xml version="1.0"?>
<robot name="arm3">
  <virtual_joint name="virtual_joint" type="fixed" parent_frame="world" child_link="base_link"/>
  <group name="arm"><chain base_link="base_link" tip_link="link3"/></group>
  <group name="wrist"><joint name="joint3"/></group>
  <disable_collisions link1="base_link" link2="link2" reason="Never"/>
  <disable_collisions link1="tool" link2="link1" reason="Never"/>
</robot>
"""

# the finger ball's centre at joint1 = 0, joint2 = joint3 = 0 (the finger turned by the mimic's offset, 0.1)
TIP_R, TIP_Z = 0.5 + 0.1 * math.cos(0.1), 0.4 - 0.1 * math.sin(0.1)
D, A, R_TIP = 0.15, 0.05, 0.03    # the rotated cube's centre distance and half side, the finger ball's radius
Q45Z = [0.0, 0.0, math.sin(math.pi / 8), math.cos(math.pi / 8)]   # 45 degrees about z
Q90Y = [0.0, math.sin(math.pi / 4), 0.0, math.cos(math.pi / 4)]   # the cylinder's axis along world x
SHIFT = np.array([0.1, -0.2, 0.05])   # scene 1's objects: scene 0's moved by this object pose


def _primitives() -> list[dict]:
    """The three primitives of scene 0 (poses as lists) near the finger ball at joint1 = 0, pi/2, -pi/2:
    a cube turned 45 degrees about z with a vertical edge facing the ball at D - A sqrt 2, a cylinder
    lying along x 0.12 below the ball (0.12 - 0.04), a sphere 0.15 above it (0.15 - 0.05)."""
    return [
        {"id": "rotated_box", "header": {"frame_id": "base_link"},
         "primitives": [{"type": "box", "dimensions": [2 * A] * 3}],
         "primitive_poses": [{"position": [TIP_R + D, 0.0, TIP_Z], "orientation": Q45Z}]},
        {"id": "cylinder", "primitives": [{"type": 3, "dimensions": [0.3, 0.04]}],
         "primitive_poses": [{"position": [0.0, TIP_R, TIP_Z - 0.12], "orientation": Q90Y}]},
        {"id": "ball", "header": {"frame_id": "world"}, "primitives": [{"type": "sphere", "dimensions": [0.05]}],
         "primitive_poses": [{"position": [0.0, -TIP_R, TIP_Z + 0.15]}]},
    ]
ANALYTIC = ((0.0, D - A * math.sqrt(2)), (math.pi / 2, 0.12 - 0.04), (-math.pi / 2, 0.15 - 0.05))


def _as_maps(obj: dict, offset: list[float]) -> dict:
    """The same object moved by an object pose ``offset`` (composed with its primitive poses), as maps."""
    out = dict(obj, pose={"position": dict(zip("xyz", offset)), "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}})
    out["primitive_poses"] = [{"position": dict(zip("xyz", p["position"])),
                               **({"orientation": dict(zip("xyzw", p["orientation"]))} if "orientation" in p else {})}
                              for p in obj["primitive_poses"]]
    return out


def _mesh_object() -> dict:
    """A 0.1 m cube as a shape_msgs/Mesh where link3 is at joint1 = pi."""
    cube = trimesh.creation.box(extents=[0.1, 0.1, 0.1])
    return {"id": "crate", "meshes": [{"vertices": [dict(zip("xyz", v)) for v in cube.vertices.tolist()],
                                      "triangles": [{"vertex_indices": f} for f in cube.faces.tolist()]}],
            "mesh_poses": [{"position": [-0.4, 0.0, 0.4], "orientation": [0, 0, 0, 1]}]}


def _request(start: list[float], goal: list[float]) -> dict:
    names = ["joint1", "joint2", "joint3", "finger_joint"]
    return {"group_name": "arm",
            "start_state": {"joint_state": {"name": names, "position": [*start, 0.7]}},
            "goal_constraints": [{"joint_constraints": [
                {"joint_name": n, "position": v, "tolerance_above": 0.01, "tolerance_below": 0.01, "weight": 1.0}
                for n, v in zip(names[:3], goal)]}]}


SCENE = """\
name: arm3
dim: 3
robot: {urdf: robot/arm3_description/urdf/arm3.urdf, srdf: robot/arm3.srdf, group: arm, sdf_resolution: 0.02,
        spheres_per_shape: 4, self_spheres_per_shape: 2, max_joint_speed: 0.5}
environments:
  - {moveit_scene: scenes/scene0000.yaml}
  - {moveit_scene: scenes/scene0001.yaml}
d_max: 0.041666666666666664
planner: {beta: 0.02, d_g: 0.04, max_iters: 300, join: {straight_first: false}}
presets:
  smoke:
    data: {pairs_per_env: 600, candidate_batch: 5000}
    train: {epochs: 2, steps_per_epoch: 2, batch_size: 128, field_images_every: 100}
    evaluate: {queries_per_env: 2, single_query_samples: 1, plot_queries: 2, feasible: {enabled: false}}
"""


def write_world(root: Path) -> Path:
    """The files of the module docstring under ``root``; returns the scene file."""
    description = root / "robot" / "arm3_description"
    (description / "urdf").mkdir(parents=True)
    (description / "meshes").mkdir()
    (description / "urdf" / "arm3.urdf").write_text(URDF)
    link3 = trimesh.creation.box(extents=[0.2, 0.05, 0.05])
    link3.apply_translation([0.1, 0.0, 0.0])
    link3.export(description / "meshes" / "link3.stl")
    (root / "robot" / "arm3.srdf").write_text(SRDF)
    (root / "scenes").mkdir()
    (root / "requests").mkdir()
    first = {"name": "scene0000", "world": {"collision_objects": _primitives()}}
    second = {"name": "scene0001", "world": {"collision_objects": [_as_maps(o, SHIFT.tolist()) for o in _primitives()]
                                             + [_mesh_object()]}}
    for i, scene in enumerate((first, second)):
        (root / "scenes" / f"scene000{i}.yaml").write_text(yaml.safe_dump(scene))
    (root / "requests" / "request0000.yaml").write_text(yaml.safe_dump(_request([1.0, -0.6, 0.4], [-1.0, -0.4, 0.8])))
    (root / "requests" / "request0001.yaml").write_text(yaml.safe_dump(_request([3.1, 0.0, 0.0], [0.5, -0.5, 0.5])))
    (root / "queries.json").write_text(json.dumps({"moveit_requests": ["requests/request0000.yaml",
                                                                      "requests/request0001.yaml"], "env": [0, 1]}))
    (root / "arm3.yaml").write_text(SCENE)
    return root / "arm3.yaml"


@pytest.fixture(scope="module")
def world(tmp_path_factory) -> Path:
    return write_world(tmp_path_factory.mktemp("moveit"))


@pytest.fixture(scope="module")
def scene(world):
    return load_scene_file(world)


def test_the_arm_comes_from_the_urdf_and_the_srdf(scene):
    """The group's chain gives the planned joints; the mimic finger follows joint3 (0.5 theta_3 + 0.1); the
    SRDF's disabled pair base_link/link2 is never checked; the virtual joint's frame names the root."""
    arm = scene.robot
    assert arm.joint_names == ["joint1", "joint2", "joint3"] and scene.dim == 3
    np.testing.assert_allclose(arm.lower, [-3.14159, -1.5, -2])
    assert arm.links == ["base_link", "link1", "link2", "link3", "finger"]
    assert frozenset(("base_link", "link2")) in arm.adjacent and ("base_link", "link2") not in arm.self_pairs
    assert ("base_link", "link3") in arm.self_pairs and ("link1", "finger") in arm.self_pairs
    assert arm.world_frames == {"base_link", "world"}
    theta = np.array([0.3, -0.4, 0.8])
    pose = arm.link_poses(arm.normalised(theta)[None])["finger"][0].numpy()
    c1, s1 = math.cos(0.3), math.sin(0.3)
    a2, a3 = -0.4, -0.4 + 0.8   # pitch about y: x' = x cos a + z sin a, z' = -x sin a + z cos a
    reach = 0.3 * np.array([math.cos(a2), -math.sin(a2)]) + 0.2 * np.array([math.cos(a3), -math.sin(a3)])
    np.testing.assert_allclose(pose[:3, 3], [c1 * reach[0], s1 * reach[0], 0.4 + reach[1]], atol=1e-6)
    finger = a3 + 0.5 * 0.8 + 0.1
    np.testing.assert_allclose(pose[0, 0], c1 * math.cos(finger), atol=1e-6)   # the finger's own x axis
    np.testing.assert_allclose(pose[2, 0], -math.sin(finger), atol=1e-6)


def test_a_robots_speed_model_is_the_papers_without_a_flag(scene):
    """A MoveIt world needs no speed_check line: a robot's S* is not checked unless its file asks."""
    from pnmp.scenes.speed_check import checked

    assert scene.config.speed_check is None and not checked(scene.config)
    assert (scene.speed_model.source, scene.speed_model.test) == ("paper", "none")
    assert scene.d_min == pytest.approx(scene.d_max / 10)
    assert checked(scene.config.model_copy(update={"speed_check": True}))
    point = scene.config.model_copy(update={"robot": None})
    assert checked(point) and not checked(point.model_copy(update={"speed_check": False}))


def test_joints_by_list_with_the_others_fixed(world):
    """``robot.joints`` plans joint1 and joint2; joint3 stays at its ``fixed_joints`` value and the finger
    follows it (0.5 * 0.5 + 0.1)."""
    spec = RobotSpec(urdf="robot/arm3_description/urdf/arm3.urdf", joints=["joint2", "joint1"], fixed_joints={"joint3": 0.5})
    arm = load_arm(spec, world.parent)
    assert arm.joint_names == ["joint2", "joint1"] and arm.dof == 2
    poses = arm.link_poses(arm.normalised(np.array([-0.4, 0.0]))[None])
    pitch = lambda pose: math.atan2(-pose[2, 0], pose[0, 0])   # noqa: E731 (rotation about y)
    assert pitch(poses["link3"][0].numpy()) == pytest.approx(-0.4 + 0.5, abs=1e-6)
    assert pitch(poses["finger"][0].numpy()) == pytest.approx(-0.4 + 0.5 + 0.35, abs=1e-6)
    with pytest.raises(PnmpError, match="robot.fixed_joints.joint1: planned"):
        load_arm(spec.model_copy(update={"fixed_joints": {"joint1": 0.1}}), world.parent)


def test_meshes_are_found_by_package_or_path_and_read_as_stl_dae_and_obj(tmp_path, monkeypatch):
    box = trimesh.creation.box(extents=[0.2, 0.1, 0.05])
    meshes = tmp_path / "share" / "parts_pkg" / "meshes"
    meshes.mkdir(parents=True)
    urdf_dir = tmp_path / "elsewhere" / "urdf"
    urdf_dir.mkdir(parents=True)
    monkeypatch.delenv("ROS_PACKAGE_PATH", raising=False)
    with pytest.raises(PnmpError, match="r.urdf: package 'parts_pkg' of 'package://parts_pkg/meshes/part.stl' not found"):
        mesh_path("package://parts_pkg/meshes/part.stl", urdf_dir, "r.urdf")
    monkeypatch.setenv("ROS_PACKAGE_PATH", f"{tmp_path / 'nothing'}{os.pathsep}{tmp_path / 'share'}")
    for ext in ("stl", "dae", "obj"):
        box.export(meshes / f"part.{ext}")
        found = [mesh_path(name, urdf_dir, "r.urdf") for name in
                 (f"package://parts_pkg/meshes/part.{ext}", f"../../share/parts_pkg/meshes/part.{ext}", str(meshes / f"part.{ext}"))]
        assert all(f.resolve() == (meshes / f"part.{ext}").resolve() for f in found)
        np.testing.assert_allclose(read_mesh(found[0], "r.urdf").extents, [0.2, 0.1, 0.05], atol=1e-6)
    (meshes / "part.ply").write_text("ply")
    with pytest.raises(PnmpError, match="unsupported format '.ply'"):
        mesh_path("package://parts_pkg/meshes/part.ply", urdf_dir, "r.urdf")


def _tip_config(scene, yaw: float) -> tuple[np.ndarray, np.ndarray]:
    """The normalised configuration with joint1 = ``yaw`` and the rest 0, and the finger ball's centre."""
    x = scene.robot.normalised(np.array([yaw, 0.0, 0.0]))
    finger = scene.robot.link_poses(x[None])["finger"][0].numpy()
    return x, (finger @ np.array([0.1, 0, 0, 1]))[:3]


def test_rotated_primitives_against_analytic_distances(scene):
    """Scene 0: fcl's clearance is the analytic distance less the finger ball's radius, and the fast
    distance a lower bound of it within the grid's error (a sphere link is its own ball). Scene 1 (object
    poses composed with primitive poses, as maps): the exact distance at the moved points is the same, and
    the grid reads below it within its error."""
    near, far = scene.envs
    for yaw, analytic in ANALYTIC:
        x, tip = _tip_config(scene, yaw)
        clearance = near.clearance(x[None])[0]
        assert clearance == pytest.approx(analytic - R_TIP, abs=1e-6)
        assert near.exact.is_free(x[None])[0] and near.is_free(x[None])[0]
        fast = near.scene_distance(x[None])[0]
        assert clearance - near.grid.error_bound - 1e-6 <= fast <= clearance + 1e-6
        assert near.scene_bound(x[None])[0] <= clearance
        np.testing.assert_allclose(tip, [TIP_R * math.cos(yaw), TIP_R * math.sin(yaw), TIP_Z], atol=1e-6)
        moved = np.array([TIP_R * math.cos(yaw), TIP_R * math.sin(yaw), TIP_Z]) + SHIFT
        primitives = [solid for solid in far.obstacles.solids if solid.kind != "mesh"]
        assert min(solid.signed_distance(moved[None])[0] for solid in primitives) == pytest.approx(analytic, abs=1e-9)
        read = float(far.grid(torch.as_tensor(moved[:, None])))
        assert analytic - far.grid.error_bound <= read <= analytic + 1e-9


def test_a_planning_scene_mesh_collides_through_fcl_and_the_grid(scene):
    """The crate (a shape_msgs/Mesh) holds link3 at joint1 = 3.1 in scene 1 only: fcl says so, the grid's
    distance is negative there, and the exact bound falls back to the grid (meshes have no closed form)."""
    near, far = scene.envs
    x = scene.robot.normalised(np.array([3.1, 0.0, 0.0]))[None]
    assert near.is_free(x).tolist() == [True] and far.is_free(x).tolist() == [False]
    assert far.clearance(x)[0] <= 0 < near.clearance(x)[0]
    assert far.scene_distance(x)[0] < 0 and not far.obstacles.analytic
    assert far.scene_bound(x)[0] <= 0
    assert len(near.obstacles.centers) == 0 and len(near.obstacles.solids) == 3   # all three rotated or round


def test_the_fast_distance_and_the_bound_stay_below_fcl_on_random_configurations(scene):
    """In both scenes (rotated primitives; with the mesh too): the labels' distance and the balls' bound
    are below fcl's clearance, fcl's collision test agrees with its distance, and ``is_free`` (balls, then
    fcl) gives fcl's verdicts."""
    q = np.random.default_rng(4).uniform(-0.5, 0.5, size=(300, 3))
    for env in scene.envs:
        exact = env.clearance(q)
        free = exact > 0
        assert 0.2 < free.mean() < 0.98
        assert (env.scene_distance(q)[free] <= exact[free] + 1e-5).all()
        assert (env.scene_bound(q)[free] <= exact[free]).all()
        assert np.array_equal(env.exact.is_free(q), free) and np.array_equal(env.is_free(q), free)


def test_the_balls_cover_a_cylinder_link_not_only_its_prism(scene):
    """link1 is a URDF cylinder (radius 0.04, length 0.3, centred 0.15 up): every point of the true
    cylinder's surface, which fcl tests, lies in one of link1's covering balls."""
    balls = scene.envs[0].balls
    start = sum(balls.counts[: balls.links.index("link1")])
    centers = balls.centers[start : start + balls.counts[balls.links.index("link1")]].double().numpy()
    radii = balls.radii[start : start + len(centers)].double().numpy()
    angle, height = np.meshgrid(np.linspace(0, 2 * math.pi, 720), np.linspace(0, 0.3, 31))
    side = np.stack([0.04 * np.cos(angle), 0.04 * np.sin(angle), height], -1).reshape(-1, 3)
    reach = (np.linalg.norm(side[:, None] - centers[None], axis=-1) - radii).min(1)
    assert reach.max() <= 1e-9


def test_the_grids_of_rotated_solids_and_meshes_are_cached(world, scene, tmp_path):
    """Both scenes' grids are written to the cache and read back the same."""
    first = load_scene_file(world, tmp_path / "cache")
    assert len(list((tmp_path / "cache").glob("arm-grid-*.npz"))) == 2
    again = load_scene_file(world, tmp_path / "cache")
    for a, b, c in zip(scene.envs, first.envs, again.envs):
        assert torch.equal(a.grid.values, b.grid.values) and torch.equal(b.grid.values, c.grid.values)


def test_a_quaternion_of_any_finite_size_is_normalised():
    """MoveIt normalises an orientation; so does the reader, without overflow (1e308s) or underflow."""
    from pnmp.scenes.moveit import pose_of

    half_turn_z = np.diag([-1.0, -1.0, 1.0])
    for scale in (1e308, 1.0, 1e-310):
        pose = pose_of({"position": [0.1, 0.0, 0.0], "orientation": [0.0, 0.0, scale, 0.0]}, "pose")
        np.testing.assert_allclose(pose[:3, :3], half_turn_z, atol=1e-12)
    even = pose_of({"orientation": [1e308] * 4}, "pose")[:3, :3]   # a third of a turn about (1, 1, 1)
    np.testing.assert_allclose(even, [[0, 0, 1], [1, 0, 0], [0, 1, 0]], atol=1e-12)


def test_requests_give_the_queries_and_report_the_invalid_ones(scene, world):
    """request0000 (env 0) is a query at its joint values (the finger's ignored); request0001 starts with
    link3 inside the crate of env 1: reported, not planned."""
    user = load_queries(world.parent / "queries.json", scene)
    arm = scene.robot
    np.testing.assert_allclose(arm.joints(user.queries["starts"]), [[1.0, -0.6, 0.4]], atol=1e-12)
    np.testing.assert_allclose(arm.joints(user.queries["goals"]), [[-1.0, -0.4, 0.8]], atol=1e-12)
    assert user.queries["env"].tolist() == [0]
    assert user.invalid == ["query 1 (requests/request0001.yaml, env 1): start in collision"]


def test_a_request_names_the_whole_robot_and_its_fixed_joints_must_match(world, tmp_path):
    """MoveIt writes every joint of the robot: a fixed URDF joint and a mimic joint are ignored, a joint of
    the chain that the scene holds fixed must be at the scene's value, and a planned one is taken."""
    from pnmp.planning.moveit_requests import read_request

    spec = RobotSpec(urdf="robot/arm3_description/urdf/arm3.urdf", joints=["joint1", "joint2"], fixed_joints={"joint3": 0.5})
    arm = load_arm(spec, world.parent)
    request = _request([1.0, -0.6, 0.5], [-1.0, -0.4, 0.5]) | {"group_name": ""}
    request["start_state"]["joint_state"]["name"].append("tool_joint")   # fixed in the URDF: no value of its own
    request["start_state"]["joint_state"]["position"].append(0.3)
    path = tmp_path / "request.yaml"
    path.write_text(yaml.safe_dump(request))
    start, goal = read_request(path, arm)
    np.testing.assert_allclose(start, [1.0, -0.6])
    np.testing.assert_allclose(goal, [-1.0, -0.4])
    request["start_state"]["joint_state"]["position"][2] = 0.4   # joint3, which the scene holds at 0.5
    path.write_text(yaml.safe_dump(request))
    with pytest.raises(PnmpError, match=r"start_state.joint_state.name.2: joint 'joint3' at 0.4, where the scene "
                                        r"holds it at 0.5 \(robot.fixed_joints"):
        read_request(path, arm)


def test_what_the_urdf_parser_ignores_is_one_note_line(tmp_path, capsys):
    """Unknown URDF attributes (a typo in an inertia, a material's extra) are listed in one line that the
    stage prints once, not one line each from pytorch-kinematics' parser."""
    scene_file = write_world(tmp_path / "world")
    urdf = scene_file.parent / "robot" / "arm3_description" / "urdf" / "arm3.urdf"
    urdf.write_text(urdf.read_text().replace('<link name="link1">', '<link name="link1"><inertial><mass value="1"/>'
                    '<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1" izy="0"/></inertial><visual><geometry>'
                    '<box size="1 1 1"/></geometry><material name="red" shade="1"/></visual>'))
    arm = load_arm(RobotSpec(urdf=str(urdf)), Path("."))
    assert capsys.readouterr().err == ""
    assert arm.ignored == f"{urdf}: the URDF parser ignored 2 unknown entries (attributes izy, shade)"
    result = CliRunner().invoke(app, ["sample", "--scene", str(scene_file), "--preset", "smoke"])
    assert result.exit_code == 0, result.output
    assert [line for line in result.stderr.splitlines() if "izy" in line] == [f"note: {arm.ignored}"]


def test_a_trajectory_reads_back_as_written(tmp_path):
    timed = timed_polyline(np.array([[0.0, 0.0, 0.0], [0.5, -0.25, 0.0], [0.5, 0.75, 1.0]]),
                             Limits(np.array([0.5, 1.0, 1.0]), np.array([2.0, 2.0, 4.0])), step=0.05)
    trajectory = joint_trajectory(["a", "b", "c"], timed)
    for name in ("t.json", "t.yaml"):
        write_trajectory(tmp_path / name, trajectory)
        names, back = read_trajectory(tmp_path / name)
        assert names == ["a", "b", "c"]
        np.testing.assert_allclose(back.times, timed.times, atol=1e-9)
        for got, wrote in ((back.positions, timed.positions), (back.velocities, timed.velocities),
                           (back.accelerations, timed.accelerations)):
            np.testing.assert_array_equal(got, wrote)
    assert yaml.safe_load((tmp_path / "t.yaml").read_text()) == json.loads((tmp_path / "t.json").read_text())


def _ok(result) -> None:
    assert result.exit_code == 0, result.output


@pytest.mark.slow
def test_sample_label_train_evaluate_and_plan_on_the_moveit_world(world, tmp_path):
    """The stages at the smoke preset on the MoveIt scene file, the held-out queries filtered by
    RRT-Connect; evaluate plans the valid request and counts the invalid one apart; ``plan --request --out`` writes the path as a trajectory of the planned joints."""
    runner = CliRunner()
    for stage in ("sample", "label", "train"):
        _ok(runner.invoke(app, [stage, "--scene", str(world), "--preset", "smoke"]))
    _ok(runner.invoke(app, ["queries", "--scene", str(world), "--preset", "smoke", "--set", "evaluate.queries_per_env=1",
                            "--set", "evaluate.feasible.enabled=true"]))   # the held-out queries RRT-Connect connects
    held_out = json.loads((tmp_path / "metrics" / "arm3" / "queries.json").read_text())
    assert held_out["n_queries"] == 2 and held_out["settings"]["witness"] == "rrt_connect"
    result = runner.invoke(app, ["evaluate", "--scene", str(world), "--preset", "smoke",
                                 "--queries", str(world.parent / "queries.json")])
    _ok(result)
    assert "invalid, not planned: query 1 (requests/request0001.yaml, env 1): start in collision" in result.output
    metrics = json.loads((tmp_path / "metrics" / "arm3" / "pntfields@queries.json").read_text())
    assert metrics["n_queries"] == 1 and metrics["n_queries_invalid"] == 1
    assert metrics["invalid_queries"] == ["query 1 (requests/request0001.yaml, env 1): start in collision"]

    arm = load_scene_file(world).robot
    out, request = tmp_path / "path.yaml", str(world.parent / "requests" / "request0000.yaml")
    both = runner.invoke(app, ["plan", "--scene", str(world), "--preset", "smoke", "--request", request, "--start", "0,0,0"])
    assert both.exit_code == 2 and "--start and --goal, or --request" in both.output
    result = runner.invoke(app, ["plan", "--scene", str(world), "--preset", "smoke", "--out", str(out),
                                 "--request", request, "--set", "evaluate.planner.join.straight_first=true"])
    _ok(result)
    planned = json.loads(result.output.splitlines()[-1])
    assert planned["success"] and planned["trajectory"] == str(out)
    names, timed = read_trajectory(out)
    assert names == ["joint1", "joint2", "joint3"]
    np.testing.assert_allclose(timed.positions[[0, -1]], [[1.0, -0.6, 0.4], [-1.0, -0.4, 0.8]], atol=1e-5)
    np.testing.assert_array_equal(timed.velocities[[0, -1]], 0)   # at rest at both ends
    # the URDF's <limit velocity="1"> on every joint, the scene's default acceleration limit (2 rad/s^2)
    assert timed.excess(Limits(np.ones(3), np.full(3, 2.0))) <= 1 + 1e-9 < timed.excess(Limits(np.ones(3), np.ones(3)))
    assert np.all(np.diff(timed.times) > 0) and np.abs(np.diff(timed.positions, axis=0)).max() <= 0.01 + 1e-9
    # the request's scaling factors scale the limits (0.5: half the speed, 0.25: a quarter the acceleration)
    scaled = tmp_path / "scaled.yaml"
    scaled.write_text(yaml.safe_dump(yaml.safe_load(Path(request).read_text())
                                     | {"max_velocity_scaling_factor": 0.5, "max_acceleration_scaling_factor": 0.25}))
    _ok(runner.invoke(app, ["plan", "--scene", str(world), "--preset", "smoke", "--out", str(out),
                            "--request", str(scaled), "--set", "evaluate.planner.join.straight_first=true"]))
    _, slow = read_trajectory(out)
    assert slow.excess(Limits(np.full(3, 0.5), np.full(3, 0.5))) <= 1 + 1e-9
    assert slow.times[-1] == pytest.approx(2 * timed.times[-1])   # both factors halve the time scale


def _broken(tmp_path: Path, file: str, old: str, new: str) -> Path:
    """The world with ``old`` replaced by ``new`` in one of its files."""
    scene = write_world(tmp_path / "broken")
    path = scene.parent / file
    assert old in path.read_text()
    path.write_text(path.read_text().replace(old, new))
    return scene


@pytest.mark.parametrize("file, old, new, needle", [
    ("robot/arm3_description/urdf/arm3.urdf", "package://arm3_description/", "package://arm9_description/",
     "arm3.urdf: link 'link3': package 'arm9_description' of 'package://arm9_description/meshes/link3.stl' not found"),
    ("robot/arm3_description/urdf/arm3.urdf", "meshes/link3.stl", "meshes/link4.stl", "link 'link3': mesh"),
    ("arm3.yaml", "group: arm,", "joints: [joint1, elbow, joint3],",
     "robot.joints: 'elbow' is not a moving joint of the chain"),
    ("arm3.yaml", "group: arm,", "joints: [joint1, finger_joint, joint3],", "'finger_joint' is a mimic joint"),
    ("robot/arm3_description/urdf/arm3.urdf", '"tool_joint" type="fixed"', '"tool_joint" type="floating"',
     "arm3.urdf: joint 'tool_joint': type 'floating' is not supported"),
    ("robot/arm3.srdf", 'link2="link2"', 'link2="link7"', "arm3.srdf: disable_collisions 0: 'link7' is not a link"),
    ("scenes/scene0000.yaml", "type: sphere", "type: cone",
     "scene0000.yaml: world.collision_objects.2 ('ball').primitives.0.type: unsupported primitive 'cone'"),
    ("scenes/scene0000.yaml", "name: scene0000", "name: scene0000\nlink_padding: [{link_name: link1, padding: 0.01}]",
     "scene0000.yaml: link_padding: {'link_name': 'link1', 'padding': 0.01}: a link padding other than 0 is not supported"),
    ("scenes/scene0000.yaml", "frame_id: world", "frame_id: camera_link",
     "world.collision_objects.2 ('ball').header.frame_id: 'camera_link' is not the robot's root frame"),
    ("arm3.yaml", "srdf: robot/arm3.srdf", "srdf: robot/nope.srdf", "nope.srdf: SRDF file not found"),
    ("robot/arm3.srdf", "<robot name", "<robot <name", "arm3.srdf: not valid XML"),
    ("arm3.yaml", "scene0001.yaml", "scene0009.yaml", "scene0009.yaml: file not found"),
    ("queries.json", "request0001.yaml", "request0009.yaml", "request0009.yaml: file not found"),
    ("requests/request0000.yaml", "- joint2", "- elbow", "request0000.yaml: start_state.joint_state.name.1: unknown joint 'elbow'"),
    ("requests/request0000.yaml", "joint_name: joint3", "joint_name: finger_joint",
     "request0000.yaml: goal_constraints.0.joint_constraints: no value for the planned joint 'joint3'"),
])
def test_bad_moveit_input_is_one_line_naming_the_file_and_element(tmp_path, file, old, new, needle):
    scene = _broken(tmp_path, file, old, new)
    args = ["sample", "--scene", str(scene), "--preset", "smoke"]
    if file.startswith("requests/") or file == "queries.json":
        args = ["evaluate", "--scene", str(scene), "--preset", "smoke", "--queries", str(scene.parent / "queries.json")]
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 2, result.output
    lines = result.output.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: ") and needle in lines[0], lines
