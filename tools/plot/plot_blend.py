#!/usr/bin/python3
"""Plots blends: each distribution's volume CDF Q3 as asked (the datasheet's curve) and as sampled (the size
classes of `fillerpack check --plan-csv`), one panel per blend, with the packing fraction a run measured.

usage: /usr/bin/python3 tools/plot/plot_blend.py OUT.png TITLE=PLAN.csv[,RESULTS.csv] [TITLE=PLAN.csv[,RESULTS.csv] ...]

PLAN.csv is `fillerpack check SCENE --plan-csv PLAN.csv`; RESULTS.csv (optional) is `fillerpack run SCENE --results
RESULTS.csv`, whose packing fraction and error bar go into the panel's title. Needs Debian's python3-matplotlib.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_plan(path):
    """{component: {"psd": [(d, Q3)], "classes": [row]}} in file order, and the size unit."""
    comps, unit = {}, ""
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            c = comps.setdefault(r["component"], {"psd": [], "classes": []})
            unit = r["unit"]
            if r["kind"] == "psd":
                c["psd"].append((float(r["d"]), float(r["share_asked"])))
            else:
                c["classes"].append(r)
    return comps, unit


def packing_fraction(path):
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            if r["quantity"] == "packing_fraction":
                return float(r["value"]), float(r["error"])
    return None


def sampled_cdf(classes):
    """The sample's Q3 at its class edges, over the classes it holds (the tails it left out are not in it)."""
    d, q, total = [], [], 0.0
    for r in classes:
        total += float(r["share_given"])
        d.append(float(r["d_hi"]))
        q.append(total)
    return [float(classes[0]["d_lo"])] + d, [0.0] + q


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    out, panels = argv[1], argv[2:]
    fig, axes = plt.subplots(1, len(panels), figsize=(5.2 * len(panels), 4.2), squeeze=False)
    for ax, spec in zip(axes[0], panels):
        title, files = spec.split("=", 1)
        plan, _, results = files.partition(",")
        comps, unit = read_plan(plan)
        for name, c in comps.items():
            line, = ax.semilogx([d for d, _ in c["psd"]], [100 * q for _, q in c["psd"]], "-", label=f"{name}: asked")
            # The sample's classes, scaled to the share of the distribution between its cuts.
            lo = next(q for d, q in c["psd"] if d >= float(c["classes"][0]["d_lo"])) if c["psd"] else 0.0
            hi = next((q for d, q in c["psd"] if d >= float(c["classes"][-1]["d_hi"])), 1.0)
            d, q = sampled_cdf(c["classes"])
            ax.semilogx(d, [100 * (lo + (hi - lo) * x) for x in q], "o--", markersize=3, color=line.get_color(),
                        label=f"{name}: sampled, at the class edges ({sum(int(r['bodies']) for r in c['classes'])} bodies)")
        if results:
            xi = packing_fraction(results)
            if xi:
                title += f"\nxi = {xi[0]:.4f} +- {xi[1]:.4f} at p* = 20"
        ax.set_title(title, fontsize=10)
        ax.set_xlabel(f"equivalent-volume diameter d ({unit})")
        ax.set_ylabel("Q3: volume finer than d (%)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


if __name__ == "__main__":
    main(sys.argv)
