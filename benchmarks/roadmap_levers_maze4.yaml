# The roadmap lever for `bellman` on maze4 (benchmarks/training_levers.py; the row without it is the
# 20-minute `bellman` run of docs/results.md#bellman-in-20-minutes-of-training; results in
# docs/results.md#a-roadmap-of-free-configurations): each lever trains for budget_s with a snapshot every
# snapshot_every_s, then `pnmp progress` plans the snapshots on the held-out queries; `set` holds
# `pnmp train --set` changes on the cpu preset and conf/methods/<method>.yaml.
scene: maze4
budget_s: 1200
snapshot_every_s: 300
levers:
  - name: + roadmap of 4096 nodes
    method: bellman
    set: {method.roadmap_nodes: 4096, method.roadmap_neighbours: 16, method.roadmap_slack: "null"}
