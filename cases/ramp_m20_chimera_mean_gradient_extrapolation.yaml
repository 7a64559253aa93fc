# ramp_m20_chimera_extrapolation.yaml with eq. (1)'s partner states carried to the receiving point by
# their limited gradients, the mean of both nodes' per pair (partner_states: mean_gradient, docs/chimera.md section 1; not the paper's).
# The seed paper's Fig. 9 flow (inviscid Mach 20 over a 40-degree ramp) on two grids that meet
# at x = 0.6, where the oblique shock crosses: upstream 120 and downstream 100 cells from wall to
# top, so the points on the common line do not match. The seed paper's extrapolating Chimera:
# each grid extrapolates its states to the line (outflow), eq. (1) couples the points across it
# after every stage. Compared with ramp_m20_chimera_single.yaml (same settings, one grid).
name: ramp_m20_chimera_mean_gradient_extrapolation
grids:
  - name: upstream
    mesh: "ramp(length=1,height=0.8,ramp_start=0.3,angle=40,nx=160,ny=120,type=quad,x_end=0.6)"
    boundaries:
      inflow: {type: supersonic_inflow}
      wall: {type: slip_wall}
      symmetry: {type: supersonic_outflow}
  - name: downstream
    mesh: "ramp(length=1,height=0.8,ramp_start=0.3,angle=40,nx=160,ny=100,type=quad,x_begin=0.6)"
    boundaries:
      outflow: {type: supersonic_outflow}
      wall: {type: slip_wall}
      symmetry: {type: supersonic_outflow}
chimera:
  interfaces:
    - {name: cut, a: {grid: upstream, patch: interface}, b: {grid: downstream, patch: interface}, coupling: extrapolation, partner_states: mean_gradient}
freestream: {mach: 20, alpha_deg: 0}
numerics: {flux: ausm+up, order: 2, gradient: least_squares, limiter: venkatakrishnan_wang, wang_epsilon: 0.003, first_order_steps: 500, wall_pressure: reflection}
time: {mode: steady, cfl: 0.8, cfl_start: 0.2, cfl_ramp_steps: 200, max_steps: 6000, residual_drop_orders: 6}
loads: {patches: [wall], reference_area: 1, reference_length: 1, moment_point: [0, 0, 0]}
output: {history_interval: 10}
