#!/usr/bin/python3
"""Draws one configuration of a run: cubes as oriented cubes, free spheres as spheres, in the periodic box.

usage: /usr/bin/python3 tools/plot/snapshot.py SCENE TRAJ.xyz [--frame N | --step S] [-o OUT.png]
                                               [--elev DEG] [--azim DEG] [--dpi N] [--no-box]

TRAJ.xyz is the body trajectory of `fillerpack run` (PREFIX.xyz: one row per body, species, position,
orientation quaternion x y z w, template index); SCENE is the scene that made it, read for the sizes: the
side l = (K - 1) A + d of each cube template and the BH diameter d = sigma (beta eps)^(1/n) Gamma(1 - 1/n)
of each sphere template (both in the scene's length unit, as the trajectory is). Templates of other shapes
are drawn as spheres of their sphere type's diameter at their centre (marked in the legend).

--frame N picks the N-th frame (0 = the first, -1 = the last, the default), --step S the frame of step S.
A cube is drawn in its template's body frame, which for the shipped cube templates is the lattice frame of
its spheres (their edges along the body axes); the quaternion turns it into the box. Bodies are drawn at
their wrapped centres. OUT defaults to TRAJ with .png for .xyz. Needs Debian's python3-matplotlib.
"""
import argparse
import math
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection
except ImportError as e:  # a clear message instead of a traceback
    sys.exit("snapshot.py: matplotlib is not installed (%s); on Debian: apt-get install -y python3-matplotlib, "
             "then run with /usr/bin/python3" % e)

K_B_KCAL = 0.0019872042586  # kcal/mol/K, the scene format's Boltzmann constant


class SceneSizes:
    """The few scene keys that size the drawing: sphere types, exponents, kT, body lines."""

    def __init__(self, path):
        self.types, self.templates = {}, []
        n, kT, temperature, real, pairs = 12, 1.0, None, False, {}
        bodies = []
        with open(path) as f:
            for number, raw in enumerate(f, 1):
                line = raw.split("#", 1)[0].strip()
                if "=" not in line:
                    continue
                key, value = (s.strip() for s in line.split("=", 1))
                w = value.split()
                try:
                    if key == "sphere_type":
                        self.types[w[0]] = (float(w[1]), float(w[2]))
                    elif key == "n":
                        n = int(value)
                    elif key == "kT":
                        kT = float(value)
                    elif key == "temperature":
                        temperature = float(w[0])
                    elif key == "units":
                        real = value == "real"
                    elif key == "n_pair" and w[0] == w[1]:
                        pairs[w[0]] = int(w[2])
                    elif key == "body":
                        bodies.append((number, w))
                except (IndexError, ValueError):
                    sys.exit("snapshot.py: %s:%d: key '%s': cannot read '%s'" % (path, number, key, value))
        if real:
            if temperature is None:
                sys.exit("snapshot.py: %s: units = real needs 'temperature'" % path)
            kT = K_B_KCAL * temperature
        self.n_of = lambda t: pairs.get(t, n)
        self.kT = kT
        for number, w in bodies:
            self.templates.append(self._template(path, number, w))

    def contact(self, t):
        sigma, eps = self.types[t]
        return sigma * (eps / self.kT) ** (1.0 / self.n_of(t))

    def diameter(self, t):
        return self.contact(t) * math.gamma(1.0 - 1.0 / self.n_of(t))

    def _template(self, path, number, w):
        def type_at(i):
            if i >= len(w) or w[i] not in self.types:
                sys.exit("snapshot.py: %s:%d: key 'body': unknown sphere type in '%s'" % (path, number, " ".join(w)))
            return w[i]

        if w[0] == "sphere":
            return ("sphere", self.diameter(type_at(1)))
        if w[0] == "cube":
            t = type_at(3)
            a = float(w[5]) if len(w) > 5 else self.contact(t)
            return ("cube", (int(w[1]) - 1) * a + self.diameter(t))
        if w[0] == "cluster":
            return ("other", min(self.diameter(t) for t in self.types))
        return ("other", self.diameter(type_at(3 if w[0] == "platelet" else 2)))


