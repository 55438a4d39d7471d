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
        - pnmp/geometry
        - pnmp/data/sampling.py
        - pipelines/sample.py
      outs:
        - data/${item}/pairs.npz
  label:
    foreach: ${scenes}
    do:
      cmd: pnmp label --scene ${item} --preset ${preset}
      params: [preset]
      deps:
        - data/${item}/pairs.npz
        - conf/scenes/${item}.yaml
        - pnmp/data/labels.py
        - pipelines/label.py
      outs:
        - data/${item}/labels.npz
  train:
    foreach: ${scenes}
    do:
      cmd: pnmp train --scene ${item} --preset ${preset} --method ${method}
      params: [preset, method]
      deps:
        - data/${item}/pairs.npz
        - data/${item}/labels.npz
        - conf/presets/${preset}.yaml
        - conf/methods/${method}.yaml
        - conf/scenes/${item}.yaml
        - pnmp/model
        - pnmp/training
        - pnmp/data/datamodule.py
        - pipelines/train.py
      outs:
        - models/${item}/${method}/model.pt
  evaluate:
    foreach: ${scenes}
    do:
      cmd: pnmp evaluate --scene ${item} --preset ${preset} --method ${method}
      params: [preset, method]
      deps:
        - models/${item}/${method}/model.pt
        - conf/scenes/${item}.yaml
        - conf/presets/${preset}.yaml
        - pnmp/planning
        - pipelines/evaluate.py
      metrics:
        - metrics/${item}/${method}.json:
            cache: false
      plots:
        - plots/${item}/${method}_paths.png:
            cache: false
