#!/usr/bin/python3
"""Appends the cubatic P4 (and its isotropic baseline) of `fillerpack analyze` to a sweep table.

usage: /usr/bin/python3 docs/data/merge_analyze.py SWEEP_DIR PARAM OUT.csv
For every row of SWEEP_DIR/sweep.csv reads SWEEP_DIR/an_VALUE.txt, the stdout of
  fillerpack analyze SCENE SWEEP_DIR/PARAM=VALUE/run.xyz --skip 50 --out SWEEP_DIR/an_VALUE
(the last 51 of the 101 trajectory frames, the run summary's second half) and writes OUT.csv: the sweep
table's columns, then P4 [1], P4_err [1], P4_isotropic [1] (mean of 200 random samples of as many cubes) and,
for mixtures, the demixing measure of analyze (contacts below the first minima of the like g(r)): f_like,
f_mixed and D, with errors.
"""
import csv
import os
import re
import sys

d, param, out = sys.argv[1:4]
rows = list(csv.reader(open(os.path.join(d, "sweep.csv"))))
head = rows[0] + ["P4 [1]", "P4_err [1]", "P4_isotropic [1]"]
mix = "f_like" in open(os.path.join(d, "an_%s.txt" % rows[1][0])).read()
if mix:
    head += ["f_like [1]", "f_like_err [1]", "f_mixed [1]", "D [1]", "D_err [1]"]
res = [head]
for r in rows[1:]:
    v = r[0]
    txt = open(os.path.join(d, "an_%s.txt" % v)).read()
    m = re.search(r"P4\s+=\s+(\S+) \+- (\S+)\s+isotropic (\S+)", txt)
    row = r + (list(m.groups()) if m else ["nan"] * 3)
    if mix:
        m = re.search(r"f_like = (\S+) \+- (\S+), f_mixed = (\S+) .*D = (\S+) \+- (\S+)", txt)
        row += list(m.groups()) if m else ["nan"] * 5
    res.append(row)
with open(out, "w", newline="") as f:
    csv.writer(f, lineterminator="\n").writerows(res)
