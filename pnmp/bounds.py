"""Bounds on the numbers a user's files may give, beyond being finite."""

MAX_COORDINATE = 1e4   # metres: the largest position or size in a robot or world file (float32 keeps millimetres there)
