#!/usr/bin/env python3
"""A run continued from a checkpoint (`--restart DIR`) gives what the uninterrupted run gives.

  check_restart.py EXE SCENE WORKDIR CASE NP [MPIEXEC]

Every case runs SCENE (made longer by the settings of LONGER below) once to completion into
WORKDIR/whole, with checkpoints every few steps, and compares against it:

  sigkill   a second run into WORKDIR/run is killed (SIGKILL, every process of the job) at a
            moment after its first checkpoint, then continued with --restart on the same NP.
            Expected: every table, .pvd and .vtu byte-identical to the whole run's (a restart
            continues bit-identically: same state bits, same operations), summary.json
            "completed" with the same steps, Newton iterations and energies.
  sigterm   the same, stopped by SIGTERM (exit 143; the interrupted run writes a checkpoint of its
            last step, which need not be a checkpoint or an output step).
  ranks     the run on NP ranks is stopped by SIGTERM and continued on 1 rank (a checkpoint stores
            values by global id): every table within 1e-12 of the whole run's, norm-wise as the
            ranks_agree tests compare 1 and 2 ranks (run_scene.compare). Only for scenes whose 1-
            and 2-rank runs agree to 1e-12 (ranks_agree_*): a partitioned iteration stops at its
            tolerance, and 1 and 2 ranks stop at states that far apart.
  extend    the run to half the Final Time, then --restart with the full Final Time (allowed: the
            step is the scene's, the grid the same). Expected: byte-identical to the whole run.
  refuse    (NP = 1) what a restart must refuse with exit 2 and a message saying why, leaving the
            directory as it was: no checkpoint; another scene (a changed parameter); a corrupt
            checkpoint (one byte flipped: CRC-32); a truncated one; --output naming another
            directory; a static solver asked for checkpoints; a Final Time that changes the
            fitted time step.
"""
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_interruption as ci  # noqa: E402
import run_scene  # noqa: E402

# Per scene: settings that make it long enough to be stopped part-way (and write VTK), the
# checkpoint interval, and the Final Time path (for extend).
LONGER = {
    "dem_axial_pulse": (["--set", "Piro/Central Difference/Final Time=1e-3",
                         "--set", "Discrete Elements/Number of Particles=200",
                         "--set", "Output/Interval=7", "--set", "Output/VTK=true"], 200,
                        "Piro/Central Difference/Final Time"),
    "dem_chain_breaks_at_weakest_bond": ([], 4000, "Piro/Central Difference/Final Time"),
    # The realized chain is not in the checkpoint: the restart rebuilds it from the scene and Seed.
    "dem_heterogeneous_chain_breaks": ([], 2000, "Piro/Central Difference/Final Time"),
    "coupled_axial_pulse_handshake_damping": (["--set", "Output/Interval=3"], 40, "Piro/Newmark/Final Time"),
    # (Beyond its Final Time of 2e-4 s the chain rebounds from the clamp and a glued bond separates.)
    # Its 1739 steps take 0.05 s, no longer than the moment the stop waits after the first
    # checkpoint: the run could end before the signal (a flaky sigterm test). A step 20 times
    # smaller makes it 34,780 steps (~1 s).
    "dem_striker_hits_chain": (["--set", "Piro/Central Difference/Critical Step Fraction=0.005",
                                "--set", "Output/Interval=400", "--set", "Output/VTK=true"], 2000,
                               "Piro/Central Difference/Final Time"),
    "coupled_axial_pulse_bridging_scale": (["--set", "Output/Interval=3"], 20, "Piro/Newmark/Final Time"),
    # The striker in a coupled bar: striker.csv (CoupledOutputObserver's body table) continues too.
    "coupled_striker_hits_chain": (["--set", "Output/Interval=10"], 300, "Piro/Central Difference/Final Time"),
    # 4535 steps; bond 0 breaks in step ~3230, after the first checkpoints (the failure table,
    # the weighted break energy and the history continue across the restart).
    "coupled_axial_tension_pulse_breaks": (["--set", "Piro/Central Difference/Critical Step Fraction=0.02",
                                            "--set", "Output/Interval=7"], 500, "Piro/Central Difference/Final Time"),
    # 200 continuum steps of 10 particle steps (Gravouil-Combescure, stable).
    "coupled_axial_pulse_multirate": (["--set", "Output/Interval=3", "--set", "Piro/Multi-Time-Step/Final Time=1.2e-3"],
                                      20, "Piro/Multi-Time-Step/Final Time"),
    "coupled_axial_pulse_bridging_scale_partitioned": (["--set", "Output/Interval=3",
                                                        "--set", "Piro/Newmark/Final Time=2e-5"], 20,
                                                       "Piro/Newmark/Final Time"),
}
QUIET = ["--quiet", "--set", "Output/Plot=false", "--set", "Output/Energy Plot=false"]
VOLATILE = {"wall_time_s", "peak_memory_mib", "peak_memory_mib_all_ranks", "restarted_from_step", "ranks"}


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def settings(scene, every):
    extra, interval, _ = LONGER[os.path.basename(scene)[:-4]]
    return QUIET + extra + ["--set", f"Output/Checkpoint/Interval={every or interval}"]


