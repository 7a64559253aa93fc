# rotating_freestream_extrapolation.yaml with eq. (1)'s partner states carried to the receiving point by
# their limited gradients, the mean of both nodes' per pair (partner_states: mean_gradient, docs/chimera.md section 1; not the paper's).
# Uniform flow (Mach 0.8, alpha 10 deg) through two annular grids that meet on the circle r = 1
# with non-matching points (96 against 80 cells around): the inner annulus (0.4 < r < 1, its
# inner circle a far field carrying the free stream) pitches harmonically about the common
# centre by +-30 deg, the outer one (1 < r < 4) is fixed. Coupling: extrapolation. Both grids
# satisfy the geometric conservation law, so the flow must stay uniform to round-off; the
# interface is the only thing that can disturb it (tests/cases/test_cases.py).
name: rotating_freestream_mean_gradient_extrapolation
grids:
  - name: rotor
    mesh: "cylinder(radius=0.4,farfield_radius=1,surface_cells=96,normal_cells=12,quad_layers=4,first_cell_height=0.03,growth_ratio=1.1)"
    motion: body
    boundaries:
      wall: {type: farfield}
  - name: stator
    mesh: "cylinder(radius=1,farfield_radius=4,surface_cells=80,normal_cells=16,quad_layers=4,first_cell_height=0.06,growth_ratio=1.1)"
    boundaries:
      farfield: {type: farfield}
chimera:
  interfaces:
    - {name: circle, a: {grid: rotor, patch: farfield}, b: {grid: stator, patch: wall}, coupling: extrapolation, partner_states: mean_gradient}
freestream: {mach: 0.8, alpha_deg: 10}
numerics: {flux: roe, order: 2, gradient: least_squares, limiter: venkatakrishnan}
time: {mode: unsteady, unsteady_scheme: rk3, cfl: 0.8, end_time: 100, max_steps: 400}
loads: {patches: [wall]}
body: {reference_point: [0, 0, 0]}
# Harmonic pitch about the common centre: 30 deg amplitude, omega 5 (about 0.8 of a period).
motion: {kind: pitch, omega: 5, amplitude_deg: 30, phase_deg: 20}
output: {history_interval: 10}
