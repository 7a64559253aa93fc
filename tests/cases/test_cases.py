#!/usr/bin/python3
"""Regression and validation tests of the cases in cases/: each runs `redyn run` and computes
its error from the outputs (summary.json, history.csv, surface.csv, solution.cgns).

Usage: test_cases.py REDYN CASES_DIR NAME
"""
import json
import math
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import case_outputs as co  # noqa: E402
import exact_riemann as er  # noqa: E402

redyn, cases_dir, name = sys.argv[1:4]


def check(condition, message):
    print(("ok    " if condition else "FAIL  ") + message)
    if not condition:
        check.failed = True


check.failed = False


def variant(case, tmp, **replace):
    """A copy of a case file with some top-level lines replaced (e.g. mesh: "...") or, with
    value None, removed."""
    with open(os.path.join(cases_dir, case)) as f:
        text = f.read()
    for key, value in replace.items():
        line = f"{key}: {value}" if value is not None else ""  # None: drop the key
        text, n = re.subn(rf"^{key}:.*$", line, text, flags=re.M)
        assert n == 1, key
    path = os.path.join(tmp, f"{case[:-5]}_{len(os.listdir(tmp))}.yaml")
    with open(path, "w") as f:
        f.write(text)
    return path


def sod(tmp):
    left, right = (1.0, 0.0, 1.0), (0.125, 0.0, 0.1)
    errors = []
    for nx in (100, 200, 400):
        out = os.path.join(tmp, f"sod{nx}")
        case = variant("sod.yaml", tmp,
                       mesh=f'"rectangle(x0=0,x1=1,y0=0,y1={1.0 / nx},nx={nx},ny=1,type=quad)"')
        co.run_case(redyn, case, out)
        s = co.solution(out)
        row = s["CoordinateY"] < 1e-12
        x, rho = s["CoordinateX"][row], s["Density"][row]
        order = np.argsort(x)
        x, rho = x[order], rho[order]
        exact = np.array([er.sample(left, right, (xi - 0.5) / 0.2)[0] for xi in x])
        errors.append(np.mean(np.abs(rho - exact)))
        dx = 1.0 / nx
        # Shock: the last crossing of the mean of the post-shock and right densities.
        p_star, u_star = er.star_state(left, right)
        rho_star_right = er.sample(left, right, u_star + 1e-9)[0]
        rho_star_left = er.sample(left, right, u_star - 1e-9)[0]
        def crossing(level, lo, hi):
            for k in range(len(x) - 1):
                if lo <= x[k] <= hi and (rho[k] - level) * (rho[k + 1] - level) <= 0 and rho[k] != rho[k + 1]:
                    return x[k] + (level - rho[k]) / (rho[k + 1] - rho[k]) * (x[k + 1] - x[k])
            return float("nan")
        shock = crossing(0.5 * (rho_star_right + 0.125), 0.75, 0.95)
        contact = crossing(0.5 * (rho_star_left + rho_star_right), 0.6, 0.78)
        exact_shock = 0.5 + 0.2 * 1.752156
        exact_contact = 0.5 + 0.2 * u_star
        check(abs(shock - exact_shock) <= dx, f"nx={nx}: shock at {shock:.5f}, exact {exact_shock:.5f} (dx {dx})")
        check(abs(contact - exact_contact) <= dx, f"nx={nx}: contact at {contact:.5f}, exact {exact_contact:.5f}")
        print(f"      nx={nx}: density L1 error {errors[-1]:.5f}")
    for k in range(1, len(errors)):
        rate = math.log(errors[k - 1] / errors[k], 2)
        check(rate >= 0.8, f"observed L1 order {rate:.2f} from {errors[k - 1]:.5f} to {errors[k]:.5f} (>= 0.8; ~1 is the limit across a shock)")


def freestream_3d(tmp):
    out = os.path.join(tmp, "fs3d")
    co.run_case(redyn, os.path.join(cases_dir, "freestream_3d.yaml"), out)
    s = co.solution(out)
    summary = co.summary(out)
    check(summary["iterations"] == 50, f"50 steps run ({summary['iterations']})")
    deviation = np.max(np.abs(s["Density"] - 1.0))
    check(deviation <= 1e-12, f"density uniform to {deviation:.2e} after 50 steps (<= 1e-12)")
    mach = np.max(np.abs(s["Mach"] - 0.7))
    check(mach <= 1e-12, f"Mach uniform to {mach:.2e} (<= 1e-12)")


def freestream_moving(tmp):
    out = os.path.join(tmp, "fsm")
    co.run_case(redyn, os.path.join(cases_dir, "freestream_moving.yaml"), out)
    summary = co.summary(out)
    check(summary["iterations"] == 1000, f"1000 steps run ({summary['iterations']})")
    frames = co.solution_frames(out)
    check(len(frames) >= 4, f"solution.cgns holds a time series of {len(frames)} frames")
    t, last = frames[-1]
    ux, uy = 0.7 * math.cos(math.radians(12)), 0.7 * math.sin(math.radians(12))
    deviation = max(np.max(np.abs(last["Density"] - 1.0)),
                    np.max(np.abs(last["Pressure"] * 1.4 - 1.0)),
                    np.max(np.abs(last["VelocityX"] - ux)) / 0.7,
                    np.max(np.abs(last["VelocityY"] - uy)) / 0.7)
    check(deviation <= 1e-12, f"uniform to {deviation:.2e} relative after 1000 steps of rigid motion (<= 1e-12)")
    # The grid really moved: first and last frames differ by a rigid motion.
    x0 = np.stack([frames[0][1]["CoordinateX"], frames[0][1]["CoordinateY"]])
    x1 = np.stack([last["CoordinateX"], last["CoordinateY"]])
    moved = np.max(np.abs(x1 - x0))
    check(moved > 0.05, f"grid moved by up to {moved:.3f} between the first and last frames")
    d0 = np.hypot(*(x0[:, 1:] - x0[:, :1]))
    d1 = np.hypot(*(x1[:, 1:] - x1[:, :1]))
    check(np.max(np.abs(d1 - d0)) < 1e-12, "node distances kept (rigid motion)")
    h = co.history(out)
    alpha = np.array([float(r["alpha_deg"]) for r in h])
    check(np.ptp(alpha) > 40, f"alpha varied over {np.ptp(alpha):.1f} deg (history alpha_deg)")
    ran, ok, text = co.cgnscheck(os.path.join(out, "solution.cgns"))
    check(ok, "cgnscheck accepts the time series" + ("" if ran else " (cgnscheck not installed)"))
    if not ok:
        print(text[-2000:])


def extrema(t, a):
    """Interior extrema of a sampled signal, each refined by the parabola through its samples:
    list of (time, value)."""
    out = []
    for i in range(1, len(a) - 1):
        if (a[i] - a[i - 1]) * (a[i + 1] - a[i]) < 0:
            h0, h1 = t[i] - t[i - 1], t[i + 1] - t[i]
            # Parabola through (t[i-1], a[i-1]), (t[i], a[i]), (t[i+1], a[i+1]).
            c = np.polyfit([-h0, 0.0, h1], [a[i - 1], a[i], a[i + 1]], 2)
            x = -c[1] / (2 * c[0]) if c[0] != 0 else 0.0
            out.append((t[i] + x, np.polyval(c, x)))
    return out


def released_history(out):
    h = [r for r in co.history(out) if r["held"] == "0"]
    return (np.array([float(r["time"]) for r in h]), np.array([float(r["alpha_deg"]) for r in h]))


