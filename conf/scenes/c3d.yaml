# C3D: 8 environments of 10 random boxes (sides 5 or 10 in a [-20, 20]^3 world, divided by 40).
name: c3d
dim: 3
d_max: 0.1    # the clearance at which the speed saturates
d_min: 0.01   # the speed's floor, inside boxes too
generator:
  type: random_boxes
  seed: 0
  n_envs: 8
  params: {n_boxes: 10, sides: [5.0, 10.0], world_half: 20.0}   # boxes per environment, side lengths, the world's half-width
planner: {beta: 0.03, d_g: 0.06, max_iters: 400, step: {rule: free_segment, length: 0.2}}   # steps of 0.2 S along free segments, else 0.03 S
presets:
  cpu:   # eight environments share one model: 10 steps an epoch, 100 queries per environment
    model: {fourier_std: 0.5}   # the Fourier features' std in 3-D
    train: {epochs: 160, steps_per_epoch: 10, alpha: {period_epochs: 56}}
    evaluate: {queries_per_env: 100}
  quick:   # 25 queries per environment: 200 in all, as demo2d
    model: {fourier_std: 0.5}
    evaluate: {queries_per_env: 25}
