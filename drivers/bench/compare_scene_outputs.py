#!/usr/bin/env python3
"""Runs every scene of input/ with two grainbridge executables and compares their tables.

usage: compare_scene_outputs.py OLD_EXE NEW_EXE [--ranks N] [--work DIR] [SCENE.xml ...]

Both executables write into DIR/<scene>/{old,new}; every *.csv both wrote is compared row by
row: the same header, the same steps and ids, and per numeric column the largest difference
relative to the column's largest magnitude (0 means bit-equal as printed, 17 digits). Prints
one line per table and the largest relative difference over all; exit 1 if a table differs in
shape or exists in one run only. Under mpirun as root, export OMPI_ALLOW_RUN_AS_ROOT=1 and
OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 first (as the ctest environment does). Used for docs/verification.md ("Output cost bounded by the
interval": main against the branch).
"""
import argparse
import csv
import glob
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def run(exe, scene, out, ranks):
    cmd = ([] if ranks == 1 else ["mpirun", "--oversubscribe", "-np", str(ranks)]) + [exe, scene, "--output", out, "--quiet"]
    return subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True).returncode


def read(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def compare(a, b):
    """(shape problem or None, largest relative difference over the numeric columns)."""
    ha, ra = read(a)
    hb, rb = read(b)
    if ha != hb:
        return "headers differ", 0.0
    if len(ra) != len(rb):
        return f"{len(ra)} rows against {len(rb)}", 0.0
    worst = 0.0
    for col in range(len(ha)):
        try:
            va = [float(r[col]) for r in ra]
            vb = [float(r[col]) for r in rb]
        except (ValueError, IndexError):
            if [r[col] for r in ra] != [r[col] for r in rb]:
                return f"column {ha[col]} differs", 0.0
            continue
        scale = max([abs(v) for v in va + vb] + [0.0])
        if scale == 0.0:
            continue
        worst = max(worst, max(abs(x - y) for x, y in zip(va, vb)) / scale)
    return None, worst


def main():
    p = argparse.ArgumentParser()
    p.add_argument("old")
    p.add_argument("new")
    p.add_argument("scenes", nargs="*")
    p.add_argument("--ranks", type=int, default=1)
    p.add_argument("--work", default="/tmp/grainbridge_compare")
    args = p.parse_args()
    scenes = args.scenes or sorted(glob.glob(os.path.join(ROOT, "input", "*.xml")))
    overall, bad = 0.0, 0
    for scene in scenes:
        name = os.path.splitext(os.path.basename(scene))[0]
        dirs = [os.path.join(args.work, f"{name}_np{args.ranks}", k) for k in ("old", "new")]
        codes = [run(exe, scene, d, args.ranks) for exe, d in zip((args.old, args.new), dirs)]
        if codes[0] != codes[1]:
            print(f"{name}: exit codes {codes[0]} and {codes[1]}")
            bad += 1
            continue
        if codes[0] != 0 and not glob.glob(os.path.join(dirs[0], "*.csv")):
            print(f"{name}: no tables (exit {codes[0]})")
            bad += 1
            continue
        tables = sorted({os.path.relpath(t, dirs[0]) for t in glob.glob(os.path.join(dirs[0], "*.csv"))} |
                        {os.path.relpath(t, dirs[1]) for t in glob.glob(os.path.join(dirs[1], "*.csv"))})
        for t in tables:
            a, b = (os.path.join(d, t) for d in dirs)
            if not (os.path.exists(a) and os.path.exists(b)):
                print(f"{name}/{t}: written by one run only")
                bad += 1
                continue
            problem, worst = compare(a, b)
            if problem:
                print(f"{name}/{t}: {problem}")
                bad += 1
            else:
                print(f"{name}/{t}: max relative difference {worst:.3g} (exit {codes[0]})")
                overall = max(overall, worst)
    print(f"largest relative difference over all tables: {overall:.3g}; {bad} table(s) differing in shape")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