def naca0012_release(tmp):
    dual = os.path.join(tmp, "dual")
    co.run_case(redyn, os.path.join(cases_dir, "naca0012_release.yaml"), dual, threads=1)
    s_dual = co.summary(dual)
    t, a = released_history(dual)
    held = [r for r in co.history(dual) if r["held"] == "1"]
    print(f"      held {len(held)} steps at alpha {float(held[-1]['alpha_deg']):.2f} deg, then released")
    peaks = extrema(t, a)
    print("      dual time extrema (t, alpha): " + ", ".join(f"({x:.2f}, {y:+.3f})" for x, y in peaks))
    periods = [peaks[k + 2][0] - peaks[k][0] for k in range(len(peaks) - 2)]
    print("      periods: " + ", ".join(f"{p:.2f}" for p in periods))
    check(len(peaks) >= 5, f"at least two full periods ({len(peaks)} extrema)")
    shrinking = all(abs(peaks[k + 1][1]) < abs(peaks[k][1]) for k in range(len(peaks) - 1))
    check(shrinking, "every peak amplitude smaller than the one before")
    ratios = [abs(peaks[k + 1][1] / peaks[k][1]) for k in range(len(peaks) - 1)]
    print("      amplitude ratios per half period: " + ", ".join(f"{r:.3f}" for r in ratios))
    check(abs(a[-1]) < 0.5, f"|alpha| = {abs(a[-1]):.3f} deg at the end (< 0.5)")
    # Explicit SSP-RK3 over the first three extrema, the body in the flow's stages.
    rk3 = os.path.join(tmp, "rk3")
    end = peaks[2][0] + 2.0
    case = variant("naca0012_release.yaml", tmp,
                   time=f"{{mode: unsteady, unsteady_scheme: rk3, cfl: 1.2, end_time: {end}, max_steps: 1000000}}",
                   output="{history_interval: 5, solution_interval: 0, progress: never}")
    co.run_case(redyn, case, rk3, threads=1)
    s_rk3 = co.summary(rk3)
    tr, ar = released_history(rk3)
    peaks_rk3 = extrema(tr, ar)
    print("      RK3 extrema (t, alpha): " + ", ".join(f"({x:.2f}, {y:+.3f})" for x, y in peaks_rk3))
    for k in range(3):
        da = abs(peaks_rk3[k][1] / peaks[k][1] - 1)
        dt = abs(peaks_rk3[k][0] / peaks[k][0] - 1)
        check(da <= 0.02 and dt <= 0.02,
              f"extremum {k + 1}: RK3 and dual time agree to {100 * da:.2f}% in amplitude, {100 * dt:.2f}% in time (<= 2%)")
    # Cost per unit of physical time of the released motion (the held phase is the same).
    rate_dual = (s_dual["wall_seconds"] - s_dual["moving"]["held_seconds"]) / s_dual["time"]
    rate_rk3 = (s_rk3["wall_seconds"] - s_rk3["moving"]["held_seconds"]) / s_rk3["time"]
    check(rate_rk3 >= 10 * rate_dual,
          f"dual time {rate_rk3 / rate_dual:.1f}x cheaper in wall time per time unit "
          f"({rate_dual:.3f} vs {rate_rk3:.3f} s; >= 10x)")
    for name, s in (("dual", s_dual), ("rk3", s_rk3)):
        m = s["moving"]
        print(f"      {name}: {m['residual_evaluations']} residual evaluations, coupling "
              f"{m['coupling_seconds']:.3f} s of {s['wall_seconds']:.1f} s ({100 * m['coupling_fraction']:.3f}%)")
        check(m["coupling_fraction"] <= 0.01, f"{name}: 6-DOF and load reductions {100 * m['coupling_fraction']:.3f}% of the run (<= 1%)")


def naca0012_pitch(tmp):
    out = os.path.join(tmp, "pitch")
    co.run_case(redyn, os.path.join(cases_dir, "naca0012_pitch.yaml"), out, threads=1)
    h = co.history(out)
    t = np.array([float(r["time"]) for r in h])
    cl = np.array([float(r["CL"]) for r in h])
    alpha = np.array([float(r["alpha_deg"]) for r in h])
    inner = np.array([int(r["inner_iterations"]) for r in h])
    period = 2 * math.pi / 0.1
    n = int(round(period / (t[1] - t[0])))
    check(len(cl) >= 3 * n, f"{len(cl) // n} periods of {n} steps run")
    last, before = cl[-n:], cl[-2 * n:-n]
    change = np.max(np.abs(last - before))
    check(change <= 1e-3, f"CL periodic: last two periods differ by {change:.2e} (<= 1e-3)")
    check(abs(np.max(alpha[-n:]) - 2.0) < 0.01, f"alpha amplitude {np.max(alpha[-n:]):.4f} deg (2)")
    print(f"      CL amplitude {0.5 * np.ptp(last):.4f}, mean inner iterations {inner.mean():.1f}")
    r = subprocess.run([redyn, "derivatives", os.path.join(out, "history.csv"), "-o", os.path.join(out, "derivatives.json")],
                       capture_output=True, text=True, timeout=600)
    print("      redyn derivatives: " + (r.stdout.strip().splitlines() or [""])[-1][:200])
    check(r.returncode == 0, "redyn derivatives reads the history and the motion: section of case.resolved.yaml")
    if r.returncode != 0:
        print(r.stderr[-1500:])


# Theodorsen's function C(k) = F + iG (REFERENCES.md section 5, computed there with mpmath).
THEODORSEN_C = {0.05: complex(0.90901, -0.13064), 0.1: complex(0.83192, -0.17230),
                0.2: complex(0.72758, -0.18862)}


def theodorsen_lift(k, a, circulatory_factor=1.0):
    """Cl/alpha of a thin airfoil pitching about a (semichords aft of mid-chord), Theodorsen
    in the Bisplinghoff-Ashley-Halfman form (dynamics/theodorsen.hpp), with the circulatory part
    scaled by circulatory_factor (the steady lift slope over 2 pi)."""
    c = THEODORSEN_C[k]
    return math.pi * (1j * k + a * k * k) + 2 * math.pi * circulatory_factor * c * (1 + (0.5 - a) * 1j * k)


def phase_deg(z):
    return math.degrees(math.atan2(z.imag, z.real))


# Tolerances of the Theodorsen comparison (docs/derivatives.md, "Validation: Theodorsen"), set by
# the first-order scheme on this 7 300-node mesh, not by the theory's corrections: its steady
# lift slope is 10.7 % below the thickness- and compressibility-corrected 2 pi (1 + 0.77 t/c) /
# beta (numerical dissipation; checked below), and the dissipated wake gives a weaker lift
# deficiency, hence less lag (measured +1.6 ... +3.1 deg and -10 ... -1.5 % in amplitude at
# both pivots; 64 -> 128 surface cells and a 30 -> 150 chord far field each moved the phase by
# 0.9 deg toward the theory).
THEODORSEN_STEADY_SLOPE_TOLERANCE = 0.12
THEODORSEN_AMPLITUDE_TOLERANCE = 0.12
THEODORSEN_PHASE_TOLERANCE_DEG = 3.5


