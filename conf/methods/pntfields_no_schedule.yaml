# Ablation: P-NTFields trained on the ground-truth speed from the start (alpha = 1 throughout).
name: pntfields_no_schedule
type: pntfields
label: P-NTFields without scheduling
viscosity: 1.0e-3
overrides:
  train: {alpha: {schedule: constant, final: 1.0}}
