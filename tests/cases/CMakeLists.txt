# Every case in cases/ is a test: it runs `redyn run` and computes its error from the outputs.
# Label `regression` runs in the default suite; `validation` is the long one
# (scripts/test.sh -L validation).
function(redyn_add_case_test name label)
  add_test(NAME "case.${name}"
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_cases.py $<TARGET_FILE:redyn>
            ${PROJECT_SOURCE_DIR}/cases ${name})
  set_tests_properties("case.${name}" PROPERTIES LABELS ${label} TIMEOUT 3000
    ENVIRONMENT "OMP_PROC_BIND=spread;OMP_PLACES=threads")
endfunction()

redyn_add_case_test(sod regression)
redyn_add_case_test(freestream_3d regression)
redyn_add_case_test(vortex regression)
redyn_add_case_test(freestream_moving regression)
# The Mach 20 ramp: converges 6 orders in about 3600 steps (reflection wall pressure,
# Venkatakrishnan-Wang limiter; docs/design.md), about 70 s on one thread.
redyn_add_case_test(ramp_m20 regression)
# Forced yaw of a 3-D capsule, twice (body pitched / free stream turned), about 25 s.
redyn_add_case_test(capsule3d_yaw_m08 regression)
# Long runs with the issue's acceptance checks that have exact references (stagnation pressure,
# Billig's stand-off).
# Moving bodies: the released pitch of the seed paper's Fig. 4 (explicit and dual time) and
# prescribed harmonic pitch to a periodic state.
# naca0012_forced_hinge: free flight (the release) against forced oscillation about its hinge.
foreach(name naca0012_m05 naca0012_m08 naca0012_m20_a20 naca0012_release naca0012_pitch
        naca0012_forced_hinge)
  redyn_add_case_test(${name} validation)
endforeach()
# The Mach 20 NACA case on the medium mesh to 5 orders (the fallback's rebuild, vacuum floor and
# passes; docs/design.md), about 90 s on two threads.
redyn_add_case_test(naca0012_m20_a20_medium validation)
# The Mach 8 cylinder forebody passes (stand-off 0.1 %, stagnation pressure 0.97 % of the 1 %
# allowed) in 5000 explicit steps, 1-5 min on 2 threads: validation because it is long, and
# because its second-order iteration stalls at ~2 orders, so the margin on the stagnation
# pressure is thin.
redyn_add_case_test(cylinder_m8 validation)
# The default main case (README): the pitching capsule on two Chimera grids, a few minutes.
redyn_add_case_test(capsule2d_pitch_m08 validation)
# Thin-airfoil validation: the first harmonic of CL in 1 deg pitch at M = 0.3, k = 0.05, 0.1,
# 0.2 against Theodorsen (corrected for thickness and compressibility), about the quarter chord
# and the leading edge; three runs of a 7 300-node mesh each.
foreach(name theodorsen_naca0012_qc theodorsen_naca0012_le)
  redyn_add_case_test(${name} validation)
endforeach()
# Chimera (docs/chimera.md). Default suite: uniform flow through a pitching inner grid (must stay
# uniform to 1e-12 with every coupling) and the isentropic vortex crossing a common line, fixed
# and sliding, or a turning inner disc (error after the crossing within 10% of the single
# grid's for the conservative interface and, on matching points, for eq. (1); the rest
# reported): a few seconds each.
foreach(name rotating_freestream_extrapolation rotating_freestream_conservative
             rotating_freestream_classical rotating_freestream_mean_gradient_extrapolation
             vortex_chimera vortex_chimera_sliding vortex_chimera_rotating)
  redyn_add_case_test(${name} regression)
endforeach()
# The seed paper's Fig. 9 (ramp, 7 x 6000 steps, eq. (1) with mean-gradient partner states reported) and Fig. 6/8 (NACA 0012 M 20, 4 x 3000 first-order steps)
# comparisons of the single grid, eq. (1), the conservative interface and classical overlap:
# minutes each, validation. The ramp's deviation acceptance for eq. (1) on non-matching points
# (<= 1% of the jump, <= 0.2 x classical) fails (2.8%, 2.1x; matching points: 0.28%): see
# docs/chimera.md section 6.
redyn_add_case_test(ramp_m20_chimera validation)
redyn_add_case_test(naca0012_m20_a20_chimera validation)
# The 12-case forced-oscillation sweep of the README, end to end (several minutes).
redyn_add_case_test(sweep_example validation)
