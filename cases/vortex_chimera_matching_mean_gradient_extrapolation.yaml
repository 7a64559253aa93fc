# vortex_chimera_matching_extrapolation.yaml with eq. (1)'s partner states carried to the receiving point by
# their limited gradients, the mean of both nodes' per pair (partner_states: mean_gradient, docs/chimera.md section 1; not the paper's).
# vortex_chimera_extrapolation.yaml with matching points on the common line x = 5 (both grids
# 40 cells high): eq. (1) then merges each pair of coincident half cells into one cell. The
# non-matching case shows what the repeated averaging of displaced points costs.
name: vortex_chimera_matching_mean_gradient_extrapolation
grids:
  - name: left
    mesh: "rectangle(x0=0,x1=5,y0=0,y1=10,nx=20,ny=40,type=quad)"
    boundaries:
      xmin: {type: farfield}
      ymin: {type: farfield}
      ymax: {type: farfield}
  - name: right
    mesh: "rectangle(x0=5,x1=10,y0=0,y1=10,nx=20,ny=40,type=quad)"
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
