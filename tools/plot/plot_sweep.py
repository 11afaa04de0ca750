#!/usr/bin/python3
"""Plots the table of `fillerpack sweep`: packing fraction and, for scenes with cubes, <P2> of the cube edges
against the swept parameter, with their error bars.

usage: /usr/bin/python3 tools/plot/plot_sweep.py DIR/sweep.csv [OUT.png]

The top panel is xi +- error; the middle one, when the table has P2_cubes, <P2> +- error with the isotropic
value for as many randomly oriented cubes (dashed: a sample is ordered only well above it); the bottom one the
measured p* +- error and the temperatures, which show whether each point held its state. OUT defaults to the
table's name with .png. Needs Debian's python3-matplotlib (apt-get install -y python3-matplotlib).
"""
import csv
import math
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as e:  # a clear message instead of a traceback
    sys.exit("plot_sweep.py: matplotlib is not installed (%s); on Debian: apt-get install -y python3-matplotlib, "
             "then run with /usr/bin/python3" % e)


def read_table(path):
    try:
        with open(path, newline="") as f:
            rows = [r for r in csv.reader(f) if r]
    except OSError as e:
        sys.exit("plot_sweep.py: %s: %s" % (path, e.strerror))
    if not rows or not rows[0] or "xi [1]" not in rows[0]:
        sys.exit("plot_sweep.py: %s: not a fillerpack sweep table (no 'xi [1]' column)" % path)
    header, body = rows[0], rows[1:]
    if not body:
        sys.exit("plot_sweep.py: %s: no completed point yet" % path)
    col = {}
    for i, h in enumerate(header):
        values = []
        for n, r in enumerate(body, 2):
            try:
                values.append(float(r[i]) if h != "state_hash" else r[i])
            except (IndexError, ValueError):
                sys.exit("plot_sweep.py: %s:%d: column '%s' is not a number" % (path, n, h))
        col[h] = values
    return header, col


def finite(v):
    return [x if math.isfinite(x) else 0.0 for x in v]


def main():
    if len(sys.argv) not in (2, 3) or sys.argv[1] in ("-h", "--help"):
        sys.exit(__doc__)
    path = sys.argv[1]
    out = sys.argv[2] if len(sys.argv) == 3 else (path[:-4] if path.endswith(".csv") else path) + ".png"
    header, col = read_table(path)
    param = header[0]
    order = sorted(range(len(col[param])), key=lambda i: col[param][i])
    x = [col[param][i] for i in order]
    pick = lambda name: [col[name][i] for i in order]  # noqa: E731
    has_p2 = "P2_cubes [1]" in col
    panels = 3 if has_p2 else 2
    fig, axes = plt.subplots(panels, 1, figsize=(6.5, 2.6 * panels + 0.6), sharex=True)
    ax = axes[0]
    ax.errorbar(x, pick("xi [1]"), yerr=finite(pick("xi_err [1]")), marker="o", capsize=3)
    ax.set_ylabel("packing fraction xi")
    ax.set_title("fillerpack sweep: %s (%d points)" % (path, len(x)))
    if has_p2:
        ax = axes[1]
        ax.errorbar(x, pick("P2_cubes [1]"), yerr=finite(pick("P2_cubes_err [1]")), marker="s", capsize=3,
                    color="tab:orange", label="<P2> of cube edges")
        ax.plot(x, pick("P2_isotropic [1]"), linestyle="--", color="grey", label="isotropic, same N")
        ax.set_ylabel("<P2>")
        ax.legend(fontsize=8)
    ax = axes[-1]
    ax.errorbar(x, pick("p_star_measured [1]"), yerr=finite(pick("p_star_measured_err [1]")), marker="^", capsize=3,
                color="tab:green", label="p* measured")
    ax.set_ylabel("p*")
    t_trans = [h for h in header if h.startswith("T_trans [")][0]
    t_rot = [h for h in header if h.startswith("T_rot [")][0]
    tax = ax.twinx()
    tax.plot(x, pick(t_trans), marker=".", color="tab:red", label="T_trans")
    tax.plot(x, pick(t_rot), marker=".", color="tab:purple", label="T_rot")
    tax.set_ylabel("T %s" % t_trans[len("T_trans "):])
    lines = ax.get_legend_handles_labels()[0] + tax.get_legend_handles_labels()[0]
    ax.legend(lines, [l.get_label() for l in lines], fontsize=8)
    ax.set_xlabel(param)
    fig.tight_layout()
    fig.savefig(out, dpi=130)
    print("plot_sweep.py: wrote %s (%d points)" % (out, len(x)))


if __name__ == "__main__":
    main()
