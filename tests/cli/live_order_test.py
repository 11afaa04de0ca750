"""Live cube order in `fillerpack run`: the thermo CSV of a scene with cubes has P2_cubes (dimensionless, 1 for
the aligned start, nan between its steps), the summary and --results give <P2> with its isotropic baseline;
a scene without cubes has neither. Also a random start runs."""
import math
import os
import sys

from cli_common import check, csv_rows, fresh_dir, run

exe, scene = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
work = fresh_dir(os.path.abspath(sys.argv[3]))

# quick_cubes: 27 aligned cubes. Order every 40 steps, thermo rows every 20.
prefix = os.path.join(work, "q")
out = run([exe, "run", scene, "-o", prefix, "--steps", "200", "--thermo-every", "20", "--order-every", "40",
           "--results", prefix + ".results.csv", "-q"])
header, rows = csv_rows(prefix + ".thermo.csv")
check(header.endswith(",eta [1/t],P2_cubes [1]"), "no P2_cubes column with its unit: " + header)
by_step = {int(r[0]): r[11] for r in rows}
check(sorted(by_step) == list(range(0, 201, 20)), "thermo rows at %s" % sorted(by_step))
check(abs(float(by_step[0]) - 1.0) < 1e-12, "aligned cubes at step 0 must give <P2> = 1, got " + by_step[0])
for step, v in by_step.items():
    if step % 40 == 0:
        check(1.0 / 3.0 - 1e-9 <= float(v) <= 1.0 + 1e-12, "P2 at step %d out of [1/3, 1]: %s" % (step, v))
    else:
        check(v == "nan", "P2 at step %d is not on the order schedule but reads %s" % (step, v))
check("cube order <P2> = " in out.stdout and "randomly oriented cubes" in out.stdout,
      "summary lacks <P2> and its baseline:\n" + out.stdout)
results = dict((l.split(",")[0], l.split(",")[1:]) for l in open(prefix + ".results.csv").read().splitlines()[1:])
check("P2_cubes" in results and "P2_isotropic" in results, "results lack P2: %s" % sorted(results))
p2, iso = float(results["P2_cubes"][0]), float(results["P2_isotropic"][0])
check(0.55 < iso < 0.75, "isotropic <P2> of 27 cubes should be about 0.665, got %g" % iso)
check(p2 > iso, "200 steps from an aligned start should stay above the isotropic value: %g vs %g" % (p2, iso))
# The summary's <P2> is the mean of (a tail of) the order samples of the second half, steps 120, 160, 200:
# it lies within their range.
second = [float(by_step[s]) for s in (120, 160, 200)]
check(min(second) - 1e-9 <= p2 <= max(second) + 1e-9, "summary <P2> %g outside the second-half samples %s" % (p2, second))

# A scene without cubes: no column, no order line; a random start with mole fractions runs.
spheres = os.path.join(work, "spheres.scene")
with open(spheres, "w") as f:
    f.write("sphere_type = s 1 1 1\nsphere_type = b 1.5 1 1\nbodies = 60\nbody = sphere s x=0.5\n"
            "body = sphere b x=0.5\nstart = random\nstart_packing_fraction = 0.2\np_star = 1\nseed = 5\n")
prefix = os.path.join(work, "s")
out = run([exe, "run", spheres, "-o", prefix, "--steps", "50", "-q"])
header, rows = csv_rows(prefix + ".thermo.csv")
check("P2_cubes" not in header, "a scene without cubes got a P2 column: " + header)
check(all(len(r) == 11 for r in rows), "rows of a scene without cubes must have 11 fields")
check("cube order" not in out.stdout, "a scene without cubes printed a cube order:\n" + out.stdout)
check(out.stdout.count("60 bodies") == 1, "the random start should hold 60 bodies:\n" + out.stdout)
check(abs(float(rows[0][4]) - 0.2) < 1e-9, "random start packing fraction %s, asked 0.2" % rows[0][4])
print("OK")
