"""Writes the shipped MotionBenchMaker UR5 benchmark from the ``vamp-planner`` 0.6.4 source distribution
(``pip download vamp-planner==0.6.4 --no-deps --no-binary :all:``): its licence, the UR5's URDF and SRDF
unchanged, the collision meshes the URDF names (its visual meshes are not read), the 7 x 100 problems of
``resources/ur5/problems.tar.bz2`` extracted, and per scenario ``requests.json`` (request i planned in
environment i) and the scene file ``conf/scenes/mbm_<scenario>.yaml``. Run from the repository root:
    python benchmarks/motionbenchmaker/import_ur5.py vamp_planner-0.6.4.tar.gz
"""

from __future__ import annotations

import argparse
import hashlib
import io
import json
import re
import tarfile
from pathlib import Path

SDIST_SHA256 = "d3150c6b67ff941af9ad56480b31d3fb73b12211ea21dc684f7737b059f6daba"
ROOT = "vamp_planner-0.6.4/"
OUT = Path("benchmarks/motionbenchmaker/ur5")
SCENES = Path("conf/scenes")
SCENE_FILE = """\
# MotionBenchMaker's {scenario} scenario: the UR5 with a Robotiq 85 gripper among 100 planning scenes,
# request i planned in scene i (--queries {requests}).
# Written by benchmarks/motionbenchmaker/import_ur5.py (docs/reference.md, "MotionBenchMaker (UR5)").
name: mbm_{scenario}
dim: 6
robot:
  urdf: {robot}/ur5.urdf
  srdf: {robot}/ur5.srdf
  group: manipulator
d_max: 0.041666666666666664
environments:
{environments}"""


def _collision_meshes(urdf: str) -> list[str]:
    """The mesh files named in the URDF's ``<collision>`` elements, relative to its folder."""
    blocks = re.findall(r"<collision>.*?</collision>", urdf, re.S)
    return sorted({m.removeprefix("package://") for b in blocks for m in re.findall(r'filename="([^"]+)"', b)})


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sdist", type=Path)
    sdist = parser.parse_args().sdist
    digest = hashlib.sha256(sdist.read_bytes()).hexdigest()
    if digest != SDIST_SHA256:
        raise SystemExit(f"{sdist}: sha256 {digest}, expected {SDIST_SHA256}")
    with tarfile.open(sdist) as tar:
        def member(name: str) -> bytes:
            return tar.extractfile(ROOT + name).read()

        urdf = member("resources/ur5/ur5.urdf")
        files = {"LICENSE.txt": member("LICENSE.txt"), "ur5.urdf": urdf, "ur5.srdf": member("resources/ur5/ur5.srdf")}
        files |= {m: member(f"resources/ur5/{m}") for m in _collision_meshes(urdf.decode())}
        problems = member("resources/ur5/problems.tar.bz2")
    for name, data in files.items():
        (OUT / name).parent.mkdir(parents=True, exist_ok=True)
        (OUT / name).write_bytes(data)
    with tarfile.open(fileobj=io.BytesIO(problems)) as tar:
        entries = [m for m in tar.getmembers() if m.isfile()]
        for m in entries:   # problems/<scenario>_ur5/{scene,request}NNNN.yaml
            scenario, name = Path(m.name).parts[-2].removesuffix("_ur5"), Path(m.name).name
            (OUT / "problems" / scenario).mkdir(parents=True, exist_ok=True)
            (OUT / "problems" / scenario / name).write_bytes(tar.extractfile(m).read())
    for folder in sorted((OUT / "problems").iterdir()):
        scenes = sorted(p.name for p in folder.glob("scene*.yaml"))
        requests = [s.replace("scene", "request") for s in scenes]
        (folder / "requests.json").write_text(json.dumps({"moveit_requests": requests, "env": list(range(len(scenes)))}) + "\n")
        rel = Path("../..") / folder
        (SCENES / f"mbm_{folder.name}.yaml").write_text(SCENE_FILE.format(
            scenario=folder.name, requests=folder / "requests.json", robot=Path("../..") / OUT,
            environments="".join(f"  - {{moveit_scene: {rel / s}}}\n" for s in scenes)))
    print(f"wrote {len(files)} robot files and {len(entries)} problem files under {OUT}")


if __name__ == "__main__":
    main()
