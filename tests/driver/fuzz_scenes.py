#!/usr/bin/env python3
"""Seeded, time-bounded fuzzing of the driver with mutated scenes (issue 17, point 6; stdlib only).

usage: fuzz_scenes.py GRAINBRIDGE OUTDIR [--seed S] [--budget SECONDS] [--count N]
                      [--timeout SECONDS] [--scenes GLOB]

Each case takes a scene of input/ (or of GLOB), applies 1-3 mutations drawn from a random.Random(S)
stream and runs `GRAINBRIDGE CASE.xml --output DIR` with a per-run timeout:
  - a value out of range (0, negative, 1e-300, 1e300, -1e300, 2147483647, -2147483648),
  - a value of the wrong type ("abc", "1.5" for an int, "maybe" for a bool, "nan", "inf"),
  - the type attribute changed, an entry removed, an entry duplicated,
  - random bytes written into the XML text.
Outcomes and what fails the run (exit 1, every failing case saved as OUTDIR/failures/NNNN.xml with
its command line and output):
  exit 0 / 3  fine if every table and summary.json is there, complete and free of nan / inf;
              summary.json valid JSON with status "completed" / "stopped";
  exit 2      fine if no output directory (or an empty one) is left;
  timeout     the fuzzer sends SIGTERM: a clean stop (exit 143, or the default action for Piro's
              solvers) is "slow", not a failure; so is exit 0 / 3 with whole outputs (the signal
              came after the last step, while the run wrote its report); no exit 10 s later is a
              hang (failure);
  anything else (exit 1, 130, 143 unasked, 134, a signal, "terminate called") is a failure.
The same seed and count give the same cases (the budget only cuts the list short). Prints one
line per case and the counts by outcome. docs/verification.md, "Fuzzing", tells how to run a
long campaign.
"""
import argparse
import glob
import json
import math
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
INPUT = os.path.join(HERE, "..", "..", "input")
OUT_OF_RANGE = ["0", "-1", "-1e-3", "1e-300", "1e300", "-1e300", "2147483647", "-2147483648", "1e30"]
WRONG_TYPE = ["abc", "1.5", "maybe", "nan", "inf", "", "{1, 2}", "1e400", "0x10", "5 mm"]
TYPES = ["int", "double", "bool", "string", "Array(int)", "Array(double)", "Array(string)"]


def mutate_tree(text, rng):
    """One structural mutation of the XML text (values, types, entries); the text if none applies."""
    root = ET.fromstring(text)
    params = list(root.iter("Parameter"))
    lists = [e for e in root.iter("ParameterList") if e is not root]
    kind = rng.choice(["range", "range", "type_value", "type_attr", "remove", "duplicate"])
    if kind in ("range", "type_value", "type_attr") and params:
        p = rng.choice(params)
        if kind == "range":
            p.set("value", rng.choice(OUT_OF_RANGE))
        elif kind == "type_value":
            p.set("value", rng.choice(WRONG_TYPE))
        else:
            p.set("type", rng.choice(TYPES))
    else:
        entries = params + lists
        if not entries:
            return text, "none"
        victim = rng.choice(entries)
        parent = next(e for e in root.iter() if victim in list(e))
        if kind == "remove":
            parent.remove(victim)
        else:
            parent.insert(list(parent).index(victim), ET.fromstring(ET.tostring(victim)))
    return ET.tostring(root, encoding="unicode"), kind


def mutate_bytes(data, rng):
    """Random bytes over (or into) the text: a few of them at random places."""
    data = bytearray(data)
    for _ in range(rng.randint(1, 8)):
        pos = rng.randrange(len(data) + 1)
        chunk = bytes(rng.randrange(256) for _ in range(rng.randint(1, 6)))
        if rng.random() < 0.5:
            data[pos:pos + len(chunk)] = chunk
        else:
            data[pos:pos] = chunk
    return bytes(data)


def make_case(scenes, rng):
    """(scene name, mutated bytes, mutation kinds) of the next case."""
    scene = rng.choice(scenes)
    with open(scene, encoding="utf-8") as f:
        text = f.read()
    kinds = []
    data = None
    for _ in range(rng.randint(1, 3)):
        if rng.random() < 0.15:
            data = mutate_bytes(data if data is not None else text.encode("utf-8"), rng)
            kinds.append("bytes")
            break  # the text may no longer be XML: no structural mutation after it
        text, kind = mutate_tree(text, rng)
        kinds.append(kind)
    return os.path.basename(scene), data if data is not None else text.encode("utf-8"), kinds


NON_FINITE = re.compile(r"(?i)(^|[,\s:\[])[-+]?(nan|inf|infinity)($|[,\s\]])")


