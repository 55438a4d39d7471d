# P-NTFields with a temporal-difference (Bellman) term (pnmp/model/bellman.py), after TD-NTFields.
name: pntfields_td
loss: pntfields
viscosity: 1.0e-3
bellman: {weight: 1.0, steps: [0.1], directions: 2, piece_length: 0.02}
description: P-NTFields + Bellman term
