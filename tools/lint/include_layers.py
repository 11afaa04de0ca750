#!/usr/bin/env python3
"""Fails when a file of lib/ includes a folder above its own, or when files include each other in a cycle.

The layers, bottom first (docs/architecture.md); a folder may include its own layer and the ones below:
"""
import pathlib
import re

import lint_common

LAYERS = ["platform", "math", "rng", "parallel", "model", "neighbor", "force", "integrate", "analysis", "theory",
          "io", "sim", "validation"]
__doc__ += "  " + " < ".join(LAYERS) + " < capi < tools\n" + """
Usage: include_layers.py [ROOT]     lint the tree at ROOT (default: this script's repository)
       include_layers.py --self-test
"""
RANK = {d: i for i, d in enumerate(LAYERS)}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def resolve(root, path, name):
    """The file an include names: next to the includer, else under lib/ or capi/; None if outside the tree."""
    for base in (path.parent, root / "lib", root / "capi"):
        q = (base / name).resolve()
        if q.is_file():
            return q
    return None


def lint(root):
    root = pathlib.Path(root).resolve()
    problems, graph = [], {}
    for p in lint_common.sources(root, ("lib", "capi", "tools")):
        rel = p.relative_to(root).as_posix()
        text = p.read_text(encoding="utf-8", errors="replace")
        graph[p.resolve()] = []
        for m in INCLUDE.finditer(text):
            name = m.group(1)
            line = text.count("\n", 0, m.start()) + 1
            target = resolve(root, p, name)
            if target is not None:
                graph[p.resolve()].append(target)
            parts = rel.split("/")
            if parts[0] != "lib":
                continue
            own = parts[1]
            inc = target.relative_to(root).as_posix().split("/") if target else []
            if inc and inc[0] in ("capi", "tools"):
                problems.append(f"{rel}:{line}: includes {name} of {inc[0]}/, above lib/")
            elif inc and inc[0] == "lib" and own in RANK and inc[1] in RANK and RANK[inc[1]] > RANK[own]:
                problems.append(f"{rel}:{line}: {own}/ includes {name} of {inc[1]}/, a higher layer")
            elif inc and inc[0] == "lib" and (own not in RANK or inc[1] not in RANK):
                problems.append(f"{rel}:{line}: folder lib/{own if own not in RANK else inc[1]}/ has no layer "
                                f"(add it to LAYERS in tools/lint/include_layers.py and to docs/architecture.md)")
    # File-level cycles, by depth-first search.
    state, stack = {}, []

    def visit(f):
        state[f] = 1
        stack.append(f)
        for g in graph.get(f, []):
            if state.get(g) == 1:
                cycle = stack[stack.index(g):] + [g]
                problems.append("include cycle: " + " -> ".join(c.relative_to(root).as_posix() for c in cycle))
            elif g not in state:
                visit(g)
        stack.pop()
        state[f] = 2

    for f in sorted(graph):
        if f not in state:
            visit(f)
    return problems


def self_test():
    files = {
        "lib/math/a.h": '#pragma once\n#include "model/b.h"\n',       # math includes model: up
        "lib/model/b.h": '#pragma once\n#include "math/c.h"\n',       # down: fine
        "lib/math/c.h": '#pragma once\n#include "math/d.h"\n',
        "lib/math/d.h": '#pragma once\n#include "math/c.h"\n',        # c <-> d: a cycle
        "lib/sim/e.cpp": '#include "fillerpack.h"\n#include "io/f.h"\n',  # capi from lib: up; io below sim: fine
        "lib/io/f.h": "#pragma once\n",
        "capi/fillerpack.h": "#pragma once\n",
        "tools/cli/g.cpp": '#include "sim/e.h"\n#include "model/b.h"\n',  # tools may include anything
    }
    problems = lint_common.lint_fixture(files, lint)
    ok = (len(problems) == 3 and any("lib/math/a.h:2" in p for p in problems) and
          any("lib/sim/e.cpp:1" in p for p in problems) and any("cycle" in p for p in problems))
    return lint_common.self_test_result(ok, "expected the upward include, the capi include and the cycle")


if __name__ == "__main__":
    lint_common.run(
        __doc__, lint, self_test,
        passed=lambda: "every include of lib/ points down the layers " + " < ".join(LAYERS) + "; no include cycle",
        failed=lambda problems: f"{len(problems)} include(s) against the layers " + " < ".join(LAYERS))
