# vortex_chimera_extrapolation.yaml with eq. (1)'s partner states carried to the receiving point by
# their limited gradients, the mean of both nodes' per pair (partner_states: mean_gradient, docs/chimera.md section 1; not the paper's).
# The vortex of vortex_chimera_single.yaml crossing a common surface at x = 5 between two grids
# whose points do not match: left [0, 5] x [0, 10] with 20 x 40 cells, right [5, 10] x [0, 10]
# with 20 x 44 cells. Coupling: extrapolation (docs/chimera.md).
name: vortex_chimera_mean_gradient_extrapolation
grids:
  - name: left
    mesh: "rectangle(x0=0,x1=5,y0=0,y1=10,nx=20,ny=40,type=quad)"
    boundaries:
      xmin: {type: farfield}
      ymin: {type: farfield}
      ymax: {type: farfield}
  - name: right
    mesh: "rectangle(x0=5,x1=10,y0=0,y1=10,nx=20,ny=44,type=quad)"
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
loads: {patches: [xmin]}
output: {history_interval: 10}