def run(cmd, expect=0):
    print("$ " + " ".join(cmd))
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, errors="replace", env=env)
    if p.returncode != expect:
        print(p.stdout)
        fail(f"exit {p.returncode}, expected {expect}")
    return p.stdout


def outputs(d):
    """The files a run writes that a restart must reproduce: tables, series, VTK steps."""
    names = []
    for root, _, files in os.walk(d):
        rel = os.path.relpath(root, d)
        if rel.startswith("checkpoint"):
            continue
        for f in files:
            if f.endswith((".csv", ".pvd", ".vtu")):
                names.append(os.path.normpath(os.path.join(rel, f)))
    return sorted(names)


def summary(d):
    with open(os.path.join(d, "summary.json")) as f:
        return json.load(f)


def compare_identical(whole, cont):
    a, b = outputs(whole), outputs(cont)
    if a != b:
        fail(f"the continued run wrote other files: {sorted(set(a) ^ set(b))}")
    for name in a:
        with open(os.path.join(whole, name), "rb") as f, open(os.path.join(cont, name), "rb") as g:
            if f.read() != g.read():
                fail(f"{name} differs from the uninterrupted run's")
    sa, sb = summary(whole), summary(cont)
    if sb["status"] != "completed" or "restarted_from_step" not in sb:
        fail(f"summary.json of the continued run: status {sb['status']}, restarted_from_step missing?")
    for key, value in sa.items():
        if key not in VOLATILE and sb.get(key) != value:
            fail(f"summary.json {key}: {sb.get(key)!r}, uninterrupted {value!r}")
    print(f"  {len(a)} files byte-identical; summary.json equal; restarted from step {sb['restarted_from_step']}")


def compare_close(whole, cont, tol=1e-12):
    """Every table within tol, norm-wise as ranks_agree compares 1 and 2 ranks (run_scene.compare:
    each column's largest difference relative to the largest value of its group)."""
    a, b = outputs(whole), outputs(cont)
    if a != b:
        fail(f"the continued run wrote other files: {sorted(set(a) ^ set(b))}")
    for name in (n for n in a if n.endswith(".csv")):
        run_scene.compare(os.path.join(whole, name), os.path.join(cont, name), tol, tol)


def wait_for_checkpoint(outdir, p, timeout=120.0):
    end = time.time() + timeout
    cdir = os.path.join(outdir, "checkpoint")
    while time.time() < end:
        if p.poll() is not None:
            print(p.communicate()[0])
            fail(f"the run ended (exit {p.returncode}) before it could be stopped after a checkpoint")
        if os.path.isdir(cdir) and any(f.endswith(".gbc") for f in os.listdir(cdir)):
            return
        time.sleep(0.01)
    fail(f"no checkpoint in {cdir} after {timeout} s")


def stopped_run(exe, scene, outdir, np, mpiexec, sig):
    """Starts the long run into outdir and stops it with sig after its first checkpoint."""
    p = ci.start(ci.command(exe, scene, outdir, np, mpiexec, settings(scene, None)))
    wait_for_checkpoint(outdir, p)
    time.sleep(0.005)  # a moment later: the stop falls on another step than the checkpoint's
    if sig == signal.SIGKILL:
        ci.kill_job(p, outdir)
        print("  killed")
        return
    target = p.pid if not mpiexec else ci.children(p.pid)[-1]
    os.kill(target, sig)
    code, _ = ci.finish(p)
    if code == 0:
        fail("the run completed before the signal reached it: make it longer (LONGER)")
    if code != 128 + sig:
        fail(f"exit {code}, expected {128 + sig}")


