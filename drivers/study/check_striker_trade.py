#!/usr/bin/env python3
"""Runs grainbridge-striker-trade --quick and checks the physics of its runs (ctest striker_trade_quick).

usage: check_striker_trade.py GRAINBRIDGE OUTDIR

The quick study: a clamped heterogeneous glued chain of N = 300 grains struck at its right end
(0.1 m/s) and four coupled layouts, DE windows of the last W = 40 and 80 grains, continuum
elements of h = 2d and 5d, Bridging Scale, Homogenized (docs/performance.md section 11).

Checks, each from causality, momentum or the input, not from the code's own figures:
 1. Broken bonds. A coupled run differs from the chain only through its overlap: nothing the
    overlap does reaches bond j before a signal has gone from the impact to a (the overlap's end
    on the DE side, x_a) and back to j, t_safe(j) = t_0 + (2 (x_s - x_a) - (x_s - x_j)) / c_f, with
    t_0 = gap / v0 the first contact, x_s the struck grain and x_j the bond's centre. c_f bounds the
    front's speed: the largest local long-wave speed of the window's bonds,
    d_i sqrt(k_n,i / min(m_i, m_i+1)), raised by the Hertz stiffening at the impact's strain
    (k_n ~ delta^(1/2), so c ~ delta^(1/4), with delta <= delta0 + d v0 / c: the particle velocity
    is at most v0), times 1.05 for the lattice's exponentially small precursor. Every bond the
    full chain breaks before its t_safe must break in the window at the same step, and the window
    may break no other bond before its t_safe. (A window shorter than the damage misses the
    bonds beyond it, and its overlap may break bonds the chain keeps: both come after t_safe,
    and the study reports them.)
 2. The striker's force record (every step of the impact run) over t < t_safe of the struck
    grain: the chain's to round-off, <= 1e-12 of the largest force (measured 6e-17).
 3. The far field, where the window holds the damage (its broken bonds are the chain's, all of
    them) and the elements are 2d: the displacement the wave leaves at each probe (the mean over
    the last quarter of the record, the chain's averaged over one element). It is the momentum P
    that passed the probe over the impedance, u = P / Z; P is the long-wave (k -> 0) content of
    the pulse, which the overlap transmits (the reflection coefficient vanishes as k -> 0,
    docs/theory/dispersion.md) and the mesh carries. What is left: the continuum's impedance
    (the window's series average) against the chain's between window and probe,
    |Z_w / Z_path - 1|, and how well the chain itself defines that displacement, the half range
    of its (element-averaged) record over the same last quarter over its mean (the dispersive
    tail and the heterogeneity still ring there; neither the mesh nor the mean carries that).
    Asserted: |late error| <= their sum, computed here from the grains and the chain's record
    (and that sum <= 10 %, or the check would allow anything: a window whose overlap breaks
    bonds the chain keeps is off by 35-38 % at N = 1e4, docs/performance.md section 11).
    Measured: 1.4 % and 2.0 % against bounds of 5.5 % and 7.5 % (impedance 0.4 % and 0.7 %, the
    chain's ringing 5.1 % and 6.8 %). The pointwise history is not bounded: the pulse is ~2 grains long,
    shorter than what an element of 2d carries, and its shape at the probe differs by 7-16 % of
    its amplitude (reported only).
 4. The study's rows: every run completed, and the full-DE row broke bonds (the scene does what
    it is meant to).
 5. The window's grains are the chain's last W: x0 at step 0 of particles.csv and every column of
    realized_chain.csv, as written (17 digits), equal to the chain's rows N - W .. N - 1.
"""
import csv
import importlib.machinery
import importlib.util
import math
import os
import subprocess
import sys

import study_check

HERE = os.path.dirname(os.path.abspath(__file__))
_loader = importlib.machinery.SourceFileLoader("gbtrade", os.path.join(HERE, "grainbridge-striker-trade"))
_spec = importlib.util.spec_from_loader("gbtrade", _loader)
trade = importlib.util.module_from_spec(_spec)
_loader.exec_module(trade)


