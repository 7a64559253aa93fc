#!/usr/bin/python3
"""Share of a Chimera run spent in the Chimera layer (summary.json chimera.fraction_of_run and,
against the grids' residual evaluations, chimera.fraction_of_residual:
overlap updates after every motion, eq. (1) / sliding and closure fluxes / fringe
interpolation after every update) for the rotating_freestream_* cases (inner grid pitching
every stage) at 1, 2 and 4 times the resolution in each direction, and for the fixed
vortex_chimera_* cases. Not a test; prints one line per run.

Usage: perf/chimera_fraction.py [build-dir] [threads]
"""
import json
import os
import re
import subprocess
import sys
import tempfile

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
build = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build")
threads = sys.argv[2] if len(sys.argv) > 2 else "1"
redyn = os.path.join(build, "apps", "redyn")


def scaled(text, factor):
    """Every surface_cells/normal_cells/nx/ny count times `factor`, first_cell_height over it,
    100 steps."""
    def times(m):
        return f"{m.group(1)}={int(m.group(2)) * factor}"
    text = re.sub(r"\b(surface_cells|normal_cells|quad_layers|nx|ny)=(\d+)", times, text)
    text = re.sub(r"first_cell_height=([0-9.]+)",
                  lambda m: f"first_cell_height={float(m.group(1)) / factor:g}", text)
    return re.sub(r"max_steps: \d+", "max_steps: 100", text)


def run(case, factor, tmp):
    with open(os.path.join(root, "cases", case + ".yaml")) as f:
        text = scaled(f.read(), factor)
    path = os.path.join(tmp, f"{case}_{factor}.yaml")
    with open(path, "w") as f:
        f.write(text)
    out = os.path.join(tmp, f"{case}_{factor}")
    subprocess.run([redyn, f"--threads={threads}", "run", path, "-o", out], check=True,
                   capture_output=True, text=True)
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    c = s["chimera"]
    entries = sum(i.get("entries_a", 0) + i.get("entries_b", 0) for i in c.get("interfaces", []))
    receivers = sum(o.get("receivers", 0) for o in c.get("overset", []))
    print(f"{case:40s} x{factor}  {s['nodes']:7d} nodes  {entries:5d} interface entries  "
          f"{receivers:5d} receivers  {s['iterations']:4d} steps  {s['wall_seconds']:7.2f} s  "
          f"Chimera {c['seconds']:6.3f} s = {100 * c['fraction_of_run']:5.2f}% of the run, "
          f"{100 * c['fraction_of_residual']:5.2f}% of the residual time", flush=True)


def build_commit(build_dir):
    """The commit of the source tree that `build_dir` was configured from (its CMakeCache.txt),
    not of this script's checkout: the two differ when another checkout's build is measured."""
    source = root
    try:
        with open(os.path.join(build_dir, "CMakeCache.txt")) as f:
            for line in f:
                if line.startswith("CMAKE_HOME_DIRECTORY:INTERNAL="):
                    source = line.split("=", 1)[1].strip()
    except OSError:
        pass
    commit = subprocess.run(["git", "-C", source, "rev-parse", "--short", "HEAD"],
                            capture_output=True, text=True).stdout.strip()
    return f"{commit} ({source})"


print(f"# {build_commit(build)}, {threads} thread(s), load {os.getloadavg()[0]:.2f}")
with tempfile.TemporaryDirectory() as tmp:
    for case in ("rotating_freestream_extrapolation", "rotating_freestream_conservative",
                 "rotating_freestream_classical"):
        for factor in (1, 2, 4):
            run(case, factor, tmp)
    for case in ("vortex_chimera_extrapolation", "vortex_chimera_conservative",
                 "vortex_chimera_classical"):
        for factor in (1, 4):
            run(case, factor, tmp)
