# Seconds, not minutes: for tests and for checking that a pipeline runs at all.
data: {pairs_per_env: 2000, seed: 0}
model: {fourier_features: 16, encoder_width: 32, encoder_blocks: 1, generator_blocks: 1}
train:
  epochs: 4
  steps_per_epoch: 4
  batch_size: 256
  alpha: {period_epochs: 2}
  field_images_every: 2
evaluate: {queries_per_env: 10, single_query_samples: 2, plot_queries: 6}
