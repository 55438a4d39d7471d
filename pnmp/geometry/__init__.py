"""Distance back ends: exact robot-scene distance (python-fcl) and its fast batched approximation for
arms; a user's triangle mesh or point cloud for point scenes."""
