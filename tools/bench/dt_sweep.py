#!/usr/bin/python3
"""Speed against error of the time step (docs/performance.md): runs a scene at several time steps with each integrator
and measures what a larger dt costs in accuracy and saves in time.

usage: /usr/bin/python3 tools/bench/dt_sweep.py [--build DIR] [--scene SCENE] [options]   (--help for all)

  1. Equilibrates the scene once (--equil-time at --equil-dt, NO_SQUISH) and keeps its final checkpoint.
  2. Starts every (integrator, dt) run from that state (`fillerpack run --initial-state`), through a copy of
     the scene with dt, integrator, steps and seed replaced. Every run covers the same simulated time
     (--time), so a larger dt takes fewer steps; its first --discard of time is dropped as the transient
     from the equilibration's dt to its own.
  3. Per run: <T_trans> - kT and <T_rot> - kT, the packing fraction <xi> and its shift against the
     smallest dt (both integrators pooled), each with a blocking error bar, and the cost in CPU and wall
     seconds per unit of simulated time and per 1000 steps, with the load average around the run.
     A run that a guard stops (or a fixed-point overflow) is "unstable", and larger dt are not tried.
  4. Fits each error linearly in dt through every stable dt (resolving a trend below one point's error bar)
     and reads off the largest dt within the tolerances (--tol-T, --tol-xi).
  5. Writes OUT/LABEL.csv and OUT/LABEL_table.md, and with matplotlib OUT/LABEL_front.png (each error
     against the cost per unit simulated time, one line per integrator, points labelled by dt) and
     OUT/LABEL_vs_dt.png (each error against dt, with the fits). --reanalyze redoes 3 to 5 from kept runs.

Only the standard library is needed for the measurement; the plot needs Debian's python3-matplotlib.
Numbers are in the scene's reduced units: time t, energy e (temperatures as k_B T in e).
"""
import argparse
import csv
import math
import os
import re
import resource
import subprocess
import sys
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
INTEGRATORS = ("no_squish", "fincham")
# What `fillerpack run` says when a guard rail or the fixed-point range stops a run (lib/sim/guards.cpp,
# lib/force/pair_forces.cpp): the integration became unstable at that dt, which is a result, not a failure.
UNSTABLE = re.compile(r"guard: |fixed-point overflow|has shrunk below twice the largest cutoff")


def die(msg):
    sys.exit("dt_sweep: error: " + msg)


def positive_float(text):
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError("'%s' is not a number" % text)
    if not (math.isfinite(v) and v > 0):
        raise argparse.ArgumentTypeError("'%s' is not a finite number > 0" % text)
    return v


def float_list(text):
    vals = [positive_float(t) for t in text.split(",") if t.strip()]
    if not vals:
        raise argparse.ArgumentTypeError("empty list")
    return sorted(set(vals))


def integrator_list(text):
    names = [t.strip() for t in text.split(",") if t.strip()]
    for n in names:
        if n not in INTEGRATORS:
            raise argparse.ArgumentTypeError("unknown integrator '%s' (known: %s)" % (n, ", ".join(INTEGRATORS)))
    if not names:
        raise argparse.ArgumentTypeError("empty list")
    return names


