#!/usr/bin/env python3
"""Numbers and table of the LAMMPS peer benchmark (drivers/bench/lammps_peer.sh; docs/performance.md,
section 9). Standard library only.

  lammps_peer.py constants E NU R DELTA0
      prints "kn kt F0": the pair gran/hertz/history constants that reproduce grainbridge's glued
      Hertz-Mindlin bond of two equal spheres (packages/dem/src/HertzMindlinBond.cpp):
        E* = 1 / (2 (1 - nu^2) / E)              (Johnson 1985, eq. 4.22, both spheres alike)
        G* = 1 / (2 * 2 (2 - nu)(1 + nu) / E)    (Mindlin 1949, as HertzMindlinBond::effectiveShearModulus)
        R* = R / 2
        grainbridge: F_n = 4/3 E* sqrt(R*) delta^(3/2), k_t = 8 G* sqrt(R* delta)
        LAMMPS:      F_n = kn delta sqrt(R* delta),     F_t = kt sqrt(R* delta) xi
      so kn = 4/3 E*, kt = 8 G*, and F0 = F_n(delta0), the preload LAMMPS balances at the struck end.
  lammps_peer.py wave E NU R DELTA0 RHO FINAL_TIME N
      prints nwave, the particles the comparison of kinetic energies covers: ten times the
      distance (in spacings) the pulse front travels by FINAL_TIME at the long-wave speed of the
      glued chain, omega d with omega = sqrt(k_n / m), k_n = 2 E* sqrt(R* delta0),
      m = rho 4/3 pi R^3 (docs/theory/dem-bonds.md), plus 100; at most N - 1.
  lammps_peer.py table RESULTS.csv STEPS TOLERANCE
      reads the rows the script wrote (n,code,rep,steps,user_s,sys_s,wall_s,maxrss_kib,u0,ke,ke_rest),
      prints the physical check of every size (grainbridge against LAMMPS: displacement of the
      struck particle u0 and kinetic energy after the run -- LAMMPS's of the wave region, see
      lammps_chain.in -- relative difference <= TOLERANCE) and
      the markdown table; exit 1 if a check fails or a run is missing.
"""
import csv
import math
import statistics
import sys


def constants(E, nu, R, delta0):
    """kn, kt, F0 of the docstring."""
    Estar = 1.0 / (2.0 * (1.0 - nu * nu) / E)
    Gstar = 1.0 / (2.0 * 2.0 * (2.0 - nu) * (1.0 + nu) / E)
    Rstar = R / 2.0
    kn = 4.0 / 3.0 * Estar
    kt = 8.0 * Gstar
    F0 = 4.0 / 3.0 * Estar * Rstar ** 0.5 * delta0 ** 1.5
    return kn, kt, F0


def wave_particles(E, nu, R, delta0, rho, final_time, n):
    Estar = 1.0 / (2.0 * (1.0 - nu * nu) / E)
    kn = 2.0 * Estar * (R / 2.0 * delta0) ** 0.5
    m = rho * 4.0 / 3.0 * math.pi * R ** 3
    front = final_time * (kn / m) ** 0.5
    return int(min(n - 1, 10 * math.ceil(front) + 100))


def relative(a, b):
    return abs(a - b) / max(abs(a), abs(b), 1e-300)


