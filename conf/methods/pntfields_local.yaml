# P-NTFields conditioned on the environment's geometry: the network reads the scene's distance at fixed
# offsets around each end (model.environment: local_distance), so one model plans in worlds it was not
# trained on (`pnmp evaluate --scene NEW --model models/<family>/pntfields_local/model.pt`).
name: pntfields_local
type: pntfields
label: P-NTFields, local distance features
viscosity: 1.0e-3
overrides:
  model: {environment: local_distance}
