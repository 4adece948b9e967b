#!/usr/bin/env python3
"""The output directory belongs to one run at a time, holds only that run's outputs, and nothing
planted in it makes grainbridge write elsewhere or write invalid JSON.

  check_output_directory.py EXE INPUTDIR WORKDIR CASE NP [MPIEXEC]

INPUTDIR is the scenes' folder (input/). CASE:

  lock          a long run into DIR is under way; a second run into DIR is refused (exit 2,
                "in use by another grainbridge run") and leaves the first run's tables alone
                (their steps never go backwards); after the first is killed (SIGKILL) a new run
                into DIR completes: a killed run leaves no stale lock
  stale         a coupled run with VTK output and plots into DIR, then a DE-only run without VTK
                or plots: DIR holds only the second run's outputs (no nodes.csv, .pvd, vtk/ or
                displacement.png of the first), and a file of the user's (notes.txt) is kept
  symlink       DIR holds symbolic links named particles.csv, energy.csv, summary.json and vtk,
                pointing outside DIR: the run completes (exit 0), writes regular files, and the
                link targets are unchanged
  title_utf8    a Title with bytes that are not UTF-8 (--set): the run completes and summary.json
                is valid JSON (strict UTF-8), the bad bytes replaced by U+FFFD
"""
import json
import os
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_interruption  # noqa: E402
import run_scene  # noqa: E402

TARGET_TEXT = "a file outside the output directory\n"


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


class Runner:
    def __init__(self, exe, np, mpiexec):
        self.exe, self.np, self.mpiexec = exe, np, mpiexec

    def command(self, scene, outdir, extra):
        return check_interruption.command(self.exe, scene, outdir, self.np, self.mpiexec, extra)

    def run(self, scene, outdir, extra=()):
        return check_interruption.finish(check_interruption.start(self.command(scene, outdir, list(extra))))


def steps_of(path):
    with open(path, "rb") as f:
        return [int(line.split(b",")[0]) for line in f.read().split(b"\n")[1:] if line[:1].isdigit()]


# The first run of case_lock writes every 200th step only: at Interval 1 its 200-particle table
# grew by about 100 MB/s (std::to_chars), and on a loaded machine the test read 8.8 GB of it and
# timed out (the run, in a session of its own, outlived the test and kept writing).
LOCK_RUN = check_interruption.LONG + ["--set", "Output/Interval=200"]


def case_lock(r, inputs, outdir):
    pulse = os.path.join(inputs, "dem_axial_pulse.xml")
    first = check_interruption.start(r.command(pulse, outdir, LOCK_RUN))
    try:
        check_interruption.wait_for_rows(outdir, 3, first)
        code, out = r.run(os.path.join(inputs, "dem_axial_compression.xml"), outdir, ["--set", "Output/Plot=false"])
        if code != 2 or "is in use by another grainbridge run" not in out or outdir not in out:
            fail(f"the second run into a directory in use: exit {code}, expected 2 naming {outdir} as in use")
        time.sleep(0.3)
        if first.poll() is not None:
            fail("the first run ended while the second was refused")
        steps = steps_of(os.path.join(outdir, "particles.csv"))
        if any(b < a for a, b in zip(steps, steps[1:])) or steps[0] != 0:
            fail("particles.csv of the first run does not count its steps up from 0: another run wrote into it")
    finally:  # whatever failed, the first run does not outlive the test
        check_interruption.kill_job(first, outdir)
    code, out = r.run(os.path.join(inputs, "dem_axial_compression.xml"), outdir, ["--set", "Output/Plot=false"])
    if code != 0:
        fail(f"a run after a killed one: exit {code}, expected 0 (no stale lock)")
    run_scene.check_outputs(outdir)


def case_stale(r, inputs, outdir):
    code, _ = r.run(os.path.join(inputs, "coupled_axial_bridging_scale.xml"), outdir, ["--set", "Output/VTK=true"])
    if code != 0:
        fail(f"the first run: exit {code}")
    before = sorted(os.listdir(outdir))
    print(f"  after the first run: {before}")
    for name in ("nodes.csv", "particles.pvd", "nodes.pvd", "vtk"):
        if name not in before:
            fail(f"the first run wrote no {name}: the case tests nothing")
    with open(os.path.join(outdir, "notes.txt"), "w") as f:
        f.write("the user's\n")
    code, _ = r.run(os.path.join(inputs, "dem_axial_compression.xml"), outdir, ["--set", "Output/Plot=false"])
    if code != 0:
        fail(f"the second run: exit {code}")
    after = sorted(n for n in os.listdir(outdir) if not n.startswith("."))
    print(f"  after the second run: {after}")
    if after != ["energy.csv", "notes.txt", "particles.csv", "summary.json"]:
        fail(f"{outdir} holds {after}: an earlier run's outputs are left, or the user's file is gone")
    run_scene.check_outputs(outdir)


def case_symlink(r, inputs, outdir, work):
    os.makedirs(outdir)
    targets = {}
    for name in ("particles.csv", "energy.csv", "summary.json"):
        target = os.path.join(work, "target_" + name)
        with open(target, "w") as f:
            f.write(TARGET_TEXT)
        os.symlink(target, os.path.join(outdir, name))
        targets[name] = target
    target_dir = os.path.join(work, "target_dir")
    os.makedirs(target_dir)
    os.symlink(target_dir, os.path.join(outdir, "vtk"))
    code, _ = r.run(os.path.join(inputs, "dem_axial_compression.xml"), outdir,
                    ["--set", "Output/Plot=false", "--set", "Output/VTK=true"])
    for name, target in targets.items():
        with open(target) as f:
            if f.read() != TARGET_TEXT:
                fail(f"the target of the link {name} was written through the link")
    if os.listdir(target_dir):
        fail(f"the run wrote into the directory the link vtk points to: {os.listdir(target_dir)}")
    if code != 0:
        fail(f"exit {code}, expected 0")
    for name in list(targets) + ["vtk"]:
        if os.path.islink(os.path.join(outdir, name)):
            fail(f"{name} is still a link")
    run_scene.check_outputs(outdir)


def case_title(r, inputs, outdir):
    # "\udcff" is the byte 0xff on the command line (os.fsencode): not UTF-8 anywhere.
    code, _ = r.run(os.path.join(inputs, "dem_axial_compression.xml"), outdir,
                    ["--set", "Output/Plot=false", "--set", "Title=grains \udcff\udcfe caf\u00e9 \udce9t\u00e9"])
    if code != 0:
        fail(f"exit {code}, expected 0")
    with open(os.path.join(outdir, "summary.json"), "rb") as f:
        raw = f.read()
    try:
        s = json.loads(raw.decode("utf-8", errors="strict"))
    except (UnicodeDecodeError, ValueError) as e:
        fail(f"summary.json is not valid UTF-8 JSON: {e}")
    expected = "grains \ufffd\ufffd caf\u00e9 \ufffdt\u00e9"
    if s["title"] != expected:
        fail(f"title {s['title']!r}, expected {expected!r}")


def main():
    exe, inputs, work, case, np, mpiexec = run_scene.script_arguments()
    outdir = os.path.join(work, "run")
    r = Runner(exe, np, mpiexec)
    if case == "lock":
        case_lock(r, inputs, outdir)
    elif case == "stale":
        case_stale(r, inputs, outdir)
    elif case == "symlink":
        case_symlink(r, inputs, outdir, work)
    elif case == "title_utf8":
        case_title(r, inputs, outdir)
    else:
        fail("unknown case " + case)
    print("PASS")


if __name__ == "__main__":
    main()
