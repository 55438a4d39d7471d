# Fitted value iteration: the time field regressed on its own Bellman targets, each kept within a roadmap's
# bounds, and a planner stepping by the same rule (pnmp/methods/bellman/; how it works: docs/reference.md,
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
# the planner (keys as a scene's `planner`, docs/reference.md "How the neural planner answers a query"):
# beta, the shortest step (a multiple of S); d_g, the distance at which the ends are joined
planner:
  beta: 0.1
  d_g: 0.15
  # each end first tries the gradient step of length S (free_segment) and where its segment is not free
  # takes the lookahead's (pnmp/methods/bellman/lookahead_step.py): the best by c + T of the step towards
  # the other end and of `directions` spread ones, a step's cost read at `pieces` pieces, only candidates
  # along free segments (free_only)
  step: {rule: free_segment, length: 0.2, fallback: {rule: lookahead, directions: 8, pieces: 5, free_only: true}}
  join: {checked: true, line_of_sight_every: 5}   # joins through free segments only; line of sight every 5 iterations
  restart: {window: 50, jump: 1.5}   # iterations without the ends closing by beta before a restart; its jump in steps
overrides:
  train: {alpha: {schedule: constant, final: 1.0}}   # trained on S* itself (alpha = 1) from the first epoch
