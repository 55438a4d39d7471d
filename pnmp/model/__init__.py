"""The time-field network (``pnmp.model.network.TimeField``), its exact forward-mode derivatives, the Eikonal
speed and the losses; ``model_config`` imports without torch."""
