#!/usr/bin/env python3
"""A DE window that grows into an explicit mesh (a fine band, graded elements beyond) through the
executable, against the full chain and on 1 and 2 ranks (issue 15).

  check_graded_window.py EXE WORKDIR MPIEXEC

The scenes are drivers/bench/striker_window_cost.py's at N = 1000 grains (its scene() function:
the breaking striker bar, 30 grains of window on 60 elements of 2d and elements growing by 1.25
up to 1000d to x = 0, Refinement by Axial Strain 2e-7 with a buffer of 4, 1e-4 s). Asserted:
  - the window grows (window_changes.csv has rows) and the mesh the run wrote (nodes.csv) is the
    scene's: elements of 2d next to the window, more than 20 times longer far from it;
  - the striker's force record (striker.csv) is the full chain's to 1e-9 of its largest value
    (measured: identical; the grains never see the overlap, as in check_striker_window.py);
  - the broken bonds, counted from the struck grain, and their steps are the full chain's;
  - 1 and 2 ranks agree to 1e-12 (run_scene.py --ranks-agree: every table, the changes included).
"""
import importlib.util
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
from run_scene import fail  # noqa: E402

spec = importlib.util.spec_from_file_location("swc", os.path.join(SOURCE, "drivers", "bench", "striker_window_cost.py"))
swc = importlib.util.module_from_spec(spec)
spec.loader.exec_module(swc)

N = 1000


def main():
    exe, work, mpiexec = sys.argv[1:4]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    runs = {}
    for kind in ("full-DE", "adaptive"):
        path = os.path.join(work, f"{kind}.xml")
        swc.scene(kind, N, 1.0e-4, 60, 1000.0, None).write(path)
        outdir = os.path.join(work, kind)
        swc.run(exe, path, outdir)
        count_at = swc.particles_at(outdir, N) if kind == "adaptive" else [(0, N)]
        runs[kind] = dict(path=path, forces=swc.forces(outdir), broken=swc.broken(outdir, count_at), changes=count_at)
    full, ad = runs["full-DE"], runs["adaptive"]
    if len(ad["changes"]) < 2:
        fail("the window did not grow")
    # The mesh the run wrote (nodes.csv, its first step): graded, not uniform.
    with open(os.path.join(work, "adaptive", "nodes.csv")) as f:
        rows = list(swc.csv.DictReader(f))
    xs = sorted(float(r["x0"]) for r in rows if int(r["step"]) == int(rows[0]["step"]))
    lengths = [b - a for a, b in zip(xs, xs[1:])]
    print(f"  the mesh written: {len(xs)} nodes, elements from {min(lengths) / swc.D:.3f} d to {max(lengths) / swc.D:.1f} d")
    if not (abs(min(lengths) / swc.D - 2.0) < 1e-6 and max(lengths) > 20.0 * min(lengths)):
        fail("the run's mesh is not the fine band and graded elements of the scene")
    peak = max(abs(v) for v in full["forces"].values())
    if sorted(full["forces"]) != sorted(ad["forces"]):
        fail("striker.csv: the two runs wrote other steps")
    err = max(abs(ad["forces"][s] - full["forces"][s]) for s in full["forces"]) / peak
    print(f"  {len(ad['changes']) - 1} window changes; striker force: max |F - F_DE| / max F_DE = {err:.3e}")
    if not err <= 1e-9:
        fail(f"the striker's force differs from the full chain's by {err:.3e} (allowed 1e-9)")
    print(f"  broken bonds (grains from the impact: step): adaptive {ad['broken']}, full chain {full['broken']}")
    if not full["broken"] or ad["broken"] != full["broken"]:
        fail("the adaptive run breaks other bonds, or at other steps, than the full chain (or none break)")
    code = subprocess.call([sys.executable, os.path.join(HERE, "run_scene.py"), exe, ad["path"],
                            os.path.join(work, "ranks"), "--ranks-agree", mpiexec, "1e-12"])
    if code != 0:
        fail("1 and 2 ranks disagree")
    print("PASS")


if __name__ == "__main__":
    main()