def restart_cmd(exe, scene, outdir, np, mpiexec, extra=()):
    return ci.command(exe, scene, outdir, np, mpiexec, list(extra)) + ["--restart", outdir]


def refusals(exe, scene, work):
    whole = os.path.join(work, "whole")
    base = settings(scene, None)

    def refused(label, cmd, words, directory):
        before = {n: open(os.path.join(directory, n), "rb").read() for n in outputs(directory)} if directory else {}
        out = run(cmd, expect=2)
        if not all(w in out for w in words):
            print(out)
            fail(f"{label}: the message does not say {words}")
        if directory:
            after = {n: open(os.path.join(directory, n), "rb").read() for n in outputs(directory)}
            if after != before or not os.path.exists(os.path.join(directory, "summary.json")):
                fail(f"{label}: the refused restart changed the directory")
        print(f"  refused: {label}")

    empty = os.path.join(work, "empty")
    os.makedirs(empty)
    refused("no checkpoint", [exe, scene, "--restart", empty] + base, ["no checkpoint"], None)
    other = base + ["--set", "Discrete Elements/Number of Particles=201"]
    refused("another scene", [exe, scene, "--restart", whole] + other, ["another scene", "Number of Particles"], whole)
    latest = sorted(os.listdir(os.path.join(whole, "checkpoint")))[-1]
    path = os.path.join(whole, "checkpoint", latest)
    with open(path, "rb") as f:
        good = f.read()
    with open(path, "wb") as f:
        f.write(good[:200] + bytes([good[200] ^ 0x40]) + good[201:])
    refused("one byte flipped", [exe, scene, "--restart", whole] + base, ["corrupt", latest], whole)
    with open(path, "wb") as f:
        f.write(good[: len(good) // 2])
    refused("truncated", [exe, scene, "--restart", whole] + base, ["corrupt", latest], whole)
    with open(path, "wb") as f:
        f.write(good)
    refused("--output elsewhere", [exe, scene, "--restart", whole, "--output", empty] + base, ["--output"], whole)
    _, _, final = LONGER[os.path.basename(scene)[:-4]]
    refused("another time step", [exe, scene, "--restart", whole] + base + ["--set", f"{final}=1.1e-3"],
            ["time step"], whole)
    static = os.path.join(os.path.dirname(scene), "dem_axial_compression.xml")
    refused("static solver", [exe, static, "--output", os.path.join(work, "static"), "--quiet",
                              "--set", "Output/Checkpoint/Interval=1"], ["Output->Checkpoint", "cannot continue"], None)


def main():
    exe, scene, work, case, np, mpiexec = run_scene.script_arguments()
    whole = os.path.join(work, "whole")
    cont = os.path.join(work, "run")
    run(ci.command(exe, scene, whole, np, mpiexec, settings(scene, None)))
    if case == "refuse":
        refusals(exe, scene, work)
    elif case in ("sigkill", "sigterm"):
        stopped_run(exe, scene, cont, np, mpiexec, signal.SIGKILL if case == "sigkill" else signal.SIGTERM)
        run(restart_cmd(exe, scene, cont, np, mpiexec, settings(scene, None)))
        compare_identical(whole, cont)
    elif case == "ranks":
        stopped_run(exe, scene, cont, np, mpiexec, signal.SIGTERM)
        run(restart_cmd(exe, scene, cont, "1", None, settings(scene, None)))
        compare_close(whole, cont)
    elif case == "extend":
        _, _, final = LONGER[os.path.basename(scene)[:-4]]
        full = None
        for token in LONGER[os.path.basename(scene)[:-4]][0]:
            if token.startswith(final + "="):
                full = float(token.split("=")[1])
        if full is None:
            fail("extend needs a scene whose LONGER settings give the Final Time")
        half = settings(scene, None) + ["--set", f"{final}={full / 2}"]
        run(ci.command(exe, scene, cont, np, mpiexec, half))
        run(restart_cmd(exe, scene, cont, np, mpiexec, settings(scene, None)))
        compare_identical(whole, cont)
    else:
        fail("unknown case " + case)
    print("PASS")


if __name__ == "__main__":
    main()
