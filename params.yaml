# What `dvc repro` runs: the preset (conf/presets), the method (conf/methods) and the scenes (conf/scenes).
preset: cpu
method: pntfields
scenes: [demo2d, c3d, indoor]
