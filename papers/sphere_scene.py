"""Writes a large generated scene for the loading benchmark: a world of
latitude-longitude spheres in one OFF file (n rings, 2n segments: 4 n^2
triangles per sphere less the poles' slivers, which are kept: a soup), a small
tetrahedron robot, and a problem file whose start and goal are free, in the
gaps either side of the second sphere (a path goes round it).

    /usr/bin/python3 papers/sphere_scene.py --triangles 360000 --out DIR

Deterministic (no randomness). Not committed data: made on demand."""
import argparse
import math
import os
import sys

import numpy as np


def sphere(rings, center, radius):
    """Vertices and triangles of one closed, consistently oriented UV sphere."""
    segments = 2 * rings
    theta = np.linspace(0.0, math.pi, rings + 1)
    phi = np.linspace(0.0, 2 * math.pi, segments, endpoint=False)
    t, p = np.meshgrid(theta[1:-1], phi, indexing="ij")
    ring = np.stack([np.sin(t) * np.cos(p), np.sin(t) * np.sin(p), np.cos(t)], axis=-1).reshape(-1, 3)
    verts = np.vstack([[0, 0, 1], ring, [0, 0, -1]]) * radius + center
    north, south = 0, len(verts) - 1
    idx = lambda i, j: 1 + i * segments + (j % segments)  # noqa: E731
    tris = []
    j = np.arange(segments)
    tris.append(np.stack([np.full(segments, north), idx(0, j), idx(0, j + 1)], axis=1))
    for i in range(rings - 2):
        a, b, c, d = idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1)
        tris.append(np.stack([a, b, c], axis=1))
        tris.append(np.stack([a, c, d], axis=1))
    tris.append(np.stack([np.full(segments, south), idx(rings - 2, j + 1), idx(rings - 2, j)], axis=1))
    return verts, np.vstack(tris)


def write_off(path, verts, tris):
    with open(path + ".tmp", "w") as f:
        f.write(f"OFF\n{len(verts)} {len(tris)} 0\n")
        np.savetxt(f, verts, fmt="%.9g")
        np.savetxt(f, np.hstack([np.full((len(tris), 1), 3), tris]), fmt="%d")
    os.replace(path + ".tmp", path)


def world(triangles, spheres):
    """`spheres` spheres in a row, together about `triangles` triangles."""
    rings = max(3, round(math.sqrt(triangles / spheres / 4)))
    vs, ts, offset = [], [], 0
    for k in range(spheres):
        v, t = sphere(rings, np.array([3.0 * k, 0.0, 0.0]), 1.0)
        vs.append(v)
        ts.append(t + offset)
        offset += len(v)
    return np.vstack(vs), np.vstack(ts)


CFG = """[problem]
name = {name}
robot = {name}_robot.off
world = {name}_env.off
{poses}volume.min.x = -2
volume.min.y = -2
volume.min.z = -2
volume.max.x = {xmax}
volume.max.y = 2
volume.max.z = 2
"""


def pose_lines(which, x):
    """OMPL.app's pose keys: position (x, 0, 0), no rotation."""
    keys = {"x": x, "y": 0, "z": 0, "theta": 0, "axis.x": 1, "axis.y": 0, "axis.z": 0}
    return "".join(f"{which}.{k} = {v}\n" for k, v in keys.items())


def write_scene(out, triangles, spheres=4):
    """Writes NAME.cfg, NAME_env.off, NAME_robot.off into `out`; returns (cfg, world triangle count)."""
    os.makedirs(out, exist_ok=True)
    name = f"spheres-{triangles}"
    v, t = world(triangles, spheres)
    write_off(os.path.join(out, name + "_env.off"), v, t)
    robot_v = np.array([[0.1, 0.1, 0.1], [0.1, -0.1, -0.1], [-0.1, 0.1, -0.1], [-0.1, -0.1, 0.1]])
    robot_t = np.array([[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]])
    write_off(os.path.join(out, name + "_robot.off"), robot_v, robot_t)
    cfg = os.path.join(out, name + ".cfg")
    with open(cfg + ".tmp", "w") as f:
        f.write(CFG.format(name=name, poses=pose_lines("start", 1.5) + pose_lines("goal", 4.5), xmax=3.0 * spheres))
    os.replace(cfg + ".tmp", cfg)
    return cfg, len(t)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--triangles", type=int, required=True, help="about this many world triangles")
    ap.add_argument("--spheres", type=int, default=4)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    if a.triangles < 100 or a.spheres < 1:
        sys.exit("sphere_scene: --triangles must be >= 100 and --spheres >= 1")
    cfg, n = write_scene(a.out, a.triangles, a.spheres)
    print(f"{cfg}: {n} world triangles")


if __name__ == "__main__":
    main()
