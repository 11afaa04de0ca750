#!/usr/bin/env python3
"""Fails on anything whose bits may differ between platforms in code that can reach a trajectory.

The determinism contract (docs/model.md) allows only + - * / sqrt and lib/math's det_ functions in what feeds
the equations of motion, set-up included. This lint finds, in the C and C++ sources of lib/, capi/ and tools/:
  - calls of platform libm transcendentals (sin, atan2, exp, pow, cbrt, hypot, ... with or without std::),
  - long double (80-bit on x86-64, 128-bit on aarch64 and s390x),
  - the standard library's random distributions (their algorithms are the library vendor's).
lib/theory/ and lib/analysis/ are exempt: theory curves and trajectory analysis never feed a trajectory. A line
of reporting code elsewhere may say so with the comment `libm: reporting only`.

Usage: platform_math.py [ROOT]          lint the tree at ROOT (default: this script's repository)
       platform_math.py --self-test     check that the lint catches what it must and passes what it may
"""
import pathlib
import re

import lint_common

SCANNED = ("lib", "capi", "tools")
EXEMPT = ("lib/theory/", "lib/analysis/")
ALLOW_MARK = "libm: reporting only"

FUNCTIONS = ("sin cos tan asin acos atan atan2 sinh cosh tanh asinh acosh atanh exp exp2 expm1 log log10 log2 "
             "log1p logb pow cbrt hypot erf erfc tgamma lgamma").split()
CALL = re.compile(r"(?<![\w.>])(?:std\s*::\s*|::\s*)?(" + "|".join(FUNCTIONS) + r")[fl]?\s*\(")
LONG_DOUBLE = re.compile(r"\blong\s+double\b")
DISTRIBUTION = re.compile(r"\bstd\s*::\s*\w+_distribution\b")


def strip_comments_and_strings(text):
    """Blanks comments and string/char literals (keeping line breaks), so only code is matched."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:j]))
            i = j
        elif text.startswith('R"', i) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            k = text.find("(", i)
            delim = ")" + text[i + 2:k] + '"'
            j = text.find(delim, k)
            j = n if j < 0 else j + len(delim)
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:j]))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(" " * (j - i))
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def findings(path, rel):
    text = path.read_text(encoding="utf-8", errors="replace")
    raw_lines = text.split("\n")
    for number, line in enumerate(strip_comments_and_strings(text).split("\n"), start=1):
        if ALLOW_MARK in raw_lines[number - 1]:
            continue
        for m in CALL.finditer(line):
            yield f"{rel}:{number}: platform libm call '{m.group(0).rstrip('( ')}' (use lib/math/det_math.h)"
        if LONG_DOUBLE.search(line):
            yield f"{rel}:{number}: long double (its width differs between CPUs)"
        for m in DISTRIBUTION.finditer(line):
            yield f"{rel}:{number}: {m.group(0)} (the library vendor's algorithm; use rng/philox.h)"


def lint(root):
    root = pathlib.Path(root)
    problems = []
    for path in lint_common.sources(root, SCANNED):
        rel = path.relative_to(root).as_posix()
        if not rel.startswith(EXEMPT):
            problems.extend(findings(path, rel))
    return problems


def self_test():
    bad = {
        "lib/model/a.cpp": "double f(double x) { return std::atan2(x, 1.0); }\n",
        "lib/sim/b.h": "inline double g(double x) { return cbrt (x); }\n",
        "capi/c.c": "double h(double x) { return sinf(x) + ::exp(x); }\n",
        "tools/cli/d.cpp": "long double e = 1;\nstd::normal_distribution<double> n;\n",
    }
    good = {
        "lib/model/ok.cpp": ("// std::sin(x) in a comment\n/* pow(a, b) */ const char* s = \"exp(x)\";\n"
                             "double k(double x) { return det_sin(x) + v.exp(x) + p->log(x) + std::sqrt(x); }\n"
                             "auto r = R\"(atan2(1, 2))\";\n"
                             "double m = std::log(2.0);  // libm: reporting only\n"),
        "lib/theory/t.cpp": "double t(double x) { return std::exp(x); }\n",
        "lib/analysis/u.cpp": "double u(double x) { return std::pow(x, 0.5); }\n",
    }
    expected = 6  # atan2; cbrt; sinf and ::exp; long double; normal_distribution
    problems = lint_common.lint_fixture({**bad, **good}, lint)
    flagged = {p.split(":")[0] for p in problems}
    return lint_common.self_test_result(len(problems) == expected and flagged == set(bad),
                                        f"{len(problems)} findings, expected {expected} in {sorted(bad)}")


if __name__ == "__main__":
    lint_common.run(
        __doc__, lint, self_test,
        passed=lambda: f"no platform libm, long double or std distribution in {', '.join(SCANNED)} "
                       f"outside {', '.join(EXEMPT)}",
        failed=lambda problems: f"{len(problems)} platform-dependent operation(s) in code that may reach a "
                                f"trajectory (exempt: {', '.join(EXEMPT)}; or mark a reporting line with "
                                f"'{ALLOW_MARK}')")
