# The flow of naca0012_m20_a20_chimera_single.yaml with classical overlapping Chimera: the same
# near-body O-grid (far field circle of radius 1 about mid-chord) over a background rectangle
# [-1, 2.5] x [-1.8, 1.8] (h = 0.03); the airfoil's wall cuts a hole in the background, whose
# two fringe layers round the hole are interpolated from the O-grid; the O-grid's outer circle
# and the ring inside it are its outer fringe, interpolated from the background.
name: naca0012_m20_a20_chimera_classical
grids:
  - name: airfoil
    mesh: "naca(digits=0012,level=coarse,farfield_radius=1)"
    boundaries:
      wall: {type: slip_wall}
  - name: background
    mesh: "rectangle(x0=-1,x1=2.5,y0=-1.8,y1=1.8,nx=117,ny=120,type=mixed)"
    boundaries:
      xmin: {type: farfield}
      xmax: {type: farfield}
      ymin: {type: farfield}
      ymax: {type: farfield}
chimera:
  overset:
    grids:
      - {grid: background}
      - {grid: airfoil, wall: [wall], outer: [farfield]}
    hole_offset: 0.02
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
