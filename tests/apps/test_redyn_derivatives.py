#!/usr/bin/python3
"""Command-line tests of `redyn derivatives` and `redyn plot`: documented keys and values of
derivatives.json on synthetic histories built from known derivatives (pitch, plunge, pitch +
plunge, free oscillation), forced yaw against forced pitch of a body of revolution, motion
parameters from a case.resolved.yaml beside the history, one
clear error with exit 1 for each kind of bad input, and valid PNG figures.

Usage: test_redyn_derivatives.py REDYN CASE
"""
import json
import math
import os
import subprocess
import sys
import tempfile

redyn, case = sys.argv[1:3]

# Known derivatives of the synthetic coefficients (per radian, rates per q L / (2 V)).
CM = dict(c0=0.01, alpha=-0.35, q=-2.1, alphadot=-0.6)
CN = dict(c0=0.12, alpha=2.4, q=3.3, alphadot=1.1)
CA = dict(c0=0.9, alpha=0.05, q=0.2, alphadot=-0.07)
OMEGA, L, V = 0.12, 2.0, 0.8  # k = 0.15


def run(*args):
    return subprocess.run([redyn] + list(args), capture_output=True, text=True, timeout=600)


def fail(message):
    print(f"FAILED: {message}")
    sys.exit(1)


def write_history(path, kind, amplitude, periods=3, per_period=120, mean_deg=5.0, moment="CM"):
    """pitch: amplitude in degrees; plunge: amplitude H in length units."""
    period = 2 * math.pi / OMEGA
    with open(path, "w") as f:
        f.write(f"step,time,CL,CD,{moment},alpha_deg,y\n")
        for i in range(periods * per_period + 1):
            t = 0.5 + i * period / per_period
            th = OMEGA * t
            if kind == "pitch":
                a = math.radians(amplitude)
                da, ad, q, y = a * math.sin(th), a * OMEGA * math.cos(th), a * OMEGA * math.cos(th), 0.0
                att = math.radians(mean_deg) + da
            else:
                y = amplitude * math.sin(th)
                da = -amplitude * OMEGA * math.cos(th) / V
                ad = amplitude * OMEGA ** 2 * math.sin(th) / V
                q, att = 0.0, math.radians(mean_deg)

            def c(m):
                return m["c0"] + m["alpha"] * da + (m["q"] * q + m["alphadot"] * ad) * L / (2 * V)
            cn, ca = c(CN), c(CA)
            cl = cn * math.cos(att) - ca * math.sin(att)
            cd = cn * math.sin(att) + ca * math.cos(att)
            f.write(f"{i},{t!r},{cl!r},{cd!r},{c(CM)!r},{math.degrees(att)!r},{y!r}\n")


def close(got, want, name, tol=1e-9):
    if got is None or abs(got - want) > tol * max(1.0, abs(want)):
        fail(f"{name} = {got}, expected {want}")


