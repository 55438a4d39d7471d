# Fitted value iteration: the time field regressed on its own Bellman targets (pnmp/methods/bellman.py),
# 4-step returns: three greedy steps q_j -> argmin_q' c(q_j, q') + T(q', g), then
# min_q' [c(q_3, q') + T(q', g)], each step of 0.1 or 0.3 towards g or along 8 spread directions, the
# segment cost c read from the scene's speed S* in pieces of at most 0.02; no Eikonal residual, so no
# derivatives of the network in training. A step computes targets for a sixteenth of the batch and fits
# the last 16 steps' targets (reuse). S* is read from a grid of 2^21 nodes per environment (2-D: 1448^2;
# 3-D: 128^3; where the scene's distance is slow to build a grid from, --set method.speed_grid=null reads
# the distance itself). Its planner steps by the same rule (lookahead on c + T, pnmp/planning/planner.py).
name: bellman
type: bellman
label: Bellman (fitted value iteration)
steps: [0.1, 0.3]
directions: 8
piece_length: 0.02
reuse: 16
horizon: 4
speed_grid: 2097152
planner: {checked: true, connect_every: 5, stall_window: 50, stall_jump: 15, lookahead_directions: 8}
overrides:
  train: {alpha: {schedule: constant, final: 1.0}}
