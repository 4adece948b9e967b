#!/usr/bin/env python3
"""An output interval changes which steps are written, not what is written (issue 16, point 2).

  check_output_interval.py REF_EXE REF_INTERVAL EXE INTERVAL SCENE WORKDIR [TOL]

Runs SCENE with REF_EXE at Output Interval REF_INTERVAL and with EXE at INTERVAL (a multiple of
REF_INTERVAL), then checks that every table EXE wrote (energy.csv, the point tables,
bond_failures.csv) has, for each of its steps, the reference's rows of that step: the same ids and,
per numeric column, values within TOL (default 1e-12) of the column's largest magnitude. The last
step is written by both. An observer that evaluates only the written steps (OutputSchedule) must
write what one that evaluates every step writes: the ctest runs the same executable at Interval 1
(every step evaluated) against a larger interval; with REF_EXE an older build (every step
evaluated whatever the interval) it compares two versions.
"""
import csv
import os
import shutil
import subprocess
import sys

QUIET = ["--quiet", "--set", "Output/Plot=false", "--set", "Output/Energy Plot=false"]


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def run(exe, scene, out, interval):
    shutil.rmtree(out, ignore_errors=True)
    cmd = [exe, scene, "--output", out, "--set", f"Output/Interval={interval}"] + QUIET
    p = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if p.returncode != 0:
        fail(f"{' '.join(cmd)} exited {p.returncode}: {p.stderr.strip()}")


def rows_by_step(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    by = {}
    for r in rows[1:]:
        by.setdefault(r[0], []).append(r)
    return rows[0], by


def main():
    ref_exe, ref_interval, exe, interval, scene, work = sys.argv[1:7]
    tol = float(sys.argv[7]) if len(sys.argv) > 7 else 1e-12
    if int(interval) % int(ref_interval) != 0:
        fail("INTERVAL must be a multiple of REF_INTERVAL")
    ref, new = os.path.join(work, "reference"), os.path.join(work, "interval")
    run(ref_exe, scene, ref, ref_interval)
    run(exe, scene, new, interval)
    tables = sorted(n for n in os.listdir(new) if n.endswith(".csv"))
    if "energy.csv" not in tables:
        fail("no energy.csv")
    worst = 0.0
    for name in tables:
        if not os.path.exists(os.path.join(ref, name)):
            fail(f"{name}: the reference did not write it")
        hr, ref_rows = rows_by_step(os.path.join(ref, name))
        hn, new_rows = rows_by_step(os.path.join(new, name))
        if hr != hn:
            fail(f"{name}: header {hn} differs from the reference's {hr}")
        numeric = [j for j, v in enumerate(next(iter(ref_rows.values()))[0]) if v.replace(".", "").replace("-", "").replace("e", "").replace("+", "").isdigit()] if ref_rows else []
        scale = {j: max((abs(float(r[j])) for rs in ref_rows.values() for r in rs), default=0.0) for j in numeric}
        table_worst = 0.0
        for step, rs in new_rows.items():
            if step not in ref_rows:
                fail(f"{name}: step {step} is not in the reference")
            if len(rs) != len(ref_rows[step]):
                fail(f"{name}: step {step} has {len(rs)} rows, the reference {len(ref_rows[step])}")
            for a, b in zip(rs, ref_rows[step]):
                for j in range(len(a)):
                    if j in numeric:
                        d = abs(float(a[j]) - float(b[j])) / (scale[j] or 1.0)
                        table_worst = max(table_worst, d)
                        if d > tol:
                            fail(f"{name} step {step} {hn[j]}: {a[j]} against the reference's {b[j]} "
                                 f"({d:.3e} of the column's largest, allowed {tol})")
                    elif a[j] != b[j]:
                        fail(f"{name} step {step} {hn[j]}: {a[j]!r} against the reference's {b[j]!r}")
        print(f"  {name}: {len(new_rows)} steps, largest difference {table_worst:.3e} of the column's largest")
        worst = max(worst, table_worst)
    print(f"PASS (largest difference {worst:.3e})")


if __name__ == "__main__":
    main()
