# Ablation: P-NTFields trained on the ground-truth speed from the start (alpha = 1 throughout).
name: pntfields_no_schedule
loss: pntfields
viscosity: 1.0e-3
description: P-NTFields ablation without progressive speed scheduling
overrides:
  train: {alpha: {schedule: constant, final: 1.0}}
