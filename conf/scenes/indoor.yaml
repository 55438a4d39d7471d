# Indoor floor plans (a stand-in for the paper's Gibson scans): two seeded buildings of 10 x 8 x 2.6 m,
# rooms split by 0.25 m walls with 1 m door gaps, two furniture boxes per room; one model for both.
# Metres map to [-0.5, 0.5]^3 with one scale (1 m = 0.095); floor, ceiling and outer walls are solid out
# to the workspace boundary, so the free space is the building's inside (z in [-0.124, 0.124]).
name: indoor
dim: 3
d_max: 0.041666667   # 1/24, as in the paper's Gibson scenes (0.44 m)
# no d_min: the speed check chooses one at which no 0.25 m wall is cheaper to cross than to go round
# (pnmp/scenes/speed_check.py; the paper's d_max / 10 is not: docs/results.md#the-speed-models-check-on-the-scenes)
generator:
  type: floor_plan
  seed: 0
  n_envs: 2
  params: {size: [10.0, 8.0, 2.6], wall: 0.25, door: 1.0, min_room: 2.5, splits: 2, furniture_per_room: 2,
           squash_axes: false}
planner: {beta: 0.03, d_g: 0.06, max_iters: 400}
plan_view_z: 0.0     # the top view of paths cuts the building at mid-height (1.3 m)
presets:   # goals deeper than d_max inside the solid surroundings are redrawn: they teach nothing the
           # building's inside needs, and without the redraw most random-ray goals land there
  cpu:     # as C3D's cpu overrides (Fourier std 0.5 in 3-D), 500 queries per environment
    data: {goal_min_distance: -0.041666667}
    model: {fourier_std: 0.5}
    # alpha stays at the preset's cap 0.9 (why: docs/results.md#indoor-floor-plans), although with the
    # speed 0.9 S* + 0.1 a 0.25 m wall is cheaper to cross than many detours
    train: {epochs: 160, steps_per_epoch: 10, alpha: {period_epochs: 56}}
    evaluate: {queries_per_env: 500}
  smoke:
    data: {goal_min_distance: -0.041666667}
  paper:
    data: {goal_min_distance: -0.041666667}
