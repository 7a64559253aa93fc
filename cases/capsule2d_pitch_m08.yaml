# The default main case: the seed paper's Fig. 10 conditions in 2-D. A Soyuz-like capsule
# section (diameter 1 = reference length; nose at x = 0) at M = 0.8 pitches harmonically about
# x = 0.35 D on its axis: mean alpha 45 deg, amplitude 5 deg, k = omega D / (2 V) = 0.05 (2 Hz
# for a 2.2 m vehicle at Mach 0.8 at sea level: k = 2 pi 2 * 2.2 / (2 * 272) = 0.05). The
# near-body grid (outer circle of radius 1.6 about the pivot) moves with the capsule inside a
# stationary background annulus; the two meet on that circle and are coupled by the seed
# paper's extrapolating Chimera, eq. (1). First order in space (docs/design.md: the
# second-order steady iteration is open). A held start (steady implicit steps at alpha = 45
# deg until the residual dropped 3 orders), then dual time stepping, 96 steps per period, with
# the inner iterations' blocks formed at every iteration (frozen blocks diverge here) and run
# at inner CFL 100 to 3 orders (at most 60; Cm_q + Cm_alphadot within 1% of a 4-order run's, see
# docs/design.md, "Dual time on Chimera grids"), until
# the response is periodic (motion.periodicity: the harmonics of the last period within 1% of
# the period before's, every coefficient; about 6 periods, at most 8); `redyn run` writes
# derivatives.json from the last 3 periods with Cm_alpha and Cm_q + Cm_alphadot, and
# scripts/run-default.sh draws the hysteresis loop.
name: capsule2d_pitch_m08
grids:
  - name: capsule
    mesh: "capsule(diameter=1,farfield_radius=1.6,farfield_center_x=0.35,level=coarse,normal_cells=28)"
    motion: body
    boundaries:
      wall: {type: slip_wall}
  - name: background
    mesh: "translate(of=cylinder(radius=1.6,farfield_radius=30,surface_cells=160,normal_cells=40,quad_layers=4,first_cell_height=0.06,growth_ratio=1.1),dx=0.35)"
    boundaries:
      farfield: {type: farfield}
chimera:
  interfaces:
    - {name: near_body, a: {grid: capsule, patch: farfield}, b: {grid: background, patch: wall}, coupling: extrapolation}
freestream: {mach: 0.8, alpha_deg: 45}
numerics: {flux: roe, order: 1}
time:
  mode: unsteady
  unsteady_scheme: dual_time
  time_step: 0.8181230868723419
  inner_iterations: 60
  inner_tolerance: 3
  inner_cfl: 100
  inner_jacobian: updated
  implicit_sweeps: 6
  end_time: 628.31853071795864
  max_steps: 100000
loads: {patches: [wall], reference_area: 1, reference_length: 1, moment_point: [0.35, 0, 0]}
body: {reference_point: [0.35, 0, 0], release: {cfl: 5, residual_drop_orders: 3, max_steps: 300}}
motion:
  {kind: pitch, k: 0.05, amplitude_deg: 5, mean_alpha_deg: 45,
   periodicity: {tolerance: 0.01, startup_periods: 1, analysis_periods: 3}}
output: {history_interval: 1, solution_interval: 0, progress: auto}
