#!/usr/bin/env python3
"""Soak test (the guard rails and checkpoints, docs/robustness.md): a long constant-pressure run of many cubes, checkpointed so that it survives
interruption, and the drift of temperature (translational, rotational), p* and packing fraction per 10^5
steps, each a slope with an error bar from block averages, with the peak memory of the run.

  soak.py run     --fillerpack EXE --dir DIR [--steps 1000000] [--cubes 1000] [--p-star 20] [--threads 1]
  soak.py analyze --dir DIR [--block 100000] [--skip 100000]

`run` writes DIR/soak.scene (if absent), then runs `fillerpack run` on it with a checkpoint every
--checkpoint-every steps; when DIR/soak.ckpt exists it resumes (`--resume`) instead, so re-running the same
command after a kill, a reboot or Ctrl-C continues where the last checkpoint left off, bitwise as an
uninterrupted run. SIGINT / SIGTERM are passed on to fillerpack, which finishes the step and checkpoints.
The peak resident memory (VmHWM, polled from /proc, and the child's ru_maxrss) of every segment is appended
to DIR/memory.csv. When the run is complete (or with `analyze` at any time) the drifts are printed and
written to DIR/drift.txt.

Drift: the thermo CSV's rows (instantaneous values every --thermo-every steps) are cut into blocks of
--block steps after the first --skip steps (the compression from the lattice and its equilibration); the
block means are fitted by least squares against the block centres, slope b per 10^5 steps. Its error bar is the
larger of two estimates: from the residual scatter of the block means, s / sqrt(sum (t_k - t_mean)^2), and from
each block mean's own error (the scatter of its 10 sub-block means / sqrt(10)), sigma / sqrt(sum (t_k -
t_mean)^2) with sigma the rms of those errors (the first needs many blocks to be reliable, the second assumes
sub-blocks longer than the correlation time; at least 3 blocks are needed). Standard library only."""
import argparse, math, os, signal, subprocess, sys, time

SCENE = """# Soak test (tools/soak/soak.py): {cubes} of the paper's 26-sphere cubes at p* = {p_star}, started on the
# simple cubic 2l superlattice with random orientations. Reduced units (k_B T = 1, sigma = 1, sphere mass 1).
units = reduced
n = 12
kT = 1
kappa = 4.5
dt = 0.005
sphere_type = s 1 1 1
body = cube 3 hollow s {cubes}
orientations = random
ensemble = npt
p_star = {p_star}
tau_p = {tau_p}
seed = {seed}
steps = {steps}
report_every = {report}
"""

COLUMNS = ("T_trans", "T_rot", "p_star", "packing_fraction")  # thermo CSV column names
PER = 100000  # the drift unit: per 10^5 steps


def kib(text, key):
    for line in text.splitlines():
        if line.startswith(key + ":"):
            return int(line.split()[1])
    return 0


def run(a):
    os.makedirs(a.dir, exist_ok=True)
    scene = os.path.join(a.dir, "soak.scene")
    prefix = os.path.join(a.dir, "soak")
    if not os.path.exists(scene):
        with open(scene, "w") as f:
            f.write(SCENE.format(cubes=a.cubes, p_star=a.p_star, tau_p=a.tau_p, seed=a.seed, steps=a.steps,
                                 report=a.checkpoint_every))
    cmd = [a.fillerpack, "run", scene, "-o", prefix, "--threads", str(a.threads), "--steps", str(a.steps),
           "--checkpoint-every", str(a.checkpoint_every), "--thermo-every", str(a.thermo_every),
           "--trajectory-every", str(a.trajectory_every), "--report-every", str(a.checkpoint_every)]
    resuming = os.path.exists(prefix + ".ckpt")
    if resuming:
        cmd.append("--resume")
    print("soak: " + " ".join(cmd), flush=True)
    log = open(os.path.join(a.dir, "soak.log"), "a")
    log.write("# %s %s\n" % (time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()), " ".join(cmd)))
    log.flush()
    t0 = time.time()
    child = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)

    def forward(sig, _frame):
        child.send_signal(sig)
    signal.signal(signal.SIGINT, forward)
    signal.signal(signal.SIGTERM, forward)
    hwm = 0
    while True:
        try:
            with open("/proc/%d/status" % child.pid) as f:
                hwm = max(hwm, kib(f.read(), "VmHWM"))
        except OSError:
            pass
        pid, status, usage = os.wait4(child.pid, os.WNOHANG)
        if pid:
            break
        time.sleep(a.poll)
    rc = os.waitstatus_to_exitcode(status) if hasattr(os, "waitstatus_to_exitcode") else status >> 8
    wall = time.time() - t0
    mem = os.path.join(a.dir, "memory.csv")
    new = not os.path.exists(mem)
    with open(mem, "a") as f:
        if new:
            f.write("segment_start_utc,resumed,exit_status,wall_s,VmHWM_KiB,ru_maxrss_KiB\n")
        f.write("%s,%d,%d,%.0f,%d,%d\n" % (time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime(t0)), resuming, rc, wall,
                                           hwm, usage.ru_maxrss))
    print("soak: fillerpack exited %d after %.0f s, peak memory %.1f MiB (VmHWM %d KiB, ru_maxrss %d KiB)" %
          (rc, wall, max(hwm, usage.ru_maxrss) / 1024.0, hwm, usage.ru_maxrss))
    if rc != 0:
        print("soak: not finished; the same command resumes from the last checkpoint")
        return rc
    return analyze(a)


