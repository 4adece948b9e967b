#!/usr/bin/env python3
"""A scene that leaves "Final Time" to the solver gives the same run with and without --quiet.

  check_defaults_untouched.py EXE SCENE OUTDIR SOLVER DEFAULT_FINAL_TIME

SCENE's "Piro -> SOLVER" sublist gives a "Time Step" and no "Final Time". The scene runs twice,
with --quiet and without (the progress line); both must exit 0 and their summary.json must say
the same number of steps, equal to ceil(DEFAULT_FINAL_TIME / Time Step) (the documented default
Final Time, docs/input-reference.md, and the scene's step, read here from the XML), and the same
final_time, DEFAULT_FINAL_TIME. Nothing outside a validator may write a default into a scene.
"""
import json
import math
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def sublist(node, name):
    for child in node.findall("ParameterList"):
        if child.get("name") == name:
            return child
    fail(f"the scene has no sublist {name!r}")


def main():
    exe, scene, outdir, solver, default_final = sys.argv[1:6]
    default_final = float(default_final)
    params = sublist(sublist(ET.parse(scene).getroot(), "Piro"), solver)
    given = {p.get("name"): p.get("value") for p in params.findall("Parameter")}
    if "Final Time" in given:
        fail("the scene gives a Final Time: it must leave it to the solver")
    dt = float(given["Time Step"])
    expected = math.ceil(default_final / dt * (1 - 1e-12))
    print(f"Time Step {dt}, default Final Time {default_final}: expected {expected} steps")
    steps = {}
    for label, extra in (("quiet", ["--quiet"]), ("progress", [])):
        d = os.path.join(outdir, label)
        shutil.rmtree(d, ignore_errors=True)
        cmd = [exe, scene, "--output", d] + extra
        try:
            p = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
        except subprocess.TimeoutExpired:
            fail(f"{' '.join(cmd)}: still running after 120 s")
        if p.returncode != 0:
            print(p.stdout + p.stderr)
            fail(f"{label}: exit code {p.returncode}")
        with open(os.path.join(d, "summary.json")) as f:
            s = json.load(f)
        print(f"  {label}: {s['steps']} steps, final_time {s['final_time']}")
        steps[label] = s["steps"]
        if s["steps"] != expected:
            fail(f"{label}: {s['steps']} steps, expected {expected} (Final Time {default_final} / Time Step {dt})")
        if abs(s["final_time"] - default_final) > 1e-12 * default_final:
            fail(f"{label}: final_time {s['final_time']}, expected {default_final}")
    if steps["quiet"] != steps["progress"]:
        fail(f"--quiet ran {steps['quiet']} steps, without it {steps['progress']}")
    print("PASS")


if __name__ == "__main__":
    main()
