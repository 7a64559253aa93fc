# vortex_chimera_sliding_extrapolation.yaml with eq. (1)'s partner states carried to the receiving point by
# their limited gradients, the mean of both nodes' per pair (partner_states: mean_gradient, docs/chimera.md section 1; not the paper's).
# vortex_chimera_extrapolation.yaml with the right grid sliding along the common line x = 5: a
# prescribed plunge y = 0.6 sin(0.8 t) (0.6 = 2.6 cells of the right grid), so the pairing of
# the non-matching points changes every stage; the ends of the line (y near 0 and 10, far from
# the vortex) are partly unpartnered. Coupling: extrapolation.
name: vortex_chimera_sliding_mean_gradient_extrapolation
grids:
  - name: left
    mesh: "rectangle(x0=0,x1=5,y0=0,y1=10,nx=20,ny=40,type=quad)"
    boundaries:
      xmin: {type: farfield}
      ymin: {type: farfield}
      ymax: {type: farfield}
  - name: right
    mesh: "rectangle(x0=5,x1=10,y0=0,y1=10,nx=20,ny=44,type=quad)"
    motion: body
    boundaries:
      xmax: {type: farfield}
      ymin: {type: farfield}
      ymax: {type: farfield}
chimera:
  interfaces:
    - {name: cut, a: {grid: left, patch: xmax}, b: {grid: right, patch: xmin}, coupling: extrapolation, partner_states: mean_gradient}
freestream: {mach: 0.5, alpha_deg: 0}
initial: {type: isentropic_vortex, center: [2.5, 5], strength: 5, radius: 1}
numerics: {flux: roe, order: 2, gradient: least_squares, limiter: none}
time: {mode: unsteady, unsteady_scheme: rk3, cfl: 0.8, end_time: 10, max_steps: 100000}
loads: {patches: [xmax]}
body: {reference_point: [7.5, 5, 0]}
motion: {kind: plunge, omega: 0.8, plunge_amplitude: 0.6}
output: {history_interval: 10}
