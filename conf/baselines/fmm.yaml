# Fast marching (scikit-fmm) with the same speed model S*, then gradient descent on T. 2-D and 3-D only.
name: fmm
type: fmm
label: FMM
params: {grid_2d: 257, grid_3d: 65, step_fraction: 0.5}
