# Every stage is `pnmp <stage>`: the same code as a single run from the command line. A stage's code
# dependencies are the files of pipelines/ and the modules and subpackages of pnmp/ that it imports, directly or
# not (tests/test_dvc_deps.py computes them from the imports and checks this file), so an edit reruns only the
# stages whose code it touches; the preset and method files are params (every key), so `dvc exp show` and
# `dvc params diff` show the hyperparameters. The scenes, methods, expert methods and baselines are the lists
# in params.yaml.
stages:
  sample:
    foreach: ${scenes}
    do:
      cmd: pnmp sample --scene ${item} --preset ${preset}
      params:
        - preset
        - conf/presets/${preset}.yaml:
      deps:
        - conf/scenes/${item}.yaml
        - pipelines/cli.py
        - pipelines/conf.py
        - pipelines/context.py
        - pipelines/data_files.py
        - pipelines/locks.py
        - pipelines/mlflow_view.py
        - pipelines/sample.py
        - pipelines/stop_signals.py
        - pipelines/tracking.py
        - pipelines/tracking_log.py
        - pnmp/atomic.py
        - pnmp/bars.py
        - pnmp/bounds.py
        - pnmp/boxes.py
        - pnmp/config.py
        - pnmp/data
        - pnmp/errors.py
        - pnmp/files.py
        - pnmp/geometry
        - pnmp/grid.py
        - pnmp/methods
        - pnmp/model
        - pnmp/planner_steps.py
        - pnmp/registry.py
        - pnmp/robots
        - pnmp/scenes
        - pnmp/schema.py
        - pnmp/solids.py
        - pnmp/training_config.py
      outs:
        - data/${item}/pairs.npz
        - metrics/${item}/sample.json:
            cache: false
  label:
    foreach: ${scenes}
    do:
      cmd: pnmp label --scene ${item} --preset ${preset}
      params:
        - preset
        - conf/presets/${preset}.yaml:
      deps:
        - data/${item}/pairs.npz
        - conf/scenes/${item}.yaml
        - pipelines/cli.py
        - pipelines/conf.py
        - pipelines/context.py
        - pipelines/data_files.py
        - pipelines/label.py
        - pipelines/locks.py
        - pipelines/mlflow_view.py
        - pipelines/stop_signals.py
        - pipelines/tracking.py
        - pipelines/tracking_log.py
        - pnmp/atomic.py
        - pnmp/bars.py
        - pnmp/bounds.py
        - pnmp/boxes.py
        - pnmp/config.py
        - pnmp/data
        - pnmp/errors.py
        - pnmp/files.py
        - pnmp/geometry
        - pnmp/grid.py
        - pnmp/methods
        - pnmp/model
        - pnmp/planner_steps.py
        - pnmp/registry.py
        - pnmp/robots
        - pnmp/scenes
        - pnmp/schema.py
        - pnmp/solids.py
        - pnmp/training_config.py
      outs:
        - data/${item}/labels.npz
        - metrics/${item}/label.json:
            cache: false
  queries:   # the held-out queries of evaluate, baseline and progress: candidates the witness planner connects
    foreach: ${scenes}
    do:
      cmd: pnmp queries --scene ${item} --preset ${preset}
      params:
        - preset
        - conf/presets/${preset}.yaml:
        - conf/baselines/rrt_connect.yaml:   # the witness planner (evaluate.feasible.planner)
      deps:
        - conf/scenes/${item}.yaml
        - pipelines/baseline_conf.py
        - pipelines/cli.py
        - pipelines/conf.py
        - pipelines/context.py
        - pipelines/data_files.py
        - pipelines/locks.py
        - pipelines/mlflow_view.py
        - pipelines/queries.py
        - pipelines/stop_signals.py
        - pipelines/tracking.py
        - pipelines/tracking_log.py
        - pnmp/atomic.py
        - pnmp/bars.py
        - pnmp/baselines
        - pnmp/bounds.py
        - pnmp/boxes.py
        - pnmp/config.py
        - pnmp/data
        - pnmp/errors.py
        - pnmp/files.py
        - pnmp/geometry
        - pnmp/grid.py
        - pnmp/methods
        - pnmp/model
        - pnmp/planner_steps.py
        - pnmp/ompl_planning.py
        - pnmp/planning
        - pnmp/polyline.py
        - pnmp/registry.py
        - pnmp/robots
        - pnmp/scenes
        - pnmp/schema.py
        - pnmp/solids.py
        - pnmp/training_config.py
      outs:
        - data/${item}/queries.npz
        - metrics/${item}/queries.json:
            cache: false
  train:
    matrix:
      scene: ${scenes}
      method: ${methods}
      seed: ${seeds}
    cmd: pnmp train --scene ${item.scene} --preset ${preset} --method ${item.method} --seed ${item.seed}
    params:
      - preset
      - conf/presets/${preset}.yaml:
      - conf/methods/${item.method}.yaml:
    deps:
      - data/${item.scene}/pairs.npz
      - data/${item.scene}/labels.npz
      - conf/scenes/${item.scene}.yaml
      - pipelines/cli.py
      - pipelines/conf.py
      - pipelines/context.py
      - pipelines/data_files.py
      - pipelines/lightning_log.py
      - pipelines/locks.py
      - pipelines/mlflow_view.py
      - pipelines/stop_signals.py
      - pipelines/tracking.py
      - pipelines/tracking_log.py
      - pipelines/train.py
      - pnmp/atomic.py
      - pnmp/bars.py
      - pnmp/bounds.py
      - pnmp/boxes.py
      - pnmp/config.py
      - pnmp/data
      - pnmp/errors.py
      - pnmp/files.py
      - pnmp/geometry
      - pnmp/grid.py
      - pnmp/methods
      - pnmp/model
      - pnmp/planner_steps.py
      - pnmp/polyline.py
      - pnmp/registry.py
      - pnmp/robots
      - pnmp/scenes
      - pnmp/schema.py
      - pnmp/solids.py
      - pnmp/training
      - pnmp/training_config.py
      - pnmp/viz
    outs:
      - models/${item.scene}/${item.method}.seed${item.seed}/model.pt
  evaluate:
    matrix:
      scene: ${scenes}
      method: ${methods}
      seed: ${seeds}
    cmd: pnmp evaluate --scene ${item.scene} --preset ${preset} --method ${item.method} --seed ${item.seed}
    params:
      - preset
      - conf/presets/${preset}.yaml:
      - conf/methods/${item.method}.yaml:
      - conf/baselines/fmm.yaml:   # the field error's reference
    deps:
      - models/${item.scene}/${item.method}.seed${item.seed}/model.pt
      - data/${item.scene}/queries.npz
      - conf/scenes/${item.scene}.yaml
      - pipelines/baseline_conf.py
      - pipelines/cli.py
      - pipelines/conf.py
      - pipelines/context.py
      - pipelines/data_files.py
      - pipelines/evaluate.py
      - pipelines/locks.py
      - pipelines/mlflow_view.py
      - pipelines/queries.py
      - pipelines/results_files.py
      - pipelines/stop_signals.py
      - pipelines/summary.py
      - pipelines/tracking.py
      - pipelines/tracking_log.py
      - pipelines/trained.py
      - pnmp/atomic.py
      - pnmp/bars.py
      - pnmp/baselines
      - pnmp/bounds.py
      - pnmp/boxes.py
      - pnmp/config.py
      - pnmp/data
      - pnmp/errors.py
      - pnmp/files.py
      - pnmp/geometry
      - pnmp/grid.py
      - pnmp/methods
      - pnmp/model
      - pnmp/planner_steps.py
      - pnmp/ompl_planning.py
      - pnmp/planning
      - pnmp/polyline.py
      - pnmp/registry.py
      - pnmp/robots
      - pnmp/scenes
      - pnmp/schema.py
      - pnmp/solids.py
      - pnmp/training_config.py
      - pnmp/viz
    outs:
      - metrics/${item.scene}/${item.method}.seed${item.seed}.json:   # every metric; summary/ holds the headline ones
          cache: false
      - paths/${item.scene}/${item.method}.seed${item.seed}.npz:
          cache: false
      - plots/${item.scene}/${item.method}.seed${item.seed}_paths.png:
          cache: false
    metrics:
      - summary/${item.scene}/${item.method}.seed${item.seed}.json:
          cache: false
  # The methods that train on FMM's travel times (expert_methods), on every scene of `scenes` (FMM grids 2-D
  # and 3-D scenes; for the arm leave expert_methods empty).
  fmm_data:
    matrix:
      scene: ${scenes}
      method: ${expert_methods}
    cmd: pnmp fmm-data --scene ${item.scene} --preset ${preset} --method ${item.method}
    params:
      - preset
      - conf/presets/${preset}.yaml:
      - conf/methods/${item.method}.yaml:
      - conf/baselines/fmm.yaml:
    deps:
      - conf/scenes/${item.scene}.yaml
      - pipelines/baseline_conf.py
      - pipelines/cli.py
      - pipelines/conf.py
      - pipelines/context.py
      - pipelines/data_files.py
      - pipelines/fmm_data.py
      - pipelines/locks.py
      - pipelines/mlflow_view.py
      - pipelines/stop_signals.py
      - pipelines/tracking.py
      - pipelines/tracking_log.py
      - pnmp/atomic.py
      - pnmp/bars.py
      - pnmp/baselines
      - pnmp/bounds.py
      - pnmp/boxes.py
      - pnmp/config.py
      - pnmp/data
      - pnmp/errors.py
      - pnmp/files.py
      - pnmp/geometry
      - pnmp/grid.py
      - pnmp/methods
      - pnmp/model
      - pnmp/planner_steps.py
      - pnmp/ompl_planning.py
      - pnmp/polyline.py
      - pnmp/registry.py
      - pnmp/robots
      - pnmp/scenes
      - pnmp/schema.py
      - pnmp/solids.py
      - pnmp/training_config.py
    outs:
      - data/${item.scene}/${item.method}/fmm_pairs.npz
      - metrics/${item.scene}/${item.method}_fmm_data.json:
          cache: false
  train_expert:
    matrix:
      scene: ${scenes}
      method: ${expert_methods}
    cmd: pnmp train --scene ${item.scene} --preset ${preset} --method ${item.method}
    params:
      - preset
      - conf/presets/${preset}.yaml:
      - conf/methods/${item.method}.yaml:
    deps:
      - data/${item.scene}/${item.method}/fmm_pairs.npz
      - conf/scenes/${item.scene}.yaml
      - pipelines/cli.py
      - pipelines/conf.py
      - pipelines/context.py
      - pipelines/data_files.py
      - pipelines/lightning_log.py
      - pipelines/locks.py
      - pipelines/mlflow_view.py
      - pipelines/stop_signals.py
      - pipelines/tracking.py
      - pipelines/tracking_log.py
      - pipelines/train.py
      - pnmp/atomic.py
      - pnmp/bars.py
      - pnmp/bounds.py
      - pnmp/boxes.py
      - pnmp/config.py
      - pnmp/data
      - pnmp/errors.py
      - pnmp/files.py
      - pnmp/geometry
      - pnmp/grid.py
      - pnmp/methods
      - pnmp/model
      - pnmp/planner_steps.py
      - pnmp/polyline.py
      - pnmp/registry.py
      - pnmp/robots
      - pnmp/scenes
      - pnmp/schema.py
      - pnmp/solids.py
      - pnmp/training
      - pnmp/training_config.py
      - pnmp/viz
    outs:
      - models/${item.scene}/${item.method}/model.pt
  evaluate_expert:
    matrix:
      scene: ${scenes}
      method: ${expert_methods}
    cmd: pnmp evaluate --scene ${item.scene} --preset ${preset} --method ${item.method}
    params:
      - preset
      - conf/presets/${preset}.yaml:
      - conf/methods/${item.method}.yaml:
      - conf/baselines/fmm.yaml:
    deps:
      - models/${item.scene}/${item.method}/model.pt
      - data/${item.scene}/queries.npz
      - conf/scenes/${item.scene}.yaml
      - pipelines/baseline_conf.py
      - pipelines/cli.py
      - pipelines/conf.py
      - pipelines/context.py
      - pipelines/data_files.py
      - pipelines/evaluate.py
      - pipelines/locks.py
      - pipelines/mlflow_view.py
      - pipelines/queries.py
      - pipelines/results_files.py
      - pipelines/stop_signals.py
      - pipelines/summary.py
      - pipelines/tracking.py
      - pipelines/tracking_log.py
      - pipelines/trained.py
      - pnmp/atomic.py
      - pnmp/bars.py
      - pnmp/baselines
      - pnmp/bounds.py
      - pnmp/boxes.py
      - pnmp/config.py
      - pnmp/data
      - pnmp/errors.py
      - pnmp/files.py
      - pnmp/geometry
      - pnmp/grid.py
      - pnmp/methods
      - pnmp/model
      - pnmp/planner_steps.py
      - pnmp/ompl_planning.py
      - pnmp/planning
      - pnmp/polyline.py
      - pnmp/registry.py
      - pnmp/robots
      - pnmp/scenes
      - pnmp/schema.py
      - pnmp/solids.py
      - pnmp/training_config.py
      - pnmp/viz
    outs:
      - metrics/${item.scene}/${item.method}.json:
          cache: false
      - paths/${item.scene}/${item.method}.npz:
          cache: false
      - plots/${item.scene}/${item.method}_paths.png:
          cache: false
    metrics:
      - summary/${item.scene}/${item.method}.json:
          cache: false
  baseline:
    matrix:
      scene: ${scenes}
      baseline: ${baselines}
    cmd: pnmp baseline --scene ${item.scene} --preset ${preset} --baseline ${item.baseline}
    params:
      - preset
      - conf/presets/${preset}.yaml:
      - conf/baselines/${item.baseline}.yaml:
    deps:
      - data/${item.scene}/queries.npz
      - conf/scenes/${item.scene}.yaml
      - pipelines/baseline.py
      - pipelines/baseline_conf.py
      - pipelines/cli.py
      - pipelines/conf.py
      - pipelines/context.py
      - pipelines/data_files.py
      - pipelines/locks.py
      - pipelines/mlflow_view.py
      - pipelines/queries.py
      - pipelines/results_files.py
      - pipelines/stop_signals.py
      - pipelines/summary.py
      - pipelines/tracking.py
      - pipelines/tracking_log.py
      - pnmp/atomic.py
      - pnmp/bars.py
      - pnmp/baselines
      - pnmp/bounds.py
      - pnmp/boxes.py
      - pnmp/config.py
      - pnmp/data
      - pnmp/errors.py
      - pnmp/files.py
      - pnmp/geometry
      - pnmp/grid.py
      - pnmp/methods
      - pnmp/model
      - pnmp/planner_steps.py
      - pnmp/ompl_planning.py
      - pnmp/planning
      - pnmp/polyline.py
      - pnmp/registry.py
      - pnmp/robots
      - pnmp/scenes
      - pnmp/schema.py
      - pnmp/solids.py
      - pnmp/training_config.py
      - pnmp/viz
    outs:
      - metrics/${item.scene}/${item.baseline}.json:
          cache: false
      - paths/${item.scene}/${item.baseline}.npz:
          cache: false
      - plots/${item.scene}/${item.baseline}_paths.png:
          cache: false
    metrics:
      - summary/${item.scene}/${item.baseline}.json:
          cache: false
  progress:   # opt-in: SR of every training snapshot, on the scenes of progress_scenes
    matrix:
      scene: ${progress_scenes}
      method: ${methods}
      seed: ${seeds}
    cmd: pnmp progress --scene ${item.scene} --preset ${preset} --method ${item.method} --seed ${item.seed}
    params:
      - preset
      - conf/presets/${preset}.yaml:
      - conf/methods/${item.method}.yaml:
      - conf/baselines/fmm.yaml:
    deps:
      - models/${item.scene}/${item.method}.seed${item.seed}/model.pt
      - data/${item.scene}/queries.npz
      - checkpoints/${item.scene}/${item.method}.seed${item.seed}/snapshots
      - conf/scenes/${item.scene}.yaml
      - pipelines/baseline_conf.py
      - pipelines/cli.py
      - pipelines/conf.py
      - pipelines/context.py
      - pipelines/data_files.py
      - pipelines/locks.py
      - pipelines/mlflow_view.py
      - pipelines/evaluate.py
      - pipelines/progress.py
      - pipelines/queries.py
      - pipelines/results_files.py
      - pipelines/stop_signals.py
      - pipelines/summary.py
      - pipelines/tracking.py
      - pipelines/tracking_log.py
      - pipelines/trained.py
      - pnmp/atomic.py
      - pnmp/bars.py
      - pnmp/baselines
      - pnmp/bounds.py
      - pnmp/boxes.py
      - pnmp/config.py
      - pnmp/data
      - pnmp/errors.py
      - pnmp/files.py
      - pnmp/geometry
      - pnmp/grid.py
      - pnmp/methods
      - pnmp/model
      - pnmp/planner_steps.py
      - pnmp/ompl_planning.py
      - pnmp/planning
      - pnmp/polyline.py
      - pnmp/registry.py
      - pnmp/robots
      - pnmp/scenes
      - pnmp/schema.py
      - pnmp/solids.py
      - pnmp/training_config.py
      - pnmp/viz
    outs:
      - metrics/${item.scene}/${item.method}.seed${item.seed}_progress.json:
          cache: false
  compare:
    foreach: ${scenes}
    do:
      cmd: pnmp compare --scene ${item} --preset ${preset}
      params: [scenes, methods, expert_methods, baselines]   # scenes: whether a scene is the pipeline's (its default rows)
      deps:
        - metrics/${item}
        - paths/${item}
        - pipelines/cli.py
        - pipelines/compare.py
        - pipelines/compare_rows.py
        - pipelines/conf.py
        - pipelines/context.py
        - pipelines/locks.py
        - pipelines/mlflow_view.py
        - pipelines/seeds.py
        - pipelines/stop_signals.py
        - pipelines/summary.py
        - pipelines/tracking.py
        - pipelines/tracking_log.py
        - pnmp/atomic.py
        - pnmp/bars.py
        - pnmp/bounds.py
        - pnmp/boxes.py
        - pnmp/config.py
        - pnmp/data
        - pnmp/errors.py
        - pnmp/files.py
        - pnmp/geometry
        - pnmp/grid.py
        - pnmp/methods
        - pnmp/model
        - pnmp/planner_steps.py
        - pnmp/ompl_planning.py
        - pnmp/planning
        - pnmp/polyline.py
        - pnmp/registry.py
        - pnmp/robots
        - pnmp/scenes
        - pnmp/schema.py
        - pnmp/solids.py
        - pnmp/training_config.py
        - pnmp/viz
      outs:
        - reports/${item}:
            cache: false
      plots:
        - summary/${item}/success_rate.csv:
            cache: false
            template: bars_by_method
            x: success_rate
            y: method
            title: ${item}, success rate on the held-out queries
            x_label: success rate
            y_label: method
        - summary/${item}/sr_vs_train_time.csv:
            cache: false
            template: lines_by_method
            x: train_minutes
            y: success_rate
            title: ${item}, success rate against training time
            x_label: training time (min)
            y_label: success rate
