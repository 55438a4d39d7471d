"""Robots: a serial arm from a URDF (kinematics, joint limits, collision geometry)."""
