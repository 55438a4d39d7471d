"""The time-field network, its exact forward-mode derivatives, the Eikonal speed and the losses."""

from pnmp.model.network import TimeField

__all__ = ["TimeField"]
