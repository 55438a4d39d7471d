# A training family of C3D-like worlds: environments drawn as C3D draws them (10 boxes, sides 5 or 10 in a
# [-20, 20]^3 world, divided by 40), as many as n_envs. Its first 8 are C3D's (the same seed sequence).
# An environment-conditioned model (model.environment) trained here plans in worlds it has not seen
# (c3d_unseen.yaml: the same generator, another seed).
name: c3d_family
dim: 3
d_max: 0.1    # the clearance at which the speed saturates
d_min: 0.01   # the speed's floor, inside boxes too
generator:
  type: random_boxes
  seed: 0
  n_envs: 32   # the number of training environments
  params: {n_boxes: 10, sides: [5.0, 10.0], world_half: 20.0}   # boxes per environment, side lengths, the world's half-width
planner: {beta: 0.03, d_g: 0.06, max_iters: 400, step: {rule: free_segment, length: 0.2}}   # steps of 0.2 S along free segments, else 0.03 S
presets:
  quick:
    model: {fourier_std: 0.5}   # the Fourier features' std in 3-D
    data: {pairs_per_env: 12500}   # a quarter of the preset's pairs per environment: as many pairs in all as 8 environments
    evaluate: {queries_per_env: 10}
