# A UR5e (airo-models ships its URDF and collision meshes) reaching into two seeded cabinets with thin
# shelves, the second with a closed door over half its front. The C-space is the arm's six joints,
# theta = 2 pi x for x in [-0.5, 0.5]^6; distances are in metres.
name: manipulator
dim: 6
robot:
  urdf: airo-models:ur5e        # or a path to any URDF
  end_link: tool0
  surface_points: 640           # on all links, for the fast labelling distance
  allowed_collisions:           # as the UR5e's MoveIt SRDF: wrist 2 always lies between these two
    - [wrist_1_link, wrist_3_link]
  sdf_resolution: 0.005         # metres, the grid of the cabinet's signed distance
  path_step_rad: 0.01           # the success check tests paths every 0.01 rad of any joint
d_max: 0.041666666666666664     # 1/24 m, as in the paper; d_min = d_max / 10
generator:
  type: cabinet
  seed: 0
  n_envs: 2
  params: {doors: [false, true], shelves: [2, 3]}
planner: {beta: 0.02, d_g: 0.04, max_iters: 500}
presets:
  cpu:
    evaluate: {queries_per_env: 100}
