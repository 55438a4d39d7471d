# A training family of floor plans: buildings drawn as indoor.yaml draws them (10 x 8 x 2.6 m, walls with
# door gaps, furniture), as many as n_envs. An environment-conditioned model (model.environment) trained
# here plans in buildings it has not seen (indoor_unseen.yaml: the same generator, another seed).
name: indoor_family
dim: 3
d_max: 0.041666667   # 1/24 (0.44 m): the clearance at which the speed saturates
# no d_min: the speed check chooses one (pnmp/scenes/speed_check.py)
generator:
  type: floor_plan
  seed: 0              # its first 2 buildings are indoor.yaml's
  n_envs: 16           # the number of training buildings
  # metres: the building's inside, wall thickness, door width, a room's smallest side; levels of splitting;
  # furniture boxes per room; squash_axes false: one scale for all axes (1 m = 1/10.5 of the workspace)
  params: {size: [10.0, 8.0, 2.6], wall: 0.25, door: 1.0, min_room: 2.5, splits: 2, furniture_per_room: 2,
           squash_axes: false}
planner: {beta: 0.03, d_g: 0.06, max_iters: 400}
plan_view_z: 0.0     # the top view of paths cuts the building at this height (mid-height, 1.3 m)
presets:   # goal_min_distance: goals with d(goal) <= this (deeper than d_max in the solid surroundings) are redrawn
  quick:
    data: {goal_min_distance: -0.041666667, pairs_per_env: 12500}   # 12,500 pairs per building
    model: {fourier_std: 0.5, encoding: {grid: 64}}   # a 64^3 distance grid (spacing 0.016, 0.17 m): a wall is 0.024 thick
    evaluate: {queries_per_env: 10}
  smoke:
    data: {goal_min_distance: -0.041666667}
