# The P-NTFields network regressed on FMM travel times (the paper's IEF3D row, without its point-cloud
# encoder): what expert data costs. Its data come from the fmm_data stage.
name: supervised_fmm
type: supervised_fmm
label: supervised on FMM times
overrides:
  train: {alpha: {schedule: constant, final: 1.0}}
