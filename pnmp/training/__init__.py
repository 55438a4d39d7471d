"""Lightning training of the time field: the module and its callbacks."""
