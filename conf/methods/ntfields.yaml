# NTFields (Ni & Qureshi, ICLR 2023): its L1 loss on square-root speed ratios, no viscosity, no
# progressive schedule, one network per environment.
name: ntfields
type: ntfields
label: NTFields (one network per environment)
overrides:
  model: {per_environment: true}
  train: {alpha: {schedule: constant, final: 1.0}}
