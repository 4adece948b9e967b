#!/usr/bin/env python3
"""The coupled striker scenes against the same bar all in DE (issue 14).

  check_striker_window.py EXE SCENE WORKDIR [--min-changes N] [--criterion NAME ENTRY=VALUE] [--set PATH=VALUE]...

(the --set values go to both runs, e.g. another stepper; those of Coupling/... to the coupled run
only; --criterion replaces the scene's Coupling -> Refinement criterion and its entry, in a copy
of the scene written to WORKDIR, since --set cannot remove the other criterion's entry; with
--min-changes the window must change at least N times, and with breakable bonds a bond must
break after the first change)

SCENE is a coupled scene with a striker and Coupling -> Continuum Side = Left (the DE window on
the right, the continuum on the left, clamped at its first node x = 0). The reference is the
same bar all in DE: the window's grains continued to x = 0 at the same spacing, particle 0
clamped, the same striker; it is built here from SCENE (the Micropolar Continuum and Coupling
lists dropped). Both run; then

  - the striker's record (striker.csv) must be the chain's: the contact is over (the indenter's
    run ends) before the wave it sends reaches the overlap, so the window's dynamics is the
    chain's. Not quite to round-off: a discrete chain's response ahead of its front is
    exponentially small but not zero (the Bessel-function tail of a lattice), so the overlap's
    difference reaches the striker early and faintly (measured: 0 for the free striker, 1.6e-11
    of the largest force for the indenter, in contact until its end at 60 us); asserted 1e-9 of
    the largest |value| of each column;
  - with breakable bonds, the bonds that break (bond_failures.csv) must be the chain's, bond for
    bond (window bond k is chain bond k + offset) at the same steps, as long as they break before
    the wave reaches the overlap, i.e. in all of the scenes of input/;
  - with a window that grows (Coupling -> Refinement, window_changes.csv): every change keeps
    T + U + D to 1e-8 of it (issue 15's bound for a refinement; the state ahead of the wave is at
    rest, which the continuum carries exactly: measured 4e-16), and at the last step the window's
    free grains are the chain's to 1e-6 of the largest |q_x| (the window grew ahead of the wave,
    so the grains never saw the overlap; what they differ by is the continuum's share of the
    lattice's exponentially small tail ahead of the front, interpolated into the new grains:
    measured 3.8e-8);
  - printed, not asserted (docs/performance.md, "The striker in a coupled bar"): the far-field
    wave, u of each node against q_x of the chain's grain at the same x at the last step, over
    the largest |q_x| of the chain's grains; and the two runs' wall times.
"""
import csv
import math
import os
import shutil
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

from run_scene import fail, run, table


def sublist(node, name):
    for child in node:
        if child.tag == "ParameterList" and child.get("name") == name:
            return child
    return None


def parameter(node, name):
    for child in node:
        if child.tag == "Parameter" and child.get("name") == name:
            return child
    return None


def full_chain_scene(scene, path):
    """The coupled scene's bar all in DE, written to path; returns the index offset of the window's
    first grain in the chain."""
    tree = ET.parse(scene)
    root = tree.getroot()
    de = sublist(root, "Discrete Elements")
    radius = float(parameter(de, "Radius").get("value"))
    overlap = float(parameter(sublist(de, "Bond"), "Initial Overlap").get("value"))
    spacing = 2.0 * radius - overlap
    origin = parameter(de, "Origin")
    offset = round(float(origin.get("value")) / spacing)
    if abs(offset * spacing - float(origin.get("value"))) > 1e-9 * spacing:
        fail(f"{scene}: the window's Origin is not a whole number of spacings from x = 0")
    de.remove(origin)
    count = parameter(de, "Number of Particles")
    count.set("value", str(int(count.get("value")) + offset))
    if sublist(de, "Boundary Conditions") is not None:
        fail(f"{scene}: the window carries conditions; the comparison expects them on the continuum")
    bcs = ET.SubElement(de, "ParameterList", name="Boundary Conditions")
    clamp = ET.SubElement(bcs, "ParameterList", name="Clamp left end")
    ET.SubElement(clamp, "Parameter", name="Type", type="string", value="Displacement")
    ET.SubElement(clamp, "Parameter", name="Particles", type="Array(int)", value="{0}")
    ET.SubElement(clamp, "Parameter", name="Components", type="Array(string)", value="{x, y, rotation}")
    for name in ("Micropolar Continuum", "Coupling"):
        root.remove(sublist(root, name))
    tree.write(path)
    return offset


