#!/usr/bin/env python3
"""Compression protocol study (docs/hard-cases.md): runs one constant-pressure scene with several
`compression` settings and prints, per setting, the temperatures during and after the compression.

  compression_study.py FILLERPACK SCENE WORKDIR STEPS [--threads N] [--window W] SETTING...

SETTING is a value of the scene key `compression` ("off", "auto", "ramp 20000", ...); the scene must not
have its own `compression` line. For each setting the table gives the largest T_trans and T_rot (sampled
every 10 steps) over the whole run and the means of T_trans, T_rot and p* over the last W steps (default
STEPS / 4) with block-average error bars (8 blocks), the packing fraction there, and the run's outcome (a
guard's message if it stopped). Standard library only."""
import math, os, subprocess, sys


def block_error(xs, nblocks=8):
    n = len(xs) // nblocks
    if n < 1:
        return float("nan")
    means = [sum(xs[k * n:(k + 1) * n]) / n for k in range(nblocks)]
    m = sum(means) / nblocks
    return math.sqrt(sum((x - m) ** 2 for x in means) / (nblocks * (nblocks - 1)))


def main():
    args = sys.argv[1:]
    threads, window = "1", None
    for flag in ("--threads", "--window"):
        if flag in args:
            i = args.index(flag)
            if flag == "--threads":
                threads = args[i + 1]
            else:
                window = int(args[i + 1])
            del args[i:i + 2]
    if len(args) < 5:
        sys.exit(__doc__)
    exe, scene, work, steps = args[0], args[1], args[2], int(args[3])
    settings = args[4:]
    window = window or steps // 4
    os.makedirs(work, exist_ok=True)
    base = open(scene).read()
    print("%-14s %9s %9s | last %d steps: %-18s %-18s %-18s %-8s | %s" %
          ("compression", "max T_tr", "max T_rot", window, "T_trans", "T_rot", "p*", "xi", "outcome"))
    for s in settings:
        tag = s.replace(" ", "_")
        path = os.path.join(work, "study_%s.scene" % tag)
        with open(path, "w") as f:
            f.write(base + "\ncompression = %s\n" % s)
        prefix = os.path.join(work, "study_%s" % tag)
        out = subprocess.run([exe, "run", path, "--steps", str(steps), "--threads", threads, "-q", "-o", prefix,
                              "--thermo-every", "10", "--no-trajectory", "--no-checkpoint"],
                             capture_output=True, text=True)
        outcome = "finished" if out.returncode == 0 else \
            next((l for l in (out.stdout + out.stderr).splitlines() if "error" in l), "exit %d" % out.returncode)
        rows = []
        with open(prefix + ".thermo.csv") as f:
            f.readline()
            for line in f:
                p = line.strip().split(",")
                if len(p) == 11:
                    rows.append((int(p[0]), float(p[4]), float(p[7]), float(p[8]), float(p[9])))
        if not rows:
            print("%-14s no rows; %s" % (s, outcome))
            continue
        last = rows[-1][0]
        tail = [r for r in rows if r[0] > last - window]
        col = lambda k, rs: [r[k] for r in rs]
        mean = lambda xs: sum(xs) / len(xs)
        cell = lambda xs: "%.3f +- %.3f" % (mean(xs), block_error(xs))
        print("%-14s %9.3g %9.3g | %-*s %-18s %-18s %-18s %-8.4f | %s" %
              (s, max(col(3, rows)), max(col(4, rows)), len("last %d steps:" % window), "", cell(col(3, tail)),
               cell(col(4, tail)), cell(col(2, tail)), mean(col(1, tail)), "%s at step %d" % (outcome, last)))
        sys.stdout.flush()


if __name__ == "__main__":
    main()
