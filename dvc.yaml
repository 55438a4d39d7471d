# Every stage is `pnmp <stage>`: the same code as a single run from the command line. Code dependencies
# are the library and the application as wholes (pnmp/, pipelines/), so no import can be missed.
stages:
  sample:
    foreach: ${scenes}
    do:
      cmd: pnmp sample --scene ${item} --preset ${preset}
      params: [preset]
      deps:
        - conf/scenes/${item}.yaml
        - conf/presets/${preset}.yaml
        - pnmp
        - pipelines
      outs:
        - data/${item}/pairs.npz
      metrics:
        - metrics/${item}/sample.json:
            cache: false
  label:
    foreach: ${scenes}
    do:
      cmd: pnmp label --scene ${item} --preset ${preset}
      params: [preset]
      deps:
        - data/${item}/pairs.npz
        - conf/scenes/${item}.yaml
        - conf/presets/${preset}.yaml
        - pnmp
        - pipelines
      outs:
        - data/${item}/labels.npz
      metrics:
        - metrics/${item}/label.json:
            cache: false
  queries:   # the held-out queries of evaluate, baseline and progress: candidates the witness planner connects
    foreach: ${scenes}
    do:
      cmd: pnmp queries --scene ${item} --preset ${preset}
      params: [preset]
      deps:
        - conf/scenes/${item}.yaml
        - conf/presets/${preset}.yaml
        - conf/baselines/rrt_connect.yaml   # the witness planner (evaluate.feasible.planner)
        - pnmp
        - pipelines
      outs:
        - data/${item}/queries.npz
      metrics:
        - metrics/${item}/queries.json:
            cache: false
  fmm_data:
    foreach: ${expert_scenes}
    do:
      cmd: pnmp fmm-data --scene ${item} --preset ${preset}
      params: [preset]
      deps:
        - conf/scenes/${item}.yaml
        - conf/presets/${preset}.yaml
        - conf/baselines/fmm.yaml
        - pnmp
        - pipelines
      outs:
        - data/${item}/fmm_pairs.npz
      metrics:
        - metrics/${item}/fmm_data.json:
            cache: false
  train:
    matrix:
      scene: ${scenes}
      method: ${methods}
    cmd: pnmp train --scene ${item.scene} --preset ${preset} --method ${item.method}
    params: [preset]
    deps:
      - data/${item.scene}/pairs.npz
      - data/${item.scene}/labels.npz
      - conf/presets/${preset}.yaml
      - conf/methods/${item.method}.yaml
      - conf/scenes/${item.scene}.yaml
      - pnmp
      - pipelines
    outs:
      - models/${item.scene}/${item.method}/model.pt
  train_expert:   # the methods that train on FMM's travel times (expert_methods) on the scenes FMM can grid
    matrix:
      scene: ${expert_scenes}
      method: ${expert_methods}
    cmd: pnmp train --scene ${item.scene} --preset ${preset} --method ${item.method}
    params: [preset]
    deps:
      - data/${item.scene}/fmm_pairs.npz
      - conf/presets/${preset}.yaml
      - conf/methods/${item.method}.yaml
      - conf/scenes/${item.scene}.yaml
      - pnmp
      - pipelines
    outs:
      - models/${item.scene}/${item.method}/model.pt
  evaluate:
    matrix:
      scene: ${scenes}
      method: ${methods}
    cmd: pnmp evaluate --scene ${item.scene} --preset ${preset} --method ${item.method}
    params: [preset]
    deps:
      - models/${item.scene}/${item.method}/model.pt
      - data/${item.scene}/queries.npz
      - conf/scenes/${item.scene}.yaml
      - conf/presets/${preset}.yaml
      - conf/methods/${item.method}.yaml
      - conf/baselines/fmm.yaml
      - pnmp
      - pipelines
    metrics:
      - metrics/${item.scene}/${item.method}.json:
          cache: false
    outs:
      - paths/${item.scene}/${item.method}.npz:
          cache: false
    plots:
      - plots/${item.scene}/${item.method}_paths.png:
          cache: false
  evaluate_expert:
    matrix:
      scene: ${expert_scenes}
      method: ${expert_methods}
    cmd: pnmp evaluate --scene ${item.scene} --preset ${preset} --method ${item.method}
    params: [preset]
    deps:
      - models/${item.scene}/${item.method}/model.pt
      - data/${item.scene}/queries.npz
      - conf/scenes/${item.scene}.yaml
      - conf/presets/${preset}.yaml
      - conf/methods/${item.method}.yaml
      - conf/baselines/fmm.yaml
      - pnmp
      - pipelines
    metrics:
      - metrics/${item.scene}/${item.method}.json:
          cache: false
    outs:
      - paths/${item.scene}/${item.method}.npz:
          cache: false
    plots:
      - plots/${item.scene}/${item.method}_paths.png:
          cache: false
  baseline:
    matrix:
      scene: ${scenes}
      baseline: ${baselines}
    cmd: pnmp baseline --scene ${item.scene} --preset ${preset} --baseline ${item.baseline}
    params: [preset]
    deps:
      - data/${item.scene}/queries.npz
      - conf/scenes/${item.scene}.yaml
      - conf/presets/${preset}.yaml
      - conf/baselines/${item.baseline}.yaml
      - pnmp
      - pipelines
    metrics:
      - metrics/${item.scene}/${item.baseline}.json:
          cache: false
    outs:
      - paths/${item.scene}/${item.baseline}.npz:
          cache: false
    plots:
      - plots/${item.scene}/${item.baseline}_paths.png:
          cache: false
  progress:
    matrix:
      scene: ${progress_scenes}
      method: ${methods}
    cmd: pnmp progress --scene ${item.scene} --preset ${preset} --method ${item.method}
    params: [preset]
    deps:
      - models/${item.scene}/${item.method}/model.pt
      - data/${item.scene}/queries.npz
      - checkpoints/${item.scene}/${item.method}/snapshots
      - conf/scenes/${item.scene}.yaml
      - conf/presets/${preset}.yaml
      - conf/methods/${item.method}.yaml
      - conf/baselines/fmm.yaml
      - pnmp
      - pipelines
    metrics:
      - metrics/${item.scene}/${item.method}_progress.json:
          cache: false
  compare:
    foreach: ${scenes}
    do:
      cmd: pnmp compare --scene ${item} --preset ${preset}
      params: [methods, expert_scenes, expert_methods, baselines]
      deps:
        - metrics/${item}
        - paths/${item}
        - pnmp
        - pipelines
      outs:
        - reports/${item}:
            cache: false
