#!/usr/bin/env python3
"""Fails unless .ci/run runs the README's test command exactly (the line after its '# README' comment equals the
code block under "Build and run all tests:"), so the command a user copies is the one CI proves.

Usage: ci_runs_readme.py [ROOT]   (default: this script's repository)
"""
import pathlib
import re
import sys


def main(argv):
    root = pathlib.Path(argv[1]) if len(argv) > 1 else pathlib.Path(__file__).resolve().parents[2]
    readme = (root / "README.md").read_text()
    m = re.search(r"Build and run all tests:\n\n```\n(.+?)\n```", readme)
    if not m:
        print("README.md: no code block after 'Build and run all tests:'")
        return 1
    lines = (root / ".ci" / "run").read_text().split("\n")
    marks = [i for i, l in enumerate(lines) if l.startswith("# README")]
    if not marks or marks[0] + 1 >= len(lines):
        print(".ci/run: no line after a '# README' comment")
        return 1
    ci = lines[marks[0] + 1]
    if ci != m.group(1):
        print(".ci/run runs:\n  %s\nREADME.md says:\n  %s" % (ci, m.group(1)))
        return 1
    print(".ci/run runs the README's test command")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
