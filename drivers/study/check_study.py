#!/usr/bin/env python3
"""Runs grainbridge-study --quick and checks the physics of its study.csv (ctest study_quick).

usage: check_study.py GRAINBRIDGE OUTDIR

Checks (transverse cantilever, N = 200, load at the DE end; see docs/performance.md):
 1. study.csv has every column, every run completed, every number finite.
 2. The full-DE reference is the linear discrete cantilever up to the second-order Hertz terms:
    |v(0) / closed form - 1| < 1e-3 (the bond rotation at the clamp is 1e-3 rad; the second-order
    terms change the bonds' stiffness by ~1.5 dn/delta0, measured ~1e-4).
 3. Static equilibrium: every model's clamp carries the load, force within 1e-5 P and moment within
    1e-5 P L of the reference (whatever the continuum, the reactions balance the same load).
 4. Homogenized continuum: the homogenized beam has the chain's linearised stiffness exactly
    (calibration.md section 5), so what remains is the Hertz nonlinearity plus the linear
    interpolation of the pure-FE fields: the pure-FE and the 50 % window displacement errors are
    below 1e-3.
 5. Homogenized Bridging Scale (and every Homogenized strategy): the displacement error does not
    grow by more than 5 % when the DE window grows (more of the chain is the chain itself).
 6. None (the seed's continuum as given: about 100 x the chain's EI): the continuum barely bends,
    so the DE window deflects like a cantilever of its own length, a share f^3 of the full
    deflection; the error is at least 0.8 (1 - f^3) for every window f.
 7. The coupled models have fewer dofs than the full DE chain.
"""
import csv
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
COLUMNS = ["case", "N", "model", "strategy", "calibration", "window_fraction", "window_particles",
           "probe_window", "probe_particles", "particles", "nodes", "dofs", "free_dofs", "steps",
           "newton_iterations", "partitioned_iterations", "wall_time_s", "cpu_time_s",
           "driver_wall_time_s", "peak_rss_mb", "err_disp_max", "err_disp_rms", "err_rot_max",
           "err_rot_rms", "err_reaction", "err_energy", "tip_vs_linear_theory", "status"]
TEXT = {"case", "model", "strategy", "calibration", "status"}


def main(exe, outdir):
    r = subprocess.run([sys.executable, os.path.join(HERE, "grainbridge-study"), "--quick",
                        "--grainbridge", exe, "--output", outdir])
    if r.returncode != 0:
        sys.exit("FAIL: grainbridge-study --quick exited with %d" % r.returncode)
    failures = []

    def check(ok, what):
        print(("ok    " if ok else "FAIL  ") + what)
        if not ok:
            failures.append(what)

    with open(os.path.join(outdir, "study.csv")) as f:
        reader = csv.DictReader(f)
        header = reader.fieldnames
        rows = list(reader)
    check(header == COLUMNS, "study.csv has the columns %s" % ", ".join(COLUMNS))
    check(os.path.getsize(os.path.join(outdir, "pareto.png")) > 0 if
          os.path.exists(os.path.join(outdir, "pareto.png")) else False, "pareto.png written")
    check(all(r["status"] == "completed" for r in rows), "every run completed")
    for r in rows:
        for k in COLUMNS:
            if k in TEXT or (k == "tip_vs_linear_theory" and r["case"] != "transverse"):
                continue
            v = float(r[k])
            if not math.isfinite(v):
                check(False, "%s %s %s %s: %s is finite" % (r["model"], r["strategy"],
                                                           r["calibration"], r["window_fraction"], k))
    full = [r for r in rows if r["model"] == "full-DE"][0]
    pure = [r for r in rows if r["model"] == "pure-FE"][0]
    coupled = [r for r in rows if r["model"] == "coupled"]
    tip = float(full["tip_vs_linear_theory"])
    check(abs(tip) < 1e-3, "full DE v(0) against the linear closed form: %.3g < 1e-3" % tip)
    worst = max(float(r["err_reaction"]) for r in coupled + [pure])
    check(worst < 1e-5, "clamp reactions balance the load in every model: %.3g < 1e-5" % worst)
    e = float(pure["err_disp_max"])
    check(e < 1e-3, "pure FE (Homogenized) displacement error %.3g < 1e-3" % e)
    fmax = max(float(r["window_fraction"]) for r in coupled)
    for r in coupled:
        if r["calibration"] == "Homogenized" and float(r["window_fraction"]) == fmax:
            e = float(r["err_disp_max"])
            check(e < 1e-3, "%s / Homogenized, window %g: displacement error %.3g < 1e-3"
                  % (r["strategy"], fmax, e))
    for st in sorted({r["strategy"] for r in coupled}):
        series = sorted((float(r["window_fraction"]), float(r["err_disp_max"])) for r in coupled
                        if r["strategy"] == st and r["calibration"] == "Homogenized")
        ok = all(e1 <= 1.05 * e0 for (_, e0), (_, e1) in zip(series, series[1:]))
        check(ok, "%s / Homogenized: error does not grow with the window %s" % (st, series))
        for f, e in sorted((float(r["window_fraction"]), float(r["err_disp_max"])) for r in coupled
                           if r["strategy"] == st and r["calibration"] == "None"):
            check(e >= 0.8 * (1 - f ** 3), "%s / None, window %g: error %.3g >= 0.8 (1 - f^3) = %.3g"
                  % (st, f, e, 0.8 * (1 - f ** 3)))
    check(all(int(float(r["dofs"])) < int(float(full["dofs"])) for r in coupled),
          "every coupled model has fewer dofs than the full DE chain (%s)" % full["dofs"])
    if failures:
        sys.exit("FAIL: %d check(s)" % len(failures))
    print("all checks passed")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
