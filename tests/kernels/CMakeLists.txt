# Kernel tests (gradients, limiters, reconstruction, fluxes, ...). Add one redyn_add_test line
# per test executable.
redyn_add_test(NAME test_gradients SOURCES test_gradients.cpp LABELS unit
  LINK redyn::mesh redyn::kernels)
redyn_add_test(NAME test_riemann SOURCES test_riemann.cpp LABELS unit LINK redyn::kernels)
redyn_add_test(NAME test_limiters SOURCES test_limiters.cpp LABELS unit
  LINK redyn::mesh redyn::kernels)
redyn_add_test(NAME test_boundary_flux SOURCES test_boundary_flux.cpp LABELS unit
  LINK redyn::kernels)
redyn_add_test(NAME test_edge_fluxes SOURCES test_edge_fluxes.cpp LABELS unit
  LINK redyn::mesh redyn::kernels)
redyn_add_test(NAME test_admissibility_fallback SOURCES test_admissibility_fallback.cpp
  LABELS unit LINK redyn::mesh redyn::kernels)
redyn_add_test(NAME test_divergence_checks SOURCES test_divergence_checks.cpp LABELS unit
  LINK redyn::kernels)
