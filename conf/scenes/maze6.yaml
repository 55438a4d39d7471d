# Perfect 6 x 6 mazes (pnmp/scenes/generators/maze.py): 8 seeded environments, one model for all.
# Cells are 1/6 wide, walls 0.04 thick, so every corridor is 0.127 wide; d_max is under half of it.
# d_min is d_max / 100: detours here are longer than in maze4, and with a weaker d_min the S*-optimal path
# crosses walls instead (inside a wall the speed is d_min / d_max; FMM on these settings:
# docs/results.md#fmm-and-the-straight-line-on-the-mazes).
name: maze6
dim: 2
d_max: 0.03
d_min: 0.0003
generator:
  type: maze
  seed: 0
  n_envs: 8
  params: {cells: 6, wall: 0.04, outer_wall: true}
planner: {beta: 0.01, d_g: 0.015, max_iters: 1000}   # steps of 0.3 d_max, as demo2d's
presets:
  cpu:   # eight environments share one model: C3D's longer epochs; a field snapshot every 2 minutes
    train: {epochs: 160, steps_per_epoch: 10, alpha: {period_epochs: 56}, snapshot_every_s: 120}
    evaluate: {queries_per_env: 50}
  smoke:
    train: {snapshot_every_s: 1}
