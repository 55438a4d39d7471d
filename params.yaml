# What `dvc repro` runs: the preset (conf/presets), the scenes (conf/scenes), the learned methods
# (conf/methods; each trained and evaluated on every scene), the methods that train on FMM's travel times
# (expert_methods) on the scenes FMM can grid (expert_scenes: 2-D and 3-D, each also in `scenes`, whose
# query sets they are evaluated on), and the classical baselines (conf/baselines).
# Running the ablations is the methods list: add or remove one and `dvc repro` runs only what changed.
preset: cpu
scenes: [demo2d, c3d, indoor, manipulator]
methods: [pntfields, pntfields_no_viscosity, pntfields_no_schedule, ntfields]
expert_methods: [supervised_fmm]
expert_scenes: [demo2d, c3d, indoor]
baselines: [straight_line, fmm, rrt_connect, rrt_star, prm_star]
# Opt-in, empty by default: scenes (each also in `scenes`) whose methods' training snapshots `pnmp progress`
# evaluates, for SR against training time; the scene's preset must set train.snapshot_every_s (the maze2d
# family's cpu and smoke presets do). The mazes, hours on a CPU, are not in the default `scenes`; to run them:
#   dvc exp run -S 'scenes=[maze4,maze6]' -S 'expert_scenes=[maze4,maze6]' -S 'progress_scenes=[maze4,maze6]'
progress_scenes: []
