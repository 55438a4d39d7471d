# The roadmap lever for `bellman` on maze6 (benchmarks/training_levers.py --jobs 2; results in
# docs/results.md#a-roadmap-of-free-configurations): each lever trains for budget_s with a snapshot every
# snapshot_every_s, then `pnmp progress` plans the snapshots on the held-out queries; `set` holds
# `pnmp train --set` changes on the cpu preset and conf/methods/<method>.yaml.
scene: maze6
budget_s: 1200
snapshot_every_s: 300
levers:
  - name: bellman
    method: bellman
    set: {method.roadmap_nodes: "null"}
  - name: + roadmap of 4096 nodes
    method: bellman
    set: {method.roadmap_nodes: 4096, method.roadmap_neighbours: 16, method.roadmap_slack: 0.1}
