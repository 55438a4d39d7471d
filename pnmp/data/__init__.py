"""Training data: start/goal pairs, their speed labels, and batching for Lightning."""
