# Fitted value iteration: the time field regressed on its own Bellman targets (pnmp/methods/bellman.py),
# 4-step returns: three greedy steps q_j -> argmin_q' c(q_j, q') + T(q', g), then
# min_q' [c(q_3, q') + T(q', g)], each step of 0.1 or 0.3 towards g or along 8 spread directions, the
# segment cost c read from the scene's speed S* in pieces of at most 0.02; no Eikonal residual, so no
# derivatives of the network in training. A step computes targets for a sixteenth of the batch and fits
# the last 16 steps' targets (reuse). Each target is kept within [R / stretch, R] of a roadmap of 4096 free
# configurations per environment, each joined to its 16 nearest by S*-costed edges (R: the roadmap's
# Dijkstra travel time, an upper bound on T; stretch: the 95th percentile of the graph's own detour factor
# over its node pairs; pnmp/model/roadmap.py).
# S* is read from a grid of 2^21 nodes per environment (2-D: 1448^2; 3-D: 128^3; where the scene's distance
# is slow to build a grid from, --set method.speed_grid=null reads the distance itself).
# Its planner steps by the same rule (lookahead on c + T, pnmp/planning/planner.py) at the training's
# shortest step (beta 0.1: the scale at which the field was fitted to Bellman's equation), costing a step
# in pieces of the training's length (5 x 0.02), along free segments only (free_steps), joins the ends
# through free segments only (checked); a stalled pair jumps 1.5 steps. Each end first tries a gradient step
# of free_beta S (0.2 S) and takes the lookahead's step only where that step's segment is not free.
name: bellman
type: bellman
label: Bellman (fitted value iteration)
steps: [0.1, 0.3]
directions: 8
piece_length: 0.02
reuse: 16
horizon: 4
speed_grid: 2097152
roadmap_nodes: 4096
roadmap_neighbours: 16
planner: {beta: 0.1, d_g: 0.15, lookahead_directions: 8, lookahead_pieces: 5, free_steps: true, checked: true,
          connect_every: 5, stall_window: 50, stall_jump: 1.5, free_beta: 0.2}   # null: every step the lookahead's
overrides:
  train: {alpha: {schedule: constant, final: 1.0}}
