#!/usr/bin/python3
"""Command-line tests of `redyn mesh ...`: JSON report keys and values, CGNS output accepted by
cgnscheck, identical reports on 1 and 2 threads, and one clear error with a non-zero exit for
each kind of bad input; a diverging `redyn run` stops with the node, its coordinates and the
step, after writing the last good solution.

Usage: test_redyn_cli.py REDYN CGNSCHECK SHARED_MESHES CASE
"""
import json
import os
import subprocess
import sys
import tempfile

redyn, cgnscheck, shared, case = sys.argv[1:5]


def run(*args, threads=None):
    cmd = [redyn] + ([f"--threads={threads}"] if threads else []) + list(args)
    return subprocess.run(cmd, capture_output=True, text=True, timeout=300)


def fail(message):
    print(f"FAILED: {message}")
    sys.exit(1)


def check_json_report():
    r = run("mesh", "info", "naca(digits=0012,level=coarse)", "--json")
    if r.returncode != 0:
        fail(f"mesh info --json exited {r.returncode}: {r.stderr}")
    report = json.loads(r.stdout)
    for key in ("nodes", "edges", "elements", "patches", "volume", "max_closure_error"):
        if key not in report:
            fail(f"key {key} missing from {sorted(report)}")
    if set(report["patches"]) != {"wall", "farfield"}:
        fail(f"patches {report['patches']}")
    if set(report["elements"]) != {"quad", "tri"}:
        fail(f"elements {report['elements']}")
    if not report["max_closure_error"] <= 1e-12:
        fail(f"closure {report['max_closure_error']}")
    # Annulus between the airfoil and the r = 30 far-field polygon: close to pi 30^2 - 0.082.
    if not abs(report["volume"] - 3.14159265 * 900) < 0.01 * 3.14159265 * 900:
        fail(f"volume {report['volume']}")
    # A 3-D mesh and a shared file too.
    box = json.loads(run("mesh", "info", "box(type=mixed,nx=3,ny=3,nz=4)", "--json").stdout)
    if set(box["elements"]) != {"hex", "pyramid", "tet", "prism"} or abs(box["volume"] - 1) > 1e-12:
        fail(f"mixed box {box['elements']} volume {box['volume']}")
    wedge = json.loads(run("mesh", "info", f"{shared}/mesh_wedge_inv.su2", "--json").stdout)
    if wedge["nodes"] != 3750 or wedge["elements"] != {"quad": 3626}:
        fail(f"wedge {wedge['nodes']} {wedge['elements']}")


def check_threads_identical():
    spec = "box(type=mixed,nx=6,ny=5,nz=6)"
    one = run("mesh", "info", spec, "--json", threads=1)
    two = run("mesh", "info", spec, "--json", threads=2)
    if one.returncode or two.returncode or one.stdout != two.stdout:
        fail("mesh info differs between 1 and 2 threads")


def check_generate_passes_cgnscheck(tmp):
    for spec in ("naca(level=coarse)", "box(type=mixed,nx=3,ny=3,nz=4)", "capsule3d(level=coarse,segments=8)"):
        out = os.path.join(tmp, "mesh.cgns")
        r = run("mesh", "generate", spec, "-o", out)
        if r.returncode != 0:
            fail(f"generate {spec}: {r.stderr}")
        if cgnscheck:
            c = subprocess.run([cgnscheck, out], capture_output=True, text=True, timeout=120)
            if c.returncode != 0 or "ERROR" in c.stdout + c.stderr:
                fail(f"cgnscheck on {spec}: {c.stdout}{c.stderr}")
        back = json.loads(run("mesh", "info", out, "--json").stdout)
        direct = json.loads(run("mesh", "info", spec, "--json").stdout)
        if back["nodes"] != direct["nodes"] or back["elements"] != direct["elements"] or \
                back["patches"] != direct["patches"]:
            fail(f"{spec}: written file reads back differently")


