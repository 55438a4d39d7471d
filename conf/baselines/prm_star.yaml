# OMPL PRM*, one roadmap per environment reused across its queries (the wheel does not bind LazyPRM*).
name: prm_star
type: ompl
label: PRM*
params: {planner: PRMstar, roadmap_time: 5.0, time_limit: 5.0}
