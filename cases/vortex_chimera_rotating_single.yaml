# Single-grid reference of vortex_chimera_rotating_*: the inner disc and the annulus of those
# cases joined into one grid (disc(...) with outer rings: the same nodes, bit for bit), fixed.
name: vortex_chimera_rotating_single
mesh: "translate(of=disc(radius=2,surface_cells=96,rings=8,core=0.7,outer_radius=5,outer_rings=12),dx=5,dy=5)"
boundaries:
  farfield: {type: farfield}
freestream: {mach: 0.5, alpha_deg: 0}
initial: {type: isentropic_vortex, center: [2.5, 5], strength: 5, radius: 1}
numerics: {flux: roe, order: 2, gradient: least_squares, limiter: none}
time: {mode: unsteady, unsteady_scheme: rk3, cfl: 0.8, end_time: 10, max_steps: 100000}
loads: {patches: [farfield]}
output: {history_interval: 10}
