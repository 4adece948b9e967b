#!/usr/bin/env python3
"""The striker on a long chain: full DE against an adaptive DE window (issue 15, its cost target).

  drivers/bench/striker_window_cost.py [--particles 10000,100000] [--grainbridge build/bin/grainbridge]
                                       [--output out/striker-window-cost] [--final-time 1e-4]

The scene is input/coupled_striker_breaks_bonds.xml's bar made N grains long: glued Hertz-Mindlin
quartz grains (R = 0.5 mm, delta0 = R/1000, d = 2R - delta0) with breakable bonds (sigma_c = 6e6 Pa),
clamped at x = 0, struck at its right end by the steel ball at 0.1 m/s. Each N runs as
  full-DE    every grain, particle 0 clamped;
  adaptive   the last 30 grains as the DE window (Continuum Side = Left, Bridging Scale, Homogenized,
             the overlap of that scene: c = (N-30) d, b = (N-22) d, a = (N-20) d) on a continuum
             that is a band of FINE elements of 2d next to the window (the strip the window can
             grow into) and beyond it elements growing by 1.25 per element up to 1000 d, to x = 0,
             node 0 clamped; Coupling -> Refinement: Axial Strain >= 2e-7 (1e-3 of the wave's peak
             strain v0 / c), a buffer of 4 elements, checked every step.
Both use the same explicit step (Time Step 5.4e-8 s, the scene's 0.05 of the critical step) to the
same final time, the striker's record written at every 10th step (Output -> Interval = 10). The wave
front runs ~500 m/s: by 1e-4 s it is ~50 grains from the impact, inside the fine band; the far
chain is at rest in both models.

Measured per N (cost.csv, one line per run, the runs of one N interleaved full-DE, adaptive):
cpu_s (user + system of the child, os.wait4), wall_s, max_rss_mib, the striker's force
record against full DE (err_force: max |F - F_DE| / max F_DE over the written steps), the broken
bonds counted from the struck grain (bond at distance k joins grains N-1-k and N-2-k of the chain)
and their steps (same set, the largest step difference), the window at the end (particles) and the
number of window changes. Only the Python 3 standard library. Not a test: docs/performance.md,
"The striker on a long chain: full DE against an adaptive window", holds the measured numbers.
"""

import argparse
import csv
import json
import os
import shutil
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))
TEMPLATE = os.path.join(SOURCE, "input", "coupled_striker_breaks_bonds.xml")
R, DELTA0 = 5.0e-4, 5.0e-7
D = 2 * R - DELTA0
WINDOW, DT = 30, 5.4e-8


def sublist(node, name):
    for child in node.findall("ParameterList"):
        if child.get("name") == name:
            return child
    return ET.SubElement(node, "ParameterList", name=name)


def param(node, name, kind, value):
    for child in node.findall("Parameter"):
        if child.get("name") == name:
            child.set("type", kind)
            child.set("value", value)
            return
    ET.SubElement(node, "Parameter", name=name, type=kind, value=value)


def drop(node, name):
    for child in list(node):
        if child.get("name") == name:
            node.remove(child)


def clamp(node, key, point):
    bc = sublist(node, "Boundary Conditions")
    for child in list(bc):
        bc.remove(child)
    c = ET.SubElement(bc, "ParameterList", name="Clamp left end")
    param(c, "Type", "string", "Displacement")
    param(c, key, "Array(int)", "{%d}" % point)
    param(c, "Components", "Array(string)", "{x, y, rotation}")


def fine_and_coarse_nodes(a, fine, largest):
    """Node x of the mesh on [0, a]: FINE elements of 2d ending at a, then lengths growing by 1.25
    per element up to LARGEST d toward x = 0 (the last one whatever is left, at least 2d)."""
    xs = [a - 2 * D * i for i in range(fine + 1)]
    h = 2 * D
    while xs[-1] > 1e-12:
        h = min(1.25 * h, largest * D)
        nxt = xs[-1] - h
        if nxt < 2 * D:
            nxt = 0.0
        xs.append(nxt)
    xs[-1] = 0.0
    return sorted(xs)


def scene(kind, n, final_time, fine, largest, solver):
    tree = ET.parse(TEMPLATE)
    root = tree.getroot()
    de = sublist(root, "Discrete Elements")
    piro = sublist(sublist(root, "Piro"), "Central Difference")
    drop(piro, "Critical Step Fraction")
    param(piro, "Time Step", "double", repr(DT))
    param(piro, "Final Time", "double", repr(final_time))
    if solver:
        param(sublist(sublist(root, "Piro"), "Stratimikos"), "Linear Solver Type", "string", solver)
    out = sublist(root, "Output")
    param(out, "Interval", "int", "10")
    param(out, "Energy Plot", "bool", "false")
    param(out, "Plot", "bool", "false")
    if kind == "full-DE":
        param(de, "Number of Particles", "int", str(n))
        param(de, "Origin", "double", "0.0")
        clamp(de, "Particles", 0)
        drop(root, "Micropolar Continuum")
        drop(root, "Coupling")
        return tree
    param(de, "Number of Particles", "int", str(WINDOW))
    param(de, "Origin", "double", repr((n - WINDOW) * D))
    a, b, c = (n - 20) * D, (n - 22) * D, (n - WINDOW) * D
    mesh = sublist(sublist(root, "Micropolar Continuum"), "Mesh")
    for child in list(mesh):
        mesh.remove(child)
    nodes = fine_and_coarse_nodes(a, fine, largest)
    param(mesh, "Node Coordinates", "Array(double)", "{" + ", ".join(repr(x) for x in nodes) + "}")
    coupling = sublist(root, "Coupling")
    regions = sublist(coupling, "Regions")
    param(regions, "Prescribed Overlap Start", "double", repr(a))
    param(regions, "Ghost Overlap Start", "double", repr(b))
    param(regions, "Ghost Overlap End", "double", repr(c))
    ref = sublist(coupling, "Refinement")
    param(ref, "Criterion", "string", "Axial Strain")
    param(ref, "Threshold", "double", "2.0e-7")
    param(ref, "Buffer Elements", "int", "4")
    return tree


