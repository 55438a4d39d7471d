# Two thick walls, each with one door, offset so that about half of all straight lines hit a wall.
name: demo2d
dim: 2
d_max: 0.1          # speed saturates at this obstacle distance
d_min: 0.01         # and bottoms out here (also inside obstacles; the speed check accepts it)
obstacles:
  - {type: box, center: [-0.22, -0.26], size: [0.12, 0.48]}   # left wall, below its door (door: y in [0.03, 0.27])
  - {type: box, center: [-0.22, 0.385], size: [0.12, 0.23]}   # left wall, above its door
  - {type: box, center: [0.22, 0.26], size: [0.12, 0.48]}     # right wall, above its door (door: y in [-0.27, -0.03])
  - {type: box, center: [0.22, -0.385], size: [0.12, 0.23]}   # right wall, below its door
planner: {beta: 0.03, d_g: 0.05, max_iters: 400, step: {rule: free_segment, length: 0.2}}   # steps of 0.2 S along free segments, else 0.03 S
