"""`fillerpack check` on a blend: the plan on stdout names its classes, tails and box, and --plan-csv writes the
same classes (every body, volume shares summing to 1) and each distribution's Q3 curve; a scene without
components is refused --plan-csv.
usage: blend_plan_test.py FILLERPACK BLEND_SCENE PLAIN_SCENE WORKDIR"""
import csv
import os
import sys

from cli_common import check, fresh_dir, run


def main(fillerpack, blend, plain, work):
    fresh_dir(work)
    plan = os.path.join(work, "plan.csv")
    out = run([fillerpack, "check", blend, "--plan-csv", plan]).stdout
    for words in ("blend: 1 component(s) sampled into 1500 bodies", "volume share of the solids asked 100.0000 %",
                  "Kolmogorov-Smirnov distance", "box: the solids fill a box", "blend plan written to"):
        check(words in out, "check's plan lacks '%s':\n%s" % (words, out))
    with open(plan, newline="") as f:
        rows = list(csv.DictReader(f))
    classes = [r for r in rows if r["kind"] == "class"]
    curve = [r for r in rows if r["kind"] == "psd"]
    check(sum(int(r["bodies"]) for r in classes) == 1500, "the classes do not hold the 1500 bodies")
    check(abs(sum(float(r["share_given"]) for r in classes) - 1.0) < 1e-6, "the given shares do not sum to 1")
    for a, b in zip(classes, classes[1:]):
        check(float(a["d_hi"]) == float(b["d_lo"]), "classes are not contiguous: %s / %s" % (a, b))
    q = [float(r["share_asked"]) for r in curve]
    check(len(curve) == 200 and all(x <= y for x, y in zip(q, q[1:])) and q[0] < 0.01 and q[-1] > 0.99,
          "the Q3 curve is not 200 rising values from ~0 to ~1")
    # Every class's size lies in its bounds; the log-normal's median (1 l) splits its curve.
    check(all(float(r["d_lo"]) <= float(r["d"]) <= float(r["d_hi"]) for r in classes), "a class size is outside its bounds")
    median = min(curve, key=lambda r: abs(float(r["share_asked"]) - 0.5))
    check(abs(float(median["d"]) - 1.0) < 0.02, "the curve's median is %s, not 1" % median["d"])
    p = run([fillerpack, "check", plain, "--plan-csv", plan], expect_rc=None)
    check(p.returncode != 0 and "has no components" in p.stderr, "--plan-csv on a plain scene: %s" % p.stderr)
    print("blend plan: ok")


if __name__ == "__main__":
    main(*sys.argv[1:5])