def theodorsen(case, pivot_a):
    """NACA 0012, M = 0.3, 1 deg pitch about pivot_a at k = 0.05, 0.1, 0.2: the first harmonic
    of CL against Theodorsen with the circulatory lift scaled by the thickness (Joukowski,
    1 + 0.77 t/c) and Prandtl-Glauert (1/beta) factors; moment damping of the theory's sign."""
    mach, thickness = 0.3, 0.12
    factor = (1 + 0.77 * thickness) / math.sqrt(1 - mach ** 2)

    def test(tmp):
        # The steady lift slope of the same mesh and scheme at alpha = 1 deg (k -> 0 limit).
        steady = os.path.join(tmp, "steady")
        co.run_case(redyn, variant(case, tmp, motion=None, body=None, freestream=f"{{mach: {mach}, alpha_deg: 1}}",
                                   time="{mode: steady, scheme: implicit, implicit_sweeps: 4, cfl: 100, "
                                        "cfl_start: 5, cfl_ramp_steps: 30, max_steps: 600, residual_drop_orders: 8}"),
                    steady)
        slope = co.summary(steady)["coefficients"]["CL"] / math.radians(1)
        slope_error = slope / (2 * math.pi * factor) - 1
        check(abs(slope_error) <= THEODORSEN_STEADY_SLOPE_TOLERANCE,
              f"steady CL_alpha {slope:.4f} vs 2 pi (1 + 0.77 t/c) / beta = {2 * math.pi * factor:.4f}: "
              f"{100 * slope_error:+.2f}% (<= {100 * THEODORSEN_STEADY_SLOPE_TOLERANCE:g}%)")
        for k in (0.05, 0.1, 0.2):
            omega = 2 * k * mach
            period = 2 * math.pi / omega
            out = os.path.join(tmp, f"k{k}")
            path = variant(case, tmp,
                           time=f"{{mode: unsteady, unsteady_scheme: dual_time, time_step: {period / 32!r}, "
                                f"end_time: {3 * period!r}, inner_iterations: 30, inner_tolerance: 3, "
                                f"inner_cfl: 100, max_steps: 100000}}",
                           motion=f"{{kind: pitch, k: {k}, amplitude_deg: 1, mean_alpha_deg: 0}}")
            co.run_case(redyn, path, out)
            result = os.path.join(out, "derivatives.json")
            r = subprocess.run([redyn, "derivatives", os.path.join(out, "history.csv"),
                                "--periods", "2", "-o", result],
                               capture_output=True, text=True, timeout=600)
            check(r.returncode == 0, f"k={k}: redyn derivatives" + ("" if r.returncode == 0 else ": " + r.stderr))
            with open(result) as f:
                d = json.load(f)
            transfer = d["harmonics"]["CL"]["transfer"]
            lift = complex(transfer["re"], transfer["im"])
            damping = d["Cm_q_plus_Cm_alphadot"]
            change = d["harmonics"]["CL"]["periodic_change"]
            theory = theodorsen_lift(k, pivot_a)
            expected = theodorsen_lift(k, pivot_a, factor)
            with_steady_slope = theodorsen_lift(k, pivot_a, slope / (2 * math.pi))
            amplitude_error = abs(lift) / abs(expected) - 1
            phase_error = phase_deg(lift) - phase_deg(expected)
            print(f"      k={k}: Cl/alpha {abs(lift):.4f} at {phase_deg(lift):+.2f} deg; Theodorsen "
                  f"{abs(theory):.4f} at {phase_deg(theory):+.2f}, corrected {abs(expected):.4f} at "
                  f"{phase_deg(expected):+.2f}, with the steady CL_alpha {abs(with_steady_slope):.4f} at "
                  f"{phase_deg(with_steady_slope):+.2f}; Cm_alpha {d['Cm_alpha']:+.4f}, D {damping:+.4f}; "
                  f"CL periodic change {change}")
            check(change is not None and change <= 1e-2, f"k={k}: CL periodic to {change} (<= 1e-2)")
            check(abs(amplitude_error) <= THEODORSEN_AMPLITUDE_TOLERANCE,
                  f"k={k}: |Cl/alpha| {100 * amplitude_error:+.2f}% from corrected Theodorsen "
                  f"(<= {100 * THEODORSEN_AMPLITUDE_TOLERANCE:g}%; {100 * (abs(lift) / abs(theory) - 1):+.2f}% "
                  f"from uncorrected)")
            check(abs(phase_error) <= THEODORSEN_PHASE_TOLERANCE_DEG,
                  f"k={k}: CL phase {phase_error:+.2f} deg from corrected Theodorsen "
                  f"(<= {THEODORSEN_PHASE_TOLERANCE_DEG:g})")
            theory_damping = theodorsen_damping(k, pivot_a)
            check(damping < 0 and theory_damping < 0,
                  f"k={k}: moment damping Cm_q + Cm_alphadot {damping:+.4f} damped like the theory's "
                  f"{theory_damping:+.4f}")
    return test


def theodorsen_damping(k, a):
    """D = Im(Cm/alpha) / k of Theodorsen's thin airfoil about pivot a (REFERENCES.md section 5)."""
    c = THEODORSEN_C[k]
    moment = 0.5 * math.pi * (-(0.5 - a) * 1j * k + (0.125 + a * a) * k * k) + math.pi * (a + 0.5) * c * (
        1 + (0.5 - a) * 1j * k)
    return moment.imag / k


def pitch_response(cm_alpha, damping_sum, inertia, dynamic_pressure, speed, length=1.0, area=1.0):
    """The linear 1-DOF pitch model of REFERENCES.md section 10 (dynamics::predict_pitch_response):
    I theta'' = q S l [Cm_alpha theta + D (l / 2V) theta']: (omega_d, zeta)."""
    omega_n = math.sqrt(-dynamic_pressure * area * length * cm_alpha / inertia)
    zeta = -dynamic_pressure * area * length ** 2 * damping_sum / (4 * speed * inertia * omega_n)
    return omega_n * math.sqrt(1 - zeta ** 2), zeta


def naca0012_forced_hinge(tmp):
    """Free flight against forced oscillation: the release of cases/naca0012_release.yaml
    identified by `redyn derivatives --motion free`, then this case in forced pitch about the
    same hinge at the identified frequency; its Cm_alpha and Cm_q + Cm_alphadot in the 1-DOF
    model predict the free-flight frequency and damping within 10%."""
    inertia = 4.0  # cases/naca0012_release.yaml, body.inertia
    release = os.path.join(tmp, "release")
    co.run_case(redyn, os.path.join(cases_dir, "naca0012_release.yaml"), release, threads=1)
    t, a = released_history(release)
    first_extremum = extrema(t, a)[0][0]
    history = os.path.join(release, "history.csv")
    free = {}
    # The whole released record, and from the first extremum on: the first half period holds the
    # indicial build-up from the held steady flow, which harmonic derivatives do not describe.
    for label, start in (("from release", t[0]), ("from the first extremum", first_extremum)):
        out = os.path.join(tmp, f"free_{len(free)}.json")
        r = subprocess.run([redyn, "derivatives", history, "--motion", "free", "--inertia", str(inertia),
                            "--start-time", repr(start), "-o", out], capture_output=True, text=True, timeout=600)
        check(r.returncode == 0, f"free-flight identification {label}" + ("" if r.returncode == 0 else ": " + r.stderr))
        with open(out) as f:
            free[label] = json.load(f)
        d = free[label]
        print(f"      free flight {label} (t >= {start:.2f}): omega_d {d['omega_d']:.5f}, zeta {d['zeta']:.4f}, "
              f"equivalent Cm_alpha {d['Cm_alpha']:+.4f}, D {d['Cm_q_plus_Cm_alphadot']:+.4f}, "
              f"fit rms {d['fit']['rms_residual']:.3f} deg")
    model = free["from release"]["model"]
    speed, dynamic_pressure = model["speed"], model["dynamic_pressure"]
    k = free["from release"]["omega_d"] * model["reference_length"] / (2 * speed)
    omega = 2 * k * speed / model["reference_length"]
    period = 2 * math.pi / omega
    forced = os.path.join(tmp, "forced")
    case = variant("naca0012_forced_hinge.yaml", tmp,
                   time=f"{{mode: unsteady, unsteady_scheme: dual_time, time_step: {period / 48!r}, "
                        f"end_time: {3 * period!r}, inner_iterations: 40, inner_tolerance: 3, "
                        f"inner_cfl: 100, max_steps: 100000}}",
                   motion=f"{{kind: pitch, k: {k!r}, amplitude_deg: 2, mean_alpha_deg: 0}}")
    co.run_case(redyn, case, forced, threads=1)
    result = os.path.join(forced, "derivatives.json")
    r = subprocess.run([redyn, "derivatives", os.path.join(forced, "history.csv"), "--periods", "2", "-o", result],
                       capture_output=True, text=True, timeout=600)
    check(r.returncode == 0, "forced-oscillation derivatives" + ("" if r.returncode == 0 else ": " + r.stderr))
    with open(result) as f:
        d = json.load(f)
    cm_alpha, damping = d["Cm_alpha"], d["Cm_q_plus_Cm_alphadot"]
    change = d["harmonics"]["Cm"]["periodic_change"]
    print(f"      forced at k = {k:.5f}: Cm_alpha {cm_alpha:+.4f}, Cm_q + Cm_alphadot {damping:+.4f} "
          f"(Cm periodic change {change})")
    check(change is not None and change <= 1e-2, f"forced Cm periodic to {change} (<= 1e-2)")
    omega_d, zeta = pitch_response(cm_alpha, damping, inertia, dynamic_pressure, speed)
    print(f"      1-DOF prediction: omega_d {omega_d:.5f}, zeta {zeta:.4f}")
    for label, f in free.items():
        frequency_error = omega_d / f["omega_d"] - 1
        damping_error = zeta / f["zeta"] - 1
        check(abs(frequency_error) <= 0.10,
              f"free flight {label}: predicted omega_d {omega_d:.5f} vs {f['omega_d']:.5f} "
              f"({100 * frequency_error:+.2f}%, <= 10%)")
        check(abs(damping_error) <= 0.10,
              f"free flight {label}: predicted zeta {zeta:.4f} vs {f['zeta']:.4f} "
              f"({100 * damping_error:+.2f}%, <= 10%)")


