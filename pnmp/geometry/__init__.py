"""Distance back ends for robots among obstacles: exact (python-fcl) and a fast batched approximation."""
