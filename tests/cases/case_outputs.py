"""Reads what `redyn run` wrote (summary.json, history.csv, surface.csv, solution.cgns) for the
case tests. solution.cgns is CGNS/HDF5: read with h5py (Debian python3-h5py)."""
import csv
import json
import os
import subprocess

import h5py
import numpy as np


def run_case(redyn, case_file, out_dir, threads=None, extra=()):
    cmd = [redyn] + ([f"--threads={threads}"] if threads else []) + ["run", case_file, "-o", out_dir]
    r = subprocess.run(cmd + list(extra), capture_output=True, text=True, timeout=3000)
    if r.returncode != 0:
        raise AssertionError(f"{' '.join(cmd)} exited {r.returncode}:\n{r.stdout}\n{r.stderr}")
    return r


def run_cases_concurrently(redyn, runs):
    """Runs several (case_file, out_dir) pairs at once, one thread each (the cores of a 2-core CI
    machine); raises AssertionError naming the first that failed."""
    processes = []
    for case_file, out_dir in runs:
        cmd = [redyn, "--threads=1", "run", case_file, "-o", out_dir]
        processes.append((cmd, subprocess.Popen(cmd, stdout=subprocess.PIPE,
                                                stderr=subprocess.STDOUT, text=True)))
    failures = []
    for cmd, p in processes:
        out, _ = p.communicate(timeout=3000)
        if p.returncode != 0:
            failures.append(f"{' '.join(cmd)} exited {p.returncode}:\n{out}")
    if failures:
        raise AssertionError("\n".join(failures))


def summary(out_dir):
    with open(os.path.join(out_dir, "summary.json")) as f:
        return json.load(f)


def history(out_dir):
    with open(os.path.join(out_dir, "history.csv")) as f:
        return list(csv.DictReader(f))


def surface(out_dir):
    with open(os.path.join(out_dir, "surface.csv")) as f:
        return list(csv.DictReader(f))


def solution(out_dir):
    """Node coordinates and fields of the (single) zone: dict name -> numpy array."""
    with h5py.File(os.path.join(out_dir, "solution.cgns"), "r") as f:
        base = next(v for k, v in f.items() if isinstance(v, h5py.Group))
        zone = next(v for k, v in base.items() if isinstance(v, h5py.Group))
        out = {}
        for name, node in zone["GridCoordinates"].items():
            out[name] = np.array(node[" data"])
        solution_node = next(v for k, v in zone.items()
                             if isinstance(v, h5py.Group) and "Density" in v)
        for name, node in solution_node.items():
            if isinstance(node, h5py.Group) and " data" in node:
                out[name] = np.array(node[" data"])
        return out


def solution_zones(out_dir):
    """Every zone of solution.cgns (a Chimera case writes one per grid, named after it, at its
    current position): dict zone name -> dict field name -> numpy array."""
    zones = {}
    with h5py.File(os.path.join(out_dir, "solution.cgns"), "r") as f:
        base = next(v for k, v in f.items() if isinstance(v, h5py.Group))
        for zone_name, zone in base.items():
            if not isinstance(zone, h5py.Group) or "GridCoordinates" not in zone:
                continue
            out = {}
            for name, node in zone["GridCoordinates"].items():
                out[name] = np.array(node[" data"])
            solution_node = next(v for k, v in zone.items()
                                 if isinstance(v, h5py.Group) and "Density" in v)
            for name, node in solution_node.items():
                if isinstance(node, h5py.Group) and " data" in node:
                    out[name] = np.array(node[" data"])
            zones[zone_name] = out
    return zones


def solution_frames(out_dir):
    """A moving-grid solution.cgns (CGNS time series): list of (time, dict name -> array) per
    frame, coordinates from GridCoordinates_i and fields from FlowSolution_i."""
    frames = []
    with h5py.File(os.path.join(out_dir, "solution.cgns"), "r") as f:
        base = next(v for k, v in f.items() if isinstance(v, h5py.Group))
        zone = next(v for k, v in base.items() if isinstance(v, h5py.Group) and "ZoneIterativeData" in v)
        times = np.array(base["BaseIterativeData"]["TimeValues"][" data"])
        for i, t in enumerate(times):
            out = {}
            for name, node in zone[f"GridCoordinates_{i + 1:04d}"].items():
                if isinstance(node, h5py.Group) and " data" in node:
                    out[name] = np.array(node[" data"])
            for name, node in zone[f"FlowSolution_{i + 1:04d}"].items():
                if isinstance(node, h5py.Group) and " data" in node:
                    out[name] = np.array(node[" data"])
            frames.append((float(t), out))
    return frames


def cgnscheck(path):
    """Runs cgnscheck on a file if it is installed: (ran, ok, output)."""
    import shutil
    exe = shutil.which("cgnscheck")
    if not exe:
        return False, True, "cgnscheck not found"
    r = subprocess.run([exe, path], capture_output=True, text=True, timeout=600)
    ok = r.returncode == 0 and "error" not in r.stdout.lower() and "checking complete" in r.stdout
    return True, ok, r.stdout