def capsule2d_pitch_m08(tmp):
    """The default main case: the capsule pitching on two grids coupled by eq. (1). Checks the
    outputs the README promises (derivatives.json with its keys, from a periodic state), the
    prescribed motion, and the interface (fully covered every step, no point without partner,
    Chimera work a small part of the run)."""
    out = os.path.join(tmp, "capsule")
    co.run_case(redyn, os.path.join(cases_dir, "capsule2d_pitch_m08.yaml"), out)
    with open(os.path.join(out, "derivatives.json")) as f:
        d = json.load(f)
    for key in ("k", "Cm_alpha", "Cm_q_plus_Cm_alphadot", "CN_alpha", "CN_q_plus_CN_alphadot",
                "CL_alpha", "CL_q_plus_CL_alphadot", "harmonics"):
        check(key in d, f"derivatives.json has '{key}'")
    check(abs(d["k"] - 0.05) <= 1e-9, f"k = {d['k']:.6g} (0.05)")
    check(d["periods_used"] == 3, f"{d['periods_used']} periods analysed (3)")
    periodicity = co.summary(out).get("periodicity", {})
    check(periodicity.get("periodic") is True and d["periodic"],
          f"periodic after {periodicity.get('periods')} periods: harmonics change "
          f"{periodicity.get('change')} of A1 between the last two (< 1%, every coefficient)")
    print(f"      Cm_alpha {d['Cm_alpha']:.4f}, Cm_q + Cm_alphadot {d['Cm_q_plus_Cm_alphadot']:.4f}, "
          f"CN_alpha {d['CN_alpha']:.4f}; A2/A1 of Cm {d['nonlinearity']['Cm']['A2_over_A1']:.3f}")
    h = [r for r in co.history(out) if r["held"] == "0"]
    alpha = np.array([float(r["alpha_deg"]) for r in h])
    check(abs(alpha.max() - 50.0) < 0.01 and abs(alpha.min() - 40.0) < 0.01,
          f"alpha between {alpha.min():.3f} and {alpha.max():.3f} deg (40, 50)")
    coverage = min(float(r["coverage_min"]) for r in h)
    unpartnered = max(int(r["unpartnered"]) for r in h)
    check(coverage >= 0.999, f"interface coverage at least {coverage:.6f} (>= 0.999)")
    check(unpartnered == 0, f"{unpartnered} interface points without partner (0)")
    s = co.summary(out)
    fraction = s["chimera"]["fraction_of_run"]
    print(f"      Chimera work {100 * fraction:.2f}% of {s['wall_seconds']:.1f} s")
    check(fraction <= 0.05, f"Chimera work {100 * fraction:.2f}% of the run (<= 5%)")
    ran, ok, text = co.cgnscheck(os.path.join(out, "solution.cgns"))
    check(ok, "solution.cgns (two zones) passes cgnscheck" + ("" if ok else ":\n" + text[-800:]))


def capsule3d_yaw_m08(tmp):
    """Forced yaw at alpha0 = 20 deg reached two ways: the body pitched by the grid in a free
    stream along x (the case), and the body unpitched in a free stream at 20 deg. The flow about
    the body is the same, so the body-axis derivatives must agree to the iteration's round-off
    (a wrong flow-to-body conversion would mix roll into yaw by sin(alpha0) in the first); a
    body of revolution has no rolling moment about its axis."""
    pitched, turned = os.path.join(tmp, "pitched"), os.path.join(tmp, "turned")
    twin = variant("capsule3d_yaw_m08.yaml", tmp, freestream="{mach: 0.8, alpha_deg: 20}")
    co.run_cases_concurrently(redyn, [(os.path.join(cases_dir, "capsule3d_yaw_m08.yaml"), pitched),
                                      (twin, turned)])
    results = []
    for out in (pitched, turned):
        with open(os.path.join(out, "derivatives.json")) as f:
            results.append(json.load(f))
    d, e = results
    check(d["motion"] == "yaw" and abs(d["k"] - 0.05) < 1e-9, f"yaw at k = {d['k']:.6g} (0.05)")
    periodicity = co.summary(pitched)["periodicity"]
    check(periodicity["periodic"] and d["periodic"] and d["periods_used"] == 2,
          f"periodic after {periodicity['periods']} periods (change {periodicity['change']:.3g} "
          f"< {periodicity['tolerance']:.3g}), {d['periods_used']} analysed (2)")
    check(co.summary(turned)["periodicity"]["periods"] == periodicity["periods"],
          "both runs stop after the same period")
    names = [f"{c}_{kind}" for c in ("Cn", "Cl", "CY")
             for kind in ("beta_cos_alpha", f"r_minus_{c}_betadot_cos_alpha")]
    for n in names:
        check(n in d, f"derivatives.json has '{n}'")
    check("harmonics" in d["runs"][0] and "Cn" in d["runs"][0]["harmonics"],
          "derivatives.json has the harmonics of Cn")
    for n in names:
        diff = abs(d[n] - e[n])
        check(diff <= 1e-6 * max(1.0, abs(d[n])),
              f"{n}: {d[n]:.8g} (body pitched) vs {e[n]:.8g} (free stream turned), "
              f"difference {diff:.2g} (<= 1e-6)")
    for n in names[2:4]:
        check(abs(d[n]) <= 1e-9, f"{n} = {d[n]:.2g}: no rolling moment on a body of revolution")
    # A weathercock-stable, yaw-damped capsule (cg 0.33 D aft of the nose).
    check(d["Cn_beta_cos_alpha"] > 0 and d["Cn_r_minus_Cn_betadot_cos_alpha"] < 0,
          f"Cn_beta cos(alpha0) {d['Cn_beta_cos_alpha']:.4f} > 0, "
          f"Cn_r - Cn_betadot cos(alpha0) {d['Cn_r_minus_Cn_betadot_cos_alpha']:.4f} < 0")
    # The prescribed attitude: pitched 20 deg nose up (psi = -20), yawing 2 deg (theta = -psi_yaw).
    h = [r for r in co.history(pitched) if r["held"] == "0"]
    omega = 2 * 0.05 * 0.8 / 2.2
    worst = max(abs(float(r["theta_deg"]) + 2.0 * math.sin(omega * float(r["time"]))) for r in h)
    check(worst < 1e-9 and all(abs(float(r["psi_deg"]) + 20.0) < 1e-9 for r in h),
          f"attitude: psi_deg = -20, theta_deg = -2 sin(omega t) (worst {worst:.2g})")


RAMP_PRESSURE_RATIO = 293.42  # exact oblique shock, M 20, 40 deg, gamma 1.4 (REFERENCES.md)
RAMP_SHOCK_ANGLE = 52.483


def ramp_plateau(out):
    """Mean and relative spread of p / p_inf on the ramp between 0.1 and 0.5 ramp lengths
    downstream of the corner (x_r = 0.3): the plateau before the reflection off the top boundary
    comes back. Every grid's wall rows of surface.csv."""
    pinf = co.summary(out)["freestream_pressure"]
    surface = co.surface(out)
    x = np.array([float(r["x"]) for r in surface])
    p = np.array([float(r["p"]) for r in surface]) / pinf
    plateau = (x > 0.3 + 0.1 * 0.7) & (x < 0.3 + 0.5 * 0.7)
    ratio = np.mean(p[plateau])
    return ratio, (np.max(p[plateau]) - np.min(p[plateau])) / ratio


