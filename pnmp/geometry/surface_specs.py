"""The scene file's ``mesh`` and ``points`` sections: a user's triangle mesh or point cloud and its distance grid."""

from __future__ import annotations

from typing import Literal

from pydantic import Field

from pnmp.schema import Strict


class MeshSpec(Strict):
    """A user's triangle mesh (OBJ, PLY, STL, GLB), path relative to the scene file. Inside a watertight
    mesh is solid; an open one (a scan) is signed by the ``inside`` test. ``grid`` nodes per axis."""

    path: str
    inside: Literal["winding", "parity"] = "winding"
    squash_axes: bool = False
    grid: int = Field(128, ge=8, le=512)


class PointsSpec(Strict):
    """A user's point cloud (PLY, XYZ, NPY): distance to the nearest point minus ``radius`` (no inside)."""

    path: str
    radius: float = Field(0.0, ge=0)
    squash_axes: bool = False
    grid: int = Field(128, ge=8, le=512)
