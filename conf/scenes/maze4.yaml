# Perfect 4 x 4 mazes (pnmp/scenes/generators/maze.py): 8 seeded environments, one model for all; cells are
# 0.25 wide, so every corridor is 0.21 wide (docs/reference.md, "Mazes and success rate against training time").
name: maze4
dim: 2
d_max: 0.05          # the clearance at which the speed saturates
d_min: 0.001         # the speed's floor (d_max / 50), inside walls too
speed_check: false   # d_min as set, unchecked
generator:
  type: maze
  seed: 0
  n_envs: 8
  params: {cells: 4, wall: 0.04, outer_wall: true}   # cells per side, wall thickness, a wall round the maze
planner: {beta: 0.015, d_g: 0.025, max_iters: 600}   # steps of 0.3 d_max
presets:
  cpu:   # 10 steps an epoch for the eight environments; a field snapshot every 2 minutes of training
    train: {epochs: 160, steps_per_epoch: 10, alpha: {period_epochs: 56}, snapshot_every_s: 120}
    evaluate: {queries_per_env: 50}
  smoke:
    train: {snapshot_every_s: 1}
