# Ablation: P-NTFields without the Laplacian (viscosity) term.
name: pntfields_no_viscosity
loss: pntfields
viscosity: 0.0
description: P-NTFields ablation without viscosity
