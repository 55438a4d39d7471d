# What `dvc repro` runs: the preset (conf/presets), the scenes (conf/scenes), the learned methods
# (conf/methods; each trained and evaluated on every scene), the FMM-supervised method on the scenes FMM
# can grid (expert_scenes: 2-D and 3-D), and the classical baselines (conf/baselines).
# Running the ablations is the methods list: add or remove one and `dvc repro` runs only what changed.
preset: cpu
scenes: [demo2d, c3d, indoor, manipulator]
methods: [pntfields, pntfields_no_viscosity, pntfields_no_schedule, ntfields]
expert_scenes: [demo2d, c3d, indoor]
baselines: [straight_line, fmm, rrt_connect, rrt_star, prm_star]
