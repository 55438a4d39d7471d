# Two walls, each with one door, offset so that most straight lines hit a wall.
name: demo2d
dim: 2
d_max: 0.1          # speed saturates at this obstacle distance
d_min: 0.01         # and bottoms out here (also inside obstacles)
obstacles:
  - {type: box, center: [-0.2, -0.275], size: [0.04, 0.45]}   # left wall, below its door
  - {type: box, center: [-0.2, 0.415], size: [0.04, 0.17]}    # left wall, above its door (door y in [0.07, 0.33])
  - {type: box, center: [0.2, 0.275], size: [0.04, 0.45]}     # right wall, above its door
  - {type: box, center: [0.2, -0.415], size: [0.04, 0.17]}    # right wall, below its door (door y in [-0.33, -0.07])
planner: {beta: 0.03, d_g: 0.05, max_iters: 400}
