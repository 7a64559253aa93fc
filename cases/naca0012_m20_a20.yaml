# NACA 0012 at M = 20, alpha = 20 deg, inviscid (the seed paper's Fig. 6/8 flow, single grid:
# the reference of the Chimera cases).
name: naca0012_m20_a20
mesh: "naca(digits=0012,level=coarse)"
freestream: {mach: 20, alpha_deg: 20}
boundaries:
  wall: {type: slip_wall}
  farfield: {type: farfield}
# The leeward flow over the aft upper surface expands to within round-off of vacuum: the
# a-posteriori fallback (numerics.a_posteriori_fallback, on by default) redoes the updates there
# with first-order HLLC fluxes. Venkatakrishnan-Wang with eps 0.003 as on the Mach 20 ramp; the
# limiter frozen after 3000 steps, which also makes the fallback persistent, so that the scheme
# stops switching and the residual converges (docs/design.md; Venkatakrishnan K 5 unfrozen
# stalls at 2.3 orders, frozen converges with a stagnation Cp 7.9 % high).
numerics: {flux: ausm+up, order: 2, gradient: least_squares, limiter: venkatakrishnan_wang, wang_epsilon: 0.003, first_order_steps: 500, freeze_limiter_after: 3000}
time: {mode: steady, cfl: 0.6, cfl_start: 0.1, cfl_ramp_steps: 500, max_steps: 20000, residual_drop_orders: 5}
loads: {patches: [wall], reference_area: 1, reference_length: 1, moment_point: [0.25, 0, 0]}
output: {history_interval: 10}
