#!/usr/bin/python3
"""Appends the cubatic P4 (and its isotropic baseline) of `fillerpack analyze` to a sweep table.

usage: /usr/bin/python3 docs/data/merge_analyze.py SWEEP_DIR PARAM OUT.csv
For every row of SWEEP_DIR/sweep.csv reads SWEEP_DIR/an_VALUE.txt, the stdout of
  fillerpack analyze SCENE SWEEP_DIR/PARAM=VALUE/run.xyz --skip 50 --out SWEEP_DIR/an_VALUE
(the last 51 of the 101 trajectory frames, the run summary's second half) and writes OUT.csv: the sweep
table's columns, then P4 [1], P4_err [1], P4_isotropic [1] (mean of 200 random samples of as many cubes).
"""
import csv
import os
import re
import sys

d, param, out = sys.argv[1:4]
rows = list(csv.reader(open(os.path.join(d, "sweep.csv"))))
head = rows[0] + ["P4 [1]", "P4_err [1]", "P4_isotropic [1]"]
res = [head]
for r in rows[1:]:
    v = r[0]
    txt = open(os.path.join(d, "an_%s.txt" % v)).read()
    m = re.search(r"P4\s+=\s+(\S+) \+- (\S+)\s+isotropic (\S+)", txt)
    res.append(r + list(m.groups()) if m else r + ["nan"] * 3)
with open(out, "w", newline="") as f:
    csv.writer(f, lineterminator="\n").writerows(res)
