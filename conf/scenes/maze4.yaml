# Perfect 4 x 4 mazes (pnmp/scenes/generators/maze.py): 8 seeded environments, one model for all.
# Cells are 0.25 wide, walls 0.04 thick, so every corridor is 0.21 wide; d_max is under half of it, so the
# speed saturates in the middle of each corridor.
# d_min is d_max / 50, not the paper's d_max / 10: inside a wall the speed is d_min / d_max, not zero, and
# with d_max / 10 crossing a thin wall costs less time than a long detour, so the S*-optimal path goes
# through walls (FMM on these settings: docs/results.md#fmm-and-the-straight-line-on-the-mazes).
# speed_check: false keeps this hand-set d_min, which maze4's recorded results used: the speed check
# (pnmp/scenes/speed_check.py) finds the longest detours cheaper through a wall at d_max / 50 and accepts
# d_max / 100 (docs/results.md#the-speed-models-check-on-the-scenes).
name: maze4
dim: 2
d_max: 0.05
d_min: 0.001
speed_check: false
generator:
  type: maze
  seed: 0
  n_envs: 8
  params: {cells: 4, wall: 0.04, outer_wall: true}
planner: {beta: 0.015, d_g: 0.025, max_iters: 600}   # steps of 0.3 d_max, as demo2d's
presets:
  cpu:   # eight environments share one model: C3D's longer epochs; a field snapshot every 2 minutes
    train: {epochs: 160, steps_per_epoch: 10, alpha: {period_epochs: 56}, snapshot_every_s: 120}
    evaluate: {queries_per_env: 50}
  smoke:
    train: {snapshot_every_s: 1}
