"""`fillerpack sweep`: a tiny p* sweep of two points in parallel gives a table with units whose rows are the
points' own runs; a rerun with --resume redoes nothing; a sweep stopped by SIGTERM resumes to the bitwise
state of an uninterrupted one; d/l, x:K and count:K points are the scenes they should be; bad input is
reported."""
import fcntl
import math
import os
import re
import signal
import subprocess
import sys
import time

from cli_common import check, csv_rows, fresh_dir, read_bytes, run, state_hash

exe, scene = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
work = fresh_dir(os.path.abspath(sys.argv[3]))
os.chdir(work)

# ---- two points, two jobs ----
sw = os.path.join(work, "sw")
out = run([exe, "sweep", scene, "--param", "p_star", "--values", "2,4", "--jobs", "2", "--steps", "300", "-o", sw])
header, rows = csv_rows(os.path.join(sw, "sweep.csv"))
cols = header.split(",")
for name in ["p_star [1]", "xi [1]", "xi_err [1]", "p_star_measured [1]", "T_trans [e]", "T_rot [e]",
             "P2_cubes [1]", "P2_cubes_err [1]", "P2_isotropic [1]", "wall_time [s]", "state_hash"]:
    check(name in cols, "sweep.csv lacks column '%s': %s" % (name, header))
check([r[0] for r in rows] == ["2", "4"], "rows %s, expected the values 2, 4 in order" % [r[0] for r in rows])
col = {c: i for i, c in enumerate(cols)}
for r in rows:
    point = os.path.join(sw, "p_star=" + r[0])
    text = open(os.path.join(point, "point.scene")).read()
    check(re.search(r"^p_star = %s$" % r[0], text, re.M) is not None, "point scene does not set p_star = " + r[0])
    check(re.search(r"^steps = 300$", text, re.M) is not None, "point scene does not set steps = 300")
    log = open(os.path.join(point, "run.log")).read()
    check(state_hash(log) == r[col["state_hash"]], "table hash %s is not the point's run's" % r[col["state_hash"]])
    check(r[col["steps"]] == "300", "point ran %s steps" % r[col["steps"]])
    xi = float(r[col["xi [1]"]])
    check(0.05 < xi < 0.75 and float(r[col["xi_err [1]"]]) > 0, "implausible xi %s" % r[1:3])
    check(0.3 < float(r[col["P2_cubes [1]"]]) <= 1.0, "P2 out of range: %s" % r[col["P2_cubes [1]"]])
# The same point run by hand gives the same state.
direct = run([exe, "run", os.path.join(sw, "p_star=4", "point.scene"), "-o", os.path.join(work, "direct"), "-q"])
check(state_hash(direct.stdout) == rows[1][col["state_hash"]], "the sweep's point differs from running its scene")
higher = float(rows[1][col["xi [1]"]]) > float(rows[0][col["xi [1]"]])
check(higher, "p* = 4 should pack denser than p* = 2 after 300 steps: %s" % [r[1] for r in rows])

# ---- nothing is redone ----
again = run([exe, "sweep", scene, "--param", "p_star", "--values", "2,4", "--steps", "300", "-o", sw], expect_rc=1)
check("--resume" in again.stderr, "an existing sweep without --resume must be refused:\n" + again.stderr)
logs = {v: read_bytes(os.path.join(sw, "p_star=" + v, "run.log")) for v in ("2", "4")}
table = read_bytes(os.path.join(sw, "sweep.csv"))
again = run([exe, "sweep", scene, "--param", "p_star", "--values", "2,4", "--steps", "300", "-o", sw, "--resume"])
check(again.stderr.count("already done, not rerun") == 2 and "started" not in again.stderr,
      "a resumed complete sweep reran something:\n" + again.stderr)
check(all(read_bytes(os.path.join(sw, "p_star=" + v, "run.log")) == logs[v] for v in logs), "a point log changed")
check(read_bytes(os.path.join(sw, "sweep.csv")) == table, "the table changed though nothing ran")
# A third value joins the finished ones.
third = run([exe, "sweep", scene, "--param", "p_star", "--values", "2,4,3", "--steps", "300", "-o", sw, "--resume"])
check(third.stderr.count("already done") == 2 and third.stderr.count("started") == 1, third.stderr)
check([r[0] for r in csv_rows(os.path.join(sw, "sweep.csv"))[1]] == ["2", "4", "3"], "the new point is not in the table")
changed = run([exe, "sweep", scene, "--param", "p_star", "--values", "2", "--steps", "400", "-o", sw, "--resume"],
              expect_rc=1)
check("is not the scene this sweep makes" in changed.stderr, "a changed point must be refused:\n" + changed.stderr)

# A point whose run.lock another process holds (an orphaned run) is not started twice.
with open(os.path.join(sw, "p_star=2", "run.lock"), "w") as held:
    fcntl.flock(held, fcntl.LOCK_EX | fcntl.LOCK_NB)
    busy = run([exe, "sweep", scene, "--param", "p_star", "--values", "2,4", "--steps", "300", "-o", sw, "--resume"],
               expect_rc=1)
    check("is being run by another process" in busy.stderr, "a held point lock must be refused:\n" + busy.stderr)

