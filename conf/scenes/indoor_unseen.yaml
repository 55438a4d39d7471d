# Unseen floor plans: indoor_family's generator with another seed, so none of its buildings is one a family
# model trained on. Plan here with `pnmp evaluate --scene indoor_unseen --model PATH`.
name: indoor_unseen
dim: 3
d_max: 0.041666667   # 1/24 (0.44 m): the clearance at which the speed saturates
# no d_min: the speed check chooses one (pnmp/scenes/speed_check.py)
generator:
  type: floor_plan
  seed: 1              # indoor and indoor_family draw from seed 0
  n_envs: 10
  # metres: the building's inside, wall thickness, door width, a room's smallest side; levels of splitting;
  # furniture boxes per room; squash_axes false: one scale for all axes (1 m = 1/10.5 of the workspace)
  params: {size: [10.0, 8.0, 2.6], wall: 0.25, door: 1.0, min_room: 2.5, splits: 2, furniture_per_room: 2,
           squash_axes: false}
planner: {beta: 0.03, d_g: 0.06, max_iters: 400}
plan_view_z: 0.0     # the top view of paths cuts the building at this height (mid-height, 1.3 m)
presets:   # goal_min_distance: goals with d(goal) <= this (deeper than d_max in the solid surroundings) are redrawn
  quick:
    data: {goal_min_distance: -0.041666667}
    evaluate: {queries_per_env: 10}   # 100 queries in all
  smoke:
    data: {goal_min_distance: -0.041666667}
