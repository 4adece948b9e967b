#!/usr/bin/env python3
"""Runs grainbridge-waves --quick and checks the physics of its waves.csv (ctest waves_quick).

usage: check_waves.py GRAINBRIDGE OUTDIR

Checks (axial half-sine pulses through the Bridging Scale overlap, h = 2d and 10d, L_p = 6d and 48d;
see docs/theory/dispersion.md and docs/verification.md):
 1. waves.csv has every run, each completed with finite numbers.
 2. Uncalibrated continuum (None: the seed's 11 um quartz disc, impedance 5.7e-3 of the chain's):
    a long pulse (48d) on a fine mesh (2d, overlap 6d = 1/8 of the pulse) sees the overlap as a
    sharp junction of two bars, whose reflected energy is ((Z_FE - Z_DE)/(Z_FE + Z_DE))^2 = 0.977:
    within 5 % of it (a junction smeared over k l = pi 6/48 = 0.39 reflects a few % less; measured
    1.2 %).
 3. Homogenized (stiffness and inertia of the chain): on elements of 2d the issue's targets hold,
    reflected / incident <= 1e-2 for L_p = 6d (>= 3d) and <= 1e-4 for L_p = 48d (>= 24d).
 4. For every long pulse (48d) Homogenized reflects less than None, on both meshes.
 5. Handshake damping (docs/theory/coupling.md section 8), Homogenized, h = 10d, a damping band
    B-hat of 20d, the same layout with and without Coupling -> Handshake Damping (Fine Scale,
    Quadratic, Coefficient 1), measured late (every reflection from the overlap back in the probe):
    a. L_p = 6d, mostly shorter than the mesh's 2h: the damped run reflects less than half of
       what the undamped one does (measured 0.141 against 0.610, a ratio of 0.23; the bound 0.5
       leaves a factor 2);
    b. L_p = 48d, which the mesh carries: the damping does not make it worse (measured 2.1e-3
       against 3.9e-3);
    c. the damping removes energy and no more than came in: 0 < damping_work and reflected +
       absorbed <= 1 (+1e-6, the balance's own error);
    d. the energy balance T + U + W_damp - W_ext closes: <= 1e-6 of max(T + U) for L_p = 48d
       (measured 5.4e-9); for L_p = 6d the time step of this quick run leaves an O(dt^2) Hertz
       error of 2.7e-6 in the undamped and the damped run alike (halving dt gives 7e-7,
       input/coupled_axial_pulse_handshake_damping.xml checks 1e-6 at that dt), so there the
       damped run's error may exceed the undamped one's by at most 10 %: the damping column adds
       nothing to it (without the column the damped balance would be off by the absorbed half of
       the incident energy).
"""
import csv
import math
import os
import subprocess
import sys

import study_check

HERE = os.path.dirname(os.path.abspath(__file__))


def main(exe, outdir):
    r = subprocess.run([sys.executable, os.path.join(HERE, "grainbridge-waves"), "--quick",
                        "--grainbridge", exe, "--output", outdir])
    failures = []
    with open(os.path.join(outdir, "waves.csv")) as f:
        rows = list(csv.DictReader(f))
    if r.returncode != 0 or len(rows) != 12:
        failures.append("grainbridge-waves exit %d with %d rows (12 expected)" % (r.returncode, len(rows)))
    get = {}
    for row in rows:
        if row["status"] != "completed" or not math.isfinite(float(row["reflected_fraction"] or "nan")):
            failures.append("run not completed or not finite: %s" % row)
            continue
        variant = "damped" if row["damping"] != "None" else ("band" if int(row["band_over_d"]) != int(row["h_over_d"])
                                                              else "")
        get[(row["calibration"], int(row["h_over_d"]), int(row["pulse_over_d"])) + ((variant,) if variant else ())] = row
    try:
        none = get[("None", 2, 48)]
        junction = float(none["junction_closed_form"])
        measured = float(none["reflected_fraction"])
        if abs(measured / junction - 1) > 0.05:
            failures.append("None, h = 2d, L_p = 48d: reflected %.4g, sharp junction %.4g" % (measured, junction))
        for pulse, bound in ((6, 1e-2), (48, 1e-4)):
            v = float(get[("Homogenized", 2, pulse)]["reflected_fraction"])
            if not v <= bound:
                failures.append("Homogenized, h = 2d, L_p = %dd: reflected %.3g > %g" % (pulse, v, bound))
        for h in (2, 10):
            hom = float(get[("Homogenized", h, 48)]["reflected_fraction"])
            unc = float(get[("None", h, 48)]["reflected_fraction"])
            if not hom < unc:
                failures.append("h = %dd, L_p = 48d: Homogenized %.3g not below None %.3g" % (h, hom, unc))
        band = {p: get[("Homogenized", 10, p, "band")] for p in (6, 48)}
        damped = {p: get[("Homogenized", 10, p, "damped")] for p in (6, 48)}
        f = lambda row, key: float(row[key])
        if not f(damped[6], "reflected_fraction") < 0.5 * f(band[6], "reflected_fraction"):
            failures.append("h = 10d, L_p = 6d: damped reflects %.3g, not below half of undamped %.3g" %
                            (f(damped[6], "reflected_fraction"), f(band[6], "reflected_fraction")))
        if not f(damped[48], "reflected_fraction") <= f(band[48], "reflected_fraction"):
            failures.append("h = 10d, L_p = 48d: damped reflects %.3g > undamped %.3g" %
                            (f(damped[48], "reflected_fraction"), f(band[48], "reflected_fraction")))
        for p in (6, 48):
            absorbed, refl = f(damped[p], "damping_fraction"), f(damped[p], "reflected_fraction")
            if not (absorbed > 0 and refl + absorbed <= 1 + 1e-6):
                failures.append("h = 10d, L_p = %dd: absorbed %.3g, reflected %.3g" % (p, absorbed, refl))
            if f(band[p], "damping_work") != 0.0:
                failures.append("h = 10d, L_p = %dd: undamped run has damping_work %s" % (p, band[p]["damping_work"]))
        if not f(damped[48], "energy_error") <= 1e-6:
            failures.append("h = 10d, L_p = 48d, damped: energy balance %.3g > 1e-6" % f(damped[48], "energy_error"))
        if not f(damped[6], "energy_error") <= 1.1 * f(band[6], "energy_error"):
            failures.append("h = 10d, L_p = 6d: damped energy balance %.3g > 1.1 x undamped %.3g" %
                            (f(damped[6], "energy_error"), f(band[6], "energy_error")))
    except KeyError as e:
        failures.append("missing run %s" % (e,))
    return study_check.report("check_waves", rows, failures)


if __name__ == "__main__":
    study_check.script(main, __doc__)
