# Every stage is `pnmp <stage>`: the same code as a single run from the command line.
stages:
  sample:
    foreach: ${scenes}
    do:
      cmd: pnmp sample --scene ${item} --preset ${preset}
      params: [preset]
      deps:
        - conf/scenes/${item}.yaml
        - conf/presets/${preset}.yaml
        - pnmp/scenes
        - pnmp/robots
        - pnmp/geometry
        - pnmp/data/sampling.py
        - pipelines/sample.py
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
        - pnmp/scenes
        - pnmp/robots
        - pnmp/geometry
        - pnmp/data/labels.py
        - pipelines/label.py
      outs:
        - data/${item}/labels.npz
      metrics:
        - metrics/${item}/label.json:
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
        - pnmp/scenes
        - pnmp/geometry
        - pnmp/baselines/fmm.py
        - pnmp/data/fmm_pairs.py
        - pipelines/fmm_data.py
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
      - pnmp/model
      - pnmp/training
      - pnmp/data/datamodule.py
      - pipelines/train.py
    outs:
      - models/${item.scene}/${item.method}/model.pt
  train_supervised:
    foreach: ${expert_scenes}
    do:
      cmd: pnmp train --scene ${item} --preset ${preset} --method supervised_fmm
      params: [preset]
      deps:
        - data/${item}/fmm_pairs.npz
        - conf/presets/${preset}.yaml
        - conf/methods/supervised_fmm.yaml
        - conf/scenes/${item}.yaml
        - pnmp/model
        - pnmp/training
        - pnmp/data/datamodule.py
        - pipelines/train.py
      outs:
        - models/${item}/supervised_fmm/model.pt
  evaluate:
    matrix:
      scene: ${scenes}
      method: ${methods}
    cmd: pnmp evaluate --scene ${item.scene} --preset ${preset} --method ${item.method}
    params: [preset]
    deps:
      - models/${item.scene}/${item.method}/model.pt
      - conf/scenes/${item.scene}.yaml
      - conf/presets/${preset}.yaml
      - conf/baselines/fmm.yaml
      - pnmp/scenes
      - pnmp/robots
      - pnmp/geometry
      - pnmp/planning
      - pnmp/viz
      - pnmp/baselines/fmm.py
      - pipelines/evaluate.py
    metrics:
      - metrics/${item.scene}/${item.method}.json:
          cache: false
    outs:
      - paths/${item.scene}/${item.method}.npz:
          cache: false
    plots:
      - plots/${item.scene}/${item.method}_paths.png:
          cache: false
  evaluate_supervised:
    foreach: ${expert_scenes}
    do:
      cmd: pnmp evaluate --scene ${item} --preset ${preset} --method supervised_fmm
      params: [preset]
      deps:
        - models/${item}/supervised_fmm/model.pt
        - conf/scenes/${item}.yaml
        - conf/presets/${preset}.yaml
        - conf/baselines/fmm.yaml
        - pnmp/scenes
        - pnmp/geometry
        - pnmp/planning
        - pnmp/viz
        - pnmp/baselines/fmm.py
        - pipelines/evaluate.py
      metrics:
        - metrics/${item}/supervised_fmm.json:
            cache: false
      outs:
        - paths/${item}/supervised_fmm.npz:
            cache: false
      plots:
        - plots/${item}/supervised_fmm_paths.png:
            cache: false
  baseline:
    matrix:
      scene: ${scenes}
      baseline: ${baselines}
    cmd: pnmp baseline --scene ${item.scene} --preset ${preset} --baseline ${item.baseline}
    params: [preset]
    deps:
      - conf/scenes/${item.scene}.yaml
      - conf/presets/${preset}.yaml
      - conf/baselines/${item.baseline}.yaml
      - pnmp/scenes
      - pnmp/robots
      - pnmp/geometry
      - pnmp/baselines
      - pnmp/planning
      - pipelines/baseline.py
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
      - checkpoints/${item.scene}/${item.method}/snapshots
      - conf/scenes/${item.scene}.yaml
      - conf/presets/${preset}.yaml
      - conf/baselines/fmm.yaml
      - pnmp/scenes
      - pnmp/geometry
      - pnmp/planning
      - pnmp/baselines/fmm.py
      - pipelines/evaluate.py
      - pipelines/progress.py
    metrics:
      - metrics/${item.scene}/${item.method}_progress.json:
          cache: false
  compare:
    foreach: ${scenes}
    do:
      cmd: pnmp compare --scene ${item} --preset ${preset}
      params: [methods, expert_scenes, baselines]
      deps:
        - metrics/${item}
        - paths/${item}
        - pnmp/viz/compare.py
        - pipelines/compare.py
      outs:
        - reports/${item}:
            cache: false