def table(path, steps, tolerance):
    rows = list(csv.DictReader(open(path)))
    ok = True
    sizes = sorted({int(r["n"]) for r in rows})
    out = []
    out.append("| N | code | CPU s (user + sys) per run | median CPU s | particle-steps per CPU-s | "
               "grainbridge / LAMMPS | max RSS MiB | RSS bytes per particle |")
    out.append("|---:|---|---|---:|---:|---:|---:|---:|")
    checks = []
    for n in sizes:
        by = {code: [r for r in rows if int(r["n"]) == n and r["code"] == code and int(r["steps"]) == steps]
              for code in ("grainbridge", "lammps")}
        if not by["grainbridge"] or not by["lammps"]:
            print(f"N = {n}: a code has no run of {steps} steps", file=sys.stderr)
            ok = False
            continue
        cpu = {c: [float(r["user_s"]) + float(r["sys_s"]) for r in by[c]] for c in by}
        med = {c: statistics.median(cpu[c]) for c in cpu}
        rate = {c: n * steps / med[c] for c in med}
        for c in ("grainbridge", "lammps"):
            rss = max(int(r["maxrss_kib"]) for r in by[c])
            ratio = f"**{rate['grainbridge'] / rate['lammps']:.2f}**" if c == "grainbridge" else ""
            out.append(f"| {n} | {c} | {', '.join(f'{x:.2f}' for x in cpu[c])} | {med[c]:.2f} | "
                       f"{rate[c]:.3g} | {ratio} | {rss / 1024:.1f} | {rss * 1024 / n:.0f} |")
        # Physical agreement: the first run of each code (every run of a code computes the same).
        g, l = by["grainbridge"][0], by["lammps"][0]
        du = relative(float(g["u0"]), float(l["u0"]))
        dk = relative(float(g["ke"]), float(l["ke"]))
        good = du <= tolerance and dk <= tolerance
        ok = ok and good
        checks.append(f"N = {n}: u0 grainbridge {float(g['u0']):.12e} m, LAMMPS {float(l['u0']):.12e} m "
                      f"(relative difference {du:.2e}); kinetic energy {float(g['ke']):.12e} J, "
                      f"LAMMPS's wave region {float(l['ke']):.12e} J ({dk:.2e}): "
                      f"{'agree' if good else 'DISAGREE'} (tolerance {tolerance:g}); "
                      f"LAMMPS's round-off motion beyond the wave region {float(l['ke_rest']):.3e} J")
    # Where the time goes: a one-step run (start, setup, outputs, one step, exit) against the
    # median of the full runs; the difference over STEPS - 1 steps is the stepping alone.
    split = ["", "| N | code | one-step run CPU s | stepping CPU s (median - one-step run) | "
             "stepping: particle-steps per CPU-s | grainbridge / LAMMPS, stepping only |",
             "|---:|---|---:|---:|---:|---:|"]
    for n in sizes:
        one = {c: [float(r["user_s"]) + float(r["sys_s"]) for r in rows
                   if int(r["n"]) == n and r["code"] == c and int(r["steps"]) == 1] for c in ("grainbridge", "lammps")}
        full = {c: [float(r["user_s"]) + float(r["sys_s"]) for r in rows
                    if int(r["n"]) == n and r["code"] == c and int(r["steps"]) == steps] for c in one}
        if not all(one.values()) or not all(full.values()):
            continue
        stepping = {c: statistics.median(full[c]) - one[c][0] for c in one}
        srate = {c: n * (steps - 1) / stepping[c] if stepping[c] > 0 else float("inf") for c in one}
        for c in ("grainbridge", "lammps"):
            ratio = f"{srate['grainbridge'] / srate['lammps']:.2f}" if c == "grainbridge" else ""
            split.append(f"| {n} | {c} | {one[c][0]:.2f} | {stepping[c]:.2f} | {srate[c]:.3g} | {ratio} |")
    if len(split) > 3:
        out.extend(split)
    print("physical check (after the run, grainbridge against LAMMPS):")
    for c in checks:
        print("  " + c)
    print()
    print("\n".join(out))
    return 0 if ok else 1


def main(argv):
    if len(argv) == 6 and argv[1] == "constants":
        print(" ".join(repr(x) for x in constants(*map(float, argv[2:]))))
        return 0
    if len(argv) == 9 and argv[1] == "wave":
        print(wave_particles(*map(float, argv[2:8]), int(argv[8])))
        return 0
    if len(argv) == 5 and argv[1] == "table":
        return table(argv[2], int(argv[3]), float(argv[4]))
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
