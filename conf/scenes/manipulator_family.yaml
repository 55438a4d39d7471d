# A training family of cabinets moved before the UR5e: manipulator.yaml's cabinet generator with a wider
# pose range (its front plane, bottom and lateral centre drawn per world), as many as n_envs. An
# environment-conditioned model (model.environment: local_distance: the robot's clearance at joint-space
# offsets) trained here plans before cabinets it has not seen (manipulator_unseen.yaml: another seed).
name: manipulator_family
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
  n_envs: 8                     # the number of training cabinets
  # a door on every other cabinet; the number of shelves drawn from these; metres: the ranges of the front
  # plane's distance from the base (x), the bottom's height (z) and the centre's lateral offset (y)
  params: {doors: [false, true], shelves: [2, 3], front: [0.28, 0.45], bottom: [-0.2, 0.0], lateral: [-0.2, 0.2]}
presets:
  quick:
    evaluate: {queries_per_env: 10}
