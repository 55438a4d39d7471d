# P-NTFields: viscosity-regularised Eikonal loss with progressive speed scheduling.
name: pntfields
type: pntfields
label: P-NTFields
viscosity: 1.0e-3