def parse_args(argv):
    ap = argparse.ArgumentParser(
        prog="dt_sweep.py", description=__doc__.split("\n\n")[0],
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="Times are in the scene's time unit t (reduced units), temperatures in e (k_B T).\n"
               "The documented sweeps and their commands: tools/bench/results/dt_sweep/README.md; the main one:\n"
               "  /usr/bin/python3 tools/bench/dt_sweep.py --build build --scene examples/cubes125.scene")
    ap.add_argument("--build", default=os.path.join(REPO, "build"),
                    help="CMake build directory holding tools/fillerpack (default: build under the repo root)")
    ap.add_argument("--scene", default=os.path.join(REPO, "examples", "cubes125.scene"),
                    help="scene file (default examples/cubes125.scene)")
    ap.add_argument("--label", help="name of the outputs (default: the scene's base name)")
    ap.add_argument("--dts", type=float_list, default=float_list("0.001,0.0025,0.005,0.0075,0.01,0.015,0.02,0.03"),
                    help="comma-separated time steps in t; the smallest is the reference for the packing "
                         "fraction (default 0.001,0.0025,0.005,0.0075,0.01,0.015,0.02,0.03)")
    ap.add_argument("--integrators", type=integrator_list, default=list(INTEGRATORS),
                    help="comma-separated: no_squish, fincham (default both)")
    ap.add_argument("--time", type=positive_float, default=100.0,
                    help="simulated time of every run, in t (default 100)")
    ap.add_argument("--discard", type=positive_float, default=10.0,
                    help="leading time of every run that is not averaged, in t (default 10)")
    ap.add_argument("--sample-every", type=positive_float, default=0.02,
                    help="sampling interval of the averages, in t (rounded to whole steps; default 0.02)")
    ap.add_argument("--equil-time", type=positive_float, default=60.0,
                    help="simulated time of the one equilibration run, in t (default 60)")
    ap.add_argument("--equil-dt", type=positive_float, default=0.0025,
                    help="time step of the equilibration run, in t (default 0.0025)")
    ap.add_argument("--initial-state", metavar="CKPT",
                    help="skip the equilibration: start every run from this checkpoint of the scene")
    ap.add_argument("--tol-T", type=positive_float, default=0.005,
                    help="tolerance of |<T> - kT| / kT for the recommendation (default 0.005)")
    ap.add_argument("--tol-xi", type=positive_float, default=1e-3,
                    help="tolerance of the packing-fraction shift for the recommendation (default 1e-3)")
    ap.add_argument("--threads", type=int, default=1, help="worker threads per run (default 1)")
    ap.add_argument("--seed", type=int, help="seed of the first run, the next runs count up (default: the scene's + 1)")
    ap.add_argument("--out", default=os.path.join(REPO, "tools", "bench", "results", "dt_sweep"),
                    help="directory for LABEL.csv, LABEL_table.md, LABEL_front.png, LABEL_vs_dt.png (default "
                         "tools/bench/results/dt_sweep)")
    ap.add_argument("--work", help="directory for the runs' files (default: a new temporary directory, kept)")
    ap.add_argument("--no-plot", action="store_true", help="write the CSV and the table only")
    ap.add_argument("--reanalyze", action="store_true",
                    help="run nothing: redo the averages, fits and plots of an earlier sweep from OUT/LABEL.csv "
                         "(its costs) and the thermo files in --work (with this --discard and tolerances)")
    a = ap.parse_args(argv)
    if a.reanalyze and not (a.work and os.path.isdir(a.work)):
        ap.error("--reanalyze needs --work DIR, the directory of the earlier sweep's runs")
    if a.discard >= a.time and not a.reanalyze:
        ap.error("--discard (%g t) must be shorter than --time (%g t)" % (a.discard, a.time))
    if not 1 <= a.threads <= 1024:
        ap.error("--threads must be in 1..1024")
    if a.seed is not None and not 0 <= a.seed < 2 ** 64 - 1000:
        ap.error("--seed must be in 0..2^64-1000")
    exe = os.path.join(a.build, "tools", "fillerpack")
    if not a.reanalyze and not (os.path.isfile(exe) and os.access(exe, os.X_OK)):
        ap.error("no fillerpack executable at %s: build it (cmake --build %s --target fillerpack_cli) or give --build"
                 % (exe, a.build))
    a.exe = os.path.abspath(exe)
    if not os.path.isfile(a.scene):
        ap.error("scene '%s' not found" % a.scene)
    a.scene = os.path.abspath(a.scene)
    if a.initial_state:
        if not os.path.isfile(a.initial_state):
            ap.error("--initial-state '%s' not found" % a.initial_state)
        a.initial_state = os.path.abspath(a.initial_state)
    a.label = a.label or os.path.splitext(os.path.basename(a.scene))[0]
    if not re.fullmatch(r"[A-Za-z0-9_.-]+", a.label):
        ap.error("--label may hold letters, digits and _ . - only")
    return a


# ---- scenes and runs ------------------------------------------------------------------------------------

def scene_with(text, scene_dir, values):
    """The scene text with the keys of values set (replaced where present, appended otherwise). A cluster
    file is named relative to its scene's directory, so it is made absolute for a copy written elsewhere."""
    out, seen = [], set()
    for line in text.splitlines():
        body = line.split("#", 1)[0]
        key = body.split("=", 1)[0].strip() if "=" in body else None
        if key in values:
            if key not in seen:
                out.append("%s = %s" % (key, values[key]))
                seen.add(key)
            continue
        m = re.match(r"(\s*body\s*=\s*cluster\s+)(\S+)(.*)", body)
        if m and not os.path.isabs(m.group(2)):
            line = m.group(1) + os.path.join(scene_dir, m.group(2)) + m.group(3)
        out.append(line)
    out += ["%s = %s" % (k, v) for k, v in values.items() if k not in seen]
    return "\n".join(out) + "\n"


