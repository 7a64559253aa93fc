# vortex_chimera_rotating_extrapolation.yaml with eq. (1)'s partner states carried to the receiving point by
# their limited gradients, the mean of both nodes' per pair (partner_states: mean_gradient, docs/chimera.md section 1; not the paper's).
# The isentropic vortex of vortex_chimera_single.yaml (eps 5, Mach 0.5, from (2.5, 5) to t = 10)
# on a circular domain of radius 5 about (5, 5): an inner disc of radius 2 (square core blended
# into the circle, 96 points round) turning about (5, 5) by 90 sin(pi t / 20) deg (monotone from
# 0 to 90 deg over the run, rim speed up to 0.49) inside an annulus 2 < r < 5 (12 polar rings),
# the two meeting on the circle r = 2, whose points slide past each other from the first step.
# The vortex crosses the turning disc and leaves it. Reference: vortex_chimera_rotating_single,
# the same two grids joined into one (node for node). Coupling: extrapolation.
name: vortex_chimera_rotating_mean_gradient_extrapolation
grids:
  - name: rotor
    mesh: "translate(of=disc(radius=2,surface_cells=96,rings=8,core=0.7),dx=5,dy=5)"
    motion: body
  - name: stator
    mesh: "translate(of=annulus(inner_radius=2,outer_radius=5,surface_cells=96,rings=12),dx=5,dy=5)"
    boundaries:
      outer: {type: farfield}
chimera:
  interfaces:
    - {name: circle, a: {grid: rotor, patch: farfield}, b: {grid: stator, patch: inner}, coupling: extrapolation, partner_states: mean_gradient}
freestream: {mach: 0.5, alpha_deg: 0}
initial: {type: isentropic_vortex, center: [2.5, 5], strength: 5, radius: 1}
numerics: {flux: roe, order: 2, gradient: least_squares, limiter: none}
time: {mode: unsteady, unsteady_scheme: rk3, cfl: 0.8, end_time: 10, max_steps: 100000}
loads: {patches: [outer]}
body: {reference_point: [5, 5, 0]}
motion: {kind: pitch, omega: 0.15707963267948966, amplitude_deg: 90}
output: {history_interval: 10}