def check_pitch(tmp):
    h = os.path.join(tmp, "history.csv")
    write_history(h, "pitch", 1.0)
    out = os.path.join(tmp, "d.json")
    r = run("derivatives", h, "--omega", str(OMEGA), "--speed", str(V), "--reference-length",
            str(L), "--amplitude", "1", "--mean", "5", "-o", out)
    if r.returncode != 0:
        fail(f"derivatives exited {r.returncode}: {r.stderr}")
    d = json.load(open(out))
    for key in ("motion", "k", "omega", "Cm_alpha", "Cm_q_plus_Cm_alphadot", "CN_alpha",
                "CN_q_plus_CN_alphadot", "CA_alpha", "CA_q_plus_CA_alphadot", "CL_alpha",
                "CL_q_plus_CL_alphadot", "harmonics", "normalisation", "periods_used",
                "periodic", "periodic_change", "nonlinearity", "runs"):
        if key not in d:
            fail(f"key {key} missing from {sorted(d)}")
    if d["motion"] != "pitch" or d["periods_used"] != 3 or d["periodic"] is not True:
        fail(f"motion {d['motion']} periods {d['periods_used']} periodic {d['periodic']}")
    close(d["k"], 0.15, "k", 1e-14)
    close(d["Cm_alpha"], CM["alpha"], "Cm_alpha")
    close(d["Cm_q_plus_Cm_alphadot"], CM["q"] + CM["alphadot"], "Cm_q_plus_Cm_alphadot")
    close(d["CN_alpha"], CN["alpha"], "CN_alpha")
    close(d["CN_q_plus_CN_alphadot"], CN["q"] + CN["alphadot"], "CN_q_plus_CN_alphadot")
    close(d["CA_alpha"], CA["alpha"], "CA_alpha")
    # The documented harmonic form: C_alpha = b1 / A, D = a1 / (A k) for sine motion (t = 0:
    # phase 0), here with the Cm harmonics written out.
    h1 = d["harmonics"]["Cm"]["harmonics"][0]
    a = math.radians(1.0)
    close(h1["sine"] / a, d["Cm_alpha"], "b1/A")
    close(h1["cosine"] / (a * 0.15), d["Cm_q_plus_Cm_alphadot"], "a1/(A k)")
    if len(d["harmonics"]["Cm"]["harmonics"]) != 3 or d["harmonics"]["Cm"]["source"] != "CM":
        fail(f"harmonics {d['harmonics']['Cm']}")
    close(d["harmonics"]["Cm"]["offset"], CM["c0"], "Cm offset")
    if not d["nonlinearity"]["Cm"]["A2_over_A1"] < 1e-12:
        fail(f"nonlinearity {d['nonlinearity']['Cm']}")
    # --json prints the same document; k, L and V from a case.resolved.yaml beside the history;
    # amplitude measured from alpha_deg.
    with open(os.path.join(tmp, "case.resolved.yaml"), "w") as f:
        f.write("name: synthetic\ngas: {gamma: 1.4}\n"
                "freestream: {mach: 0.8, alpha_deg: 5, density: 1, pressure: 0.7142857142857143}\n"
                "loads: {reference_length: 2}\n")
    r = run("derivatives", h, "--k", "0.15", "--json")
    if r.returncode != 0:
        fail(f"derivatives --json with the case file exited {r.returncode}: {r.stderr}")
    j = json.loads(r.stdout)
    close(j["omega"], OMEGA, "omega from k and the case", 1e-12)
    close(j["Cm_q_plus_Cm_alphadot"], CM["q"] + CM["alphadot"], "damping via the case")
    if j["runs"][0]["dalpha_reference"] != "alpha_deg":
        fail(f"reference {j['runs'][0]['dalpha_reference']}")
    if not os.path.exists(os.path.join(tmp, "derivatives.json")):
        fail("derivatives.json not written beside the history by default")


def check_pitch_plunge(tmp):
    p = os.path.join(tmp, "pitch.csv")
    h = os.path.join(tmp, "plunge.csv")
    write_history(p, "pitch", 1.0, moment="Cm")
    write_history(h, "plunge", 0.05, periods=4, per_period=90, moment="Cm")
    out = os.path.join(tmp, "pair.json")
    r = run("derivatives", p, h, "--motion", "pitch_plunge", "--omega", str(OMEGA), "--speed",
            str(V), "--reference-length", str(L), "--amplitude", "1", "--mean", "5",
            "--plunge-amplitude", "0.05", "-o", out)
    if r.returncode != 0:
        fail(f"pitch_plunge exited {r.returncode}: {r.stderr}")
    d = json.load(open(out))
    for name, m in (("Cm", CM), ("CN", CN), ("CA", CA)):
        close(d[f"{name}_q"], m["q"], f"{name}_q")
        close(d[f"{name}_alphadot"], m["alphadot"], f"{name}_alphadot")
        close(d[f"{name}_alpha_plunge"], m["alpha"], f"{name}_alpha_plunge")
    if [x["motion"] for x in d["runs"]] != ["pitch", "plunge"]:
        fail(f"runs {d['runs']}")
    # The plunge alone.
    r = run("derivatives", h, "--motion", "plunge", "--omega", str(OMEGA), "--speed", str(V),
            "--reference-length", str(L), "--mean", "5", "--json", "-o", out)
    j = json.loads(r.stdout)
    close(j["Cm_alphadot"], CM["alphadot"], "plunge Cm_alphadot (H measured from y)")