def front_speed(chain, first, v0):
    """An upper bound of the front's speed over grains first..N-1 (see check 1)."""
    c_max = 0.0
    for i in range(first, chain.n - 1):
        ra, rb = chain.radius[i], chain.radius[i + 1]
        es = 1.0 / ((1 - chain.poisson[i] ** 2) / chain.young[i] + (1 - chain.poisson[i + 1] ** 2) / chain.young[i + 1])
        kn = 2.0 * es * math.sqrt(ra * rb / (ra + rb) * chain.delta0)
        m = trade.study.GRAIN["density"] * 4.0 / 3.0 * math.pi * min(ra, rb) ** 3
        c_max = max(c_max, (chain.x[i + 1] - chain.x[i]) * math.sqrt(kn / m))
    d = chain.x[-1] / (chain.n - 1)
    stiffening = (1.0 + d * v0 / (chain.wave_speed(first) * chain.delta0)) ** 0.25
    return 1.05 * stiffening * c_max


def impedance(chain, i0, i1):
    """Z = sqrt(EA m / d) of grains i0..i1-1 (series stiffness, mean mass per length)."""
    c = chain.wave_speed(i0, i1)
    mass = sum(trade.study.GRAIN["density"] * 4.0 / 3.0 * math.pi * chain.radius[i] ** 3 for i in range(i0, i1 - 1))
    return c * mass / (chain.x[i1 - 1] - chain.x[i0])


def same_grains(path, key):
    """{grain: its row's text} of a run's table: x0 at step 0 of particles.csv (key), or the
    realized values (key None; the last grain's bond columns are empty in both: the window's last
    bond is the chain's last)."""
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if key:
        return {int(r["id"]): r[key] for r in rows if r["step"] == "0" and r["role"] != "striker"}
    return {int(r["particle"]): tuple(v for k, v in r.items() if k != "particle") for r in rows}


