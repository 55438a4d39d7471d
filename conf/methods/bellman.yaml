# Fitted value iteration: the time field regressed on its own Bellman targets (pnmp/model/bellman.py),
# T(q, g) = min_q' [c(q, q') + T(q', g)] with the segment cost c read from the scene's speed S*, at steps
# of 0.1 and 0.3 along 8 spread directions; no Eikonal residual, so no derivatives of the network in
# training. Its planner steps by the same rule (lookahead on c + T, pnmp/planning/planner.py).
name: bellman
loss: bellman
viscosity: 0.0
bellman: {steps: [0.1, 0.3], directions: 8, greedy: false, piece_length: 0.02}
description: Bellman targets on S* (fitted value iteration) + lookahead planner
overrides:
  train: {alpha: {schedule: constant, final: 1.0}}
  evaluate:
    planner: {checked: true, connect_every: 5, stall_window: 50, stall_jump: 15, lookahead_directions: 8}
