"""What the source lints of tools/lint/ share: the files they read, a fixture tree for their self-tests, and the
command line (ROOT, --self-test, --help)."""
import pathlib
import sys
import tempfile

SUFFIXES = {".h", ".hpp", ".c", ".cc", ".cpp"}


def sources(root, tops):
    """The C and C++ files under root/top for each top, in a fixed order."""
    for top in tops:
        for p in sorted((pathlib.Path(root) / top).rglob("*")):
            if p.suffix in SUFFIXES and p.is_file():
                yield p


def lint_fixture(files, lint):
    """Writes files ({relative path: text}) into a fresh tree, lints it, prints and returns the findings."""
    with tempfile.TemporaryDirectory() as d:
        for name, text in files.items():
            p = pathlib.Path(d) / name
            p.parent.mkdir(parents=True, exist_ok=True)
            p.write_text(text)
        problems = lint(d)
    for p in problems:
        print("  found:", p)
    return problems


def self_test_result(ok, failure):
    print("self-test", "passed" if ok else "FAILED: " + failure)
    return 0 if ok else 1


def main(argv, doc, lint, self_test, passed, failed):
    """passed(): the line printed on a clean tree; failed(problems): the line after the findings."""
    if len(argv) > 1 and argv[1] in ("-h", "--help"):
        print(doc)
        return 0
    if len(argv) > 1 and argv[1] == "--self-test":
        return self_test()
    root = argv[1] if len(argv) > 1 else pathlib.Path(__file__).resolve().parents[2]
    problems = lint(root)
    for p in problems:
        print(p)
    print(failed(problems) if problems else passed())
    return 1 if problems else 0


def run(doc, lint, self_test, passed, failed):
    sys.exit(main(sys.argv, doc, lint, self_test, passed, failed))