# ---- interrupted and resumed: bitwise the uninterrupted state ----
steps = "4000"
ref = run([exe, "sweep", scene, "--param", "p_star", "--values", "3", "--steps", steps, "-o", "ref", "-q"])
ref_hash = csv_rows(os.path.join("ref", "sweep.csv"))[1][0][-1]
cmd = [exe, "sweep", scene, "--param", "p_star", "--values", "3", "--steps", steps, "-o", "int"]
p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
ckpt = os.path.join("int", "p_star=3", "run.ckpt")
deadline = time.time() + 30
while not os.path.exists(ckpt) and time.time() < deadline and p.poll() is None:
    time.sleep(0.02)
interrupted = p.poll() is None
if interrupted:
    p.send_signal(signal.SIGTERM)
out_, err_ = p.communicate(timeout=60)
# The point may still finish between the signal and its forwarding; then the sweep says "done" for it.
if interrupted and p.returncode == 143 and "stopped by the signal, checkpointed" in err_:
    check(not os.path.exists(os.path.join("int", "p_star=3", "run.results.csv")), "an interrupted point has results")
    check("--resume" in err_, "no resume hint:\n" + err_)
    res = run(cmd + ["--resume"])
    check("resumed from its checkpoint" in res.stderr, "the interrupted point did not resume:\n" + res.stderr)
else:
    check(p.returncode in (0, 143) and "done in" in err_, "the sweep neither stopped nor finished the point:\n" + err_)
    print("note: the point finished before the signal (rc %d); resume not exercised" % p.returncode)
got = csv_rows(os.path.join("int", "sweep.csv"))[1][0][-1]
check(got == ref_hash, "interrupted and resumed sweep ends in %s, the uninterrupted one in %s" % (got, ref_hash))

# ---- d/l, x:K, count:K points ----
mix = os.path.join(work, "mix.scene")
with open(mix, "w") as f:
    f.write("sphere_type = c 1 1 1\nsphere_type = s 1 1 1\nbody = cube 3 hollow c 8\nbody = sphere s 8\n"
            "cutoff = per_pair\norientations = random\np_star = 20\nseed = 3\n")
run([exe, "sweep", mix, "--param", "d/l", "--values", "0.5,1.25", "--steps", "10", "-o", "dl", "-q"])
l = 2.0 + math.gamma(11.0 / 12.0)  # cube side, a = 1, d = Gamma(11/12)
for v in (0.5, 1.25):
    point = os.path.join("dl", "d_l=%g" % v)
    text = open(os.path.join(point, "point.scene")).read()
    sigma = float(re.search(r"^sphere_type = s (\S+) 1 1$", text, re.M).group(1))
    check(abs(sigma * math.gamma(11.0 / 12.0) / l - v) < 1e-12, "d/l point %g has sigma %r" % (v, sigma))
    # p* stays 20 and beta p follows from the size volumes of this point: <s> = (l^3 + pi d^3 / 6) / 2.
    log = open(os.path.join(point, "run.log")).read()
    beta_p = float(re.search(r"beta p = (\S+) l\^-3, p =", log).group(1))
    want = 20.0 / (0.5 * l ** 3 + 0.5 * math.pi * (v * l) ** 3 / 6.0)
    check(abs(beta_p / want - 1) < 1e-5, "d/l %g: beta p %g, expected %g" % (v, beta_p, want))
run([exe, "sweep", mix, "--param", "x:2", "--values", "0.25", "--steps", "10", "-o", "x", "-q"])
text = open(os.path.join("x", "x_2=0.25", "point.scene")).read()
check("bodies = 16" in text and "body = cube 3 hollow c x=0.75" in text and "body = sphere s x=0.25" in text,
      "x:2 point scene:\n" + text)
run([exe, "sweep", mix, "--param", "count:1", "--values", "5", "--steps", "10", "-o", "n", "-q"])
check("body = cube 3 hollow c 5" in open(os.path.join("n", "count_1=5", "point.scene")).read(), "count:1 point")

# ---- errors ----
bad = run([exe, "sweep", scene, "--param", "body", "--values", "1"], expect_rc=2)
check("cannot be swept" in bad.stderr, bad.stderr)
bad = run([exe, "sweep", scene, "--param", "d/l", "--values", "1", "-o", "bad1"], expect_rc=1)
check("d/l" in bad.stderr and "free-sphere" in bad.stderr, "d/l on a cube-only scene:\n" + bad.stderr)
bad = run([exe, "sweep", scene, "--param", "p_star", "--values", "2,x", "-o", "bad2"], expect_rc=1)
check("p_star = x" in bad.stderr, bad.stderr)
bad = run([exe, "sweep", scene, "--param", "p_star", "--values", "2,2"], expect_rc=2)
check("given twice" in bad.stderr, bad.stderr)
bad = run([exe, "sweep", scene, "--param", "dt", "--values", "-1", "-o", "bad3"], expect_rc=1)
check("dt" in bad.stderr and "point.scene" in bad.stderr, "a bad value must name the point's scene:\n" + bad.stderr)
print("OK")
