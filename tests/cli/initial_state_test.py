"""`run --initial-state CKPT`: a run starts at step 0 from a checkpoint's bodies, box and eta, with the dt and
integrator of its own scene; it can be stopped and resumed like any run; a checkpoint of other bodies, a
missing file and an empty value are refused with one line."""
import os
import sys

from cli_common import check, csv_rows, fresh_dir, run, state_hash

exe, scene = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
work = fresh_dir(os.path.abspath(sys.argv[3]))


def scene_copy(name, replace, extra=""):
    """The scene with some keys replaced (key -> value) and extra lines appended."""
    out = []
    with open(scene) as f:
        for line in f:
            key = line.split("=")[0].strip()
            out.append("%s = %s\n" % (key, replace[key]) if key in replace and "=" in line else line)
    path = os.path.join(work, name)
    with open(path, "w") as f:
        f.write("".join(out) + extra)
    return path


# The state to start from: 300 steps of the quick example.
src = os.path.join(work, "src")
run([exe, "run", scene, "-o", src, "--steps", "300", "--thermo-every", "300", "--no-trajectory", "-q"])
_, src_rows = csv_rows(src + ".thermo.csv")
last = src_rows[-1]

# Another dt and the other integrator, from that state.
other = scene_copy("other.scene", {"dt": "0.0025"}, "integrator = fincham\n")
opts = ["--steps", "200", "--thermo-every", "10", "--checkpoint-every", "50", "--no-trajectory", "-q",
        "--initial-state", src + ".ckpt"]
full = os.path.join(work, "full")
ref = run([exe, "run", other, "-o", full] + opts)
check("initial state: bodies, box and eta from " + src + ".ckpt" in ref.stdout, "no initial-state line:\n" + ref.stdout)
check("dt = 0.0025 t" in ref.stdout, "the scene's dt is not the one used:\n" + ref.stdout)
_, rows = csv_rows(full + ".thermo.csv")
# Step 0 of the new run is the checkpoint's state: volume, box, packing fraction, T_trans, T_rot, eta.
check(rows[0][0] == "0", "the run does not start at step 0: " + ",".join(rows[0]))
for col, name in [(2, "volume"), (3, "box"), (4, "packing fraction"), (8, "T_trans"), (9, "T_rot"), (10, "eta")]:
    check(rows[0][col] == last[col], "%s at step 0 is %s, the checkpoint's %s" % (name, rows[0][col], last[col]))
check(rows[-1][0] == "200" and abs(float(rows[-1][1]) - 0.5) < 1e-12, "200 steps of dt 0.0025 are t = 0.5")

# Stopped and resumed (the resume hint repeats --initial-state; the run's own checkpoint wins).
part = os.path.join(work, "part")
stop = run([exe, "run", other, "-o", part, "--stop-after", "120"] + opts, expect_rc=3)
check("--initial-state" in stop.stderr and "--resume" in stop.stderr, "resume hint:\n" + stop.stderr)
res = run([exe, "run", other, "-o", part, "--resume"] + opts)
check(state_hash(res.stdout) == state_hash(ref.stdout), "resumed initial-state run: hash %s != %s"
      % (state_hash(res.stdout), state_hash(ref.stdout)))

# Refusals: one line each, naming the problem.
fewer = scene_copy("fewer.scene", {"body": "cube 3 hollow s 8"})
cases = [
    ([other, "--initial-state", os.path.join(work, "missing.ckpt")], 1, "--initial-state: "),
    ([fewer, "--initial-state", src + ".ckpt"], 1, "does not hold the bodies of scene"),
    ([other, "--initial-state="], 2, "option --initial-state needs a checkpoint file"),
    ([other, "--initial-state"], 2, "option --initial-state needs a checkpoint file"),
]
for args, rc, text in cases:
    p = run([exe, "run", "-o", os.path.join(work, "bad"), "-q"] + args, expect_rc=rc)  # a bare option last
    lines = [l for l in p.stderr.splitlines() if l.strip()]
    check(len(lines) == 1 and text in lines[0], "%s: expected one line with %r, got:\n%s" % (args, text, p.stderr))
print("OK: --initial-state starts from the checkpoint's state with the scene's dt and integrator, resumes, "
      "and refuses %d bad uses" % len(cases))
