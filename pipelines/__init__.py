"""Pipeline stages: each reads its config and inputs, calls the library, writes outputs atomically and
logs to MLflow. ``dvc.yaml`` and the ``pnmp`` CLI both call these functions and nothing else."""
