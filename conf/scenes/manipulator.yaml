# A UR5e reaching into two seeded cabinets with thin shelves, the second with a closed door over half its
# front, planned in its six joints, theta = 2 pi x for x in [-0.5, 0.5]^6; distances in metres
# (docs/reference.md, "Manipulator (UR5e)").
name: manipulator
dim: 6
robot:
  urdf: airo-models:ur5e        # the airo-models wheel's URDF and collision meshes, or a path to any URDF
  end_link: tool0               # the chain from the root to this link
  allowed_collisions:           # link pairs never checked, besides adjacent ones
    - [wrist_1_link, wrist_3_link]
  sdf_resolution: 0.005         # metres, the grid of the cabinet's signed distance
  path_step_rad: 0.01           # radians: the largest joint motion between the success check's tests
d_max: 0.041666666666666664     # metres (1/24): the clearance at which the speed saturates
generator:
  type: cabinet
  seed: 0
  n_envs: 2
  params: {doors: [false, true], shelves: [2, 3]}   # a door per environment; the number of shelves drawn from these
# everything else (the planner, bellman's planner, the data and the training at each preset) is the robot
# defaults' (docs/reference.md, "What a robot gets"); a field snapshot every 300 s of training at the cpu
# preset gives the arm's SR against training time (pnmp progress)
presets:
  cpu:
    train: {snapshot_every_s: 300}
