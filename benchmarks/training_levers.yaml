# Training levers for `bellman` on maze4 (benchmarks/training_levers.py; results in
# docs/results.md#training-levers): each lever trains for budget_s with a snapshot every snapshot_every_s,
# then `pnmp progress` plans the snapshots on the evaluate stage's held-out queries. `set` holds
# `pnmp train --set` changes on the cpu preset and conf/methods/<method>.yaml; every lever names the keys
# that differ between levers, so a row does not depend on the method's defaults.
scene: maze4
budget_s: 1200
snapshot_every_s: 240
levers:
  - name: pieces of 0.02
    method: bellman
    set: {method.reuse: 1, method.horizon: 1}
  - name: + targets reused 4 times
    method: bellman
    set: {method.reuse: 4, method.horizon: 1}
  - name: + reused 16 times, S* grid
    method: bellman
    set: {method.reuse: 16, method.horizon: 1, method.speed_grid: 2097152}
  - name: + 4-step returns
    method: bellman
    set: {method.reuse: 16, method.horizon: 4, method.speed_grid: 2097152}
  - name: 8-step returns
    method: bellman
    set: {method.reuse: 16, method.horizon: 8, method.speed_grid: 2097152}