def ramp_shock_angle(zones, pinf):
    """Shock angle in degrees: along lines y = const above the ramp, the x where p crosses the
    mean of the free-stream and post-shock pressures (nodes of all zones together); the slope
    of those points. Returns (angle, number of points)."""
    xs = np.concatenate([z["CoordinateX"] for z in zones])
    ys = np.concatenate([z["CoordinateY"] for z in zones])
    ps = np.concatenate([z["Pressure"] for z in zones]) / pinf
    points = []
    for y0 in np.linspace(0.05, 0.45, 9):
        band = np.abs(ys - y0) < 0.004
        if band.sum() < 10:
            continue
        xb, pb = xs[band], ps[band]
        o = np.argsort(xb)
        xb, pb = xb[o], pb[o]
        level = 0.5 * (1 + RAMP_PRESSURE_RATIO)
        for k in range(len(xb) - 1):
            if pb[k] < level <= pb[k + 1]:
                points.append((xb[k] + (level - pb[k]) / (pb[k + 1] - pb[k]) * (xb[k + 1] - xb[k]), y0))
                break
    pts = np.array(points)
    slope = np.polyfit(pts[:, 0], pts[:, 1], 1)[0]
    return math.degrees(math.atan(slope)), len(pts)


def ramp_m20(tmp):
    out = os.path.join(tmp, "ramp")
    co.run_case(redyn, os.path.join(cases_dir, "ramp_m20.yaml"), out)
    ratio, spread = ramp_plateau(out)
    check(abs(ratio / RAMP_PRESSURE_RATIO - 1) <= 0.01, f"ramp pressure ratio {ratio:.2f} vs 293.42 (1%)")
    check(spread <= 0.02, f"oscillation behind the shock {100 * spread:.2f}% (<= 2%)")
    beta, n = ramp_shock_angle([co.solution(out)], co.summary(out)["freestream_pressure"])
    check(abs(beta - RAMP_SHOCK_ANGLE) <= 0.5, f"shock angle {beta:.2f} deg vs 52.48 (0.5 deg), from {n} points")


def sample_zones(zones, points, margin=0.02):
    """Linear interpolation (Delaunay, scipy griddata) of the pressure at `points` (n x 2), each
    point from the first zone whose x range holds it with `margin` to spare (overlapping grids:
    one donor grid per point, away from its cut line)."""
    from scipy.interpolate import griddata
    out = np.full(len(points), np.nan)
    for z in zones:
        x, y = z["CoordinateX"], z["CoordinateY"]
        todo = np.isnan(out) & (points[:, 0] > x.min() + margin) & (points[:, 0] < x.max() - margin)
        if not todo.any():
            continue
        near = (x > points[todo, 0].min() - 0.1) & (x < points[todo, 0].max() + 0.1)
        out[todo] = griddata(np.column_stack([x[near], y[near]]), z["Pressure"][near], points[todo],
                             method="linear")
    return out


# Vertical lines downstream of where the shock crosses the common line x = 0.6 (at y = 0.39):
# x = 0.65, 0.7 and 0.8 cross the shock at y = 0.585, 0.521 and 0.651.
RAMP_LINES = (0.65, 0.7, 0.8)


def ramp_line_points():
    pts = []
    for x0 in RAMP_LINES:
        wall = (x0 - 0.3) * math.tan(math.radians(40))
        for y in np.linspace(wall + 0.004, 0.796, 200):
            pts.append((x0, y))
    return np.array(pts)


def ramp_m20_chimera(tmp):
    """The seed paper's Fig. 9 comparison: the ramp_m20_chimera_* cases (single grid, the
    extrapolating common surface on non-matching and on matching points, the conservative
    sliding interface, classical overlap; eq. (1) with mean-gradient partner states reported). The single grid and eq. (1) meet the exact shock
    angle and pressure ratio; the pressures along RAMP_LINES of eq. (1) deviate from the single
    grid's by an RMS of at most 1% of the shock's jump and 20% of the classical method's
    deviation (the issue's acceptance; on the non-matching points it is not met, docs/chimera.md
    section 6), and on matching points by at most 1%. The single grid with 100 steps fewer gives
    the noise floor of a fixed-step comparison (zero once both runs converge before it, as they
    do since the ramp converges: docs/design.md, "Mach 20 ramp: steady convergence")."""
    points = ramp_line_points()
    jump = RAMP_PRESSURE_RATIO - 1
    sampled, results = {}, {}
    # The single grid stopped 100 steps earlier measures how much a fixed-step comparison moves
    # by itself (it did 1.6% of the jump while the iteration did not converge).
    early = variant("ramp_m20_chimera_single.yaml", tmp,
                    time="{mode: steady, cfl: 0.8, cfl_start: 0.2, cfl_ramp_steps: 200, "
                         "max_steps: 5900, residual_drop_orders: 6}")
    for method in ("single", "single_5900", "extrapolation", "matching_extrapolation",
                   "conservative", "classical", "mean_gradient_extrapolation"):
        out = os.path.join(tmp, method)
        case = early if method == "single_5900" else os.path.join(
            cases_dir, f"ramp_m20_chimera_{method}.yaml")
        co.run_case(redyn, case, out)
        summary = co.summary(out)
        pinf = summary["freestream_pressure"]
        zones = list(co.solution_zones(out).values())
        ratio, spread = ramp_plateau(out)
        beta, n = ramp_shock_angle(zones, pinf)
        sampled[method] = sample_zones(zones, points) / pinf
        results[method] = (ratio, beta)
        cl = summary["coefficients"]["CL"]
        fraction = summary.get("chimera", {}).get("fraction_of_run", 0.0)
        print(f"      {method}: {summary['iterations']} steps, {summary['residual_drop_orders']:.2f} orders, "
              f"CL {cl:.5f}, plateau spread {100 * spread:.2f}%, {len(zones)} zone(s), "
              f"{summary['wall_seconds']:.1f} s, Chimera {100 * fraction:.2f}% of the run")
        if method in ("single", "extrapolation"):
            check(abs(ratio / RAMP_PRESSURE_RATIO - 1) <= 0.01,
                  f"{method}: ramp pressure ratio {ratio:.2f} vs 293.42 (1%)")
            check(abs(beta - RAMP_SHOCK_ANGLE) <= 0.5,
                  f"{method}: shock angle {beta:.2f} deg vs 52.48 (0.5 deg), from {n} points")
        else:
            print(f"      {method}: ramp pressure ratio {ratio:.2f} ({100 * (ratio / RAMP_PRESSURE_RATIO - 1):+.2f}%), "
                  f"shock angle {beta:.2f} deg ({beta - RAMP_SHOCK_ANGLE:+.2f})")
    deviation = {}
    for method in ("single_5900", "extrapolation", "matching_extrapolation", "conservative",
                   "classical", "mean_gradient_extrapolation"):
        d = (sampled[method] - sampled["single"]) / jump
        check(np.all(np.isfinite(d)), f"{method}: every line point inside the grids")
        rms = float(np.sqrt(np.nanmean(d ** 2)))
        deviation[method] = rms
        per_line = ", ".join(f"x={x0}: {100 * np.sqrt(np.nanmean(dl ** 2)):.3f}%"
                             for x0, dl in zip(RAMP_LINES, np.split(d, len(RAMP_LINES))))
        print(f"      {method}: pressure deviation from the single grid, RMS {100 * rms:.3f}% of the jump "
              f"(max {100 * np.nanmax(np.abs(d)):.2f}%; {per_line})")
    check(deviation["extrapolation"] <= 0.01,
          f"extrapolation: RMS pressure deviation {100 * deviation['extrapolation']:.3f}% of the jump (<= 1%)")
    check(deviation["extrapolation"] <= 0.2 * deviation["classical"],
          f"extrapolation: deviation {deviation['extrapolation'] / deviation['classical']:.3f} of the "
          f"classical method's (<= 0.2)")
    check(deviation["matching_extrapolation"] <= 0.01,
          f"matching_extrapolation: RMS pressure deviation {100 * deviation['matching_extrapolation']:.3f}% "
          f"of the jump (<= 1%)")
    # eq. (1) with partner_states: mean_gradient (not the paper's), reported.
    print(f"      mean_gradient_extrapolation: deviation "
          f"{deviation['mean_gradient_extrapolation'] / deviation['classical']:.3f} of the "
          f"classical method's")


