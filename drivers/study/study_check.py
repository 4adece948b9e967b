"""What the study checks (check_*.py, run by ctest as SCRIPT GRAINBRIDGE OUTDIR) share: the
report of their failures and the command line."""
import os
import sys


def report(prog, rows, failures):
    """Print each failure and a summary line; the exit code (1 if anything failed)."""
    for f in failures:
        print("%s: FAIL: %s" % (prog, f))
    print("%s: %d rows, %d failures" % (prog, len(rows), len(failures)))
    return 1 if failures else 0


def script(main, doc):
    """Run main(GRAINBRIDGE, OUTDIR) from the command line (absolute paths); usage: doc."""
    if len(sys.argv) != 3:
        sys.exit(doc)
    sys.exit(main(os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])))
