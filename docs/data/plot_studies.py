#!/usr/bin/python3
"""Plots for docs/studies.md that tools/plot/plot_sweep.py does not draw.

usage (from the repository root, after the runs of docs/studies.md):
  /usr/bin/python3 docs/data/plot_studies.py series  SWEEP_DIR PARAM OUT.png   # xi(t), <P2>(t) of every point
  /usr/bin/python3 docs/data/plot_studies.py study2  STUDY2_CSV STUDY1_CSV PURE_CSV|- OUT.png [MORE_CSV...]
  /usr/bin/python3 docs/data/plot_studies.py study1  STUDY1_CSV OUT.png   # xi and <P2> (with P4) against p*
  /usr/bin/python3 docs/data/plot_studies.py rdf2    EARLY_rdf.csv LATE_rdf.csv OUT.png  # study 3, both RDFs
Reads the sweep tables (sweep.csv) and the points' run.thermo.csv. Needs python3-matplotlib.
"""
import csv
import glob
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def table(path):
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if r]
    head = rows[0]
    out = {h: [] for h in head}
    for r in rows[1:]:
        for h, v in zip(head, r):
            try:
                out[h].append(float(v))
            except ValueError:
                out[h].append(v)
    return head, out


def col(t, prefix):
    head, data = t
    for h in head:
        if h.split(" [")[0] == prefix:
            return data[h]
    raise KeyError(prefix)


def series(sweep_dir, param, out):
    dirs = glob.glob(os.path.join(sweep_dir, param + "=*"))
    dirs.sort(key=lambda d: float(d.rsplit("=", 1)[1]))
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    cmap = plt.get_cmap("viridis")
    for i, d in enumerate(dirs):
        p = os.path.join(d, "run.thermo.csv")
        if not os.path.exists(p):
            continue
        t = table(p)
        time = col(t, "time")
        c = cmap(i / max(1, len(dirs) - 1))
        lab = "%s = %s" % (param, d.rsplit("=", 1)[1])
        a1.plot(time, col(t, "packing_fraction"), color=c, lw=1, label=lab)
        try:
            p2 = col(t, "P2_cubes")
            tt = [x for x, y in zip(time, p2) if isinstance(y, float) and math.isfinite(y)]
            yy = [y for y in p2 if isinstance(y, float) and math.isfinite(y)]
            a2.plot(tt, yy, color=c, lw=1)
        except KeyError:
            pass
    tmax = a1.get_xlim()[1]
    for a in (a1, a2):
        a.axvspan(0, tmax / 2, color="grey", alpha=0.12, lw=0)
    a1.set_ylabel("packing fraction xi [1]")
    a2.set_ylabel("<P2> of cube edges [1]")
    a2.set_xlabel("time [t]")
    a1.set_title("time series (shaded: first half, discarded as equilibration)")
    a1.legend(fontsize=7, ncol=3)
    fig.tight_layout()
    fig.savefig(out, dpi=95)


def study1(path, out):
    t = table(path)
    p = col(t, "p_star")
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 7), sharex=True)
    a1.errorbar(p, col(t, "xi"), yerr=col(t, "xi_err"), fmt="o-", ms=4, capsize=3)
    a1.set_ylabel("packing fraction xi [1]")
    a1.set_title("125 hollow 26-sphere cubes from the 2l superlattice")
    a2.errorbar(p, col(t, "P2_cubes"), yerr=col(t, "P2_cubes_err"), fmt="o-", ms=4, capsize=3, label="<P2> (live, run summary)")
    a2.plot(p, col(t, "P2_isotropic"), "k--", lw=1, label="<P2> isotropic, 125 random cubes")
    try:
        a2.errorbar(p, col(t, "P4"), yerr=col(t, "P4_err"), fmt="s-", ms=4, capsize=3, label="cubatic P4 (analyze)")
        a2.plot(p, col(t, "P4_isotropic"), "k:", lw=1, label="P4 isotropic")
    except KeyError:
        pass
    a2.set_ylabel("order parameter [1]")
    a2.set_xlabel("p* [1]")
    a2.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=95)