def stagnation_cp(mach, gamma=1.4):
    """Cp at a stagnation point: isentropic below Mach 1, behind a normal shock (Rayleigh pitot
    formula) above."""
    if mach < 1:
        p0 = (1 + 0.5 * (gamma - 1) * mach ** 2) ** (gamma / (gamma - 1))
    else:
        p0 = (((gamma + 1) ** 2 * mach ** 2) / (4 * gamma * mach ** 2 - 2 * (gamma - 1))) ** (
            gamma / (gamma - 1)) * (1 - gamma + 2 * gamma * mach ** 2) / (gamma + 1)
    return (p0 - 1) / (0.5 * gamma * mach ** 2)


# Grid-converged Euler loads of the NACA 0012 at alpha = 1.25 deg (Vassberg & Jameson, "In
# pursuit of grid convergence for two-dimensional Euler solutions", J. Aircraft 47(4), 2010,
# doi:10.2514/1.46737). M = 0.8: CL 0.3513, CD 0.0225 (pressure drag), CM -0.0382 about c/4,
# the values quoted in the issue. Cross-check of CL only: a public transcription of the paper's
# table 8 (CFL3D, no far-field vortex correction, 256^2..2048^2 grids: CL 0.35907, 0.35758,
# 0.35594, 0.35459) extrapolates to CL* = 0.34823, 0.9% below 0.3513; CD and CM were not
# re-verified here. M = 0.5 is subcritical: the exact drag is 0 and all computed drag is
# spurious (entropy error).
NACA_REFERENCE = {"naca0012_m08.yaml": {"CL": (0.3513, 0.02), "CD": (0.0225, 0.05)}}
SPURIOUS_DRAG_LIMIT = {"naca0012_m05.yaml": 5e-4}


def naca(case, mach, wall_nodes=288):
    """A NACA 0012 case run to its convergence criterion: outputs complete and consistent (one
    surface row per wall node of the case's mesh: 288 at level medium, 144 at coarse), the
    residual dropped as the case asks, the stagnation pressure within 2% of exact, and the loads
    against the grid-converged reference (NACA_REFERENCE, relative tolerances) or, subcritical,
    the drag below SPURIOUS_DRAG_LIMIT."""
    def test(tmp):
        out = os.path.join(tmp, "naca")
        co.run_case(redyn, os.path.join(cases_dir, case), out)
        summary = co.summary(out)
        check(summary["converged"], f"converged: {summary['stop_reason']} "
              f"({summary['residual_drop_orders']:.2f} orders)")
        for key in ("coefficients", "iterations", "residual_drop_orders", "wall_seconds", "nodes",
                    "node_stage_updates_per_second"):
            check(key in summary, f"summary.json has {key}")
        check(set(summary["coefficients"]) == {"CL", "CD", "CM", "CX", "CY"}, "2-D coefficients")
        rows = co.history(out)
        check(int(rows[-1]["step"]) == summary["iterations"] and "res_rho" in rows[0] and "CL" in rows[0],
              f"history.csv: {len(rows)} rows up to step {rows[-1]['step']}")
        surface = co.surface(out)
        check(len(surface) == wall_nodes, f"surface.csv: {len(surface)} wall nodes ({wall_nodes})")
        cp = max(float(r["cp"]) for r in surface)
        exact = stagnation_cp(mach)
        check(abs(cp / exact - 1) <= 0.02, f"stagnation Cp {cp:.4f} vs {exact:.4f} (2%)")
        coefficients = summary["coefficients"]
        for key, (reference, tolerance) in NACA_REFERENCE.get(case, {}).items():
            error = abs(coefficients[key] / reference - 1)
            check(error <= tolerance, f"{key} {coefficients[key]:.5f} vs {reference:.5f}: "
                  f"{100 * error:.2f}% (<= {100 * tolerance:g}%)")
        if case in SPURIOUS_DRAG_LIMIT:
            cd, limit = coefficients["CD"], SPURIOUS_DRAG_LIMIT[case]
            check(abs(cd) < limit, f"spurious drag |CD| {abs(cd) * 1e4:.2f} counts (< {limit * 1e4:g})")
    return test


def naca0012_m20_a20_medium(tmp):
    """The Mach 20 case on the medium mesh (21024 nodes, 288 wall nodes), where the leeward flow
    reaches zero temperature and the wake holds near vacuum beside dense gas: the a-posteriori
    fallback must carry it to the case's 5 orders of residual drop (it stopped at step 455 in
    session 14; docs/design.md, "NACA 0012, Mach 20"), here with up to 30000 steps (it converges
    at step 23298), with the stagnation pressure within 2% of the Rayleigh pitot value."""
    out = os.path.join(tmp, "medium")
    case = variant("naca0012_m20_a20.yaml", tmp, mesh='"naca(digits=0012,level=medium)"',
                   time="{mode: steady, cfl: 0.6, cfl_start: 0.1, cfl_ramp_steps: 500, "
                        "max_steps: 30000, residual_drop_orders: 5}")
    co.run_case(redyn, case, out)
    summary = co.summary(out)
    check("error" not in summary, f"no divergence: {summary.get('error', '')}")
    check(summary["converged"], f"converged: {summary['stop_reason']} "
          f"({summary['residual_drop_orders']:.2f} orders in {summary['iterations']} steps)")
    check(summary["a_posteriori_fallbacks"] > 0,
          f"{summary['a_posteriori_fallbacks']} node updates redone, "
          f"{summary['a_posteriori_vacuum_floors']} given the vacuum floor")
    surface = co.surface(out)
    check(len(surface) == 288, f"surface.csv: {len(surface)} wall nodes (288)")
    cp = max(float(r["cp"]) for r in surface)
    exact = stagnation_cp(20.0)
    check(abs(cp / exact - 1) <= 0.02, f"stagnation Cp {cp:.4f} vs {exact:.4f} (2%)")
    c = summary["coefficients"]
    print(f"      CL {c['CL']:.5f}, CD {c['CD']:.5f}, {summary['wall_seconds']:.1f} s")


def cylinder_m8(tmp):
    out = os.path.join(tmp, "cyl")
    co.run_case(redyn, os.path.join(cases_dir, "cylinder_m8.yaml"), out)
    summary = co.summary(out)
    surface = co.surface(out)
    cp = max(float(r["cp"]) for r in surface)
    exact = stagnation_cp(8.0)
    check(abs(cp / exact - 1) <= 0.01, f"stagnation Cp {cp:.4f} vs Rayleigh pitot {exact:.4f} (1%)")
    # Stand-off: along the stagnation line y = 0 ahead of the body (x < -R), the shock is where
    # the pressure crosses the mean of the free-stream and stagnation pressures.
    s = co.solution(out)
    pinf = summary["freestream_pressure"]
    line = (np.abs(s["CoordinateY"]) < 1e-9) & (s["CoordinateX"] < -0.5)
    x, p = s["CoordinateX"][line], s["Pressure"][line] / pinf
    o = np.argsort(x)
    x, p = x[o], p[o]
    level = 0.5 * (1 + p[-1])
    shock = next(x[k] + (level - p[k]) / (p[k + 1] - p[k]) * (x[k + 1] - x[k])
                 for k in range(len(x) - 1) if p[k] < level <= p[k + 1])
    standoff = (-0.5 - shock) / 0.5
    billig = 0.386 * math.exp(4.67 / 64.0)
    check(abs(standoff / billig - 1) <= 0.05, f"stand-off {standoff:.4f} R vs Billig {billig:.4f} R (5%)")


def vortex(tmp):
    """Isentropic vortex: at t the exact solution is the initial field moved by u t; L2 density
    error on three hybrid quadrilateral/triangle meshes, observed order >= 1.8."""
    errors = []
    for n in (20, 40, 80):
        out = os.path.join(tmp, f"vortex{n}")
        co.run_case(redyn, variant("vortex.yaml", tmp,
                                   mesh=f'"ramp(length=10,height=10,ramp_start=5,angle=0,'
                                        f'nx={n},ny={n},type=mixed)"'), out)
        s = co.solution(out)
        t = co.summary(out)["time"]
        gamma, eps = 1.4, 5.0
        x0 = 5.0 + 0.5 * t
        dx, dy = s["CoordinateX"] - x0, s["CoordinateY"] - 5.0
        r2 = dx ** 2 + dy ** 2
        tinf = 1.0 / gamma
        temperature = tinf - (gamma - 1) * eps ** 2 / (8 * gamma * math.pi ** 2) * np.exp(1 - r2)
        rho = (temperature / tinf) ** (1 / (gamma - 1))
        errors.append(math.sqrt(np.mean((s["Density"] - rho) ** 2)))
        print(f"      n={n}: L2 density error {errors[-1]:.3e}")
    for k in range(1, len(errors)):
        rate = math.log(errors[k - 1] / errors[k], 2)
        check(rate >= 1.8, f"observed L2 order {rate:.2f} (>= 1.8)")


