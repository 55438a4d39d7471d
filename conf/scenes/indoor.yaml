# Indoor floor plans (a stand-in for the paper's Gibson scans): two seeded buildings of 10 x 8 x 2.6 m,
# rooms split by walls with door gaps, furniture along the walls; one model for both (docs/reference.md,
# "Indoor scenes and your own mesh").
name: indoor
dim: 3
d_max: 0.041666667   # 1/24 (0.44 m): the clearance at which the speed saturates
# no d_min: the speed check chooses one (pnmp/scenes/speed_check.py)
generator:
  type: floor_plan
  seed: 0
  n_envs: 2
  # metres: the building's inside, wall thickness, door width, a room's smallest side; levels of splitting;
  # furniture boxes per room; squash_axes false: one scale for all axes
  params: {size: [10.0, 8.0, 2.6], wall: 0.25, door: 1.0, min_room: 2.5, splits: 2, furniture_per_room: 2,
           squash_axes: false}
planner: {beta: 0.03, d_g: 0.06, max_iters: 400}
plan_view_z: 0.0     # the top view of paths cuts the building at this height (mid-height, 1.3 m)
presets:   # goal_min_distance: goals with d(goal) <= this (deeper than d_max in the solid surroundings) are redrawn
  cpu:     # 10 steps an epoch, 500 queries per environment
    data: {goal_min_distance: -0.041666667}
    model: {fourier_std: 0.5}   # the Fourier features' std, as in 3-D scenes
    train: {epochs: 160, steps_per_epoch: 10, alpha: {period_epochs: 56}}
    evaluate: {queries_per_env: 500}
  smoke:
    data: {goal_min_distance: -0.041666667}
  paper:
    data: {goal_min_distance: -0.041666667}
