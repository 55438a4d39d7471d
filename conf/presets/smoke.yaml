# Seconds, not minutes: for tests and for checking that a pipeline runs at all.
data: {pairs_per_env: 2000, seed: 0}
model: {fourier_features: 16, encoder_width: 32, encoder_blocks: 1, generator_blocks: 1}
train:
  epochs: 4
  steps_per_epoch: 4
  batch_size: 256
  alpha: {period_epochs: 2}
  field_images_every: 4   # the last epoch's picture only
evaluate:
  queries_per_env: 10
  single_query_samples: 2
  plot_queries: 6
  feasible: {time_limit: 0.5, workers: 1}   # witness budget per candidate; in this process, none to start
baselines:
  rrt_star: {time_limit: 0.2}
  rrt_connect: {time_limit: 0.5}
  prm_star: {roadmap_time: 0.2, time_limit: 0.5}
  fmm: {grid_2d: 65, grid_3d: 33}
supervised: {sources_per_env: 4, pairs_per_source: 200}
field_error: {sources_per_env: 2, points_per_source: 200}
# What a scene with a robot changes at this preset, beside the robot defaults' rules (docs/reference.md,
# "What a robot gets"): the first candidates, unfiltered, since a witness path is an exact collision test at
# every robot.path_step_rad
robot:
  evaluate: {feasible: {enabled: false}}
methods:   # per method type, over its method file (a robot's rules and the scene's methods.<type> come after)
  bellman: {speed_grid: 65536, roadmap_nodes: 512}   # S* grid nodes and roadmap nodes per environment
