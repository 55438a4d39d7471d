# Fitted value iteration: the time field regressed on its own Bellman targets, each kept within a roadmap's
# bounds, and a planner stepping by the same rule (pnmp/methods/bellman.py; how it works: docs/reference.md,
# "Where detours are long: bellman").
name: bellman
type: bellman
label: Bellman (fitted value iteration)
steps: [0.1, 0.3]        # lengths of a target's candidate steps, in configuration-space units
directions: 8            # spread directions tried at each step length, besides the step towards the goal
piece_length: 0.02       # longest piece of a step at which S* is read for the step's cost
reuse: 16                # training steps each target is fitted for (a step computes targets for 1/reuse of its batch)
horizon: 4               # h-step returns: h - 1 greedy steps before the one-step minimum
speed_grid: auto         # S* read from a grid of at most this many nodes per environment; null: the scene's
                         # distance; auto: 2097152 for a point robot, null for a robot
roadmap_nodes: auto      # free configurations per environment in the roadmap that bounds each target; null:
                         # none; auto: 4096 for a point robot, null for a robot
roadmap_neighbours: 16   # nearest nodes each roadmap node is joined to
# the planner (keys as a scene's `planner`): beta, the shortest step (a multiple of S); d_g, the distance at
# which the ends are joined; lookahead_directions, spread steps compared by c + T; lookahead_pieces, pieces of
# a step's cost; free_steps, candidates along free segments only; checked, joins through free segments only;
# connect_every, iterations between line-of-sight tests; stall_window, iterations without closing by beta
# before a restart; stall_jump, a restart's jump in steps; free_beta, the gradient step of free_beta S tried
# first where its segment is free (null: every step the lookahead's)
planner: {beta: 0.1, d_g: 0.15, lookahead_directions: 8, lookahead_pieces: 5, free_steps: true, checked: true,
          connect_every: 5, stall_window: 50, stall_jump: 1.5, free_beta: 0.2}
overrides:
  train: {alpha: {schedule: constant, final: 1.0}}   # trained on S* itself (alpha = 1) from the first epoch
