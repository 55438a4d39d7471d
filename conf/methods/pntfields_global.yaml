# P-NTFields conditioned on a global code of the environment's distance grid (a small CNN).
name: pntfields_global
type: pntfields
label: P-NTFields, global CNN code
viscosity: 1.0e-3
overrides:
  model: {environment: global_code}
