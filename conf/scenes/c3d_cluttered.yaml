# Unseen worlds more cluttered than c3d_family's: 20 boxes instead of 10 (sides 5 or 10 in a [-20, 20]^3
# world, divided by 40), from a seed no family uses. Plan here with `pnmp evaluate --model PATH`.
name: c3d_cluttered
dim: 3
d_max: 0.1    # the clearance at which the speed saturates
d_min: 0.01   # the speed's floor, inside boxes too
generator:
  type: random_boxes
  seed: 2      # c3d and c3d_family draw from seed 0, c3d_unseen from 1
  n_envs: 20
  params: {n_boxes: 20, sides: [5.0, 10.0], world_half: 20.0}   # boxes per environment, side lengths, the world's half-width
planner: {beta: 0.03, d_g: 0.06, max_iters: 400, step: {rule: free_segment, length: 0.2}}   # steps of 0.2 S along free segments, else 0.03 S
presets:
  quick:
    evaluate: {queries_per_env: 10}   # 200 queries in all
