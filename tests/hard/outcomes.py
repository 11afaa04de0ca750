#!/usr/bin/env python3
"""Runs hard-case scenes for the table of docs/robustness.md: per scene the outcome (finished, with T_trans,
T_rot and p* against their targets within 4 error bars + 3% (T) / 2% (p*), as check_targets.py judges; or
the error that stopped it), the dt, the steps and the wall time.

  outcomes.py FILLERPACK WORKDIR STEPS SCENE... [--threads N]

STEPS applies to every scene ("scene" = the scene's own steps). The summary's averages are over the second
half of the run. Standard library only."""
import os, re, subprocess, sys, time


def main():
    args = sys.argv[1:]
    threads = "1"
    if "--threads" in args:
        i = args.index("--threads")
        threads = args[i + 1]
        del args[i:i + 2]
    if len(args) < 4:
        sys.exit(__doc__)
    exe, work, steps, scenes = args[0], args[1], args[2], args[3:]
    os.makedirs(work, exist_ok=True)
    print("| case | dt | steps | outcome | wall |")
    print("|---|---|---|---|---|")
    for scene in scenes:
        name = os.path.splitext(os.path.basename(scene))[0]
        cmd = [exe, "run", scene, "--no-thermo", "--no-trajectory", "-q", "-o", os.path.join(work, name),
               "--threads", threads, "--checkpoint-every", "1000000000"]
        if steps != "scene":
            cmd += ["--steps", steps]
        t0 = time.time()
        out = subprocess.run(cmd, capture_output=True, text=True)
        wall = time.time() - t0
        text = out.stdout + out.stderr
        dt = re.search(r"dt = (\S+) ", text)
        run_steps = re.search(r"summary over the second half of (\d+) steps", text)
        if out.returncode != 0:
            err = next((l for l in text.splitlines() if l.startswith("fillerpack: error:")), "exit %d" % out.returncode)
            outcome = "stopped: " + err[len("fillerpack: error: "):]
        else:
            parts = []
            m = re.search(r"temperature: translational (\S+) \+- (\S+) \S+, rotational (\S+) \+- (\S+) \S+ \(target (\S+)",
                          text)
            on = True
            if m:
                target = float(m.group(5))
                for label, v, e in (("T_trans", m.group(1), m.group(2)), ("T_rot", m.group(3), m.group(4))):
                    if v == "nan":
                        continue
                    ok = abs(float(v) - target) <= 4 * float(e) + 0.03 * target
                    on = on and ok
                    parts.append("%s %s +- %s%s" % (label, v, e, "" if ok else " (OFF)"))
            p = re.search(r"p\* = beta p <s> = (\S+) \+- (\S+)", text)
            t = re.search(r"constant pressure: p\* = (\S+)", text)
            if p and t and p.group(1) != "nan":
                ok = abs(float(p.group(1)) - float(t.group(1))) <= 4 * float(p.group(2)) + 0.02 * float(t.group(1))
                on = on and ok
                parts.append("p* %s +- %s (target %s)%s" % (p.group(1), p.group(2), t.group(1), "" if ok else " (OFF)"))
            xi = re.search(r"packing fraction xi = (\S+) \+- (\S+)", text)
            if xi:
                parts.append("xi %s +- %s" % (xi.group(1), xi.group(2)))
            outcome = ("finished, on target: " if on else "finished, NOT on target: ") + ", ".join(parts)
        print("| %s | %s | %s | %s | %.1f s |" % (name, dt.group(1) if dt else "?",
                                                   run_steps.group(1) if run_steps else steps, outcome, wall))
        sys.stdout.flush()


if __name__ == "__main__":
    main()
