# What `dvc repro` runs. The default is the `quick` preset on two scenes: four learned methods and three
# baselines in under half an hour on a 2-core CPU. The paper-sized tables, the mazes and the arm are each one
# `dvc exp run -S ...` command (README, "The pipeline").
preset: quick                       # conf/presets/<preset>.yaml
scenes: [demo2d, c3d]               # conf/scenes/<scene>.yaml
# Learned methods (conf/methods), each trained and evaluated on every scene: the ablations are this list.
methods: [pntfields, pntfields_no_viscosity, pntfields_no_schedule, bellman]
# Training seeds: each method of `methods` is trained and evaluated once per seed, on the same data and
# queries (its results under <method>.seed<K>); with several, the comparison gives each method's mean and
# standard deviation over them, its per-seed values and paired tests between methods.
seeds: [0]
# Methods that train on FMM's travel times (supervised_fmm), on every scene; FMM grids 2-D and 3-D scenes.
expert_methods: []
baselines: [straight_line, fmm, rrt_connect]   # conf/baselines/<baseline>.yaml
# Scenes (each also in `scenes`) whose methods' training snapshots `pnmp progress` evaluates, for SR against
# training time; the scene's preset must set train.snapshot_every_s.
progress_scenes: []
