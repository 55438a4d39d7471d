"""Distance back ends for scenes given as geometry: a user's triangle mesh or point cloud."""