def vortex_density(x, y, t, centre=(2.5, 5.0), speed=0.5, gamma=1.4, eps=5.0):
    """Exact density of the convected isentropic vortex (Yee, Sandham & Djomehri 1999; free-stream
    sound speed 1, so T_inf = 1/gamma): the initial field moved by speed * t along x."""
    r2 = (x - centre[0] - speed * t) ** 2 + (y - centre[1]) ** 2
    tinf = 1.0 / gamma
    temperature = tinf - (gamma - 1) * eps ** 2 / (8 * gamma * math.pi ** 2) * np.exp(1 - r2)
    return (temperature / tinf) ** (1 / (gamma - 1))


def vortex_error(out, cut=5.0):
    """Area-weighted L2 density error at the end of a vortex_chimera_* run against the exact
    solution, over the nodes within 3 core radii of the exact centre. Each zone counts on its
    own side of the cut line x = `cut` (overlapping grids count once); a node's area is its
    zone's area over its node count (uniform rectangles)."""
    t = co.summary(out)["time"]
    total = weight = 0.0
    zones = co.solution_zones(out)
    for z in zones.values():
        x, y = z["CoordinateX"], z["CoordinateY"]
        area = np.ptp(x) * np.ptp(y) / len(x)
        own = np.ones(len(x), bool)
        if len(zones) > 1:
            own = x <= cut + 1e-9 if np.mean(x) < cut else x >= cut - 1e-9
        near = own & ((x - 2.5 - 0.5 * t) ** 2 + (y - 5.0) ** 2 < 9.0)
        e = z["Density"][near] - vortex_density(x[near], y[near], t)
        total += area * np.sum(e ** 2)
        weight += area * near.sum()
    return math.sqrt(total / weight), t


def vortex_chimera_cases(methods):
    """The isentropic vortex convected through x = 5 (vortex_chimera_*): the density error at
    t = 10 (centre at x = 7.5, after the crossing) of each method is within 10% of the single
    grid's (extrapolation and conservative; the others are reported), and the sliding cases'
    right grid really moved."""
    def test(tmp):
        out = os.path.join(tmp, "single")
        co.run_case(redyn, os.path.join(cases_dir, "vortex_chimera_single.yaml"), out)
        single, t = vortex_error(out)
        print(f"      single: L2 density error {single:.4e} at t = {t:g}")
        for case, checked in methods:
            out = os.path.join(tmp, case)
            co.run_case(redyn, os.path.join(cases_dir, f"vortex_chimera_{case}.yaml"), out)
            error, t = vortex_error(out)
            summary = co.summary(out)
            h = co.history(out)
            defect = sum(float(r["defect_mass"]) for r in h)
            text = (f"{case}: L2 density error {error:.4e} at t = {t:g}, {error / single:.3f} of the "
                    f"single grid's (history rows' summed |mass defect| {defect:.2e}, Chimera "
                    f"{100 * summary['chimera']['fraction_of_run']:.1f}% of the run)")
            if checked:
                check(error <= 1.1 * single, text + " (<= 1.1)")
            else:
                print("      " + text)
            if "sliding" in case:
                y = np.array([float(r["y"]) for r in h])
                check(np.ptp(y) > 1.0, f"{case}: the right grid slid by {np.ptp(y):.2f} (history y)")
    return test


def vortex_rotating_error(out):
    """Density error of a vortex_chimera_rotating_* run at its end against the exact solution:
    RMS over a uniform 0.04 lattice of sample points within 3 core radii of the exact centre
    (inside the domain r < 5 about (5, 5)), each point interpolated linearly from the grid that
    owns it (the turned disc inside r = 2, the annulus outside; one grid for the reference)."""
    from scipy.interpolate import LinearNDInterpolator
    t = co.summary(out)["time"]
    zones = co.solution_zones(out)
    cx = 2.5 + 0.5 * t
    g = np.arange(-3.0, 3.0 + 1e-9, 0.04)
    x, y = (a.ravel() for a in np.meshgrid(cx + g, 5.0 + g))
    r = np.hypot(x - 5.0, y - 5.0)
    keep = ((x - cx) ** 2 + (y - 5.0) ** 2 < 9.0) & (r < 5.0 * math.cos(math.pi / 96) - 1e-6)
    x, y, r = x[keep], y[keep], r[keep]
    values = {name: LinearNDInterpolator(np.c_[z["CoordinateX"], z["CoordinateY"]],
                                         z["Density"])(x, y) for name, z in zones.items()}
    if len(values) == 1:
        rho = next(iter(values.values()))
    else:
        inner, outer = values["rotor"], values["stator"]
        # Between the two grids' inscribed polygons (O(h^2) slivers) take whichever covers.
        rho = np.where((r < 2.0) & ~np.isnan(inner), inner, outer)
        rho = np.where(np.isnan(rho), inner, rho)
    check(not np.isnan(rho).any(), f"{out}: every sample point covered by a grid")
    return math.sqrt(np.mean((rho - vortex_density(x, y, t)) ** 2)), t


def vortex_chimera_rotating(tmp):
    """The isentropic vortex through a turning inner disc (vortex_chimera_rotating_*): the
    conservative interface's density error after the crossing is within 10% of the joined
    single grid's, eq. (1) on the sliding points is reported, and the disc really turned."""
    runs = {m: os.path.join(tmp, m) for m in ("single", "conservative", "extrapolation",
                                              "mean_gradient_extrapolation")}
    co.run_cases_concurrently(redyn, [(os.path.join(cases_dir, f"vortex_chimera_rotating_{m}.yaml"),
                                       out) for m, out in runs.items()])
    single, t = vortex_rotating_error(runs["single"])
    print(f"      single (joined grid): density error {single:.4e} at t = {t:g}")
    for method in ("conservative", "extrapolation", "mean_gradient_extrapolation"):
        out = runs[method]
        error, t = vortex_rotating_error(out)
        h = co.history(out)
        defect = sum(float(r["defect_mass"]) for r in h)
        turned = max(float(r["alpha_deg"]) for r in h)
        text = (f"{method}: density error {error:.4e} at t = {t:g}, {error / single:.3f} of the "
                f"single grid's (summed |mass defect| {defect:.2e}, disc turned {turned:.1f} deg, "
                f"Chimera {100 * co.summary(out)['chimera']['fraction_of_run']:.1f}% of the run)")
        check(turned > 89.0, f"{method}: the disc turned by {turned:.2f} deg (90)")
        if method in ("conservative", "mean_gradient_extrapolation"):
            check(error <= 1.1 * single, text + " (<= 1.1)")
        else:
            print("      " + text)


def rotating_freestream(method):
    """Uniform flow through a pitching inner grid (rotating_freestream_*): uniform to 1e-12
    relative after the run in every grid, and the inner grid turned."""
    def test(tmp):
        out = os.path.join(tmp, method)
        co.run_case(redyn, os.path.join(cases_dir, f"rotating_freestream_{method}.yaml"), out)
        summary = co.summary(out)
        check(summary["iterations"] == 400, f"400 steps run ({summary['iterations']})")
        mach, alpha = 0.8, math.radians(10)
        ux, uy = mach * math.cos(alpha), mach * math.sin(alpha)
        for name, z in co.solution_zones(out).items():
            deviation = max(np.max(np.abs(z["Density"] - 1.0)),
                            np.max(np.abs(z["Pressure"] * 1.4 - 1.0)),
                            np.max(np.abs(z["VelocityX"] - ux)) / mach,
                            np.max(np.abs(z["VelocityY"] - uy)) / mach)
            check(deviation <= 1e-12, f"{method}: grid {name} uniform to {deviation:.2e} relative (<= 1e-12)")
        h = co.history(out)
        alpha_deg = np.array([float(r["alpha_deg"]) for r in h])
        check(np.ptp(alpha_deg) > 40, f"inner grid pitched over {np.ptp(alpha_deg):.1f} deg (history alpha_deg)")
        c = summary["chimera"]
        print(f"      Chimera {c['seconds']:.3f} s of {summary['wall_seconds']:.2f} s "
              f"({100 * c['fraction_of_run']:.2f}%)")
    return test


