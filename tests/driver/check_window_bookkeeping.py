#!/usr/bin/env python3
"""The bookkeeping of a DE window that grows late (issue 15, point 3).

  check_window_bookkeeping.py EXE SCENE WORKDIR

SCENE grows its window (Coupling -> Refinement); here it is checked only every 1500 steps with a
buffer of one element, so the wave is already in the strip that becomes grains when it grows:
the new grains are interpolated from the continuum, which carries the wave only as its linear
elements can, and T + U + D jumps at the change (measured 1.8 % of it). Checked:

  - window_changes.csv has a row per change, and the jumps it lists, summed, are energy.csv's
    window_energy E_x at the end and summary.json's window_energy (to round-off, 1e-12);
  - the balance with E_x closes as without growth: |total - total_0| <= 1e-3 of max(T + U)
    (the scene's own bound, set by central differences' O((omega dt)^2) in the stiff contact),
    and without E_x it would not: T + U + D - W_ext drifts by more than 10 times that bound;
  - particles.csv and nodes.csv hold, at each written step, as many rows as the window had then
    (the particle and node counts of window_changes.csv);
  - the jump is the method's error and is reported, not hidden: it is larger than round-off.
"""
import json
import os
import shutil
import sys

from run_scene import fail, run, table


def main():
    exe, scene, work = sys.argv[1:4]
    shutil.rmtree(work, ignore_errors=True)
    code, out = run([exe, scene, "--output", work, "--set", "Coupling/Refinement/Check Interval=1500",
                     "--set", "Coupling/Refinement/Buffer Elements=1", "--set", "Output/Plot=false",
                     "--set", "Output/Energy Plot=false"])
    if code != 0:
        print(out)
        fail(f"exit code {code}")
    hw, rw = table(os.path.join(work, "window_changes.csv"))
    if not rw:
        fail("window_changes.csv has no change")
    col = {name: hw.index(name) for name in hw}
    jumps = [float(r[col["energy_after"]]) - float(r[col["energy_before"]]) for r in rw]
    he, re_ = table(os.path.join(work, "energy.csv"))
    e = {name: he.index(name) for name in he}
    with open(os.path.join(work, "summary.json")) as f:
        summary = json.load(f)
    mechanical = max(float(r[e["kinetic"]]) + float(r[e["potential"]]) for r in re_)
    total_x = sum(jumps)
    print(f"  {len(rw)} changes, jumps {['%.3e' % j for j in jumps]} J, sum {total_x:.6e} J; "
          f"energy.csv window_energy {float(re_[-1][e['window_energy']]):.6e}, summary {summary['window_energy']:.6e}")
    for value, where in ((float(re_[-1][e["window_energy"]]), "energy.csv"), (summary["window_energy"], "summary.json")):
        if abs(value - total_x) > 1e-12 * mechanical:
            fail(f"{where}'s window_energy {value:.6e} is not the sum of the listed jumps {total_x:.6e}")
    largest = max(abs(j) for j in jumps) / mechanical
    if not largest > 1e-6:
        fail(f"the late growth's largest jump is {largest:.3e} of T + U: expected a visible jump")
    totals = [float(r[e["total"]]) for r in re_]
    drift = max(abs(t - totals[0]) for t in totals) / mechanical
    without = [t + float(r[e["window_energy"]]) for t, r in zip(totals, re_)]
    drift_without = max(abs(t - without[0]) for t in without) / mechanical
    print(f"  balance with E_x: {drift:.3e} of max(T + U); without it: {drift_without:.3e}")
    if not drift <= 1e-3:
        fail(f"the balance with E_x drifts by {drift:.3e} (allowed 1e-3)")
    if not drift_without > 1e-2:
        fail(f"without E_x the balance drifts by only {drift_without:.3e}: the test would not see a lost jump")
    # Rows per written step: the window's size at that step (a change at step n is made after n is
    # written, so step n has the old layout).
    for name, kind in (("particles.csv", "particles"), ("nodes.csv", "nodes")):
        header, rows = table(os.path.join(work, name))
        counts = {}
        for r in rows:
            counts[int(r[0])] = counts.get(int(r[0]), 0) + 1
        first = int(rw[0][col[f"{kind}_before"]])
        for step, n in sorted(counts.items()):
            expected = first
            for r in rw:
                if int(r[col["step"]]) < step:
                    expected = int(r[col[f"{kind}_after"]])
            # (The particle module's points: the grains and the striker.)
            if n != expected:
                fail(f"{name}: step {step} has {n} rows, the window had {expected} {kind} then")
        print(f"  {name}: every written step has the rows of the window at that step ({len(counts)} steps)")
    print("PASS")


if __name__ == "__main__":
    main()
