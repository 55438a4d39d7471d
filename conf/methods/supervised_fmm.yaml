# The P-NTFields network regressed on FMM travel times (the paper's IEF3D row, without its point-cloud
# encoder): what expert data costs. Its data come from the fmm_data stage.
name: supervised_fmm
loss: supervised_fmm
viscosity: 0.0
description: Supervised on FMM travel times (IEF3D-style, no point-cloud encoder)
overrides:
  train: {alpha: {schedule: constant, final: 1.0}}