def late_ringing(grains, pid, k):
    """Half the range of the chain's displacement at the probe (averaged over one element of k
    grains, as the driver averages it) over the last quarter of the record, over its mean there:
    how well the chain itself defines the displacement the wave leaves."""
    steps = sorted(grains)
    late = steps[-max(1, len(steps) // 4):]
    half = k // 2
    q = [sum(grains[s][pid + i] for i in range(-half, k - half)) / k for s in late]
    return 0.5 * (max(q) - min(q)) / abs(sum(q) / len(q))


def main(exe, outdir):
    cmd = [sys.executable, os.path.join(HERE, "grainbridge-striker-trade"), "--quick", "--keep",
           "--grainbridge", exe, "--output", outdir]
    r = subprocess.run(cmd)
    failures = []
    args = trade.parse_args(["--quick"])
    with open(os.path.join(outdir, "trade.csv")) as f:
        rows = list(csv.DictReader(f))
    if r.returncode != 0 or len(rows) != 1 + len(args.layouts):
        failures.append("grainbridge-striker-trade exit %d with %d rows (%d expected)"
                        % (r.returncode, len(rows), 1 + len(args.layouts)))
    for row in rows:
        if row["status"] != "completed":
            failures.append("run not completed: %s" % row)
    n = args.particles[0]
    chain = trade.Chain(n, args.seed, args.strength)
    runs = os.path.join(outdir, "runs")
    full = dict(trade.failures(os.path.join(runs, "N%d_full_long" % n), 0))
    f_full = trade.striker_force(os.path.join(runs, "N%d_full_impact" % n))
    grains = trade.point_history(os.path.join(runs, "N%d_full_long" % n, "particles.csv"),
                                 [n - 1 - p + i for p in args.probes for i in range(-5, 6)], "qx")
    if not full:
        failures.append("the full chain broke no bond")
    t0 = trade.STRIKER["Initial Gap"] / args.speed
    x_s = chain.x[-1]
    for w, k, strategy, damped in args.layouts:
        name = "N%d_%s%s_w%d_h%d" % (n, trade.SLUG[strategy], "_hd" if damped else "", w, k)
        lay = trade.Layout(chain, w, k, args.overlap // k, args.band // k, 0, 0)
        c_f = front_speed(chain, lay.first, args.speed)
        dt = args.dt
        t_safe = lambda xj: t0 + (2.0 * (x_s - lay.a) - (x_s - xj)) / c_f
        bond_x = lambda b: 0.5 * (chain.x[b] + chain.x[b + 1])
        got = dict(trade.failures(os.path.join(runs, name + "_long"), lay.first))
        for table, key in (("particles.csv", "x0"), ("realized_chain.csv", None)):
            a, b = (same_grains(os.path.join(runs, d + "_long", table), key) for d in ("N%d_full" % n, name))
            if any(b[i] != a[i + lay.first] for i in b):
                failures.append("%s: %s differs from the chain's rows %d.." % (name, table, lay.first))
        early_full = {b: s for b, s in full.items() if s * dt < t_safe(bond_x(b))}
        early_got = {b: s for b, s in got.items() if s * dt < t_safe(bond_x(b))}
        print("check_striker_trade: %s: c_f = %.1f m/s, t_safe(struck grain) = %.3g s; bonds broken before their "
              "t_safe: chain %s, window %s; all: chain %s, window %s"
              % (name, c_f, t_safe(x_s), sorted(early_full.items()), sorted(early_got.items()),
                 sorted(full.items()), sorted(got.items())))
        if early_full != early_got:
            failures.append("%s: bonds broken before t_safe differ: chain %s, window %s"
                            % (name, sorted(early_full.items()), sorted(early_got.items())))
        if not early_full:
            failures.append("%s: no bond breaks before t_safe (the check would test nothing)" % name)
        f = trade.striker_force(os.path.join(runs, name + "_impact"))
        scale = max(abs(v) for v in f_full.values())
        steps = [s for s in f_full if s * dt < t_safe(x_s)]
        worst = max(abs(f[s] - f_full[s]) for s in steps) / scale
        print("check_striker_trade: %s: striker force over %d steps before t_safe: max |F - F_chain| / max F = %.3g"
              % (name, len(steps), worst))
        if not worst <= 1e-12:
            failures.append("%s: striker force differs from the chain's by %.3g of its peak (allowed 1e-12)" % (name, worst))
        if got == full and k == 2:
            row = next(r for r in rows if r["window"] == str(w) and r["h_over_d"] == str(k) and r["model"] == "coupled")
            for j, p in enumerate(args.probes, start=1):
                pid = n - 1 - p
                z_ratio = impedance(chain, lay.first, n) / impedance(chain, pid, lay.first + 1) - 1.0
                ring = late_ringing(grains, pid, k)
                bound = abs(z_ratio) + ring
                late = float(row["err_final_%d" % j])
                print("check_striker_trade: %s: probe %d (%d grains from the impact): late displacement %+.4f of the "
                      "chain's (bound %.4f: |Z_w / Z_path - 1| = %.4f, the chain's own late ringing %.4f), pointwise "
                      "history %.3g of its amplitude" % (name, j, p, late, bound, abs(z_ratio), ring,
                                                         float(row["err_far_%d" % j])))
                if not bound <= 0.10:
                    failures.append("%s: probe %d: the bound %.3g exceeds 0.1: the check would allow anything"
                                    % (name, j, bound))
                if not abs(late) <= bound:
                    failures.append("%s: probe %d: late displacement off by %.3g (allowed %.3g)" % (name, j, late, bound))
    return study_check.report("check_striker_trade", rows, failures)


if __name__ == "__main__":
    study_check.script(main, __doc__)
