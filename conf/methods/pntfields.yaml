# P-NTFields: viscosity-regularised Eikonal loss with progressive speed scheduling.
name: pntfields
loss: pntfields
viscosity: 1.0e-3
description: P-NTFields (Ni & Qureshi, RSS 2023)
