# OMPL RRT-Connect, then OMPL's path simplifier within the remaining time.
name: rrt_connect
type: ompl
label: RRT-Connect + simplify
params: {planner: RRTConnect, simplify: true, time_limit: 5.0}
