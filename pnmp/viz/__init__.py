"""Pictures: speed and time fields with contours, planned paths."""