def naca_chimera(tmp):
    """The seed paper's Fig. 6/8 comparison (naca0012_m20_a20_chimera_*): the surface Cp of the
    extrapolating method within 1% (relative L2) of the single grid's, on the same near-body
    O-grid after the same number of steps; conservative and classical reported."""
    def wall_cp(out):
        rows = [r for r in co.surface(out) if r["patch"] == "wall"]
        xy = np.array([(float(r["x"]), float(r["y"])) for r in rows])
        cp = np.array([float(r["cp"]) for r in rows])
        o = np.lexsort((xy[:, 1], xy[:, 0]))
        return xy[o], cp[o]
    out = os.path.join(tmp, "single")
    co.run_case(redyn, os.path.join(cases_dir, "naca0012_m20_a20_chimera_single.yaml"), out)
    xy0, cp0 = wall_cp(out)
    s0 = co.summary(out)
    print(f"      single: {s0['iterations']} steps, {s0['residual_drop_orders']:.2f} orders, "
          f"CL {s0['coefficients']['CL']:.5f}, CD {s0['coefficients']['CD']:.5f}, max Cp {cp0.max():.4f}")
    # Reported, not checked: the first-order run the comparison needs (see the case files)
    # overshoots the Rayleigh pitot value at the stagnation point.
    exact = stagnation_cp(20.0)
    print(f"      single: stagnation Cp {cp0.max():.4f} vs Rayleigh pitot {exact:.4f} "
          f"({100 * (cp0.max() / exact - 1):+.1f}%)")
    for method in ("extrapolation", "conservative", "classical"):
        out = os.path.join(tmp, method)
        co.run_case(redyn, os.path.join(cases_dir, f"naca0012_m20_a20_chimera_{method}.yaml"), out)
        xy, cp = wall_cp(out)
        s = co.summary(out)
        check(len(cp) == len(cp0) and np.max(np.abs(xy - xy0)) < 1e-12,
              f"{method}: the same {len(cp)} wall nodes as the single grid")
        deviation = np.linalg.norm(cp - cp0) / np.linalg.norm(cp0)
        c = s["chimera"]
        text = (f"{method}: surface Cp deviation {100 * deviation:.3e}% (relative L2; max "
                f"|dCp| {np.max(np.abs(cp - cp0)):.3e}), {s['iterations']} steps, CL {s['coefficients']['CL']:.5f}, "
                f"CD {s['coefficients']['CD']:.5f}, Chimera {100 * c['fraction_of_run']:.2f}% of the run")
        if method == "extrapolation":
            check(deviation <= 0.01, text + " (<= 1%)")
        else:
            print("      " + text)


def sweep_example(tmp):
    """cases/sweep_example.yaml end to end: 12 forced-pitch cases (3 Mach x 2 alpha x 2 k) from
    6 shared steady pre-runs; every case analysed over its last two periods, periodic, damped
    (Cm_q + Cm_alphadot < 0), with a lift slope that grows with Mach number as compressibility
    says (Prandtl-Glauert: 1/beta rises 1.05 -> 1.15 -> 1.40 from M 0.3 to 0.5 to 0.7)."""
    import csv
    import time
    out = os.path.join(tmp, "sweep")
    start = time.monotonic()
    r = subprocess.run([redyn, "sweep", os.path.join(cases_dir, "sweep_example.yaml"), "-o", out],
                       capture_output=True, text=True, timeout=3000)
    seconds = time.monotonic() - start
    check(r.returncode == 0, f"redyn sweep exit {r.returncode}: {r.stderr[-600:]}")
    if r.returncode != 0:
        return
    rows = list(csv.DictReader(open(os.path.join(out, "derivatives.csv"))))
    check(len(rows) == 12, f"{len(rows)} rows in derivatives.csv (12)")
    for row in rows:
        label = f"M {row['mach']} alpha {row['alpha']} k {row['k']}"
        values = {key: float(row[key]) for key in ("Cm_alpha", "Cm_q_plus_Cm_alphadot", "CL_alpha")}
        check(all(math.isfinite(v) for v in values.values()), f"{label}: finite derivatives")
        check(values["Cm_q_plus_Cm_alphadot"] < 0, f"{label}: damped, Cm_q + Cm_alphadot "
              f"{values['Cm_q_plus_Cm_alphadot']:.4f} < 0")
        with open(os.path.join(out, "cases", row["case"], "derivatives.json")) as f:
            d = json.load(f)
        check(d["periods_used"] == 2 and d["periodic"],
              f"{label}: {d['periods_used']} periods analysed (2), periodic {d['periodic']}")
    for alpha in ("0", "2"):
        for k in ("0.05", "0.1"):
            slope = [float(r["CL_alpha"]) for r in sorted(rows, key=lambda r: float(r["mach"]))
                     if r["alpha"] == alpha and r["k"] == k]
            check(slope[0] < slope[1] < slope[2],
                  f"alpha {alpha} k {k}: CL_alpha {', '.join(f'{v:.3f}' for v in slope)} grows with Mach")
    print(f"      12 cases in {seconds:.0f} s ({12 * 3600 / seconds:.0f} cases per hour; the "
          f"README's goal: under 600 s on 2 cores)")


tests = {"sod": sod, "freestream_3d": freestream_3d, "ramp_m20": ramp_m20,
         "capsule2d_pitch_m08": capsule2d_pitch_m08, "capsule3d_yaw_m08": capsule3d_yaw_m08,
         "freestream_moving": freestream_moving, "naca0012_release": naca0012_release,
         "naca0012_pitch": naca0012_pitch, "naca0012_forced_hinge": naca0012_forced_hinge,
         "naca0012_m05": naca("naca0012_m05.yaml", 0.5),
         "naca0012_m08": naca("naca0012_m08.yaml", 0.8),
         "naca0012_m20_a20": naca("naca0012_m20_a20.yaml", 20.0, wall_nodes=144),
         "naca0012_m20_a20_medium": naca0012_m20_a20_medium,
         "cylinder_m8": cylinder_m8, "vortex": vortex,
         "theodorsen_naca0012_qc": theodorsen("theodorsen_naca0012_qc.yaml", -0.5),
         "theodorsen_naca0012_le": theodorsen("theodorsen_naca0012_le.yaml", -1.0),
         "ramp_m20_chimera": ramp_m20_chimera,
         "naca0012_m20_a20_chimera": naca_chimera,
         # Eq. (1) averages displaced points after every stage: on non-matching points that
         # smooths the vortex along the line (docs/chimera.md), so only the matching variant of
         # the extrapolating method is held to 10%; the others are reported.
         # *_mean_gradient_extrapolation: eq. (1) with each pair's offset corrected by the mean
         # of the two limited gradients (partner_states: mean_gradient), held to 10% as well.
         "vortex_chimera": vortex_chimera_cases([("matching_extrapolation", True),
                                                 ("conservative", True),
                                                 ("extrapolation", False), ("classical", False),
                                                 ("mean_gradient_extrapolation", True),
                                                 ("matching_mean_gradient_extrapolation", True)]),
         "vortex_chimera_rotating": vortex_chimera_rotating,
         "vortex_chimera_sliding": vortex_chimera_cases([("sliding_conservative", True),
                                                         ("sliding_extrapolation", False),
                                                         ("sliding_mean_gradient_extrapolation",
                                                          True)]),
         "rotating_freestream_extrapolation": rotating_freestream("extrapolation"),
         "rotating_freestream_mean_gradient_extrapolation":
             rotating_freestream("mean_gradient_extrapolation"),
         "rotating_freestream_conservative": rotating_freestream("conservative"),
         "rotating_freestream_classical": rotating_freestream("classical"),
         "sweep_example": sweep_example}
with tempfile.TemporaryDirectory() as tmp:
    tests[name](tmp)
if check.failed:
    print(f"{name}: FAILED")
    sys.exit(1)
print(f"{name}: passed")
