#!/usr/bin/env python3
"""Regression checks that run the real grainbridge executable on input decks (stdlib only).

  run_scene.py EXE SCENE OUTDIR            the scene runs (exit 0) and writes complete outputs, uses
                                           every parameter it gives (summary.json unused_parameters
                                           is []), and
                                           every '<!-- check: KEY < VALUE -->' of the scene holds
                                           for summary.json (a physics expectation of the scene),
                                           every '<!-- check: KEY = VALUE within REL -->' and
                                           '<!-- check: KEY is TEXT -->' too,
                                           every '<!-- check: FILE id=ID COLUMN = VALUE within REL -->'
                                           for the last step of FILE (|got - VALUE| <= REL |VALUE|;
                                           ID < 0 counts from the last point), and
                                           '<!-- check: weakest_bond_breaks_first delta0 = D -->':
                                           the first bond of bond_failures.csv is
                                           argmin_i sigma_c,i pi R*_i D over realized_chain.csv
                                           (a glued Hertz bond's strength in tension, computed here),
                                           '<!-- check: first_failure bond = B at time = T within REL -->':
                                           the first row of bond_failures.csv is bond B at T, and
                                           '<!-- check: striker QUANTITY = VALUE within REL -->' for
                                           the first contact of striker.csv: contact_duration (the
                                           overlap's zero crossings, interpolated linearly),
                                           max_overlap, or rebound_velocity (the last row's)
  run_scene.py EXE SCENE OUTDIR --on-ranks N MPIEXEC
                                           the same checks with the scene run on N ranks
  run_scene.py EXE SCENE OUTDIR --refined NAME=VALUE BOUND
                                           the same checks with the scene run with --set NAME=VALUE
                                           (a finer step: the scene's physics expectations hold
                                           there too, but for first_failure, whose time is a
                                           reference computed at the scene's own step), and
                                           max_relative_energy_error < BOUND
  run_scene.py EXE SCENE OUTDIR --bad      the scene is refused: exit 2, a message containing
                                           every '<!-- expect: TEXT -->' of the scene, no outputs
  run_scene.py EXE SCENE OUTDIR --stops     the run starts and stops: exit 3, a message containing
                                           every '<!-- expect: TEXT -->', summary.json status
                                           "stopped" with that message, and the steps before it
                                           written (finite values, headers as for a complete run)
  run_scene.py EXE SCENE OUTDIR --ranks-agree MPIEXEC [FORCE_TOL [TOL [N,N,...]]]
                                           1 and 2 ranks (or 1 and each N) give the same particles.csv and
                                           energy.csv to 1e-12, norm-wise: the largest difference
                                           in a column over the largest magnitude among the
                                           columns of the same physical quantity (displacements
                                           qx, qy together; forces fx, fy together; energies
                                           together), so that a column that is itself at the
                                           round-off level of its quantity is not divided by itself.
                                           FORCE_TOL (default 1e-12) applies to fx, fy, moment and to
                                           external_work, total (integrals of the reactions), TOL
                                           (default 1e-12) to the other columns.
                                           With breakable bonds bond_failures.csv is compared too,
                                           with a striker striker.csv; a heterogeneous chain's
                                           realized_chain.csv must be byte-identical.
"""
import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys

PARTICLES_HEADER = "step,time,id,x0,qx,qy,omega,fx,fy,moment,role"
NODES_HEADER = "step,time,id,x0,u,v,theta,fu,fv,ftheta,role"
ENERGY_HEADER = "step,time,kinetic,potential,external_work,total"
STRIKER_HEADER = "step,time,displacement,velocity,force,overlap"


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def run(cmd):
    # Ranks waiting in MPI yield their core (ctest -j 2 runs the 2-rank runs beside other tests).
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_mpi_yield_when_idle="1")
    p = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=600)
    return p.returncode, p.stdout + p.stderr