def read_frame(path, frame, step):
    """(box side, step, rows) of the chosen frame of an extended-XYZ body trajectory."""
    frames = []
    with open(path) as f:
        lines = f.read().split("\n")
    i = 0
    while i < len(lines) and lines[i].strip():
        try:
            count = int(lines[i])
        except ValueError:
            sys.exit("snapshot.py: %s:%d: expected a body count, got '%s'" % (path, i + 1, lines[i][:40]))
        if i + 2 + count > len(lines):
            break  # a frame cut short by a run that was killed mid-write
        frames.append((i, count))
        i += 2 + count
    if not frames:
        sys.exit("snapshot.py: %s: no complete frame" % path)

    def header(at):
        comment = lines[at + 1]
        if "orientation:R:4" not in comment:
            sys.exit("snapshot.py: %s:%d: not a body trajectory (no orientation column); give PREFIX.xyz, "
                     "not PREFIX.spheres.xyz" % (path, at + 2))
        kv = {}
        lattice = comment.split('Lattice="', 1)[1].split('"', 1)[0].split()
        kv["box"] = float(lattice[0])
        kv["step"] = int(comment.split("Step=", 1)[1].split()[0])
        return kv

    if step is not None:
        chosen = [fr for fr in frames if header(fr[0])["step"] == step]
        if not chosen:
            sys.exit("snapshot.py: %s: no frame of step %d (steps %d..%d)" %
                     (path, step, header(frames[0][0])["step"], header(frames[-1][0])["step"]))
        at, count = chosen[0]
    else:
        if not -len(frames) <= frame < len(frames):
            sys.exit("snapshot.py: %s: frame %d does not exist (%d frames)" % (path, frame, len(frames)))
        at, count = frames[frame]
    kv = header(at)
    rows = []
    for k in range(count):
        w = lines[at + 2 + k].split()
        try:
            rows.append((w[0], [float(v) for v in w[1:4]], [float(v) for v in w[4:8]], int(w[8])))
        except (IndexError, ValueError):
            sys.exit("snapshot.py: %s:%d: not a body row: '%s'" % (path, at + 3 + k, lines[at + 2 + k][:60]))
    return kv["box"], kv["step"], rows


def rotation(q):
    """A(q), body frame to box, q = (x, y, z, w) as the trajectory writes it."""
    x, y, z, w = q
    s = 1.0 / math.sqrt(x * x + y * y + z * z + w * w)
    x, y, z, w = x * s, y * s, z * s, w * s
    return [[w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z]]


def apply(a, v):
    return [sum(a[i][j] * v[j] for j in range(3)) for i in range(3)]


LIGHT = [0.45, -0.35, 0.82]


def shade(rgb, normal):
    lam = max(0.0, sum(n * l for n, l in zip(normal, LIGHT)))
    f = 0.35 + 0.65 * lam
    return (rgb[0] * f, rgb[1] * f, rgb[2] * f, 1.0)


def cube_faces(centre, a, side):
    h = 0.5 * side
    faces = []
    for axis in range(3):
        for sign in (-1.0, 1.0):
            u, v = [k for k in range(3) if k != axis]
            corners = []
            for cu, cv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                p = [0.0, 0.0, 0.0]
                p[axis], p[u], p[v] = sign * h, cu * h, cv * h
                corners.append([c + d for c, d in zip(centre, apply(a, p))])
            n = [0.0, 0.0, 0.0]
            n[axis] = sign
            faces.append((corners, apply(a, n)))
    return faces


def sphere_faces(centre, d, rings=7, segments=12):
    r = 0.5 * d
    faces = []
    for i in range(rings):
        t0, t1 = math.pi * i / rings, math.pi * (i + 1) / rings
        for j in range(segments):
            p0, p1 = 2 * math.pi * j / segments, 2 * math.pi * (j + 1) / segments
            quad = []
            for t, p in ((t0, p0), (t0, p1), (t1, p1), (t1, p0)):
                quad.append([centre[0] + r * math.sin(t) * math.cos(p), centre[1] + r * math.sin(t) * math.sin(p),
                             centre[2] + r * math.cos(t)])
            tm, pm = 0.5 * (t0 + t1), 0.5 * (p0 + p1)
            faces.append((quad, [math.sin(tm) * math.cos(pm), math.sin(tm) * math.sin(pm), math.cos(tm)]))
    return faces


