# Unseen C3D-like worlds: c3d_family's generator with another seed, so none of its environments is one a
# family model trained on. Plan here with `pnmp evaluate --scene c3d_unseen --model PATH`.
name: c3d_unseen
dim: 3
d_max: 0.1    # the clearance at which the speed saturates
d_min: 0.01   # the speed's floor, inside boxes too
generator:
  type: random_boxes
  seed: 1      # c3d and c3d_family draw from seed 0
  n_envs: 100  # the unseen worlds: each draws its own queries, so the first 50 are those of a 50-world set
  params: {n_boxes: 10, sides: [5.0, 10.0], world_half: 20.0}   # boxes per environment, side lengths, the world's half-width
planner: {beta: 0.03, d_g: 0.06, max_iters: 400, step: {rule: free_segment, length: 0.2}}   # steps of 0.2 S along free segments, else 0.03 S
presets:
  quick:
    model: {fourier_std: 0.5}   # c3d_family's: a model trained here (from scratch or --init-from) is a family model's network
    data: {pairs_per_env: 12500}   # c3d_family's pairs per world, for a training here (adaptation)
    evaluate: {queries_per_env: 10}   # 1,000 queries in all