def point_tables(outdir):
    """The point tables of the run: particles.csv (DE), nodes.csv (FE), or both (coupled)."""
    found = [(name, header) for name, header in (("particles.csv", PARTICLES_HEADER), ("nodes.csv", NODES_HEADER))
             if os.path.exists(os.path.join(outdir, name))]
    if not found:
        fail(f"{outdir} holds neither particles.csv nor nodes.csv")
    return found


def run_expecting(exe, scene, outdir, expected_code, launcher=(), extra=()):
    """Runs the scene (under launcher, e.g. mpiexec -np 3; with the driver's extra arguments, e.g.
    --set NAME=VALUE), prints what it said, fails unless it exits with expected_code."""
    code, out = run([*launcher, exe, scene, "--output", outdir, *extra])
    print(out)
    if code != expected_code:
        fail(f"exit code {code}, expected {expected_code}")
    return out


def check_outputs(outdir, status="completed"):
    for name, header in point_tables(outdir) + [("energy.csv", ENERGY_HEADER)]:
        path = os.path.join(outdir, name)
        if not os.path.exists(path):
            fail(f"{path} missing")
        with open(path) as f:
            lines = f.read().splitlines()
        # A coupled run's energy.csv appends its parts after the common columns.
        if lines[0] != header and not (name == "energy.csv" and lines[0].startswith(header + ",")):
            fail(f"{name} header is {lines[0]!r}, expected {header!r}")
        if len(lines) < 2:
            fail(f"{name} has no data rows")
        for row in csv.reader(lines[1:]):
            for v in row:
                if v in ("free", "prescribed", "ghost", "striker"):
                    continue
                x = float(v)
                if not math.isfinite(x):
                    fail(f"{name} holds a non-finite value: {row}")
    # A striker's record (Discrete Elements -> Striker): its header, finite rows.
    striker = os.path.join(outdir, "striker.csv")
    if os.path.exists(striker):
        with open(striker) as f:
            lines = f.read().splitlines()
        if lines[0] != STRIKER_HEADER or len(lines) < 2:
            fail(f"striker.csv header {lines[0]!r} (expected {STRIKER_HEADER!r}) or no rows")
        for row in csv.reader(lines[1:]):
            if not all(math.isfinite(float(v)) for v in row):
                fail(f"striker.csv holds a non-finite value: {row}")
    with open(os.path.join(outdir, "summary.json")) as f:
        s = json.load(f)
    for key in ("scene", "solver", "dofs", "steps", "newton_iterations", "wall_time_s", "status"):
        if key not in s:
            fail(f"summary.json lacks {key}")
    if s["status"] != status:
        fail(f"summary.json status {s['status']}")
    # Every table ends with the last completed step under its own number: for a stopped run that
    # is the last good state (written at the stop, whatever the output interval).
    for name, _ in point_tables(outdir) + [("energy.csv", ENERGY_HEADER)]:
        with open(os.path.join(outdir, name)) as f:
            last = f.read().splitlines()[-1]
        if int(last.split(",")[0]) != s["steps"]:
            fail(f"{name} ends at step {last.split(',')[0]}, summary.json says {s['steps']} steps completed")
    # What the run cost: a process holds at least its code, so a peak resident memory below 1 MiB
    # (or missing) would be a wrong reading.
    for key in ("peak_memory_mib", "peak_memory_mib_all_ranks"):
        if not isinstance(s.get(key), (int, float)) or not s[key] >= 1.0:
            fail(f"summary.json {key} = {s.get(key)!r}, expected a peak resident memory >= 1 MiB")
    if s["peak_memory_mib_all_ranks"] < s["peak_memory_mib"]:
        fail("summary.json: the memory of all ranks is below that of the largest one")
    return s


def script_arguments():
    """The command line EXE INPUT WORKDIR CASE NP [MPIEXEC] of the check_*.py scripts, WORKDIR
    made empty (absolute): (exe, input, workdir, case, np, mpiexec or None)."""
    exe, given, work, case, np = sys.argv[1:6]
    mpiexec = sys.argv[6] if len(sys.argv) > 6 else None
    work = os.path.abspath(work)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    return exe, given, work, case, np, mpiexec