def read_thermo(path):
    rows = []
    with open(path) as f:
        header = f.readline().strip().split(",")
        names = [h.split(" [")[0] for h in header]
        idx = [names.index(c) for c in ("step",) + COLUMNS]
        for line in f:
            parts = line.strip().split(",")
            if len(parts) != len(names):
                continue  # a row cut by an interruption (resume rewrites it)
            rows.append([float(parts[i]) for i in idx])
    return rows


def fit(ts, ms, errs):
    """Least-squares line through the block means; the slope's error bar (see the top of this file)."""
    k = len(ts)
    tm, mm = sum(ts) / k, sum(ms) / k
    sxx = sum((t - tm) ** 2 for t in ts)
    b = sum((t - tm) * (m - mm) for t, m in zip(ts, ms)) / sxx
    resid = sum((m - mm - b * (t - tm)) ** 2 for t, m in zip(ts, ms))
    from_scatter = math.sqrt(resid / (k - 2) / sxx)
    from_blocks = math.sqrt(sum(e * e for e in errs) / k / sxx)
    return mm, b, max(from_scatter, from_blocks)


def block_error(values, parts=10):
    n = len(values) // parts
    if n < 1:
        return 0.0
    means = [sum(values[j * n:(j + 1) * n]) / n for j in range(parts)]
    m = sum(means) / parts
    return math.sqrt(sum((x - m) ** 2 for x in means) / (parts * (parts - 1)))


def analyze(a):
    path = os.path.join(a.dir, "soak.thermo.csv")
    rows = read_thermo(path)
    if not rows:
        print("soak: no rows in " + path)
        return 1
    last = int(rows[-1][0])
    nblocks = (last - a.skip) // a.block
    out = ["soak drift: %s, %d steps done, blocks of %d steps after step %d: %d complete blocks" %
           (path, last, a.block, a.skip, nblocks)]
    if nblocks < 3:
        out.append("fewer than 3 complete blocks: no slope yet")
    else:
        sums = [[0.0] * len(COLUMNS) for _ in range(nblocks)]
        counts = [0] * nblocks
        values = [[[] for _ in COLUMNS] for _ in range(nblocks)]
        for r in rows:
            k = int((r[0] - a.skip - 1) // a.block)  # a row at step s averages the steps before it
            if r[0] <= a.skip or k >= nblocks:
                continue
            counts[k] += 1
            for c in range(len(COLUMNS)):
                sums[k][c] += r[1 + c]
                values[k][c].append(r[1 + c])
        centres = [(a.skip + (k + 0.5) * a.block) / PER for k in range(nblocks)]
        for c, name in enumerate(COLUMNS):
            means = [sums[k][c] / counts[k] for k in range(nblocks)]
            mean, slope, err = fit(centres, means, [block_error(values[k][c]) for k in range(nblocks)])
            out.append("  %-16s mean %.5g, drift %+.3g +- %.2g per 10^5 steps (%.2f error bars; %+.2g%% +- %.2g%%)"
                       % (name, mean, slope, err, abs(slope) / err if err > 0 else float("inf"),
                          100 * slope / mean, 100 * err / mean))
        out.append("  block means (step of block end: T_trans, T_rot, p*, xi):")
        for k in range(nblocks):
            out.append("    %8d: " % (a.skip + (k + 1) * a.block) +
                       ", ".join("%.5g" % (sums[k][c] / counts[k]) for c in range(len(COLUMNS))))
    mem = os.path.join(a.dir, "memory.csv")
    if os.path.exists(mem):
        with open(mem) as f:
            f.readline()
            # VmHWM polled while it ran; ru_maxrss (the same peak, from the kernel at exit) covers short segments
            peaks = [max(int(x) for x in line.split(",")[4:6]) for line in f if line.count(",") == 5]
        if peaks:
            out.append("  peak memory (VmHWM, largest of %d segments): %.1f MiB" % (len(peaks), max(peaks) / 1024.0))
    text = "\n".join(out)
    print(text)
    with open(os.path.join(a.dir, "drift.txt"), "w") as f:
        f.write(text + "\n")
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run")
    r.add_argument("--fillerpack", required=True)
    r.add_argument("--steps", type=int, default=1000000)
    r.add_argument("--cubes", type=int, default=1000)
    r.add_argument("--p-star", type=float, default=20.0)
    r.add_argument("--tau-p", type=float, default=5.0)
    r.add_argument("--seed", type=int, default=2027)
    r.add_argument("--threads", type=int, default=1)
    r.add_argument("--checkpoint-every", type=int, default=10000)
    r.add_argument("--thermo-every", type=int, default=200)
    r.add_argument("--trajectory-every", type=int, default=100000)
    r.add_argument("--poll", type=float, default=5.0, help="seconds between VmHWM reads")
    for p in (r, sub.add_parser("analyze")):
        p.add_argument("--dir", required=True)
        p.add_argument("--block", type=int, default=PER)
        p.add_argument("--skip", type=int, default=PER, help="steps left out before the first block")
    a = ap.parse_args()
    sys.exit(run(a) if a.cmd == "run" else analyze(a))


if __name__ == "__main__":
    main()
