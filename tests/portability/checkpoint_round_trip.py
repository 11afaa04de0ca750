"""Checkpoints cross between two builds of fillerpack: the build machine's (normally x86-64) and a cross build run
under an emulator (aarch64, big-endian s390x). Each writes a checkpoint halfway that the other resumes, and both
resumed runs, and the cross build's uninterrupted run, end in the native uninterrupted run's state hash.

usage: checkpoint_round_trip.py --native EXE --cross EMULATOR... EXE --scene SCENE --work DIR
"""
import os
import shutil
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "cli"))
from cli_common import fail, fresh_dir, run, state_hash  # noqa: E402

STEPS, HALF = 200, 90
OPTS = ["--steps", str(STEPS), "--no-thermo", "--no-trajectory", "-q"]


def parse(argv):
    args = {"--native": None, "--cross": None, "--scene": None, "--work": None}
    i = 1
    while i < len(argv):
        key = argv[i]
        if key not in args or i + 1 >= len(argv):
            fail("bad arguments: " + " ".join(argv[1:]) + "\n" + __doc__)
        if key == "--cross":  # the emulator's words (one ';'-separated CMake list) and then the binary
            args[key] = [w for w in argv[i + 1].split(";") if w] + [argv[i + 2]]
            i += 3
        else:
            args[key] = argv[i + 1]
            i += 2
    if None in args.values():
        fail("missing arguments\n" + __doc__)
    return args


def run_hash(cmd, prefix, extra=(), expect_rc=0):
    return state_hash(run(cmd + ["run", SCENE, "-o", prefix] + OPTS + list(extra), expect_rc=expect_rc).stdout)


def fresh(name):
    return os.path.join(fresh_dir(os.path.join(WORK, name)), "q")


def hand_over(src_prefix, dst_prefix):
    for suffix in (".ckpt", ".ckpt.samples"):
        shutil.copy(src_prefix + suffix, dst_prefix + suffix)


args = parse(sys.argv)
native, cross = [os.path.abspath(args["--native"])], args["--cross"]
SCENE, WORK = os.path.abspath(args["--scene"]), os.path.abspath(args["--work"])
os.makedirs(WORK, exist_ok=True)

reference = run_hash(native, fresh("native_full"))
cross_full = run_hash(cross, fresh("cross_full"))
if cross_full != reference:
    fail("uninterrupted runs differ: native %s, cross %s" % (reference, cross_full))

for writer, reader, name in ((native, cross, "native_to_cross"), (cross, native, "cross_to_native")):
    first, second = fresh(name + "_writer"), fresh(name + "_reader")
    run_hash(writer, first, ["--stop-after", str(HALF), "--threads", "2"], expect_rc=3)
    hand_over(first, second)
    resumed = run_hash(reader, second, ["--resume", "--threads", "1"])
    if resumed != reference:
        fail("%s: checkpoint at step %d resumed to %s, the uninterrupted run gives %s" % (name, HALF, resumed,
                                                                                        reference))
    print("%s: checkpoint at step %d of %d resumed to %s, as uninterrupted" % (name, HALF, STEPS, resumed))
print("OK: %s on both builds, uninterrupted and across the checkpoint either way" % reference)