def check_outputs(outdir, code):
    """What is wrong with the outputs of a run that exited 0 or 3 (None if nothing)."""
    summary = os.path.join(outdir, "summary.json")
    if not os.path.isfile(summary):
        return "no summary.json"
    try:
        with open(summary) as f:
            s = json.load(f)
    except ValueError as e:
        return f"summary.json is not JSON: {e}"
    expected = "completed" if code == 0 else "stopped"
    if s.get("status") != expected:
        return f"summary.json status {s.get('status')!r}, expected {expected!r}"
    for name in sorted(os.listdir(outdir)):
        if not name.endswith(".csv"):
            continue
        with open(os.path.join(outdir, name), errors="replace") as f:
            lines = f.read().splitlines()
        if not lines:
            return f"{name} is empty"
        width = lines[0].count(",")
        for i, line in enumerate(lines[1:], 2):
            if line.count(",") != width:
                return f"{name} line {i} has {line.count(',') + 1} fields, the header {width + 1}"
            if NON_FINITE.search(line):
                return f"{name} line {i} holds a non-finite value: {line[:200]}"
    for key, value in s.items():
        if isinstance(value, float) and not math.isfinite(value):
            return f"summary.json {key} = {value}"
    return None


def finished(outdir, code, text, slow=None):
    """The outcome of a run that exited 0 or 3: "fail" if its outputs are not whole, else
    "exitN", or "slow" with the detail \p slow when the timeout's SIGTERM had come."""
    problem = check_outputs(outdir, code)
    if problem:
        return "fail", f"exit {code}{' after SIGTERM at the timeout' if slow else ''}: {problem}", text
    if slow:
        return "slow", f"{slow} (exit {code})", text
    return f"exit{code}", "", text


def run_case(exe, path, outdir, timeout):
    """(outcome, detail, output text) of one run."""
    cmd = [exe, path, "--output", outdir]
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, start_new_session=True)
    try:
        out, _ = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGTERM)
        try:
            out, _ = p.communicate(timeout=10)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            out, _ = p.communicate()
            return "hang", f"no exit 10 s after SIGTERM (timeout {timeout} s)", out.decode("utf-8", "replace")
        text = out.decode("utf-8", "replace")
        if p.returncode in (143, -signal.SIGTERM):
            return "slow", f"stopped by SIGTERM after {timeout} s (exit {p.returncode})", text
        if p.returncode in (0, 3):
            # The signal came after the last step, while the run wrote its report: nothing was left
            # to stop, so the run ends as it would have (a race with the timeout, not a failure),
            # provided its outputs are whole.
            return finished(outdir, p.returncode, text, f"finished as SIGTERM came after {timeout} s")
        return "fail", f"exit {p.returncode} after SIGTERM at the timeout", text
    text = out.decode("utf-8", "replace")
    code = p.returncode
    if "terminate called" in text or "uncaught" in text.lower():
        return "fail", f"exit {code}: an uncaught exception", text
    if code == 2:
        if os.path.isdir(outdir) and os.listdir(outdir):
            return "fail", f"exit 2 left output: {sorted(os.listdir(outdir))[:5]}", text
        return "exit2", "", text
    if code in (0, 3):
        return finished(outdir, code, text)
    if code < 0:
        return "fail", f"killed by signal {-code} ({signal.Signals(-code).name})", text
    return "fail", f"exit {code}", text


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("exe")
    ap.add_argument("outdir")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--budget", type=float, default=60.0, help="seconds; no case starts after it")
    ap.add_argument("--count", type=int, default=0, help="at most this many cases (0: until the budget)")
    ap.add_argument("--timeout", type=float, default=20.0, help="seconds per run before SIGTERM")
    ap.add_argument("--scenes", default=os.path.join(INPUT, "*.xml"))
    a = ap.parse_args()
    exe = os.path.abspath(a.exe)
    work = os.path.abspath(a.outdir)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(os.path.join(work, "failures"))
    scenes = sorted(glob.glob(a.scenes))
    if not scenes:
        sys.exit(f"no scene matches {a.scenes}")
    rng = random.Random(a.seed)
    counts, failures = {}, 0
    start = time.monotonic()
    n = 0
    while (a.count == 0 or n < a.count) and time.monotonic() - start < a.budget:
        name, data, kinds = make_case(scenes, rng)
        path = os.path.join(work, "case.xml")
        with open(path, "wb") as f:
            f.write(data)
        outdir = os.path.join(work, "out")
        shutil.rmtree(outdir, ignore_errors=True)
        t0 = time.monotonic()
        outcome, detail, text = run_case(exe, path, outdir, a.timeout)
        counts[outcome] = counts.get(outcome, 0) + 1
        print(f"case {n:4d} {name} {'+'.join(kinds)}: {outcome} {detail} ({time.monotonic() - t0:.1f} s)", flush=True)
        if outcome in ("fail", "hang"):
            failures += 1
            shutil.copy(path, os.path.join(work, "failures", f"{n:04d}.xml"))
            with open(os.path.join(work, "failures", f"{n:04d}.txt"), "w") as f:
                f.write(f"{exe} {path} --output DIR\nfrom {name}, mutations {kinds}\n{outcome}: {detail}\n\n{text[-5000:]}")
        n += 1
    shutil.rmtree(os.path.join(work, "out"), ignore_errors=True)
    summary = ", ".join(f"{k} {v}" for k, v in sorted(counts.items()))
    print(f"fuzz_scenes: seed {a.seed}, {n} cases in {time.monotonic() - start:.0f} s: {summary}")
    print(f"{n - failures} passed, {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
