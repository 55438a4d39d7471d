# The published settings (Ni & Qureshi, RSS 2023), for a GPU: ~10^9 pair evaluations.
# Several GPUs: --set train.devices=4 --set train.strategy=ddp (each rank takes every 4th batch).
data: {pairs_per_env: 1000000, seed: 0}
model: {fourier_features: 128, encoder_width: 128, encoder_blocks: 2, generator_blocks: 3}
train:
  epochs: 10000
  steps_per_epoch: 48
  batch_size: 10000
  alpha: {period_epochs: 4000}
  spike: {eta: 1.5, max_retries: 5}
  field_images_every: 500
  accelerator: auto
evaluate: {queries_per_env: 100, single_query_samples: 50}
baselines:
  fmm: {grid_3d: 129}
