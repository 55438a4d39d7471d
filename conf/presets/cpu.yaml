# A laptop: a 2-core CPU, minutes per scene; about 1000x fewer pair evaluations than the paper (what the
# compression changes: docs/reference.md, "How the cpu preset compresses the paper").
data: {pairs_per_env: 100000, seed: 0}
model: {fourier_features: 64, fourier_std: 1.0, encoder_width: 64, encoder_blocks: 2, generator_blocks: 3}   # 136k parameters
train:
  epochs: 120
  steps_per_epoch: 5
  batch_size: 2000
  lr_decay_fraction: 0.2
  alpha: {period_epochs: 42, final: 0.9}   # alpha capped at 0.9 (the paper's final alpha: 1.07)
  viscosity_scale: 10.0                    # the methods' viscosity eps times this (1e-3 -> 1e-2)
  spike: {max_rollbacks: 40}   # at most 40 epochs added by rollbacks, so a run's length is bounded
  field_images_every: 40
evaluate: {queries_per_env: 200, single_query_samples: 100000}   # every query also timed alone
# Classical baselines at laptop budgets (the paper gives RRT* 10 s): conf/baselines/<name>.yaml's params.
baselines:
  rrt_star: {time_limit: 1.0}
  rrt_connect: {time_limit: 2.0}
  prm_star: {roadmap_time: 2.0, time_limit: 2.0}
supervised: {sources_per_env: 48, pairs_per_source: 2000}
