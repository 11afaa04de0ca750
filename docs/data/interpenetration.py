#!/usr/bin/python3
"""Free spheres whose centres lie inside a cube: the interpenetration of small spheres into cubes (study 2).

usage: /usr/bin/python3 docs/data/interpenetration.py TRAJ.xyz [HALF_SIDE] [HULL_HALF]
Reads a body trajectory of `fillerpack run` (extended XYZ; rows 'species x y z qx qy qz qw template'), keeps the
second half of its frames and counts, per frame, the free spheres ('sphere' rows) whose centre lies, in the
body frame of some cube ('cube26' rows; the body frame is the lattice frame of the cube's spheres), within the
cube's particle volume (|x|,|y|,|z| < HALF_SIDE = l/2, default 1.5277733 for l = 3.0555466) and within the
convex hull of the cube's sphere centres (|x|,|y|,|z| < HULL_HALF = a, default 1). Prints the mean fractions
of the free spheres and their block-average errors (10 blocks). Minimum image in a cubic box.
"""
import sys

import numpy as np


def frames(path):
    with open(path) as f:
        while True:
            line = f.readline()
            if not line:
                return
            n = int(line)
            head = f.readline()
            box = float(head.split('Lattice="')[1].split()[0])
            rows = [f.readline().split() for _ in range(n)]
            yield box, rows


def rot(q):
    x, y, z, w = q.T
    r = np.empty((len(q), 3, 3))
    r[:, 0, 0] = 1 - 2 * (y * y + z * z)
    r[:, 0, 1] = 2 * (x * y - z * w)
    r[:, 0, 2] = 2 * (x * z + y * w)
    r[:, 1, 0] = 2 * (x * y + z * w)
    r[:, 1, 1] = 1 - 2 * (x * x + z * z)
    r[:, 1, 2] = 2 * (y * z - x * w)
    r[:, 2, 0] = 2 * (x * z - y * w)
    r[:, 2, 1] = 2 * (y * z + x * w)
    r[:, 2, 2] = 1 - 2 * (x * x + y * y)
    return r


path = sys.argv[1]
half = float(sys.argv[2]) if len(sys.argv) > 2 else 1.5277733
hull = float(sys.argv[3]) if len(sys.argv) > 3 else 1.0
fr = list(frames(path))
fr = fr[len(fr) // 2:]
inside, inhull = [], []
for box, rows in fr:
    s = np.array([[float(v) for v in r[1:4]] for r in rows if r[0] == "sphere"])
    c = np.array([[float(v) for v in r[1:8]] for r in rows if r[0].startswith("cube")])
    R = rot(c[:, 3:7])
    d = s[:, None, :] - c[None, :, :3]
    d -= box * np.round(d / box)
    loc = np.einsum("cji,scj->sci", R, d)  # R^T d: body-frame coordinates
    m = np.abs(loc).max(axis=2)
    inside.append((m < half).any(axis=1).mean())
    inhull.append((m < hull).any(axis=1).mean())


def blk(x, n=10):
    x = np.asarray(x)
    k = len(x) // n
    b = x[: k * n].reshape(n, k).mean(axis=1)
    return x.mean(), b.std(ddof=1) / np.sqrt(n)


a, b = blk(inside), blk(inhull)
print("frames %d; free spheres with centre inside a cube's l^3: %.4f +- %.4f; inside the hull of its sphere "
      "centres: %.4f +- %.4f" % (len(fr), a[0], a[1], b[0], b[1]))
