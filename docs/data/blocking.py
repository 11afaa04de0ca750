#!/usr/bin/python3
"""Checks the block-average error bars of a sweep against the block length (run length vs correlation time).

usage: /usr/bin/python3 docs/data/blocking.py SWEEP_DIR PARAM
For every point reads PARAM=VALUE/run.thermo.csv, keeps the second half of the rows (the run summary's
equilibration cut) and prints, for the packing fraction and <P2>, the standard error of the mean from 20, 10
and 5 blocks, and the integrated autocorrelation time tau_int (in samples, summed to the first negative
autocorrelation). Error bars that grow from 20 to 5 blocks mean blocks shorter than the correlation time.
"""
import csv
import glob
import math
import os
import sys


def blocks(x, n):
    m = len(x) // n
    if m < 1:
        return float("nan")
    b = [sum(x[i * m:(i + 1) * m]) / m for i in range(n)]
    mu = sum(b) / n
    return math.sqrt(sum((v - mu) ** 2 for v in b) / (n * (n - 1)))


def tau_int(x):
    n = len(x)
    mu = sum(x) / n
    c0 = sum((v - mu) ** 2 for v in x) / n
    if c0 == 0:
        return float("nan")
    t = 0.5
    for k in range(1, n // 2):
        c = sum((x[i] - mu) * (x[i + k] - mu) for i in range(n - k)) / (n - k) / c0
        if c < 0:
            break
        t += c
    return t


d, param = sys.argv[1:3]
dirs = sorted(glob.glob(os.path.join(d, param.replace("/", "_") + "=*")), key=lambda s: float(s.rsplit("=", 1)[1]))
print("%s,quantity,samples,err20,err10,err5,tau_int_samples" % param)
for p in dirs:
    f = os.path.join(p, "run.thermo.csv")
    if not os.path.exists(f):
        continue
    rows = list(csv.reader(open(f)))
    head, rows = rows[0], rows[1:]
    rows = rows[len(rows) // 2:]
    for q in ("packing_fraction", "P2_cubes"):
        idx = [i for i, h in enumerate(head) if h.split(" [")[0] == q]
        if not idx:
            continue
        x = [float(r[idx[0]]) for r in rows if r[idx[0]] not in ("nan", "")]
        x = [v for v in x if math.isfinite(v)]
        print("%s,%s,%d,%.5f,%.5f,%.5f,%.2f" % (p.rsplit("=", 1)[1], q, len(x), blocks(x, 20), blocks(x, 10),
                                                blocks(x, 5), tau_int(x)))
