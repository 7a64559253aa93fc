# NACA 0012, M = 0.5, alpha = 1.25 deg, inviscid, steady (subsonic: the drag is spurious).
# Newton-Krylov steady iteration (docs/design.md, second-order NACA 0012): no limiter (no
# shock), a short first-order start, CFL 5 -> 2000 over 100 steps.
name: naca0012_m05
mesh: "naca(digits=0012,level=medium)"
freestream: {mach: 0.5, alpha_deg: 1.25}
boundaries:
  wall: {type: slip_wall}
  farfield: {type: farfield}
numerics: {flux: roe, order: 2, gradient: green_gauss, limiter: none, first_order_steps: 50}
time: {mode: steady, scheme: implicit, implicit_sweeps: 3, krylov_iterations: 40,
       krylov_tolerance: 0.1, cfl: 2000, cfl_start: 5, cfl_ramp_steps: 100, max_steps: 1000,
       residual_drop_orders: 8}
loads: {patches: [wall], reference_area: 1, reference_length: 1, moment_point: [0.25, 0, 0]}
output: {history_interval: 10}