def load_average():
    """The 1-minute load average: the machine is shared, so timings come with it."""
    try:
        with open("/proc/loadavg") as f:
            return float(f.read().split()[0])
    except (OSError, ValueError, IndexError):
        return float("nan")


def children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run_fillerpack(exe, args, what):
    """Runs fillerpack; returns (status, stdout, stderr, cpu s, wall s, load before, load after) with status
    'ok' or 'unstable'. Any other failure ends the sweep with fillerpack's message."""
    load0, cpu0, t0 = load_average(), children_cpu(), time.monotonic()
    p = subprocess.run([exe] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wall, cpu, load1 = time.monotonic() - t0, children_cpu() - cpu0, load_average()
    if p.returncode == 0:
        status = "ok"
    elif p.returncode == 1 and UNSTABLE.search(p.stderr):
        status = "unstable"
    else:
        die("%s failed (exit status %d):\n  %s\n%s" % (what, p.returncode, " ".join(args), p.stderr.strip()))
    return status, p.stdout, p.stderr, cpu, wall, load0, load1


def read_thermo(path):
    """The thermo CSV as columns keyed by name without the unit ('time', 'packing_fraction', 'T_rot', ...)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if len(rows) < 2:
        die("%s holds no samples" % path)
    names = [h.split(" [")[0] for h in rows[0]]
    cols = {n: [] for n in names}
    for r in rows[1:]:
        for n, v in zip(names, r):
            cols[n].append(float(v))  # float() reads 'nan' (T_rot of a scene without rotation)
    for need in ("step", "time", "packing_fraction", "T_trans", "T_rot"):
        if need not in cols:
            die("%s has no column '%s'" % (path, need))
    return cols


# ---- statistics ---------------------------------------------------------------------------------------

def mean(x):
    return sum(x) / len(x)


def blocking_error(x, min_blocks=16):
    """Standard error of the mean of a correlated series (Flyvbjerg and Petersen 1989): the series is
    halved into pair averages again and again, and the standard error of the means of the blocks is
    taken at each block length. It grows until the blocks are longer than the correlation time; the
    largest value over the block lengths with at least min_blocks blocks is returned, a conservative
    reading of the plateau (its own uncertainty at 16 blocks is about 18%)."""
    if len(x) < 2 * min_blocks or any(math.isnan(v) for v in x):
        return float("nan")
    best, b = 0.0, list(x)
    while len(b) >= min_blocks:
        m = mean(b)
        se = math.sqrt(sum((v - m) ** 2 for v in b) / (len(b) * (len(b) - 1)))
        best = max(best, se)
        b = [0.5 * (b[2 * i] + b[2 * i + 1]) for i in range(len(b) // 2)]
    return best


def averages(cols, discard, kT):
    keep = [i for i, t in enumerate(cols["time"]) if t >= discard - 1e-9]
    out = {"samples": len(keep)}
    for key, col in (("T_trans", "T_trans"), ("T_rot", "T_rot"), ("xi", "packing_fraction")):
        x = [cols[col][i] for i in keep]
        if any(math.isnan(v) for v in x):
            out[key], out[key + "_err"] = float("nan"), float("nan")
        else:
            out[key], out[key + "_err"] = mean(x), blocking_error(x)
    # Temperature errors relative to the target: T / kT - 1.
    for key in ("T_trans", "T_rot"):
        out[key + "_dev"] = out[key] / kT - 1.0
        out[key + "_dev_err"] = out[key + "_err"] / kT
    return out


def pooled_reference(rows):
    """Inverse-variance mean of <xi> over the reference runs, and each run's weight in it."""
    w = [1.0 / r["xi_err"] ** 2 for r in rows]
    ref = sum(wi * r["xi"] for wi, r in zip(w, rows)) / sum(w)
    return ref, math.sqrt(1.0 / sum(w)), [wi / sum(w) for wi in w]


def add_shifts(results, ref_rows):
    """xi - xi_ref with its error bar. Runs outside the reference are independent of it; a reference run's
    shift is (1 - w) x - sum of the others' w x', so its variance is (1 - w)^2 s^2 + sum w'^2 s'^2."""
    ok = [r for r in ref_rows if r["status"] == "ok"]
    if not ok:
        die("no reference run (the smallest dt) finished: nothing to measure the packing-fraction shift against")
    ok = [r for r in ok if r["xi_err"] > 0]  # False for NaN too
    if not ok:
        die("the reference runs have too few samples after --discard for an error bar (at least 32 needed): "
            "give a longer --time or a smaller --sample-every")
    ref, ref_err, weights = pooled_reference(ok)
    wmap = {id(r): w for r, w in zip(ok, weights)}
    for r in results:
        if r["status"] != "ok":
            continue
        r["xi_shift"] = r["xi"] - ref
        if id(r) in wmap:
            var = (1 - wmap[id(r)]) ** 2 * r["xi_err"] ** 2
            var += sum((wmap[id(o)] * o["xi_err"]) ** 2 for o in ok if o is not r)
        else:
            var = r["xi_err"] ** 2 + ref_err ** 2
        r["xi_shift_err"] = math.sqrt(var)
    return ref, ref_err


def fit_slope(points, intercept):
    """Weighted least squares of y = a + b dt (a = 0 unless intercept) over points (dt, y, sigma): the
    leading-order dt error, fitted through every stable dt at once, so it resolves a trend well below one
    point's error bar. Returns (a, b, sigma_b, chi2 per degree of freedom); sigma_b is scaled up by
    sqrt(chi2/dof) where that exceeds 1 (the Birge ratio: scatter beyond the error bars widens the fit's)."""
    pts = [(x, y, e) for x, y, e in points if not (math.isnan(y) or math.isnan(e)) and e > 0]
    npar = 2 if intercept else 1
    if len(pts) <= npar:
        return float("nan"), float("nan"), float("nan"), float("nan")
    w = [1.0 / e ** 2 for _, _, e in pts]
    sw, sx, sy = sum(w), sum(wi * x for wi, (x, _, _) in zip(w, pts)), sum(wi * y for wi, (_, y, _) in zip(w, pts))
    sxx = sum(wi * x * x for wi, (x, _, _) in zip(w, pts))
    sxy = sum(wi * x * y for wi, (x, y, _) in zip(w, pts))
    if intercept:
        det = sw * sxx - sx * sx
        b, var_b = (sw * sxy - sx * sy) / det, sw / det
        a = (sy - b * sx) / sw
    else:
        b, var_b, a = sxy / sxx, 1.0 / sxx, 0.0
    chi2 = sum(wi * (y - a - b * x) ** 2 for wi, (x, y, _) in zip(w, pts)) / (len(pts) - npar)
    return a, b, math.sqrt(var_b * max(1.0, chi2)), chi2


QUANTITIES = [  # key, name, value column, error column, tolerance argument, fitted with an intercept
    ("T_trans", "T_trans / kT - 1", "T_trans_dev", "T_trans_dev_err", "tol_T", False),
    ("T_rot", "T_rot / kT - 1", "T_rot_dev", "T_rot_dev_err", "tol_T", False),
    ("xi", "xi - xi(dt -> 0)", "xi", "xi_err", "tol_xi", True),
]


def fits(results, a):
    """Per integrator and quantity: (a, b, sigma_b, chi2/dof) of the linear dt error. Temperatures go through
    the exact dt -> 0 limit kT; the packing fraction's limit is fitted (the small-dt runs are no more exact)."""
    out = {}
    for integ in a.integrators:
        ok = [r for r in results if r["integrator"] == integ and r["status"] == "ok"]
        for key, _, val, err, _, intercept in QUANTITIES:
            out[integ, key] = fit_slope([(r["dt"], r[val], r[err]) for r in ok], intercept)
    return out


def recommend(results, a, fit):
    """Per integrator, two readings of the largest tested dt, among those that ran stably together with every
    smaller dt: 'consistent', where each fitted error b dt is within its tolerance or within 2 sigma of zero;
    and 'shown', where even the 2-sigma bound (|b| + 2 sigma_b) dt is within the tolerance."""
    out = {}
    for integ in a.integrators:
        consistent = shown = None
        for r in sorted((r for r in results if r["integrator"] == integ), key=lambda r: r["dt"]):
            if r["status"] != "ok":
                break
            errs = [(fit[integ, key], getattr(a, tol)) for key, _, _, _, tol, _ in QUANTITIES
                    if not math.isnan(fit[integ, key][1])]
            if not errs:  # too few stable dt for a fit: no reading
                break
            if all(abs(b) * r["dt"] <= max(tol, 2 * sb * r["dt"]) for (_, b, sb, _), tol in errs):
                consistent = r  # both conditions hold up to some dt and fail beyond it (the fit is linear)
            if all((abs(b) + 2 * sb) * r["dt"] <= tol for (_, b, sb, _), tol in errs):
                shown = r
        out[integ] = (consistent, shown)
    return out


# ---- outputs ------------------------------------------------------------------------------------------

FIELDS = ["scene", "integrator", "dt [t]", "steps", "sim_time [t]", "status", "samples",
          "T_trans [e]", "T_trans_err [e]", "T_rot [e]", "T_rot_err [e]", "xi [1]", "xi_err [1]",
          "xi_shift [1]", "xi_shift_err [1]", "cpu [s]", "wall [s]", "cpu_per_t [s/t]", "wall_per_t [s/t]",
          "cpu_per_1000_steps [s]", "loadavg_before", "loadavg_after", "message"]


def fmt(v, spec):
    return "" if v is None or (isinstance(v, float) and math.isnan(v)) else format(v, spec)


def csv_row(r):
    return [r["scene"], r["integrator"], fmt(r["dt"], "g"), r["steps"], fmt(r["sim_time"], "g"), r["status"],
            r.get("samples", ""), fmt(r.get("T_trans"), ".5f"), fmt(r.get("T_trans_err"), ".5f"),
            fmt(r.get("T_rot"), ".5f"), fmt(r.get("T_rot_err"), ".5f"), fmt(r.get("xi"), ".5f"),
            fmt(r.get("xi_err"), ".5f"), fmt(r.get("xi_shift"), ".5f"), fmt(r.get("xi_shift_err"), ".5f"),
            fmt(r["cpu"], ".2f"), fmt(r["wall"], ".2f"), fmt(r.get("cpu_per_t"), ".4f"),
            fmt(r.get("wall_per_t"), ".4f"), fmt(r.get("cpu_per_1000"), ".3f"), fmt(r["load0"], ".2f"),
            fmt(r["load1"], ".2f"), r.get("message", "")]


def pm(v, e, spec):
    if v is None or math.isnan(v):
        return "-"
    return "%s +- %s" % (format(v, spec), format(e, spec))


def short(message):
    """A guard's message without its remedy: what tripped, and at which step."""
    return message.split("; ")[0]


def point_check(r, a):
    """'ok' if each of the run's own errors is within its tolerance or within 2 error bars of zero, else the
    quantities that are not."""
    bad = [name for key, name, tol in (("T_trans_dev", "T_trans", a.tol_T), ("T_rot_dev", "T_rot", a.tol_T),
                                       ("xi_shift", "xi", a.tol_xi))
           if not math.isnan(r[key]) and abs(r[key]) > max(tol, 2 * r[key + "_err"])]
    return "ok" if not bad else "off: " + ", ".join(bad)


def table_md(results, a, ref, ref_err, fit, rec):
    lines = ["| integrator | dt [t] | steps | T_trans [e] | T_rot [e] | xi | xi - xi_ref | point check | "
             "CPU s per t | CPU s per 1000 steps | load |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in results:
        if r["status"] != "ok":
            lines.append("| %s | %g | %d | unstable: %s | | | | | | | %.1f |"
                         % (r["integrator"], r["dt"], r["steps"], short(r["message"]).replace("|", "/"), r["load0"]))
            continue
        lines.append("| %s | %g | %d | %s | %s | %s | %s | %s | %.3f | %.3f | %.1f-%.1f |" % (
            r["integrator"], r["dt"], r["steps"], pm(r["T_trans"], r["T_trans_err"], ".4f"),
            pm(r["T_rot"], r["T_rot_err"], ".4f"), pm(r["xi"], r["xi_err"], ".4f"),
            pm(r["xi_shift"], r["xi_shift_err"], ".4f"), point_check(r, a), r["cpu_per_t"], r["cpu_per_1000"],
            r["load0"], r["load1"]))
    lines += ["", "Every run %g t, the first %g t discarded, sampled every %g t; error bars: blocking, one standard "
              "error. xi_ref = %.5f +- %.5f: the runs at dt = %g t (%s) pooled. CPU seconds of one thread; load: "
              "the 1-minute load average before and after the run. Point check: each error within its tolerance "
              "(T %g, xi %g) or within 2 error bars of zero." % (
                  a.time, a.discard, a.sample_every, ref, ref_err, a.dts[0], " and ".join(a.integrators), a.tol_T,
                  a.tol_xi),
              "", "Linear dt error fitted through every stable dt (T: through the exact limit kT at dt = 0; xi: with "
              "a fitted limit), error bars scaled by the Birge ratio where chi2/dof > 1:", "",
              "| integrator | quantity | slope [1/t] | chi2/dof | fitted error at dt = 0.005, 0.01, 0.02 t |",
              "|---|---|---|---|---|"]
    for integ in a.integrators:
        for key, name, _, _, _, _ in QUANTITIES:
            _, b, sb, chi2 = fit[integ, key]
            if math.isnan(b):
                continue
            lines.append("| %s | %s | %+.3f +- %.3f | %.2f | %s |" % (
                integ, name, b, sb, chi2, ", ".join("%+.4f +- %.4f" % (b * d, sb * d) for d in (0.005, 0.01, 0.02))))
    lines.append("")
    for integ in a.integrators:
        consistent, shown = rec[integ]
        lines.append("%s: largest dt whose fitted errors are within tolerance (|T/kT - 1| <= %g, |xi shift| <= %g) "
                     "or within 2 sigma of zero: %s; whose 2-sigma bounds are within tolerance: %s" % (
                         integ, a.tol_T, a.tol_xi, "%g t" % consistent["dt"] if consistent else "none",
                         "%g t" % shown["dt"] if shown else "none"))
    return "\n".join(lines) + "\n"


def plot(results, a, fit, ref, out_prefix):
    """LABEL_front.png: each error against the cost per unit simulated time (the front); LABEL_vs_dt.png: the
    same errors against dt with the fitted linear dt error."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import matplotlib.ticker
    except ImportError:
        print("dt_sweep: matplotlib is not installed (apt-get install python3-matplotlib): no plot, CSV only")
        return []
    panels = [("T_trans", "T_trans_dev", "T_trans / kT - 1", a.tol_T), ("T_rot", "T_rot_dev", "T_rot / kT - 1", a.tol_T),
              ("xi", "xi_shift", "xi - xi_ref", a.tol_xi)]
    ok = [r for r in results if r["status"] == "ok"]
    panels = [p for p in panels if any(not math.isnan(r[p[1]]) for r in ok)]
    styles = {"no_squish": ("tab:blue", "o"), "fincham": ("tab:red", "s")}
    written = []
    for kind in ("front", "vs_dt"):
        fig, axes = plt.subplots(1, len(panels), figsize=(5.2 * len(panels), 4.4), squeeze=False)
        for ax, (qkey, key, name, tol) in zip(axes[0], panels):
            ax.axhspan(-tol, tol, color="0.9", label="tolerance +-%g" % tol)
            ax.axhline(0.0, color="0.5", lw=0.8)
            for integ in a.integrators:
                rs = [r for r in ok if r["integrator"] == integ and not math.isnan(r[key])]
                colour, marker = styles[integ]
                x = [r["cpu_per_t" if kind == "front" else "dt"] for r in rs]
                ax.errorbar(x, [r[key] for r in rs], yerr=[r[key + "_err"] for r in rs], color=colour,
                            marker=marker, ms=4, capsize=3, label=integ, ls="-" if kind == "front" else "none")
                if kind == "front":
                    for xi_, r in zip(x, rs):
                        ax.annotate("%g" % r["dt"], (xi_, r[key]), textcoords="offset points", xytext=(4, 4),
                                    fontsize=7, color=colour)
                else:
                    f0, b, sb, _ = fit[integ, qkey]
                    if math.isnan(b):
                        continue
                    off = f0 - ref if qkey == "xi" else 0.0  # the xi panel is against xi_ref
                    xs = [0.0, max(x)]
                    ax.plot(xs, [off + b * v for v in xs], color=colour, lw=1, label="%s fit %+.3f dt" % (integ, b))
                    ax.fill_between(xs, [off + (b - 2 * sb) * v for v in xs], [off + (b + 2 * sb) * v for v in xs],
                                    color=colour, alpha=0.12, lw=0)
            if kind == "front":
                ax.set_xscale("log")
                ax.xaxis.set_major_formatter(matplotlib.ticker.ScalarFormatter())  # plain numbers, short range
                ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
                ax.set_xlabel("cost: CPU seconds per unit simulated time t (1 thread)")
                ax.set_title("%s (labels: dt in t; error bars: 1 s.e.)" % a.label, fontsize=9)
            else:
                ax.set_xlabel("dt [t]")
                ax.set_title("%s (lines: linear fit, band: 2 s.e.)" % a.label, fontsize=9)
            ax.set_ylabel(name)
            ax.legend(fontsize=7)
        fig.tight_layout()
        path = "%s_%s.png" % (out_prefix, kind)
        fig.savefig(path, dpi=120)
        plt.close(fig)
        written.append(path)
    return written


# ---- the sweep ----------------------------------------------------------------------------------------

def measure(a, text, kT, rel_scene, work):
    """Equilibrates (unless --initial-state) and runs every (integrator, dt); returns the results."""
    scene_dir = os.path.dirname(a.scene)
    m = re.search(r"^\s*seed\s*=\s*(\d+)", text, re.M)
    seed = a.seed if a.seed is not None else (int(m.group(1)) if m else 1) + 1
    base = ["--no-trajectory", "-q", "--threads", str(a.threads)]
    start = a.initial_state
    if not start:
        steps = int(round(a.equil_time / a.equil_dt))
        path = os.path.join(work, "equil.scene")
        with open(path, "w") as f:
            f.write(scene_with(text, scene_dir, {"dt": repr(a.equil_dt), "integrator": "no_squish",
                                                 "steps": steps, "report_every": max(1, steps // 10)}))
        print("equilibration: %d steps of dt = %g t (%g t), no_squish ..." % (steps, a.equil_dt, a.equil_time),
              flush=True)
        status, out, err, cpu, _, _, _ = run_fillerpack(
            a.exe, ["run", path, "-o", os.path.join(work, "equil"), "--checkpoint-every", str(steps)] + base,
            "the equilibration run")
        if status != "ok":
            die("the equilibration run was stopped by a guard; use a smaller --equil-dt:\n" + err.strip())
        xi_line = re.search(r"packing fraction xi = .*", out)
        print("  done in %.0f s CPU: %s" % (cpu, xi_line.group(0) if xi_line else "(no summary)"))
        start = os.path.join(work, "equil.ckpt")

    results = []
    for integ in a.integrators:
        for dt in a.dts:
            steps = int(round(a.time / dt))
            if steps <= 1000:  # kGuardSettleSteps: the guards only judge a run after its step 1000
                print("dt_sweep: warning: %d steps at dt = %g t: the guards check stability from step 1000 on"
                      % (steps, dt))
            every = max(1, int(round(a.sample_every / dt)))
            name = run_name(integ, dt)
            path = os.path.join(work, name + ".scene")
            with open(path, "w") as f:
                f.write(scene_with(text, scene_dir, {"dt": repr(dt), "integrator": integ, "steps": steps,
                                                     "seed": seed, "report_every": max(1, steps // 10)}))
            seed += 1  # independent noise for every run, so that error bars of differences add
            print("%-9s dt = %-7g t: %6d steps ..." % (integ, dt, steps), end=" ", flush=True)
            status, out, err, cpu, wall, load0, load1 = run_fillerpack(
                a.exe, ["run", path, "-o", os.path.join(work, name), "--initial-state", start, "--no-checkpoint",
                        "--thermo-every", str(every)] + base, "the run %s" % name)
            r = {"scene": rel_scene, "integrator": integ, "dt": dt, "steps": steps, "sim_time": steps * dt,
                 "status": status, "cpu": cpu, "wall": wall, "load0": load0, "load1": load1}
            if status == "unstable":
                r["message"] = err.strip().splitlines()[0].replace("fillerpack: error: ", "")
                results.append(finish(r, work, a.discard, kT))
                print("unstable (%s)" % short(r["message"]))
                break  # a larger dt is no more stable
            results.append(finish(r, work, a.discard, kT))
            print("T_trans %.4f +- %.4f e, T_rot %s e, xi %.4f +- %.4f; %.1f s CPU (%.3f s per t), load %.1f"
                  % (r["T_trans"], r["T_trans_err"], pm(r["T_rot"], r["T_rot_err"], ".4f"), r["xi"], r["xi_err"],
                     cpu, r["cpu_per_t"], load1), flush=True)
    return results


def run_name(integ, dt):
    return "%s_dt%g" % (integ, dt)


def finish(r, work, discard, kT):
    """Averages from the run's thermo CSV and the costs per unit simulated time and per 1000 steps."""
    if r["status"] != "ok":
        for k in ("T_trans_dev", "T_rot_dev", "xi_shift", "xi"):
            r[k] = r[k + "_err"] = float("nan")
        return r
    r.update(averages(read_thermo(os.path.join(work, run_name(r["integrator"], r["dt"]) + ".thermo.csv")),
                      discard, kT))
    r["cpu_per_t"] = r["cpu"] / r["sim_time"]
    r["wall_per_t"] = r["wall"] / r["sim_time"]
    r["cpu_per_1000"] = 1000.0 * r["cpu"] / r["steps"]
    return r


def reanalyze(a, csv_path, work, kT):
    """The runs of an earlier sweep: status, costs and load from its CSV, averages again from the thermo
    files in WORK (for another --discard or tolerance without running anything)."""
    if not os.path.isfile(csv_path):
        die("--reanalyze: no %s from an earlier sweep" % csv_path)
    with open(csv_path, newline="") as f:
        rows = list(csv.DictReader(f))
    results = []
    for row in rows:
        r = {"scene": row["scene"], "integrator": row["integrator"], "dt": float(row["dt [t]"]),
             "steps": int(row["steps"]), "sim_time": float(row["sim_time [t]"]), "status": row["status"],
             "cpu": float(row["cpu [s]"]), "wall": float(row["wall [s]"]),
             "load0": float(row["loadavg_before"] or "nan"), "load1": float(row["loadavg_after"] or "nan"),
             "message": row["message"]}
        results.append(finish(r, work, a.discard, kT))
    if not results:
        die("--reanalyze: %s lists no runs" % csv_path)
    a.dts = sorted({r["dt"] for r in results})
    a.integrators = [i for i in INTEGRATORS if any(r["integrator"] == i for r in results)]
    a.time = max(r["sim_time"] for r in results)
    return results


def main(argv):
    a = parse_args(argv)
    with open(a.scene) as f:
        text = f.read()
    m = re.search(r"^\s*kT\s*=\s*([^#\s]+)", text, re.M)
    kT = float(m.group(1)) if m else 1.0
    if re.search(r"^\s*units\s*=\s*real", text, re.M):
        die("a real-units scene: give a reduced-units scene (the dt values are in reduced time t)")
    os.makedirs(a.out, exist_ok=True)
    csv_path = os.path.join(a.out, a.label + ".csv")
    rel_scene = os.path.relpath(a.scene, REPO) if a.scene.startswith(REPO + os.sep) else os.path.basename(a.scene)
    if a.reanalyze:
        results = reanalyze(a, csv_path, a.work, kT)
    else:
        work = a.work or tempfile.mkdtemp(prefix="dt_sweep_")
        os.makedirs(work, exist_ok=True)
        version = subprocess.run([a.exe, "--version"], stdout=subprocess.PIPE, text=True).stdout.strip()
        helptext = subprocess.run([a.exe, "run", "--help"], stdout=subprocess.PIPE, text=True).stdout
        if "--initial-state" not in helptext:
            die("%s has no 'run --initial-state': build a newer fillerpack" % a.exe)
        print("dt_sweep: %s, scene %s, runs of %g t (first %g t discarded), samples every %g t, %d thread(s); "
              "run files in %s" % (version, rel_scene, a.time, a.discard, a.sample_every, a.threads, work))
        results = measure(a, text, kT, rel_scene, work)
        if not a.work:
            print("run files kept in %s (delete when done)" % work)

    ref, ref_err = add_shifts(results, [r for r in results if r["dt"] == a.dts[0]])
    fit = fits(results, a)
    rec = recommend(results, a, fit)
    if not a.reanalyze:
        with open(csv_path, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(FIELDS)
            for r in results:
                w.writerow(csv_row(r))
    md = table_md(results, a, ref, ref_err, fit, rec)
    md_path = os.path.join(a.out, a.label + "_table.md")
    with open(md_path, "w") as f:
        f.write(md)
    print("\n" + md)
    print("wrote %s" % ("%s and %s" % (csv_path, md_path) if not a.reanalyze else md_path))
    if not a.no_plot:
        for path in plot(results, a, fit, ref, os.path.join(a.out, a.label)):
            print("wrote %s" % path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
