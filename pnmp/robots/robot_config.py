"""The scene file's ``robot`` section: an arm from a URDF, its planned joints and its collision model."""

from __future__ import annotations

from typing import Annotated

from pydantic import Field, model_validator
from pydantic import Strict as StrictType

from pnmp.bounds import MAX_COORDINATE
from pnmp.schema import Strict

LinkPair = Annotated[tuple[str, str], StrictType(False)]   # two link names, from a YAML list


class RobotSpec(Strict):
    """An arm from a URDF: a packaged model (``airo-models:ur5e``) or a URDF file (relative to the scene
    file), optionally with its MoveIt SRDF.

    The planned joints are ``joints``, or the SRDF's ``group``, or else every moving joint that mimics
    none; every other joint stays at ``fixed_joints``' value (radians or metres) or 0, and a mimic joint
    follows its joint. Their space, normalised to [-0.5, 0.5]^dof, is the scene's C-space; the obstacles
    live in the world frame (metres), with the URDF root placed at ``base_xyz`` / ``base_rpy``."""

    urdf: str
    srdf: str | None = None               # its <disable_collisions> pairs are allowed to touch
    group: str | None = None              # a planning group of the SRDF
    joints: list[str] | None = Field(None, min_length=1)
    fixed_joints: dict[str, float] = {}
    end_link: str | None = None           # the chain from the root to this link only (None: the whole tree)
    base_xyz: list[Annotated[float, Field(ge=-MAX_COORDINATE, le=MAX_COORDINATE)]] = Field([0.0, 0.0, 0.0], min_length=3,
                                                                                        max_length=3)
    base_rpy: list[float] = Field([0.0, 0.0, 0.0], min_length=3, max_length=3)
    spheres_per_shape: int = Field(8, ge=1, le=64)   # balls covering each collision mesh (robot-scene
                                                     # distance: conservative, pnmp/geometry/link_spheres.py)
    self_spheres_per_shape: int = Field(4, ge=1, le=64)  # smaller balls per mesh for self-collision
    sphere_tolerance: float = Field(0.015, gt=0)     # metres: self-collision balls' radius beyond the
                                                     # largest ball inside the link at the same centre
    allowed_collisions: list[LinkPair] = []          # link pairs never checked (besides adjacent ones)
    sdf_resolution: float = Field(0.01, gt=0)        # metres, the grid of the scene's signed distance
    path_step_rad: float = Field(0.01, gt=0)         # largest joint motion between success checks
    max_joint_speed: float = Field(1.0, gt=0)        # rad/s (m/s): a joint's speed limit where the URDF and
                                                     # joint_limits give none (trajectories written out)
    max_joint_acceleration: float = Field(2.0, gt=0)  # rad/s^2 (m/s^2): likewise, a joint's acceleration limit
    joint_limits: str | None = None                  # a MoveIt config's joint_limits.yaml (relative to the scene)

    @model_validator(mode="after")
    def _joints(self) -> RobotSpec:
        if self.group is not None and self.srdf is None:
            raise ValueError("group: a planning group needs the SRDF that defines it (robot.srdf)")
        if self.group is not None and self.joints is not None:
            raise ValueError("give either 'group' or 'joints', not both")
        return self