def study2(path, s1, pure, out, more=()):
    t = table(path)
    x = col(t, "d/l")
    for extra in more:  # further tables of the same columns (a point rerun with other settings)
        te = table(extra)
        for h in t[0]:
            t[1][h] += te[1].get(h, [float("nan")] * len(te[1][te[0][0]]))
    order = sorted(range(len(x)), key=lambda i: x[i])
    t = (t[0], {h: [v[i] for i in order] for h, v in t[1].items()})
    x = col(t, "d/l")
    t1 = table(s1)
    i20 = [i for i, v in enumerate(col(t1, "p_star")) if v == 20.0][0]
    tp = table(pure) if pure != "-" else None
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 7), sharex=True)
    a1.errorbar(x, col(t, "xi"), yerr=col(t, "xi_err"), fmt="o-", ms=4, capsize=3, label="125 cubes + 125 spheres")
    xc, ec = col(t1, "xi")[i20], col(t1, "xi_err")[i20]
    a1.axhspan(xc - ec, xc + ec, color="C1", alpha=0.3)
    a1.axhline(xc, color="C1", ls="--", label="pure cubes (study 1, p* = 20): %.4f" % xc)
    if tp:
        xs, es = col(tp, "xi")[0], col(tp, "xi_err")[0]
        a1.axhspan(xs - es, xs + es, color="C2", alpha=0.3)
        a1.axhline(xs, color="C2", ls=":", label="pure spheres (p* = 20): %.4f" % xs)
    a1.set_ylabel("packing fraction xi [1]")
    a1.set_title("equal numbers of cubes and spheres, p* = 20")
    a1.legend(fontsize=8)
    a2.errorbar(x, col(t, "P2_cubes"), yerr=col(t, "P2_cubes_err"), fmt="o-", ms=4, capsize=3, label="<P2> mixture")
    a2.plot(x, col(t, "P2_isotropic"), "k--", lw=1, label="isotropic, 125 random cubes")
    pc, pe = col(t1, "P2_cubes")[i20], col(t1, "P2_cubes_err")[i20]
    a2.axhspan(pc - pe, pc + pe, color="C1", alpha=0.3)
    a2.axhline(pc, color="C1", ls="--", label="pure cubes (study 1, p* = 20)")
    a2.set_ylabel("<P2> of cube edges [1]")
    a2.set_xlabel("d/l [1]")
    a2.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=95)


def rdf2(early, late, out):
    fig, ax = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    te, tl = table(early), table(late)
    pairs = [h[len("g "):-len(" [1]")] for h in te[0] if h.startswith("g ")]
    for a, p in zip(ax, pairs):
        for t, ls, lab in ((te, "--", "early (steps 5000-15000)"), (tl, "-", "late (steps 31000-60000)")):
            r, g, e = t[1][t[0][0]], col(t, "g " + p), col(t, "g_err " + p)
            (line,) = a.plot(r, g, ls=ls, label=lab)
            a.fill_between(r, [x - (y if math.isfinite(y) else 0) for x, y in zip(g, e)],
                           [x + (y if math.isfinite(y) else 0) for x, y in zip(g, e)], color=line.get_color(),
                           alpha=0.25, lw=0)
        a.axhline(1, color="grey", lw=0.8)
        a.set_ylabel("g(r) " + p)
        a.legend(fontsize=8)
    ax[0].set_title("RDFs of body centres, 216 cubes + 216 spheres, d/l = 1.25, p* = 20")
    ax[-1].set_xlabel("r [l]")
    fig.tight_layout()
    fig.savefig(out, dpi=95)


if __name__ == "__main__":
    a = sys.argv[1:]
    if a[0] == "series":
        series(a[1], a[2], a[3])
    elif a[0] == "study1":
        study1(a[1], a[2])
    elif a[0] == "rdf2":
        rdf2(a[1], a[2], a[3])
    elif a[0] == "study2":
        study2(a[1], a[2], a[3], a[4], a[5:])
    else:
        sys.exit(__doc__)
