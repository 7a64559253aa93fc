# NACA 0012, M = 0.8, alpha = 1.25 deg, inviscid, steady (AGARD AR-211 test case 1).
# Newton-Krylov steady iteration (docs/design.md, transonic NACA 0012): van Albada's smooth
# edge limiter (the shock), a short first-order start, the whole update scaled by one factor
# where it would change density or pressure by more than half (a damped Newton step), and the
# CFL number following that factor from 5 up to 2000 (pseudo-transient continuation).
name: naca0012_m08
mesh: "naca(digits=0012,level=medium)"
freestream: {mach: 0.8, alpha_deg: 1.25}
boundaries:
  wall: {type: slip_wall}
  farfield: {type: farfield}
numerics: {flux: roe, order: 2, gradient: green_gauss, limiter: van_albada, venkatakrishnan_k: 5,
           first_order_steps: 50}
time: {mode: steady, scheme: implicit, implicit_sweeps: 3, krylov_iterations: 40,
       krylov_tolerance: 0.1, relaxation: uniform, cfl_adapt: true, cfl: 2000, cfl_start: 5,
       max_steps: 400, residual_drop_orders: 8}
loads: {patches: [wall], reference_area: 1, reference_length: 1, moment_point: [0.25, 0, 0]}
output: {history_interval: 10}
