"""`fillerpack run` writes the CSV and the XYZ trajectories on their schedules, in the format OVITO reads."""
import math
import os
import sys

from cli_common import check, csv_rows, fresh_dir, run, xyz_frames

exe, scene = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
work = fresh_dir(os.path.abspath(sys.argv[3]))
steps, thermo_every, traj_every = 400, 20, 40
p = run([exe, "run", scene, "--steps", str(steps), "--thermo-every", str(thermo_every),
         "--trajectory-every", str(traj_every), "--spheres", "--checkpoint-every", "200"], cwd=work)
base = os.path.splitext(os.path.basename(scene))[0]
for suffix in (".thermo.csv", ".xyz", ".spheres.xyz", ".ckpt", ".ckpt.samples"):
    check(os.path.exists(os.path.join(work, base + suffix)), "default output %s%s missing" % (base, suffix))

header, rows = csv_rows(os.path.join(work, base + ".thermo.csv"))
check(header.startswith("step,time [t],volume [l^3],box [l],packing_fraction [1],p [e/l^3]"),
      "CSV header: " + header)
check(len(rows) == steps // thermo_every + 1, "CSV has %d rows, expected %d" % (len(rows), steps // thermo_every + 1))
check([int(r[0]) for r in rows] == list(range(0, steps + 1, thermo_every)), "CSV steps")
# The quick scene has cubes: <P2> of their edges is the 12th column (on the thermo schedule by default).
check(header.endswith(",eta [1/t],P2_cubes [1]"), "CSV header lacks P2_cubes: " + header)
for r in rows:
    check(len(r) == 12, "CSV row has %d columns" % len(r))
    check(1.0 / 3.0 - 1e-9 <= float(r[11]) <= 1.0 + 1e-12, "P2_cubes %s out of [1/3, 1]" % r[11])
    box, volume = float(r[3]), float(r[2])
    check(abs(box ** 3 - volume) < 1e-6 * volume, "CSV volume != box^3")
    check(abs(float(r[6]) - float(r[5])) < 1e-9, "beta p != p / kT (kT = 1)")

frames = xyz_frames(os.path.join(work, base + ".xyz"))
check(len(frames) == steps // traj_every + 1, "XYZ has %d frames, expected %d" % (len(frames), steps // traj_every + 1))
for k, (kv, rows_) in enumerate(frames):
    check(kv.get("Properties") == "species:S:1:pos:R:3:orientation:R:4:template:I:1", "Properties: %s" % kv)
    check(int(kv["Step"]) == k * traj_every, "frame %d has Step=%s" % (k, kv["Step"]))
    lat = [float(x) for x in kv["Lattice"].split()]
    check(len(lat) == 9 and lat[0] == lat[4] == lat[8] and lat[1] == lat[2] == lat[3] == 0, "Lattice " + kv["Lattice"])
    check(len(rows_) == 27, "frame %d has %d bodies" % (k, len(rows_)))
    for r in rows_:
        check(len(r) == 9 and r[0] == "cube26", "row " + " ".join(r))
        q = [float(x) for x in r[4:8]]
        check(abs(math.sqrt(sum(c * c for c in q)) - 1) < 1e-6, "orientation not a unit quaternion")
        check(all(0 <= float(x) < lat[0] * (1 + 1e-9) for x in r[1:4]), "body centre outside the box")
spheres = xyz_frames(os.path.join(work, base + ".spheres.xyz"))
check(len(spheres) == len(frames), "sphere trajectory has %d frames" % len(spheres))
check(all(len(rs) == 27 * 26 for _, rs in spheres), "sphere frame size")
check(spheres[0][0]["Properties"] == "species:S:1:pos:R:3:radius:R:1:body:I:1", "sphere Properties")

# Each output can be turned off.
off = fresh_dir(os.path.join(work, "off"))
run([exe, "run", scene, "--steps", "50", "--no-thermo", "--no-trajectory", "--no-checkpoint", "-q"], cwd=off)
check(os.listdir(off) == [], "files written despite --no-*: %s" % os.listdir(off))
# --output PREFIX names every file.
run([exe, "run", scene, "--steps", "50", "-q", "--output", "sub_prefix"], cwd=off)
check(sorted(os.listdir(off)) == ["sub_prefix.ckpt", "sub_prefix.ckpt.samples", "sub_prefix.thermo.csv",
                                  "sub_prefix.xyz"], "--output files: %s" % sorted(os.listdir(off)))
print("OK: %d CSV rows, %d XYZ frames of 27 bodies, %d sphere frames" % (len(rows), len(frames), len(spheres)))
