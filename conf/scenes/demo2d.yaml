# Two walls, each with one door, offset so that about half of all straight lines hit a wall.
name: demo2d
dim: 2
d_max: 0.1          # speed saturates at this obstacle distance
d_min: 0.01         # and bottoms out here (also inside obstacles)
obstacles:
  - {type: box, center: [-0.2, -0.2], size: [0.04, 0.6]}    # left wall, below its door (door: y in [0.1, 0.3])
  - {type: box, center: [-0.2, 0.4], size: [0.04, 0.2]}     # left wall, above its door
  - {type: box, center: [0.2, 0.2], size: [0.04, 0.6]}      # right wall, above its door (door: y in [-0.3, -0.1])
  - {type: box, center: [0.2, -0.4], size: [0.04, 0.2]}     # right wall, below its door
planner: {beta: 0.03, d_g: 0.05, max_iters: 400}
