# A UR5e reaching into two seeded cabinets with thin shelves, the second with a closed door over half its
# front, planned in its six joints, theta = 2 pi x for x in [-0.5, 0.5]^6; distances in metres
# (docs/reference.md, "Manipulator (UR5e)").
name: manipulator
dim: 6
robot:
  urdf: airo-models:ur5e        # the airo-models wheel's URDF and collision meshes, or a path to any URDF
  end_link: tool0               # the chain from the root to this link
  allowed_collisions:           # link pairs never checked, besides adjacent ones
    - [wrist_1_link, wrist_3_link]
  sdf_resolution: 0.005         # metres, the grid of the cabinet's signed distance
  path_step_rad: 0.01           # radians: the largest joint motion between the success check's tests
d_max: 0.041666666666666664     # metres (1/24): the clearance at which the speed saturates
generator:
  type: cabinet
  seed: 0
  n_envs: 2
  params: {doors: [false, true], shelves: [2, 3]}   # a door per environment; the number of shelves drawn from these
# the planner's step and joins (keys: docs/reference.md, "How the neural planner answers a query"); no
# straight segment first, no line of sight; repair: the repairing planner's own row
planner: {beta: 0.02, d_g: 0.04, max_iters: 500, join: {straight_first: false, line_of_sight_every: 0},
          repair: {enabled: true}}
# bellman's planner on this scene: the scene's beta and d_g, 4 pieces per lookahead step's cost, its
# candidates without a segment test, restarts of 15 steps (its S* grid and roadmap are off for a robot by default)
methods:
  bellman: {planner: {beta: 0.02, d_g: 0.04, step: {fallback: {pieces: 4, free_only: false}}, restart: {jump: 15}}}
presets:
  smoke:
    data: {candidate_batch: 20000}     # configurations drawn per batch while sampling
    train: {field_images_every: 100}   # epochs between field pictures: one, at the end
    # feasible.enabled false: the first candidates, unfiltered
    evaluate: {queries_per_env: 4, single_query_samples: 1, plot_queries: 2, feasible: {enabled: false}}
  cpu:   # 3.2M pair evaluations
    # band_fraction: the share of starts in the band d_min < d < d_max, the rest anywhere
    data: {pairs_per_env: 50000, band_fraction: 0.5, candidate_batch: 50000}
    model: {fourier_std: 0.5}   # the Fourier features' std, as in 3-D scenes
    # alpha reaches its cap 0.9 at epoch 180; a field snapshot every 300 s of training (pnmp progress)
    train: {epochs: 320, steps_per_epoch: 5, alpha: {period_epochs: 112}, field_images_every: 80,
            snapshot_every_s: 300}
    evaluate: {queries_per_env: 100}
