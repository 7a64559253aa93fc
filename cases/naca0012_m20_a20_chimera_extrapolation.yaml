# The seed paper's Fig. 6/8 set-up: the near-body O-grid of naca0012_m20_a20_chimera_single.yaml
# (144 cells round, far field circle of radius 1 about mid-chord) inside a background annulus
# (1 < r < 10 about (0.5, 0), 128 cells round: the points on the common circle do not match).
# Coupling: extrapolation (docs/chimera.md).
name: naca0012_m20_a20_chimera_extrapolation
grids:
  - name: airfoil
    mesh: "naca(digits=0012,level=coarse,farfield_radius=1)"
    boundaries:
      wall: {type: slip_wall}
  - name: background
    mesh: "translate(of=cylinder(radius=1,farfield_radius=10,surface_cells=128,normal_cells=24,quad_layers=4,first_cell_height=0.03,growth_ratio=1.1),dx=0.5)"
    boundaries:
      farfield: {type: farfield}
chimera:
  interfaces:
    - {name: circle, a: {grid: airfoil, patch: farfield}, b: {grid: background, patch: wall}, coupling: extrapolation}
freestream: {mach: 20, alpha_deg: 20}
# First-order HLLC: with cases/naca0012_m20_a20.yaml's numerics (AUSM+-up, second order after
# 500 steps) this flow diverged on the single grid at step 213 (leeward expansion, x = 0.067),
# and HLLC/Roe at second order at step 501 near the trailing edge (commit 86ed6bb). Since the
# a-posteriori fallback (numerics.a_posteriori_fallback) those runs finish, and the single-grid
# case converges with its limiter frozen (docs/design.md); the comparison of the couplings keeps
# the first-order run, whose surface solution it compares to round-off.
numerics: {flux: hllc, order: 1}
# A fixed step count for all four methods (the single grid drops about 3 orders in 3000 steps
# and stalls): residual_drop_orders is out of reach on purpose.
time: {mode: steady, cfl: 0.6, cfl_start: 0.1, cfl_ramp_steps: 500, max_steps: 3000, residual_drop_orders: 15}
loads: {patches: [wall], reference_area: 1, reference_length: 1, moment_point: [0.25, 0, 0]}
output: {history_interval: 10}