def check_bad_inputs(tmp):
    def write(name, text):
        path = os.path.join(tmp, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    inverted = write("inverted.su2", "NDIME= 2\nNELEM= 2\n5 0 1 2 0\n5 1 2 3 1\nNPOIN= 4\n"
                     "0 0 0\n1 0 1\n0 1 2\n1 1 3\nNMARK= 0\n")
    truncated = write("truncated.su2", "NDIME= 2\nNELEM= 2\n5 0 1 2 0\n")
    stray_face = write("stray.su2", "NDIME= 2\nNELEM= 1\n5 0 1 2 0\nNPOIN= 4\n0 0 0\n1 0 1\n"
                       "0 1 2\n5 5 3\nNMARK= 1\nMARKER_TAG= wall\nMARKER_ELEMS= 1\n3 2 3\n")
    garbage = write("garbage.cgns", "this is not an HDF5 file\n")
    cases = [
        (["mesh", "info", os.path.join(tmp, "missing.su2")], ["missing.su2"]),
        (["mesh", "info", truncated], ["truncated.su2"]),
        (["mesh", "info", inverted], ["inverted.su2", "element 1", "inverted"]),
        (["mesh", "info", stray_face], ["stray.su2", "wall", "not a face of any element"]),
        (["mesh", "info", garbage], ["garbage.cgns"]),
        (["mesh", "info", "box(nx=abc)"], ["nx"]),
        (["mesh", "info", "naca(digits=12345)"], ["digits"]),
        (["mesh", "info", "wing(span=3)"], ["wing"]),
        (["mesh", "generate", "box(nx=2,ny=2,nz=2,colour=red)", "-o", os.path.join(tmp, "x.cgns")], ["colour"]),
    ]
    for args, needles in cases:
        r = run(*args)
        if r.returncode <= 0:
            fail(f"{args}: exit {r.returncode} (expected a non-zero exit, not a signal)")
        lines = [l for l in r.stderr.splitlines() if l.strip()]
        if len(lines) != 1 or not lines[0].startswith("redyn: error:"):
            fail(f"{args}: expected one error line, got {r.stderr!r}")
        for n in needles:
            if n not in lines[0]:
                fail(f"{args}: '{n}' not in {lines[0]!r}")


def require_needles(line, needles):
    """Every needle is a substring of `line`."""
    for needle in needles:
        if needle not in line:
            fail(f"'{needle}' not in {line!r}")


def failing_run(case, out, threads):
    """Runs `case` into `out`; it must exit 1 with one line on stderr, which is returned."""
    r = run("run", case, "-o", out, threads=threads)
    lines = [l for l in r.stderr.splitlines() if l.strip()]
    if r.returncode != 1 or len(lines) != 1:
        fail(f"{os.path.basename(case)}: exit {r.returncode}, stderr {r.stderr!r} (exit 1, one line)")
    return lines[0]


def check_divergence(tmp):
    """Sod's shock tube at CFL 10 without a limiter blows up within a few explicit steps: the run
    must end with exit 1 and one error line naming the step, the node and its coordinates, with
    summary.json saying "diverged" and a solution.cgns (the last good state) that cgnscheck
    accepts and that holds only finite, positive densities and pressures."""
    import h5py
    import numpy as np
    case = os.path.join(tmp, "diverging.yaml")
    with open(case, "w") as f:
        f.write("""name: diverging
mesh: "rectangle(x0=0,x1=1,y0=0,y1=0.0025,nx=400,ny=1,type=quad)"
freestream: {mach: 0, density: 1, pressure: 1}
initial: {type: riemann, axis: x, position: 0.5, left: {density: 1, velocity: [0, 0], pressure: 1},
          right: {density: 0.125, velocity: [0, 0], pressure: 0.1}}
boundaries: {xmin: {type: slip_wall}, xmax: {type: slip_wall}, ymin: {type: symmetry},
             ymax: {type: symmetry}}
numerics: {flux: hllc, order: 2, gradient: least_squares, limiter: none}
time: {mode: unsteady, cfl: 10, end_time: 0.2, max_steps: 1000}
output: {progress: never}
""")
    out = os.path.join(tmp, "diverging")
    line = failing_run(case, out, threads=1)
    require_needles(line, ("redyn: error:", "diverging.yaml: step ", "non-physical state",
                           "at node ", "(x = ", "last good solution is in"))
    with open(os.path.join(out, "summary.json")) as f:
        if json.load(f)["stop_reason"] != "diverged":
            fail("summary.json stop_reason is not 'diverged'")
    solution = os.path.join(out, "solution.cgns")
    c = subprocess.run([cgnscheck, solution], capture_output=True, text=True, timeout=120)
    if c.returncode != 0 or "ERROR" in c.stdout:
        fail(f"cgnscheck on the last good solution: {c.stdout[-600:]}")
    with h5py.File(solution, "r") as f:
        base = next(v for k, v in f.items() if isinstance(v, h5py.Group))
        zone = next(v for k, v in base.items() if isinstance(v, h5py.Group) and "GridCoordinates" in v)
        fields = next(v for k, v in zone.items() if isinstance(v, h5py.Group) and "Density" in v)
        for name in ("Density", "Pressure"):
            values = np.array(fields[name][" data"])
            if not (np.isfinite(values).all() and (values > 0).all()):
                fail(f"the last good solution's {name} is not finite and positive")


def ramp_chimera_case(tmp, name, time):
    """Writes tmp/name.yaml: the Mach 20 ramp on two grids (eq. (1), first order), with the
    given time settings; returns its path."""
    case = os.path.join(tmp, f"{name}.yaml")
    with open(case, "w") as f:
        f.write(f"name: {name}\n" + """grids:
  - name: upstream
    mesh: "ramp(length=1,height=0.8,ramp_start=0.3,angle=40,nx=40,ny=30,type=quad,x_end=0.6)"
    boundaries: {inflow: {type: supersonic_inflow}, wall: {type: slip_wall},
                 symmetry: {type: supersonic_outflow}}
  - name: downstream
    mesh: "ramp(length=1,height=0.8,ramp_start=0.3,angle=40,nx=40,ny=25,type=quad,x_begin=0.6)"
    boundaries: {outflow: {type: supersonic_outflow}, wall: {type: slip_wall},
                 symmetry: {type: supersonic_outflow}}
chimera:
  interfaces:
    - {name: cut, a: {grid: upstream, patch: interface}, b: {grid: downstream, patch: interface},
       coupling: extrapolation}
freestream: {mach: 20, alpha_deg: 0}
numerics: {flux: ausm+up, order: 1}
""" + f"time: {time}\noutput: {{progress: never}}\n")
    return case


def check_diverged_alike(case, tmp, name, needles):
    """`case` stops as diverged before step 100 on 1 and 2 threads alike: exit 1, one error
    line holding every needle, stop reason `diverged` and a last good solution."""
    messages = []
    for threads in (1, 2):
        out = os.path.join(tmp, f"{name}{threads}")
        line = failing_run(case, out, threads=threads)
        require_needles(line, needles)
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
        if summary["stop_reason"] != "diverged" or summary["iterations"] >= 100:
            fail(f"stop reason {summary['stop_reason']!r} after {summary['iterations']} steps")
        if not os.path.exists(os.path.join(out, "solution.cgns")):
            fail("no last good solution.cgns")
        messages.append(line.replace(out, "OUT"))
    if messages[0] != messages[1]:
        fail(f"1 and 2 threads stop differently: {messages}")


def check_residual_growth(tmp):
    """A steady implicit iteration beyond the CFL its Jacobian bounds (coarse NACA 0012, M 0.5,
    second order, CFL 200 from the first step) blows up with every state physical: its density
    residual rises from 112 to about 925 (0.92 orders; 7500 with `implicit_jacobian:
    matrix_free`) and stays there. Without the check it runs to max_steps and exits 0 (unless
    the state-growth check stops it: at step 79 a far-field node's density or energy is 1170 x
    the free stream's, so that check is set out of reach here); with
    time.divergence_orders 0.5 it must stop as diverged with exit 1,
    one error line naming the rise and the node with the largest residual, on 1 and 2 threads
    alike, and leave a last good solution. On several grids the message names the grid."""
    case = os.path.join(tmp, "growing.yaml")
    with open(case, "w") as f:
        f.write("""name: growing
mesh: "naca(digits=0012,level=coarse)"
freestream: {mach: 0.5, alpha_deg: 1.25}
boundaries: {wall: {type: slip_wall}, farfield: {type: farfield}}
numerics: {flux: roe, order: 2, gradient: green_gauss, limiter: none}
time: {mode: steady, scheme: implicit, implicit_sweeps: 4, cfl: 200, max_steps: 100,
       residual_drop_orders: 12, divergence_orders: 0.5,
       divergence_growth_factor: 1e9}
output: {progress: never}
""")
    check_diverged_alike(case, tmp, "growing",
                         ("redyn: error:", "growing.yaml: step ", "density residual rose",
                          "time.divergence_orders 0.5", "the largest is at node ", "(x = ",
                          "last good solution is in"))
    # Chimera: the message names the grid. A Mach 20 ramp on two grids (eq. (1)) whose density
    # residual rises from its first step to the second: with a threshold of 1e-6 orders the
    # run stops at step 2, naming the downstream grid's outflow corner.
    case = ramp_chimera_case(tmp, "growing_chimera",
                             "{mode: steady, cfl: 0.8, max_steps: 30, divergence_orders: 0.000001}")
    line = failing_run(case, os.path.join(tmp, "growing_chimera"), threads=1)
    require_needles(line, ("growing_chimera.yaml: step 2: ", "density residual rose",
                           "the largest is at grid downstream, node ", "(x = 1.000000"))



def check_state_growth(tmp):
    """time.divergence_growth_factor stops every run (time-accurate ones too, whose residual is
    not checked) whose density or total energy outgrows the initial state's largest. Behind the
    Mach 20 ramp's shock density and energy are about 5.6 and 5.3 times the free stream's: with
    the factor 2 a time-accurate run stops within a few steps, exit 1, one error line naming
    the growth, the references and the node, the same on 1 and 2 threads, and leaves a last
    good solution; with the default (1000) the same flow runs (case.ramp_m20). On several grids
    the message names the grid."""
    case = os.path.join(tmp, "growing_state.yaml")
    with open(case, "w") as f:
        f.write("""name: growing_state
mesh: "ramp(length=1,height=0.8,ramp_start=0.3,angle=40,nx=40,ny=30,type=quad)"
freestream: {mach: 20, alpha_deg: 0}
boundaries: {inflow: {type: supersonic_inflow}, outflow: {type: supersonic_outflow},
             wall: {type: slip_wall}, symmetry: {type: supersonic_outflow}}
numerics: {flux: ausm+up, order: 1}
time: {mode: unsteady, cfl: 0.8, end_time: 1, max_steps: 1000, divergence_growth_factor: 2}
output: {progress: never}
""")
    check_diverged_alike(case, tmp, "growing_state",
                         ("redyn: error:", "growing_state.yaml: step ",
                          "the density or total energy at node ", "(x = ",
                          " x the initial state's largest (density 1, energy 201.8;",
                          "time.divergence_growth_factor 2)", "last good solution is in"))
    # Chimera: the same flow on two grids.
    case = ramp_chimera_case(tmp, "growing_state_chimera",
                             "{mode: steady, cfl: 0.8, max_steps: 100, divergence_growth_factor: 2}")
    line = failing_run(case, os.path.join(tmp, "growing_state_chimera"), threads=1)
    require_needles(line, ("growing_state_chimera.yaml: step ",
                           "the density or total energy at grid ", ", node ",
                           "time.divergence_growth_factor 2)"))


with tempfile.TemporaryDirectory() as tmp:
    {"json_report": check_json_report,
     "divergence": lambda: check_divergence(tmp),
     "residual_growth": lambda: check_residual_growth(tmp),
     "state_growth": lambda: check_state_growth(tmp),
     "threads_identical": check_threads_identical,
     "generate_cgnscheck": lambda: check_generate_passes_cgnscheck(tmp),
     "bad_inputs": lambda: check_bad_inputs(tmp)}[case]()
print(f"{case}: passed")
