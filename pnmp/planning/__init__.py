"""Planning with a trained time field, and the one success check every method is judged by."""
