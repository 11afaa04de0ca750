"""Smoke test of the plot scripts: snapshot.py draws a short run's last frame and its first (cubes from the
quaternion columns, whose body frame must be the cubes' lattice frame: checked against the sphere
trajectory), plot_sweep.py draws a sweep table; both refuse wrong input with a message. Skips (exit 77,
with the reason) when matplotlib is not installed."""
import math
import os
import subprocess
import sys

try:
    import matplotlib  # noqa: F401
except ImportError as e:
    print("SKIP: matplotlib is not installed for %s (%s); apt-get install -y python3-matplotlib" % (sys.executable, e))
    sys.exit(77)

exe, root, work = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2]), os.path.abspath(sys.argv[3])
os.makedirs(work, exist_ok=True)
os.chdir(work)
plot = os.path.join(root, "tools", "plot")


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def run(cmd, rc=0):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=120)
    if p.returncode != rc:
        fail("%s exited %d, expected %d\n%s\n%s" % (" ".join(cmd), p.returncode, rc, p.stdout, p.stderr))
    return p


def is_png(path):
    with open(path, "rb") as f:
        head = f.read(8)
    return head == b"\x89PNG\r\n\x1a\n" and os.path.getsize(path) > 10000


scene = os.path.join(root, "examples", "cube_sphere_mix.scene")
run([exe, "run", scene, "-o", "mix", "--steps", "30", "--trajectory-every", "10", "--spheres", "--no-checkpoint", "-q"])

# The cube's body frame is its lattice frame: every sphere sits at a body-frame offset in {-a, 0, a}^3.
lines = open("mix.spheres.xyz").read().split("\n")
bodies = open("mix.xyz").read().split("\n")
n_spheres, n_bodies = int(lines[0]), int(bodies[0])
rows = [l.split() for l in lines[2:2 + n_spheres]]
body_rows = [l.split() for l in bodies[2:2 + n_bodies]]
box = float(bodies[1].split('Lattice="')[1].split()[0])
checked = 0
for s in rows:
    b = body_rows[int(s[5])]
    if b[0] != "cube26":
        continue
    x, y, z, w = (float(v) for v in b[4:8])
    a = [[w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)],
         [2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)],
         [2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z]]
    d = [float(s[1 + k]) - float(b[1 + k]) for k in range(3)]
    d = [v - box * round(v / box) for v in d]
    body = [sum(a[j][i] * d[j] for j in range(3)) for i in range(3)]  # A^T d
    if any(abs(v - round(v)) > 1e-6 or abs(round(v)) > 1 for v in body):
        fail("a cube sphere at body-frame offset %s: the body frame is not the lattice frame" % body)
    checked += 1
if checked != 125 * 26:
    fail("checked %d cube spheres, expected %d" % (checked, 125 * 26))

py = sys.executable
out = run([py, os.path.join(plot, "snapshot.py"), scene, "mix.xyz", "-o", "last.png"])
if "step 30, 250 bodies" not in out.stdout or not is_png("last.png"):
    fail("snapshot of the last frame: %s" % out.stdout)
out = run([py, os.path.join(plot, "snapshot.py"), scene, "mix.xyz", "--step", "0", "-o", "first.png"])
if "step 0" not in out.stdout or not is_png("first.png"):
    fail("snapshot of step 0: %s" % out.stdout)
bad = run([py, os.path.join(plot, "snapshot.py"), scene, "mix.spheres.xyz"], rc=1)
if "not a body trajectory" not in bad.stderr:
    fail("a sphere trajectory must be refused: " + bad.stderr)
bad = run([py, os.path.join(plot, "snapshot.py"), scene, "mix.xyz", "--step", "7"], rc=1)
if "no frame of step 7" not in bad.stderr:
    fail("a missing step must be named: " + bad.stderr)

with open("sweep.csv", "w") as f:
    f.write("d/l [1],xi [1],xi_err [1],p_star_measured [1],p_star_measured_err [1],beta_p [l^-3],T_trans [e],"
            "T_trans_err [e],T_rot [e],T_rot_err [e],P2_cubes [1],P2_cubes_err [1],P2_isotropic [1],"
            "wall_time [s],steps,state_hash\n"
            "0.5,0.55,0.01,20.1,0.4,0.6,1.01,0.01,0.99,0.02,0.62,0.01,0.604,12.5,1000,0123456789abcdef\n"
            "1.0,0.58,0.01,19.9,0.5,0.3,1.00,0.01,1.00,0.02,0.71,0.02,0.604,13.0,1000,fedcba9876543210\n")
out = run([py, os.path.join(plot, "plot_sweep.py"), "sweep.csv"])
if "2 points" not in out.stdout or not is_png("sweep.png"):
    fail("plot_sweep: " + out.stdout)
with open("other.csv", "w") as f:
    f.write("a,b\n1,2\n")
bad = run([py, os.path.join(plot, "plot_sweep.py"), "other.csv"], rc=1)
if "not a fillerpack sweep table" not in bad.stderr:
    fail("a foreign CSV must be refused: " + bad.stderr)
print("OK")
