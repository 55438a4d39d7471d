# A laptop: a 2-core CPU, minutes per scene. The paper's schedule compressed about 100x.
# Short epochs keep alpha's step per epoch small, so the spike guard compares like with like.
data: {pairs_per_env: 100000, seed: 0}
model: {fourier_features: 128, encoder_width: 128, encoder_blocks: 2, generator_blocks: 3}
train:
  epochs: 160
  steps_per_epoch: 5
  batch_size: 2000
  alpha: {period_epochs: 56}
  field_images_every: 40
evaluate: {queries_per_env: 100, single_query_samples: 20}
