# A UR5e (airo-models ships its URDF and collision meshes) reaching into two seeded cabinets with thin
# shelves, the second with a closed door over half its front. The C-space is the arm's six joints,
# theta = 2 pi x for x in [-0.5, 0.5]^6; distances are in metres.
name: manipulator
dim: 6
robot:
  urdf: airo-models:ur5e        # or a path to any URDF
  end_link: tool0
  allowed_collisions:           # as the UR5e's MoveIt SRDF: wrist 2 always lies between these two
    - [wrist_1_link, wrist_3_link]
  sdf_resolution: 0.005         # metres, the grid of the cabinet's signed distance
  path_step_rad: 0.01           # the success check tests paths every 0.01 rad of any joint
d_max: 0.041666666666666664     # 1/24 m, as in the paper
# speed_check: false keeps the paper's d_min = d_max / 10, which the arm's recorded results used; the speed
# check's sufficient condition (pnmp/scenes/speed_check.py) cannot prove it safe and would choose d_max / 1000
speed_check: false
generator:
  type: cabinet
  seed: 0
  n_envs: 2
  params: {doors: [false, true], shelves: [2, 3]}
# straight_first and line of sight off: the arm's segment test is fcl every 0.01 rad, hundreds of exact
# tests per straight segment, more than planning the query costs; repair adds the repairing planner's row
planner: {beta: 0.02, d_g: 0.04, max_iters: 500, straight_first: false, connect_every: 0, repair: {enabled: true}}
# bellman reads S* from the arm's ball distance itself (a grid of 6-D configurations is out of reach); its
# steps, directions and piece length are the method file's (docs/results.md#bellman-on-the-arm). Its
# planner keeps the arm's own step (the scene's beta and d_g, 4 pieces, jumps of 15 steps) and takes
# steps without a segment test (each is hundreds of fcl tests here); it trains without the roadmap
methods:
  bellman: {speed_grid: null, roadmap_nodes: null,
            planner: {beta: 0.02, d_g: 0.04, lookahead_pieces: 4, free_steps: false, stall_jump: 15}}
presets:
  smoke:
    data: {candidate_batch: 20000}
    train: {field_images_every: 100}   # one picture, at the end: a 6-D slice with fcl outlines takes seconds
    # queries unfiltered: checking a witness path on the arm is fcl at every 0.01 rad of it
    evaluate: {queries_per_env: 4, single_query_samples: 1, plot_queries: 2, feasible: {enabled: false}}
  cpu:   # 3.2M pair evaluations; half the starts in the band, half anywhere (most of C-space is far from it)
    data: {pairs_per_env: 50000, band_fraction: 0.5, candidate_batch: 50000}
    model: {fourier_std: 0.5}   # as c3d: a larger std starts with a Laplacian term far too large
    # alpha reaches its cap 0.9 at epoch 180 (SR against the number of epochs: docs/results.md#the-arm-ur5e)
    # snapshots every 300 s of training for SR against training time (pnmp progress)
    train: {epochs: 320, steps_per_epoch: 5, alpha: {period_epochs: 112}, field_images_every: 80,
            snapshot_every_s: 300}
    evaluate: {queries_per_env: 100}