def check_free(tmp):
    h = os.path.join(tmp, "free.csv")
    zeta, wn = 0.05, 0.3
    wd = wn * math.sqrt(1 - zeta ** 2)
    with open(h, "w") as f:
        f.write("step,time,alpha_deg,q\n")
        for i in range(3000):
            t = i * 0.04  # 120 time units: 5.7 periods
            f.write(f"{i},{t!r},{2 + 3 * math.exp(-zeta * wn * t) * math.cos(wd * t + 0.4)!r},0\n")
    out = os.path.join(tmp, "free.json")
    # Model parameters chosen so that the linear model gives Cm_alpha = -I wn^2 / (q S l).
    inertia, q, s, l = 2.0, 0.5, 1.5, 1.2
    r = run("derivatives", h, "--motion", "free", "--inertia", str(inertia), "--dynamic-pressure",
            str(q), "--reference-area", str(s), "--reference-length", str(l), "--speed", "0.9",
            "-o", out)
    if r.returncode != 0:
        fail(f"free exited {r.returncode}: {r.stderr}")
    d = json.load(open(out))
    close(d["zeta"], zeta, "zeta", 1e-6)
    close(d["omega_n"], wn, "omega_n", 1e-6)
    close(d["Cm_alpha"], -inertia * wn ** 2 / (q * s * l), "free Cm_alpha", 1e-6)
    close(d["Cm_q_plus_Cm_alphadot"], -4 * 0.9 * inertia * wn * zeta / (q * s * l * l),
          "free damping", 1e-6)
    if len(d["amplitude_decrement"]) < 5 or "text" not in d["model"]:
        fail(f"free report {sorted(d)}")


