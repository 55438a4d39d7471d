# The default `dvc repro` (params.yaml): every method on demo2d and C3D in under half an hour on a 2-core CPU.
# The cpu preset's network, batch and schedule shape, with a quarter of its training steps.
data: {pairs_per_env: 50000, seed: 0}
model: {fourier_features: 64, fourier_std: 1.0, encoder_width: 64, encoder_blocks: 2, generator_blocks: 3}
train:
  epochs: 30
  steps_per_epoch: 5
  batch_size: 2000
  lr_decay_fraction: 0.2
  alpha: {period_epochs: 10, final: 0.9}
  viscosity_scale: 10.0
  spike: {max_rollbacks: 10}   # at most 10 epochs added by rollbacks, so a run's length is bounded
  field_images_every: 15
evaluate: {queries_per_env: 200, single_query_samples: 100000}   # every query also timed alone
baselines:
  rrt_connect: {time_limit: 2.0}
supervised: {sources_per_env: 48, pairs_per_source: 2000}
