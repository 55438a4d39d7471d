# OMPL RRT* with the paper's 10 s budget; reports the time to the first solution and the length at the budget.
name: rrt_star
type: ompl
label: RRT*
params: {planner: RRTstar, time_limit: 10.0}