def with_criterion(scene, path, name, entry):
    """SCENE with its Refinement criterion replaced by NAME and ENTRY (KEY=VALUE, a double), to path."""
    tree = ET.parse(scene)
    coupling = sublist(tree.getroot(), "Coupling")
    refinement = sublist(coupling, "Refinement") if coupling is not None else None
    if refinement is None:
        fail(f"{scene}: --criterion needs a scene with Coupling -> Refinement")
    for child in list(refinement):
        if child.get("name") not in ("Buffer Elements", "Check Interval"):
            refinement.remove(child)
    key, value = entry.split("=", 1)
    ET.SubElement(refinement, "Parameter", name="Criterion", type="string", value=name)
    ET.SubElement(refinement, "Parameter", name=key, type="double", value=value)
    tree.write(path)


def timed(exe, scene, outdir, extra):
    start = time.perf_counter()
    # No plots: the comparison reads the tables only.
    code, out = run([exe, scene, "--output", outdir, "--set", "Output/Plot=false", "--set", "Output/Energy Plot=false"]
                    + extra)
    if code != 0:
        print(out)
        fail(f"{scene}: exit code {code}")
    return time.perf_counter() - start


def last_step(path, key):
    header, rows = table(path)
    last = [r for r in rows if r[0] == rows[-1][0]]
    return [(float(r[header.index("x0")]), float(r[header.index(key)]), r[header.index("role")]) for r in last]