def check_whole_rows(outdir, killed=False):
    """Every table of outdir that exists holds whole rows only: each line ends with a newline and
    has as many fields as the header (what a killed or starved run may leave). With \p killed
    (SIGKILL) the last line may be torn: Linux ends a write(2) short at a page boundary when a
    fatal signal is pending (mm/filemap.c, generic_perform_write), so no program can promise
    whole rows there; --restart cuts a torn row off (check_restart.py, OutputFile::resume)."""
    for name in ("particles.csv", "nodes.csv", "energy.csv"):
        path = os.path.join(outdir, name)
        if not os.path.exists(path):
            continue
        with open(path, "rb") as f:
            data = f.read()
        if not data:
            continue
        if not data.endswith(b"\n"):
            if not killed:
                fail(f"{name} ends inside a row: ...{data[-80:]!r}")
            print(f"  {name}: the last row is torn (killed during its write): {data[-40:]!r}")
        lines = data.split(b"\n")[:-1]
        fields = lines[0].count(b",")
        for i, line in enumerate(lines):
            if line.count(b",") != fields:
                fail(f"{name} line {i + 1} is not a whole row: {line[:120]!r}")
        print(f"  {name}: {len(lines) - 1} whole rows")


def table(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


GROUPS = [("qx", "qy"), ("fx", "fy"), ("u", "v"), ("fu", "fv"), ("kinetic", "potential", "external_work", "total")]


def compare(a, b, tol, force_tol, floors=None):
    """Every column of tables a and b, each relative to the largest |value| of its group in a, or
    to floors[group's first column] (else floors["*"]) if that is larger: the system's scale."""
    ha, ra = table(a)
    hb, rb = table(b)
    if ha != hb or len(ra) != len(rb):
        fail(f"{a} and {b} differ in shape")

    def column_max(name):
        c = ha.index(name)
        return max(abs(float(r[c])) for r in ra)

    for c, name in enumerate(ha):
        try:
            col_a = [float(r[c]) for r in ra]
            col_b = [float(r[c]) for r in rb]
        except ValueError:
            if [r[c] for r in ra] != [r[c] for r in rb]:
                fail(f"column {name} differs")
            continue
        group = next((g for g in GROUPS if name in g), (name,))
        floor = (floors or {}).get(group[0], (floors or {}).get("*", 0.0))
        scale = max(max(column_max(n) for n in group if n in ha), floor, 1e-300)
        worst = max(abs(x - y) for x, y in zip(col_a, col_b)) / scale
        over = f"max|{'|'.join(group)}|" + (" or the system's scale" if floor > 0.0 else "")
        print(f"  {os.path.basename(a)} {name}: max |1 rank - other| / {over} = {worst:.3e}")
        # external_work (and so total) integrates the reaction forces: it inherits their round-off.
        allowed = force_tol if name in ("fx", "fy", "moment", "fu", "fv", "ftheta", "external_work", "total") else tol
        if worst > allowed:
            fail(f"{name} differs by {worst:.3e} relative (allowed {allowed})")


def check_weakest_bond(outdir, delta0):
    """The first bond to break is the one whose tensile strength, sigma_c,i times the glued disc
    pi a0_i^2 = pi R*_i delta0 (R* = R_a R_b / (R_a + R_b)), is the smallest: in a chain under
    slowly growing tension every bond carries the same force."""
    header, rows = table(os.path.join(outdir, "realized_chain.csv"))
    radius, strength = header.index("radius"), header.index("tensile_strength")
    force = []
    for i in range(len(rows) - 1):
        ra, rb = float(rows[i][radius]), float(rows[i + 1][radius])
        force.append(float(rows[i][strength]) * math.pi * ra * rb / (ra + rb) * delta0)
    weakest = min(range(len(force)), key=force.__getitem__)
    fh, broken = table(os.path.join(outdir, "bond_failures.csv"))
    if not broken:
        fail("no bond broke")
    first = int(broken[0][fh.index("bond")])
    print(f"  check first broken bond {first}, weakest bond {weakest} (F* = {force[weakest]:.6e} N)")
    if first != weakest:
        fail(f"bond {first} broke first; the weakest is bond {weakest}")


def check_first_failure(outdir, cell, time, rel):
    """The first row of bond_failures.csv is bond \p cell, at a time within \p rel of \p time
    (a closed-form arrival time the scene derives)."""
    fh, broken = table(os.path.join(outdir, "bond_failures.csv"))
    if not broken:
        fail("no bond broke")
    first, t = int(broken[0][fh.index("bond")]), float(broken[0][fh.index("time")])
    print(f"  check first broken bond {first} at t = {t:.6e}, expected bond {cell} at {time:.6e} within {rel}")
    if first != cell or not abs(t - time) <= rel * abs(time):
        fail(f"bond {first} broke first at t = {t:.6e}; expected bond {cell} at t = {time:.6e} within {rel} relative")


def striker_contact(outdir):
    """The first contact of striker.csv: (duration, largest overlap, velocity of the last row).
    The contact starts and ends where the overlap crosses zero, each crossing interpolated
    linearly between the two rows around it (the overlap is linear in t there, to first order)."""
    header, rows = table(os.path.join(outdir, "striker.csv"))
    t = [float(r[header.index("time")]) for r in rows]
    overlap = [float(r[header.index("overlap")]) for r in rows]
    start = next((k for k in range(1, len(rows)) if overlap[k] > 0.0 >= overlap[k - 1]), None)
    end = next((k for k in range(start, len(rows)) if overlap[k] <= 0.0), None) if start else None
    if start is None or end is None:
        fail("striker.csv: no complete contact (the overlap does not rise above 0 and fall back)")

    def crossing(k):
        return t[k - 1] + (t[k] - t[k - 1]) * (0.0 - overlap[k - 1]) / (overlap[k] - overlap[k - 1])

    return {"contact_duration": crossing(end) - crossing(start), "max_overlap": max(overlap[start:end]),
            "rebound_velocity": float(rows[-1][header.index("velocity")])}


def check_striker(outdir, quantity, expected, rel):
    """A closed-form value of the striker's first contact (striker_contact)."""
    got = striker_contact(outdir).get(quantity)
    if got is None:
        fail(f"striker check: unknown quantity {quantity!r} (contact_duration, max_overlap, rebound_velocity)")
    print(f"  check striker {quantity} = {got:.6e}, expected {expected:.6e} within {rel}")
    if not abs(got - expected) <= rel * abs(expected):
        fail(f"striker {quantity} = {got:.6e}, expected {expected:.6e} within {rel} relative")


def scene_parameters(scene, path):
    """The values of the parameters in sublist \p path (names, outermost first) of \p scene: a
    dict name -> value string."""
    import xml.etree.ElementTree as ET
    node = ET.parse(scene).getroot()
    for name in path:
        node = next((c for c in node.findall("ParameterList") if c.get("name") == name), None)
        if node is None:
            fail(f"{scene}: no sublist {'->'.join(path)}")
    return {c.get("name"): c.get("value") for c in node.findall("Parameter")}


def check_static_indentation(scene, outdir, rel):
    """A slow indenter on a glued Hertz chain clamped at particle 0, against the static solution
    computed here from the scene's inputs alone: the contact and the N - 1 bonds are springs in
    series carrying the same force F, so the indenter has travelled
      s(F) = g0 + (F / (4/3 C_c))^(2/3) + sum_i [((F_H,i(delta0) + F) / (4/3 C_i))^(2/3) - delta0],
    F_H,i(d) = 4/3 C_i d^(3/2), C = E* sqrt(R*) of the contact (last grain and indenter) and of
    bond i (grains i, i + 1), delta0 the glued overlap. A homogeneous chain takes its grain from
    the scene; a heterogeneous one (distributions) each grain's radius, modulus and Poisson's
    ratio from realized_chain.csv. Each row of striker.csv gives s (its displacement) and F; the
    largest |F - F_static(s)| over the largest F must be within \p rel (what inertia and the time
    step leave of a quasi-static push)."""
    de = scene_parameters(scene, ["Discrete Elements"])
    bond = scene_parameters(scene, ["Discrete Elements", "Bond"])
    body = scene_parameters(scene, ["Discrete Elements", "Striker"])
    if bond.get("Law") != "Hertz-Mindlin" or "Radii" in de:
        fail("static_indentation: needs a Hertz-Mindlin chain, homogeneous or from distributions")
    n = int(de["Number of Particles"])
    if "Radius" in de:
        grains = [(float(de["Radius"]), float(de["Young's Modulus"]), float(de["Poisson's Ratio"]))] * n
    else:
        header, rows = table(os.path.join(outdir, "realized_chain.csv"))
        columns = [header.index(c) for c in ("radius", "youngs_modulus", "poissons_ratio")]
        grains = [tuple(float(r[c]) for c in columns) for r in rows]
        if len(grains) != n:
            fail(f"static_indentation: realized_chain.csv has {len(grains)} grains, the scene {n}")
    Rs, Es, nus = float(body["Radius"]), float(body["Young's Modulus"]), float(body["Poisson's Ratio"])
    g0, delta0 = float(body["Initial Gap"]), float(bond["Initial Overlap"])

    def modulus(e1, n1, e2, n2):
        return 1.0 / ((1 - n1 * n1) / e1 + (1 - n2 * n2) / e2)

    def stiffness(a, b):  # C = E* sqrt(R*) of two spheres (radius, E, nu)
        return modulus(a[1], a[2], b[1], b[2]) * math.sqrt(a[0] * b[0] / (a[0] + b[0]))

    cbs = [stiffness(grains[i], grains[i + 1]) for i in range(n - 1)]
    cc = stiffness(grains[-1], (Rs, Es, nus))
    preloads = [4.0 / 3.0 * cb * delta0 ** 1.5 for cb in cbs]

    def travel(F):
        return g0 + (F / (4.0 / 3.0 * cc)) ** (2.0 / 3.0) + sum(
            ((p + F) / (4.0 / 3.0 * cb)) ** (2.0 / 3.0) - delta0 for p, cb in zip(preloads, cbs))

    def static_force(s):
        if s <= g0:
            return 0.0
        lo, hi = 0.0, 1.0
        while travel(hi) < s:
            hi *= 2.0
        for _ in range(200):  # bisection: travel(F) increases with F
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if travel(mid) < s else (lo, mid)
        return 0.5 * (lo + hi)

    header, rows = table(os.path.join(outdir, "striker.csv"))
    record = [(abs(float(r[header.index("displacement")])), float(r[header.index("force")])) for r in rows]
    fmax = max(abs(F) for _, F in record)
    if fmax <= 0.0:
        fail("static_indentation: the indenter never pressed the chain")
    worst = max(abs(F - static_force(s)) for s, F in record) / fmax
    print(f"  check static indentation: max |F - F_static| / max F = {worst:.3e} within {rel} "
          f"(F_static at the end {static_force(record[-1][0]):.6e} N, run {record[-1][1]:.6e} N)")
    if not worst <= rel:
        fail(f"force-travel record differs from the static series solution by {worst:.3e} of max F, above {rel}")


def main():
    exe, scene, outdir = sys.argv[1:4]
    mode = sys.argv[4] if len(sys.argv) > 4 else ""
    shutil.rmtree(outdir, ignore_errors=True)
    with open(scene) as f:
        expects = re.findall(r"<!--\s*expect:\s*(.*?)\s*-->", f.read())
    if mode in ("--bad", "--stops") and not expects:
        fail("scene without '<!-- expect: ... -->'")
    if mode == "--stops":
        out = run_expecting(exe, scene, outdir, 3)
        s = check_outputs(outdir, status="stopped")
        for e in expects:
            if e not in out or e not in s.get("message", ""):
                fail(f"message (output and summary.json) does not contain {e!r}")
        if s["steps"] < 1:
            fail("no step before the stop was written")
    elif mode == "--bad":
        out = run_expecting(exe, scene, outdir, 2)
        for e in expects:
            if e not in out:
                fail(f"message does not contain {e!r}")
        if os.path.exists(outdir) and os.listdir(outdir):
            fail(f"a refused scene left output in {outdir}: {os.listdir(outdir)}")
    elif mode == "--ranks-agree":
        mpiexec = sys.argv[5]
        # Optional: TOL for the other columns (default 1e-12) and the rank counts compared with
        # 1 rank (default 2; e.g. 2,3,4).
        tol = float(sys.argv[7]) if len(sys.argv) > 7 else 1e-12
        counts = [int(n) for n in sys.argv[8].split(",")] if len(sys.argv) > 8 else [2]
        dirs = []
        for np in [1] + counts:
            d = f"{outdir}/np{np}"
            code, out = run([mpiexec, "-np", str(np), "--oversubscribe", exe, scene, "--output", d])
            if code != 0:
                print(out)
                fail(f"{np} rank(s): exit code {code}")
            check_outputs(d)
            dirs.append(d)
        force_tol = float(sys.argv[6]) if len(sys.argv) > 6 else 1e-12
        # Breakable bonds: which broke, when and how (bond_failures.csv) must agree too.
        # A striker: its record (striker.csv) too; a window that moves: when and where (window_changes.csv).
        failures = [n for n in ("bond_failures.csv", "striker.csv", "window_changes.csv") if os.path.exists(os.path.join(dirs[0], n))]
        # A coupled run's round-off is relative to the system's displacements and forces: where the
        # nodes barely move (a DE window that grows ahead of the wave keeps them at 1e-9 of the
        # grains' displacement), their columns are compared on the grains' scale.
        floors, energy_floors = {}, None
        tables = [n for n, _ in point_tables(dirs[0])]
        if "particles.csv" in tables and "nodes.csv" in tables:
            hp, rp = table(os.path.join(dirs[0], "particles.csv"))
            for group, node_group in ((("qx", "qy"), "u"), (("fx", "fy"), "fu")):
                floors[node_group] = max(abs(float(r[hp.index(n)])) for r in rp for n in group)
            # The parts of a coupled run's energy (kinetic_fe, overlap_de, ...) on the scale of its
            # mechanical energy, of which they are parts.
            he, re_ = table(os.path.join(dirs[0], "energy.csv"))
            energy_floors = {"*": max(abs(float(r[he.index("kinetic")])) + abs(float(r[he.index("potential")]))
                                      for r in re_)}
        for other in dirs[1:]:
            print(f"  1 rank against {other}:")
            for name in tables + ["energy.csv"] + failures:
                compare(os.path.join(dirs[0], name), os.path.join(other, name), tol, force_tol,
                        floors if name == "nodes.csv" else energy_floors if name == "energy.csv" and floors else None)
        # The same seed gives the same chain on any number of ranks: the same values, bit for bit.
        if os.path.exists(os.path.join(dirs[0], "realized_chain.csv")):
            with open(os.path.join(dirs[0], "realized_chain.csv"), "rb") as f, \
                    open(os.path.join(dirs[1], "realized_chain.csv"), "rb") as g:
                if f.read() != g.read():
                    fail("realized_chain.csv differs between 1 and 2 ranks")
            print("  realized_chain.csv: byte-identical on 1 and 2 ranks")
    else:
        launcher, extra, balance = (), (), None
        if mode == "--on-ranks":
            launcher = (sys.argv[6], "-np", sys.argv[5], "--oversubscribe")
        elif mode == "--refined":
            extra, balance = ("--set", sys.argv[5]), float(sys.argv[6])
        elif mode:
            fail(f"unknown mode {mode!r}")
        run_expecting(exe, scene, outdir, 0, launcher, extra)
        summary = check_outputs(outdir)
        if balance is not None:
            value = summary["max_relative_energy_error"]
            print(f"  check max_relative_energy_error = {value} < {balance} (refined: {sys.argv[5]})")
            if not value < balance:
                fail(f"max_relative_energy_error = {value} is not below {balance} with {sys.argv[5]}")
        # A scene of the repository carries no value its run ignores (issue 17, point 6).
        if summary.get("unused_parameters") != []:
            fail(f"summary.json unused_parameters = {summary.get('unused_parameters')!r}, expected []")
        with open(scene) as f:
            for key, bound in re.findall(r"<!--\s*check:\s*(\w+)\s*<\s*([0-9.eE+-]+)\s*-->", f.read()):
                value = summary[key]
                print(f"  check {key} = {value} < {bound}")
                if not value < float(bound):
                    fail(f"{key} = {value} is not below {bound}")
            f.seek(0)
            text = f.read()
            for key, expected, rel in re.findall(
                    r"<!--\s*check:\s*(\w+)\s*=\s*([0-9.eE+-]+)\s+within\s+([0-9.eE+-]+)\s*-->", text):
                value = summary[key]
                print(f"  check {key} = {value!r}, expected {expected} within {rel}")
                if not abs(value - float(expected)) <= float(rel) * abs(float(expected)):
                    fail(f"{key} = {value!r}, expected {expected} within {rel} relative")
            for key, expected in re.findall(r"<!--\s*check:\s*(\w+)\s+is\s+(.*?)\s*-->", text):
                print(f"  check {key} = {summary.get(key)!r}, expected {expected!r}")
                if summary.get(key) != expected:
                    fail(f"{key} = {summary.get(key)!r}, expected {expected!r}")
            for delta0 in re.findall(r"<!--\s*check:\s*weakest_bond_breaks_first\s+delta0\s*=\s*([0-9.eE+-]+)\s*-->",
                                     text):
                check_weakest_bond(outdir, float(delta0))
            number = r"([0-9.eE+-]+)"
            for cell, time, rel in re.findall(r"<!--\s*check:\s*first_failure\s+bond\s*=\s*(\d+)\s+at\s+time\s*=\s*" +
                                              number + r"\s+within\s+" + number + r"\s*-->", text):
                if balance is None:  # refined: the time is a reference at the scene's own step
                    check_first_failure(outdir, int(cell), float(time), float(rel))
            for quantity, expected, rel in re.findall(r"<!--\s*check:\s*striker\s+(\w+)\s*=\s*" + number +
                                                      r"\s+within\s+" + number + r"\s*-->", text):
                check_striker(outdir, quantity, float(expected), float(rel))
            for rel in re.findall(r"<!--\s*check:\s*static_indentation\s+within\s+" + number + r"\s*-->", text):
                check_static_indentation(scene, outdir, float(rel))
            f.seek(0)
            pattern = r"<!--\s*check:\s*(\w+\.csv)\s+id=(-?\d+)\s+(\w+)\s*=\s*([0-9.eE+-]+)\s+within\s+([0-9.eE+-]+)\s*-->"
            for name, pid, column, expected, rel in re.findall(pattern, f.read()):
                header, rows = table(os.path.join(outdir, name))
                last = [r for r in rows if r[0] == rows[-1][0]]
                row = last[int(pid)]
                got = float(row[header.index(column)])
                print(f"  check {name} point {row[header.index('id')]} {column} = {got:.6e}, expected {expected} within {rel}")
                if not abs(got - float(expected)) <= float(rel) * abs(float(expected)):
                    fail(f"{name} point {row[header.index('id')]} {column} = {got:.6e}, expected {expected} within {rel} relative")
    print("PASS")


if __name__ == "__main__":
    main()
