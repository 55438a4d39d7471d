# What `dvc repro` runs: the preset (conf/presets), the scenes (conf/scenes), the learned methods
# (conf/methods; each trained and evaluated on every scene) and the classical baselines (conf/baselines).
# Running the ablations is this list: add or remove a method and `dvc repro` runs only what changed.
preset: cpu
scenes: [demo2d, c3d]
methods: [pntfields, pntfields_no_viscosity, pntfields_no_schedule, ntfields, supervised_fmm]
baselines: [straight_line, fmm, rrt_connect, rrt_star, prm_star]
