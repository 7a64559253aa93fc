# Forced yaw of a 3-D Soyuz-like capsule (diameter 2.2, the section of capsule2d_pitch_m08
# revolved into 8 segments, 1342 nodes, first order): M = 0.8, mean angle of attack 20 deg, yaw
# amplitude 2 deg about the body's vertical axis through the pivot 0.7 aft of the nose (on the
# axis), k = omega D / (2 V) = 0.05, dual time with 24 steps per period. The body is pitched to
# alpha0 by the grid (free stream along x), so the flow frame is not the body frame:
# derivatives.json gives Cn, Cl, CY in the body's flight-mechanics axes
# (dynamics/forced_oscillation.hpp): Cn_beta cos(alpha0) and Cn_r - Cn_betadot cos(alpha0).
# The test (tests/cases/test_cases.py) runs the same flow with the free stream at 20 deg and the
# body unpitched and asks for the same derivatives, and for zero rolling moment (a body of
# revolution about its axis).
name: capsule3d_yaw_m08
mesh: "capsule3d(surface_cells=32,normal_cells=10,quad_layers=3,segments=8)"
freestream: {mach: 0.8, alpha_deg: 0}
boundaries:
  wall: {type: slip_wall}
  farfield: {type: farfield}
numerics: {flux: roe, order: 1}
time:
  mode: unsteady
  unsteady_scheme: dual_time
  time_step: 7.199483164476608
  inner_iterations: 20
  inner_tolerance: 2
  inner_cfl: 20
  inner_jacobian: updated
  implicit_sweeps: 6
  end_time: 1036.7255756846316
  max_steps: 100000
# Held until the steady flow at alpha0 has dropped 3 orders (an impulsive start diverges the
# first physical step).
body: {reference_point: [0.7, 0, 0], release: {cfl: 5, residual_drop_orders: 3, max_steps: 300}}
loads: {patches: [wall], reference_area: 3.8013271108436504, reference_length: 2.2, moment_point: [0.7, 0, 0]}
motion:
  {kind: yaw, k: 0.05, amplitude_deg: 2, mean_alpha_deg: 20,
   periodicity: {tolerance: 0.003, startup_periods: 1, analysis_periods: 2}}
output: {history_interval: 1, solution_interval: 0, progress: never}
