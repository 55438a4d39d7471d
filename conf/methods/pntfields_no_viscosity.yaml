# Ablation: P-NTFields without the Laplacian (viscosity) term.
name: pntfields_no_viscosity
type: pntfields
label: P-NTFields without viscosity
viscosity: 0.0
