#!/usr/bin/env python3
"""Fails when docs/input-reference.md differs from what `grainbridge --print-parameters` prints."""
import difflib
import subprocess
import sys

exe, committed = sys.argv[1:3]
generated = subprocess.run([exe, "--print-parameters"], capture_output=True, text=True, check=True).stdout
with open(committed) as f:
    current = f.read()
if generated != current:
    sys.stdout.writelines(difflib.unified_diff(current.splitlines(True), generated.splitlines(True),
                                               committed, "grainbridge --print-parameters"))
    print(f"FAIL: {committed} is stale: regenerate it with `grainbridge --print-parameters > {committed}`")
    sys.exit(1)
print("PASS: the committed reference matches the validators")