COLOURS = [(0.85, 0.45, 0.15), (0.20, 0.45, 0.80), (0.30, 0.65, 0.30), (0.60, 0.35, 0.70), (0.75, 0.70, 0.20)]


def main():
    ap = argparse.ArgumentParser(description="Draws one frame of a fillerpack body trajectory.")
    ap.add_argument("scene")
    ap.add_argument("trajectory")
    ap.add_argument("--frame", type=int, default=-1)
    ap.add_argument("--step", type=int, default=None)
    ap.add_argument("-o", "--output", default=None)
    ap.add_argument("--elev", type=float, default=22.0)
    ap.add_argument("--azim", type=float, default=-58.0)
    ap.add_argument("--dpi", type=int, default=150)
    ap.add_argument("--no-box", action="store_true")
    args = ap.parse_args()

    sizes = SceneSizes(args.scene)
    box, step, rows = read_frame(args.trajectory, args.frame, args.step)
    polys, colours, edges, seen = [], [], [], {}
    for species, pos, q, templ in rows:
        if not 0 <= templ < len(sizes.templates):
            sys.exit("snapshot.py: %s: template %d of body '%s' is not in %s (%d body lines)" %
                     (args.trajectory, templ, species, args.scene, len(sizes.templates)))
        kind, size = sizes.templates[templ]
        rgb = COLOURS[templ % len(COLOURS)]
        seen[templ] = (species, kind, size, rgb)
        faces = cube_faces(pos, rotation(q), size) if kind == "cube" else sphere_faces(pos, size)
        for quad, normal in faces:
            polys.append(quad)
            colours.append(shade(rgb, normal))
            edges.append((0, 0, 0, 0.35) if kind == "cube" else (0, 0, 0, 0))  # cube edges; spheres smooth

    fig = plt.figure(figsize=(7, 7))
    ax = fig.add_subplot(111, projection="3d")
    # One collection for every face, so that faces of different bodies are depth-sorted against each other.
    ax.add_collection3d(Poly3DCollection(polys, facecolors=colours, edgecolors=edges, linewidths=0.3))
    if not args.no_box:
        for a in (0, box):
            for b in (0, box):
                for axis in range(3):
                    p0, p1 = [0.0] * 3, [0.0] * 3
                    u, v = [k for k in range(3) if k != axis]
                    p0[u] = p1[u] = a
                    p0[v] = p1[v] = b
                    p1[axis] = box
                    ax.plot(*zip(p0, p1), color="grey", linewidth=0.7)
    margin = 0.1 * box
    for setter in (ax.set_xlim, ax.set_ylim, ax.set_zlim):
        setter(-margin, box + margin)
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(elev=args.elev, azim=args.azim)
    ax.set_axis_off()
    handles = [plt.Line2D([], [], marker="s" if kind == "cube" else "o", linestyle="", color=rgb,
                          label="%s (%s %s %.4g)" % (species, kind, "side" if kind == "cube" else "d", size))
               for species, kind, size, rgb in (seen[t] for t in sorted(seen))]
    ax.legend(handles=handles, loc="upper left", fontsize=8)
    ax.set_title("%s: step %d, %d bodies, box %.4g" % (args.trajectory.split("/")[-1], step, len(rows), box), fontsize=9)
    out = args.output or (args.trajectory[:-4] if args.trajectory.endswith(".xyz") else args.trajectory) + ".png"
    fig.savefig(out, dpi=args.dpi, bbox_inches="tight")
    print("snapshot.py: wrote %s (step %d, %d bodies)" % (out, step, len(rows)))


if __name__ == "__main__":
    main()
