# bellman's training (conf/methods/bellman.yaml: fitted value iteration, targets within a roadmap's bounds)
# of an environment-conditioned field (model.environment: local_distance), planned by the scene's gradient
# planner: the field plans, without bellman's lookahead, which solves box worlds by itself (docs/reference.md,
# "Planning in unseen worlds"). Train on a family, then
# `pnmp evaluate --scene NEW --method bellman_local --model models/<family>/bellman_local/model.pt`.
name: bellman_local
type: bellman
label: Bellman, local distance features
steps: [0.1, 0.3]        # lengths of a target's candidate steps, in configuration-space units
directions: 8            # spread directions tried at each step length, besides the step towards the goal
piece_length: 0.02       # longest piece of a step at which S* is read for the step's cost
reuse: 16                # training steps each target is fitted for
horizon: 4               # h-step returns: h - 1 greedy steps before the one-step minimum
speed_grid: auto         # S* read from a grid (auto: 2097152 nodes per environment for a point robot)
roadmap_nodes: 1024      # free configurations per world in the roadmap bounding each target (its all-pairs
                         # table holds 32 worlds of 1024 in 2 GiB)
roadmap_neighbours: 16   # nearest nodes each roadmap node is joined to
# no planner: the scene's (the gradient planner)
overrides:
  model: {environment: local_distance}
  train: {alpha: {schedule: constant, final: 1.0}}   # trained on S* itself (alpha = 1) from the first epoch
