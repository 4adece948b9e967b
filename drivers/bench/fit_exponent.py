#!/usr/bin/env python3
"""Log-log least-squares exponent of the cost growth from Google Benchmark JSON output.

Usage:
    fit_exponent.py RESULTS.json [RESULTS2.json ...] [--markdown] [--min-n N]

Reads the runs of bench_cost_growth (--benchmark_format=json, or --benchmark_out=FILE), takes
per benchmark family (name without the trailing /N) and N the median of the repetitions (the
"_median" aggregate when --benchmark_report_aggregates_only=true was used, else the median of the
iteration runs; real_time), fits log t = p log N + c by least squares over the N present, and
prints per family the time per N and the exponent p (with the two-point slopes between
neighbouring N). Later files override earlier ones for the same (family, N), so a separate run of
the largest size can be merged in. Skipped runs (error_occurred) are listed as skipped.
Stdlib only.
"""
import json
import math
import re
import statistics
import sys
from collections import defaultdict

UNIT = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}


def load(paths):
    """{family: {N: seconds}}, {family: reason} of the skipped runs, context of the last file."""
    samples = defaultdict(lambda: defaultdict(list))
    medians = defaultdict(dict)
    skipped = {}
    context = {}
    for path in paths:
        with open(path) as fh:
            data = json.load(fh)
        context = data.get("context", context)
        file_samples = defaultdict(lambda: defaultdict(list))
        file_medians = defaultdict(dict)
        for b in data.get("benchmarks", []):
            name = b.get("run_name", b["name"])
            m = re.match(r"^(.*)/(\d+)$", name)
            if not m:
                continue  # the _BigO / _RMS complexity rows
            family, n = m.group(1), int(m.group(2))
            if b.get("error_occurred"):
                skipped[family] = b.get("error_message", "skipped")
                continue
            seconds = b["real_time"] * UNIT[b.get("time_unit", "ns")]
            if b.get("run_type") == "aggregate":
                if b.get("aggregate_name") == "median":
                    file_medians[family][n] = seconds
            else:
                file_samples[family][n].append(seconds)
        for family, by_n in file_samples.items():
            for n, ts in by_n.items():
                medians[family][n] = statistics.median(ts)
        for family, by_n in file_medians.items():
            medians[family].update(by_n)
    return medians, skipped, context


def slope(points):
    """Least-squares slope of log t against log N."""
    xs = [math.log(n) for n, _ in points]
    ys = [math.log(t) for _, t in points]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx


def fmt_time(t):
    for unit, scale in (("s", 1.0), ("ms", 1e-3), ("us", 1e-6)):
        if t >= scale:
            return "%.4g %s" % (t / scale, unit)
    return "%.4g ns" % (t / 1e-9)


def main(argv):
    markdown = "--markdown" in argv
    min_n = 0
    args = []
    it = iter(argv)
    for a in it:
        if a == "--markdown":
            continue
        if a == "--min-n":
            min_n = int(next(it))
            continue
        args.append(a)
    if not args:
        print(__doc__, file=sys.stderr)
        return 2
    medians, skipped, context = load(args)
    sizes = sorted({n for by_n in medians.values() for n in by_n if n >= min_n})
    if markdown:
        print("| benchmark | " + " | ".join("N = %d" % n for n in sizes) +
              " | fitted exponent | local slopes |")
        print("|---|" + "---:|" * len(sizes) + "---:|---|")
    for family in sorted(set(medians) | set(skipped)):
        by_n = {n: t for n, t in medians.get(family, {}).items() if n >= min_n}
        if not by_n:
            reason = skipped.get(family, "no runs")
            line = reason if reason.startswith("skipped") else "skipped: " + reason
            print(("| %s | " % family + " | ".join("-" for _ in sizes) + " | - | %s |" % line)
                  if markdown else "%-40s %s" % (family, line))
            continue
        pts = sorted(by_n.items())
        p = slope(pts) if len(pts) >= 2 else float("nan")
        local = ["%.2f" % (math.log(t1 / t0) / math.log(n1 / n0))
                 for (n0, t0), (n1, t1) in zip(pts, pts[1:])]
        if markdown:
            cells = [fmt_time(by_n[n]) if n in by_n else "-" for n in sizes]
            print("| %s | %s | %.3f | %s |" % (family, " | ".join(cells), p, ", ".join(local)))
        else:
            print("%-40s p = %.3f  (local %s)  %s" % (
                family, p, ", ".join(local),
                "  ".join("N=%d: %s" % (n, fmt_time(t)) for n, t in pts)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