def check_bad_inputs(tmp):
    def write(name, text):
        path = os.path.join(tmp, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    good = os.path.join(tmp, "good.csv")
    write_history(good, "pitch", 1.0)
    bad_number = write("bad_number.csv", "step,time,CM\n0,0.0,0.1\n1,0.5,x7\n")
    ragged = write("ragged.csv", "step,time,CM\n0,0.0,0.1\n1,0.5\n")
    no_time = write("no_time.csv", "step,CM\n0,0.1\n1,0.2\n")
    freq = ["--omega", str(OMEGA), "--speed", str(V), "--reference-length", str(L)]
    cases = [
        (["derivatives", bad_number] + freq, ["bad_number.csv:3", "column 3", "'CM'", "x7"]),
        (["derivatives", ragged] + freq, ["ragged.csv:3", "2 values for 3 header columns"]),
        (["derivatives", no_time] + freq, ["no_time.csv", "no column 'time'"]),
        (["derivatives", os.path.join(tmp, "missing.csv")] + freq, ["missing.csv", "cannot read"]),
        (["derivatives", good] + freq + ["--amplitude", "1", "--skip-periods", "3"],
         ["good.csv", "periods"]),
        (["derivatives", good, "--no-case"], ["--omega or --k"]),
        (["derivatives", good, "--motion", "pitch_plunge"] + freq, ["2 history"]),
        (["derivatives", good, "--motion", "free", "--column", "theta_deg"],
         ["good.csv", "no column 'theta_deg'"]),
        (["plot", "hysteresis", bad_number, "-o", os.path.join(tmp, "x.png")],
         ["bad_number.csv:3", "x7"]),
        (["plot", "history", good, "--columns", "CL,nope", "-o", os.path.join(tmp, "x.png")],
         ["no column 'nope'"]),
        (["plot", "sweep", good, "--x", "mach", "--y", "Cm_alpha", "-o", os.path.join(tmp, "x.png")],
         ["no column 'mach'"]),
        (["plot", "bogus"], ["plot", "bogus"]),
    ]
    for args, needles in cases:
        r = run(*args)
        if r.returncode != 1:
            fail(f"{args}: exit {r.returncode} (expected 1): {r.stderr}")
        lines = [l for l in r.stderr.splitlines() if l.strip()]
        if len(lines) != 1 or not lines[0].startswith("redyn: error:"):
            fail(f"{args}: expected one error line, got {r.stderr!r}")
        for n in needles:
            if n not in lines[0]:
                fail(f"{args}: '{n}' not in {lines[0]!r}")
    if os.path.exists(os.path.join(tmp, "x.png")):
        fail("a failed plot left a file behind")


def check_png(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail(f"{path}: not a PNG")
    if len(data) < 5000:
        fail(f"{path}: {len(data)} bytes, too small for a figure")
    # IHDR: width and height of a real figure.
    width, height = int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")
    if width < 300 or height < 200:
        fail(f"{path}: {width} x {height}")


def check_plot(tmp):
    h = os.path.join(tmp, "history.csv")
    write_history(h, "pitch", 1.0)
    sweep = os.path.join(tmp, "derivatives.csv")
    with open(sweep, "w") as f:
        f.write("case,mach,k,Cm_alpha,Cm_q_plus_Cm_alphadot\n")
        for k in (0.05, 0.1):
            for m in (2, 5, 10, 20):
                f.write(f"c{m}_{k},{m},{k},{-0.5 / m},{-1.0 / m - k}\n")
    for args in (["hysteresis", h, "--coefficient", "CM"],
                 ["history", h, "--columns", "CL,CM,alpha_deg"],
                 ["sweep", sweep, "--x", "mach", "--y", "Cm_alpha,Cm_q_plus_Cm_alphadot",
                  "--group", "k"]):
        out = os.path.join(tmp, f"{args[0]}.png")
        r = run("plot", *args, "-o", out)
        if r.returncode != 0:
            fail(f"plot {args}: exit {r.returncode}: {r.stderr}")
        check_png(out)
        leftovers = [n for n in os.listdir(tmp) if ".tmp-" in n]
        if leftovers:
            fail(f"temporary files left: {leftovers}")


def periodic_case(path, tolerance, periods_cap):
    """A small first-order NACA 0012 pitching 2 deg at k = 0.1, M 0.5 (omega 0.1), 32 dual-time
    steps per period, with motion.periodicity and time.end_time = periods_cap periods."""
    period = 2 * math.pi / 0.1
    with open(path, "w") as f:
        f.write(f"""name: periodic
mesh: "naca(digits=0012,surface_cells=48,normal_cells=16,quad_layers=3,first_cell_height=0.02,growth_ratio=1.3)"
freestream: {{mach: 0.5, alpha_deg: 0}}
boundaries: {{wall: {{type: slip_wall}}, farfield: {{type: farfield}}}}
numerics: {{flux: roe, order: 1}}
time: {{mode: unsteady, unsteady_scheme: dual_time, time_step: {period / 32!r}, inner_iterations: 20,
        inner_tolerance: 2.5, inner_cfl: 100, end_time: {periods_cap * period!r}, max_steps: 100000}}
loads: {{patches: [wall], reference_area: 1, reference_length: 1, moment_point: [0.25, 0, 0]}}
motion: {{kind: pitch, k: 0.1, amplitude_deg: 2, periodicity: {{tolerance: {tolerance!r}, startup_periods: 1, analysis_periods: 2}}}}
output: {{history_interval: 1, solution_interval: 0, surface: false, progress: never}}
""")


def period_change(history, n_per, periods):
    """The periodic change between periods `periods` - 1 and `periods` (1-based) as
    dynamics/harmonic_analysis.hpp and forced_oscillation.hpp define it: per coefficient (CM,
    CL, CD, and CN, CA from CL, CD and alpha_deg), the largest change of the offset or a
    harmonic part relative to the later period's first-harmonic amplitude (or 1e-3 |offset|);
    the largest over the coefficients whose first harmonic is at least 1% of the largest one.
    Trapezoid-weighted summation formulas over the uniform samples of [(p - 1) T, p T]."""
    def signal(r, name):
        a = math.radians(float(r["alpha_deg"]))
        cl, cd = float(r["CL"]), float(r["CD"])
        return {"CM": float(r["CM"]), "CL": cl, "CD": cd, "CN": cl * math.cos(a) + cd * math.sin(a),
                "CA": cd * math.cos(a) - cl * math.sin(a)}[name]

    def parts(p, name):
        # Samples at (p - 1) T ... p T, trapezoid weights (1/2 at both ends; p >= 2).
        rows = history[(p - 1) * n_per - 1:p * n_per]
        w = [0.5] + [1.0] * (n_per - 1) + [0.5]
        theta = [0.1 * float(r["time"]) for r in rows]
        c = [signal(r, name) for r in rows]
        out = [sum(wi * ci for wi, ci in zip(w, c)) / n_per]
        for h in (1, 2, 3):
            out.append(2 / n_per * sum(wi * ci * math.cos(h * t) for wi, ci, t in zip(w, c, theta)))
            out.append(2 / n_per * sum(wi * ci * math.sin(h * t) for wi, ci, t in zip(w, c, theta)))
        return out
    changes, amplitudes = [], []
    for name in ("CM", "CL", "CD", "CN", "CA"):
        a, b = parts(periods - 1, name), parts(periods, name)
        amplitude = math.hypot(b[1], b[2])
        amplitudes.append(amplitude)
        changes.append(max(abs(x - y) for x, y in zip(a, b)) / max(amplitude, 1e-3 * abs(b[0])))
    return max(c for c, a in zip(changes, amplitudes) if a >= 1e-2 * max(amplitudes))


def check_run_periodicity(tmp):
    """`redyn run` with motion.periodicity stops at the first period end where the harmonics of
    the last period repeat those of the one before within the tolerance (checked here from
    history.csv with the summation formulas), reports it in summary.json, and analyses the last
    analysis_periods periods; with a tolerance it cannot meet it runs to time.end_time and says
    it is not periodic."""
    import csv

    def run_periodic(name, tolerance, periods_cap):
        case_file = os.path.join(tmp, f"{name}.yaml")
        periodic_case(case_file, tolerance, periods_cap)
        out = os.path.join(tmp, name)
        r = run("run", case_file, "-o", out)
        if r.returncode != 0:
            fail(f"redyn run {name}: exit {r.returncode}: {r.stderr[-800:]}")
        return out, json.load(open(os.path.join(out, "summary.json")))

    out, summary = run_periodic("periodic", 1e-3, 8)
    history = list(csv.DictReader(open(os.path.join(out, "history.csv"))))
    p = summary.get("periodicity")
    if not p or not p["periodic"]:
        fail(f"summary.json periodicity: {p}, stop reason {summary['stop_reason']!r}")
    periods = p["periods"]
    if not summary["stop_reason"].startswith(f"periodic after {periods} periods"):
        fail(f"stop reason {summary['stop_reason']!r}")
    if not 3 <= periods < 8 or len(history) != 32 * periods:
        fail(f"stopped after {periods} periods, {len(history)} steps (32 per period, cap 8)")
    change = period_change(history, 32, periods)
    if not change < 1e-3 or abs(change - p["change"]) > 1e-9 * change:
        fail(f"change {change:.3g} from history.csv vs summary {p['change']:.3g} (< 1e-3)")
    if periods > 3 and not period_change(history, 32, periods - 1) >= 1e-3:
        fail(f"already periodic one period earlier ({period_change(history, 32, periods - 1):.3g})")
    d = json.load(open(os.path.join(out, "derivatives.json")))
    if d["periods_used"] != 2 or not d["periodic"]:
        fail(f"derivatives.json: periods_used {d['periods_used']} (2), periodic {d['periodic']}")
    print(f"      periodic after {periods} periods (change {change:.2e}); "
          f"CL_alpha {d['CL_alpha']:.4f}, CL_q_plus_CL_alphadot {d['CL_q_plus_CL_alphadot']:.4f}")

    out, summary = run_periodic("capped", 1e-12, 3)
    if not summary["stop_reason"].startswith("end time reached, not periodic") or \
            summary["periodicity"]["periodic"] or summary["periodicity"]["periods"] != 3:
        fail(f"capped run: {summary['stop_reason']!r}, {summary.get('periodicity')}")


def capsule3d_case(path, kind):
    """The 3-D capsule of cases/capsule3d_yaw_m08.yaml (8 segments: the mesh maps onto itself
    under a quarter turn about its axis) in a 2 deg forced `kind` oscillation at alpha0 = 0,
    M 0.8, k 0.05, three fixed periods of 24 steps (no periodicity stop, so both runs analyse
    the same window)."""
    omega = 2 * 0.05 * 0.8 / 2.2
    period = 2 * math.pi / omega
    with open(path, "w") as f:
        f.write(f"""name: capsule3d_{kind}
mesh: "capsule3d(surface_cells=32,normal_cells=10,quad_layers=3,segments=8)"
freestream: {{mach: 0.8, alpha_deg: 0}}
boundaries: {{wall: {{type: slip_wall}}, farfield: {{type: farfield}}}}
numerics: {{flux: roe, order: 1}}
time: {{mode: unsteady, unsteady_scheme: dual_time, time_step: {period / 24!r}, inner_iterations: 20,
        inner_tolerance: 2, inner_cfl: 20, inner_jacobian: updated, implicit_sweeps: 6,
        end_time: {3 * period!r}, max_steps: 100000}}
body: {{reference_point: [0.7, 0, 0], release: {{cfl: 5, residual_drop_orders: 3, max_steps: 300}}}}
loads: {{patches: [wall], reference_area: {math.pi * 2.2 ** 2 / 4!r}, reference_length: 2.2, moment_point: [0.7, 0, 0]}}
motion: {{kind: {kind}, k: 0.05, amplitude_deg: 2, mean_alpha_deg: 0}}
output: {{history_interval: 1, solution_interval: 0, surface: false, progress: never}}
""")


def check_yaw_symmetry(tmp):
    """A body of revolution at zero incidence: a quarter turn about its axis takes the pitch plane
    to the yaw plane (nose up to nose left, normal force up to side force left), so the forced
    yaw must give Cn_beta = -Cm_alpha, Cn_r - Cn_betadot = Cm_q + Cm_alphadot, CY_beta =
    -CN_alpha and CY_r - CY_betadot = CN_q + CN_alphadot of the forced pitch, to the iteration's
    round-off. This ties the sign conventions of the yaw analysis (nose right, side force right,
    beta = -psi cos(alpha0)) to the solver's loads and grid motion."""
    processes = []
    for kind in ("pitch", "yaw"):
        case_file = os.path.join(tmp, f"{kind}.yaml")
        capsule3d_case(case_file, kind)
        cmd = [redyn, "--threads=1", "run", case_file, "-o", os.path.join(tmp, kind)]
        processes.append((kind, subprocess.Popen(cmd, stdout=subprocess.PIPE,
                                                 stderr=subprocess.STDOUT, text=True)))
    for kind, p in processes:
        out, _ = p.communicate(timeout=600)
        if p.returncode != 0:
            fail(f"redyn run {kind}: exit {p.returncode}: {out[-800:]}")
    pitch = json.load(open(os.path.join(tmp, "pitch", "derivatives.json")))
    yaw = json.load(open(os.path.join(tmp, "yaw", "derivatives.json")))
    if yaw["motion"] != "yaw" or yaw["periods_used"] != pitch["periods_used"]:
        fail(f"yaw run: motion {yaw['motion']}, {yaw['periods_used']} periods "
             f"(pitch {pitch['periods_used']})")
    pairs = [("Cn_beta_cos_alpha", "Cm_alpha", -1.0),
             ("Cn_r_minus_Cn_betadot_cos_alpha", "Cm_q_plus_Cm_alphadot", 1.0),
             ("CY_beta_cos_alpha", "CN_alpha", -1.0),
             ("CY_r_minus_CY_betadot_cos_alpha", "CN_q_plus_CN_alphadot", 1.0)]
    for y, p, sign in pairs:
        diff = abs(yaw[y] - sign * pitch[p])
        print(f"      {y} {yaw[y]:.8g} vs {'-' if sign < 0 else ''}{p} {sign * pitch[p]:.8g}: "
              f"difference {diff:.2g}")
        if not diff <= 1e-6 * max(1.0, abs(pitch[p])):
            fail(f"{y} = {yaw[y]!r} is not {sign:+.0f} x {p} = {pitch[p]!r} (<= 1e-6)")
    if not (yaw["Cn_beta_cos_alpha"] > 0.0 and pitch["Cm_alpha"] < 0.0):
        fail("a statically stable capsule must have Cm_alpha < 0 and Cn_beta > 0")
    # A 2-D mesh cannot yaw.
    flat = os.path.join(tmp, "flat.yaml")
    with open(flat, "w") as f:
        f.write("mesh: \"rectangle(nx=4,ny=4)\"\nboundaries: {xmin: {type: farfield}, "
                "xmax: {type: farfield}, ymin: {type: farfield}, ymax: {type: farfield}}\n"
                "time: {mode: unsteady, unsteady_scheme: dual_time, time_step: 1, end_time: 10}\n"
                "motion: {kind: yaw, omega: 1, amplitude_deg: 2}\n")
    r = run("run", flat, "-o", os.path.join(tmp, "flat"))
    if r.returncode == 0 or "yaw needs a 3-D mesh" not in r.stderr:
        fail(f"2-D yaw: exit {r.returncode}, {r.stderr[-400:]!r}")


with tempfile.TemporaryDirectory() as tmp:
    {"pitch": lambda: check_pitch(tmp),
     "yaw_symmetry": lambda: check_yaw_symmetry(tmp),
     "pitch_plunge": lambda: check_pitch_plunge(tmp),
     "free": lambda: check_free(tmp),
     "bad_inputs": lambda: check_bad_inputs(tmp),
     "plot": lambda: check_plot(tmp),
     "run_periodicity": lambda: check_run_periodicity(tmp)}[case]()
print(f"{case}: passed")