def run(exe, path, outdir):
    if os.path.isdir(outdir):
        shutil.rmtree(outdir)
    start = time.time()
    p = subprocess.Popen([exe, path, "--output", outdir, "--quiet"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         text=True, errors="replace")
    out = p.stdout.read()
    _, status, usage = os.wait4(p.pid, 0)  # this child's own rusage (CPU, peak RSS)
    p.returncode = os.waitstatus_to_exitcode(status)
    wall = time.time() - start
    if p.returncode != 0:
        print(out)
        sys.exit(f"{path}: exit {p.returncode}")
    return usage.ru_utime + usage.ru_stime, wall, usage.ru_maxrss / 1024.0


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def forces(outdir):
    return {int(r["step"]): float(r["force"]) for r in rows(os.path.join(outdir, "striker.csv"))}


def particles_at(outdir, n):
    """The chain's particle count (striker excluded) in force from each step on (window_changes.csv)."""
    changes = [(0, WINDOW)]
    path = os.path.join(outdir, "window_changes.csv")
    if os.path.exists(path):
        changes += [(int(r["step"]), int(r["particles_after"]) - 1) for r in rows(path)]
    return changes


def broken(outdir, count_at):
    """{distance from the struck grain: step} of the broken bonds; bond j joins grains j, j + 1."""
    out = {}
    path = os.path.join(outdir, "bond_failures.csv")
    if not os.path.exists(path):
        return out
    for r in rows(path):
        step = int(r["step"])
        n = [c for s, c in count_at if s < step or s == 0][-1]
        out[n - 2 - int(r["bond"])] = step
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--grainbridge", default=os.path.join(SOURCE, "build", "bin", "grainbridge"))
    ap.add_argument("--output", default="out/striker-window-cost")
    ap.add_argument("--particles", type=lambda s: [int(v) for v in s.split(",")], default=[10000, 100000])
    ap.add_argument("--final-time", dest="final_time", type=float, default=1.0e-4)
    ap.add_argument("--fine", type=int, default=60, help="elements of 2d next to the window (default 60)")
    ap.add_argument("--largest", type=float, default=1000.0, help="largest element, in spacings (default 1000)")
    ap.add_argument("--solver", default=None, help="Piro -> Stratimikos -> Linear Solver Type (default: the scene's)")
    args = ap.parse_args()
    os.makedirs(args.output, exist_ok=True)
    print(f"machine: {os.cpu_count()} cores; load before: {os.getloadavg()}")
    table = []
    for n in args.particles:
        results = {}
        for kind in ("full-DE", "adaptive"):
            path = os.path.join(args.output, f"{kind}_{n}.xml")
            scene(kind, n, args.final_time, args.fine, args.largest, args.solver).write(path)
            outdir = os.path.join(args.output, f"{kind}_{n}")
            cpu, wall, rss = run(args.grainbridge, path, outdir)
            with open(os.path.join(outdir, "summary.json")) as f:
                summary = json.load(f)
            count_at = particles_at(outdir, n) if kind == "adaptive" else [(0, n)]
            results[kind] = dict(cpu=cpu, wall=wall, rss=rss, forces=forces(outdir), broken=broken(outdir, count_at),
                                 summary=summary, count_at=count_at)
            print(f"N = {n} {kind}: cpu {cpu:.2f} s, wall {wall:.2f} s, max rss {rss:.0f} MiB", flush=True)
        full, ad = results["full-DE"], results["adaptive"]
        peak = max(abs(f) for f in full["forces"].values())
        common = sorted(set(full["forces"]) & set(ad["forces"]))
        err = max(abs(ad["forces"][s] - full["forces"][s]) for s in common) / peak
        same = sorted(full["broken"]) == sorted(ad["broken"])
        dsteps = max((abs(ad["broken"][k] - full["broken"][k]) for k in full["broken"] if k in ad["broken"]), default=0)
        for kind, r in results.items():
            table.append(dict(N=n, run=kind, cpu_s=f"{r['cpu']:.3f}", wall_s=f"{r['wall']:.3f}",
                              max_rss_mib=f"{r['rss']:.1f}",
                              cpu_ratio=f"{full['cpu'] / r['cpu']:.2f}",
                              err_force=f"{err:.3e}" if kind == "adaptive" else "0",
                              broken=" ".join(f"{k}@{s}" for k, s in sorted(r["broken"].items())),
                              same_bonds=str(same), bond_step_difference=str(dsteps),
                              final_particles=str(r["count_at"][-1][1]),
                              window_changes=str(r["summary"].get("window_changes", 0)),
                              energy_error=str(r["summary"].get("max_relative_energy_error"))))
        print(f"N = {n}: full/adaptive CPU {full['cpu'] / ad['cpu']:.1f}x, err_force {err:.2e} over {len(common)} "
              f"steps, broken bonds {sorted(full['broken'])} vs {sorted(ad['broken'])}", flush=True)
    with open(os.path.join(args.output, "cost.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(table[0]))
        w.writeheader()
        w.writerows(table)
    print(f"load after: {os.getloadavg()}; {os.path.join(args.output, 'cost.csv')}")


if __name__ == "__main__":
    main()
