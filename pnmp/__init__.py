"""pnmp: physics-informed neural motion planning (P-NTFields) as a reproducible workflow."""

__version__ = "0.1.0"
