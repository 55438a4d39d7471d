# `bellman` conditioned on the environment's geometry: its fitted value iteration trains a field that reads
# the scene's distance around each end (model.environment: local_distance), so one model trained on a family
# plans in worlds it has not seen (`pnmp evaluate --scene c3d_unseen --model models/<family>/bellman_local/model.pt`).
# It plans with the scene's gradient planner, not `bellman`'s lookahead, so that the field alone plans (why:
# docs/reference.md, "Planning in unseen worlds").
name: bellman_local
type: bellman
label: Bellman, local distance features
steps: [0.1, 0.3]        # lengths of a target's candidate steps, in configuration-space units
directions: 8            # spread directions tried at each step length, besides the step towards the goal
piece_length: 0.02       # longest piece of a step at which S* is read for the step's cost
reuse: 16                # training steps each target is fitted for (a step computes targets for 1/reuse of its batch)
horizon: 4               # h-step returns: h - 1 greedy steps before the one-step minimum
speed_grid: auto         # S* read from a grid of at most this many nodes per environment; auto: 2097152 for a point robot
roadmap_nodes: auto      # free configurations per environment in the roadmap that bounds each target; auto: 4096 for
                         # a point robot, fewer in a family whose tables would pass 2 GiB (2048 at 128 worlds)
roadmap_neighbours: 16   # nearest nodes each roadmap node is joined to
overrides:
  train: {alpha: {schedule: constant, final: 1.0}}   # trained on S* itself (alpha = 1) from the first epoch
  model: {environment: local_distance}               # the field reads the distance grid around each end