def main():
    exe, scene, work = sys.argv[1:4]
    extra = sys.argv[4:]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    min_changes = 0
    if extra[:1] == ["--min-changes"]:
        min_changes, extra = int(extra[1]), extra[2:]
    if extra[:1] == ["--criterion"]:
        copy = os.path.join(work, "scene.xml")
        with_criterion(scene, copy, extra[1], extra[2])
        scene, extra = copy, extra[3:]
    chain = os.path.join(work, "full_chain.xml")
    offset = full_chain_scene(scene, chain)
    # A --set of the Coupling list is the coupled run's alone (the chain has none).
    pairs = list(zip(extra[0::2], extra[1::2]))
    chain_extra = [w for flag, value in pairs if not value.startswith("Coupling/") for w in (flag, value)]
    t_coupled = timed(exe, scene, os.path.join(work, "coupled"), extra)
    t_chain = timed(exe, chain, os.path.join(work, "chain"), chain_extra)

    # The striker's record.
    hc, rc = table(os.path.join(work, "coupled", "striker.csv"))
    hd, rd = table(os.path.join(work, "chain", "striker.csv"))
    if hc != hd or len(rc) != len(rd):
        fail("striker.csv: the two runs differ in shape")
    for column in ("force", "displacement", "velocity"):
        k = hc.index(column)
        scale = max(abs(float(r[k])) for r in rd)
        worst = max(abs(float(a[k]) - float(b[k])) for a, b in zip(rc, rd)) / scale
        print(f"  striker.csv {column}: max |coupled - chain| / max |chain| = {worst:.3e}")
        if not worst <= 1e-9:
            fail(f"striker.csv {column} differs from the full chain's by {worst:.3e} (allowed 1e-9)")

    # Broken bonds.
    failures = os.path.join(work, "coupled", "bond_failures.csv")
    chain_failures = os.path.join(work, "chain", "bond_failures.csv")
    if os.path.exists(failures) != os.path.exists(chain_failures):
        fail("only one of the two runs wrote bond_failures.csv (breakable bonds in one of them only?)")
    if os.path.exists(failures):
        _, bc = table(failures)
        _, bd = table(chain_failures)
        # On the Left a change adds its particles before the old ones: a row's bond id is in the
        # layout of its step, shifted by the particles added at the changes before that step.
        added = []
        changes = os.path.join(work, "coupled", "window_changes.csv")
        if os.path.exists(changes):
            hw, rw = table(changes)
            s, b, a = hw.index("step"), hw.index("particles_before"), hw.index("particles_after")
            added = [(int(r[s]), int(r[a]) - int(r[b])) for r in rw]
        coupled = [(int(r[0]), int(r[2]) + offset - sum(n for step, n in added if step < int(r[0]))) for r in bc]
        full = [(int(r[0]), int(r[2])) for r in bd]
        print(f"  broken bonds (step, chain bond): coupled {coupled}, chain {full}")
        if coupled != full:
            fail("the coupled window breaks other bonds, or at other steps, than the full chain")
        if min_changes and (not added or not any(step > added[0][0] for step, _ in coupled)):
            fail("no bond breaks after a change of the window (the case is meant to break bonds on a grown window)")

    # The far field (printed).
    grains = [(x, q) for x, q, role in last_step(os.path.join(work, "chain", "particles.csv"), "qx") if role != "striker"]
    scale = max(abs(q) for _, q in grains)
    spacing = grains[1][0] - grains[0][0]
    print(f"  far field at the last step, over max |q_x| = {scale:.4e} m of the chain's grains:")
    worst, pairs = 0.0, []
    nodes = last_step(os.path.join(work, "coupled", "nodes.csv"), "u")
    for x, u, _ in nodes:
        q = min(grains, key=lambda g: abs(g[0] - x))
        if abs(q[0] - x) > 1e-6 * spacing:
            continue
        pairs.append((x, u, q[1]))
        worst = max(worst, abs(u - q[1]) / scale)
        print(f"    x = {x * 1e3:8.4f} mm: node u = {u:+.4e}, chain q_x = {q[1]:+.4e}, difference {(u - q[1]) / scale:+.3e}")
    print(f"  far field: max |u - q_x| / max |q_x| = {worst:.3e}")
    # Behind the front (the mesh's right half, which the wave has crossed): the mean displacement,
    # the momentum the wave has carried in.
    half = [(u, q) for x, u, q in pairs if x >= 0.5 * nodes[-1][0]]
    mean_u, mean_q = sum(u for u, _ in half) / len(half), sum(q for _, q in half) / len(half)
    print(f"  behind the front (x >= {0.5 * nodes[-1][0] * 1e3:.2f} mm): mean u = {mean_u:+.4e}, mean chain q_x = "
          f"{mean_q:+.4e}, relative difference {(mean_u - mean_q) / mean_q:+.3e}")
    window = [(x, q) for x, q, role in last_step(os.path.join(work, "coupled", "particles.csv"), "qx")
              if role == "free" and q is not None]
    wworst = max(abs(q - min(grains, key=lambda g: abs(g[0] - x))[1]) for x, q in window) / scale
    print(f"  window (free grains): max |q_x - chain q_x| / max |q_x| = {wworst:.3e}")
    changes = os.path.join(work, "coupled", "window_changes.csv")
    if min_changes:
        rows = table(changes)[1] if os.path.exists(changes) else []
        print(f"  window: {len(rows)} change(s), at least {min_changes} asked")
        if len(rows) < min_changes:
            fail(f"the window changed {len(rows)} time(s), fewer than the {min_changes} this case is for")
    if os.path.exists(changes):
        hw, rw = table(changes)
        before, after = hw.index("energy_before"), hw.index("energy_after")
        jump = max(abs(float(r[after]) - float(r[before])) / abs(float(r[before])) for r in rw)
        print(f"  window: {len(rw)} change(s), largest |T + U + D after - before| / before = {jump:.3e}")
        if not jump <= 1e-8:
            fail(f"a change of the window changed T + U + D by {jump:.3e} of it (allowed 1e-8)")
        if not wworst <= 1e-6:
            fail(f"the grown window's grains differ from the chain's by {wworst:.3e} (allowed 1e-6)")
    print(f"  wall time: coupled {t_coupled:.2f} s, full chain {t_chain:.2f} s")
    print("PASS")


if __name__ == "__main__":
    main()
