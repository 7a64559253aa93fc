# Flow solver and time-integration tests.
redyn_add_test(NAME test_flow_solver SOURCES test_flow_solver.cpp LABELS unit LINK redyn::dynamics)
redyn_add_test(NAME test_implicit_smoother SOURCES test_implicit_smoother.cpp LABELS unit
  LINK redyn::dynamics)
redyn_add_test(NAME test_no_allocation SOURCES test_no_allocation.cpp LABELS unit
  LINK redyn::dynamics redyn_case_config)
target_compile_definitions(test_no_allocation PRIVATE REDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
redyn_add_test(NAME test_chimera_placement SOURCES test_chimera_placement.cpp LABELS unit
  LINK redyn::dynamics redyn_case_config)
target_compile_definitions(test_chimera_placement PRIVATE REDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Derivative extraction: harmonic analysis, forced and free oscillations, Theodorsen reference.
foreach(t test_harmonic_analysis test_forced_oscillation test_periodicity_monitor test_end_time
          test_free_flight_identification
          test_theodorsen)
  redyn_add_test(NAME ${t} SOURCES ${t}.cpp LABELS unit LINK redyn::dynamics)
endforeach()
# 6-DOF module: rigid body, motion laws, integrators, constraints, torque-free rotation.
foreach(t test_rigid_body test_motion_law test_rigid_body_integrator test_torque_free
          test_body_constraints test_body_motion)
  redyn_add_test(NAME ${t} SOURCES ${t}.cpp LABELS unit LINK redyn::dynamics)
endforeach()
# Moving grids (ALE, geometric conservation law) and flow-body coupling. Their grids have a
# few hundred nodes, where OpenMP's fork-join overhead on a shared machine costs ten times the
# work: one thread (the results do not depend on the thread count).
foreach(t test_moving_grid test_moving_flow)
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE redyn_test_main redyn::compiler_options redyn::dynamics)
  target_compile_definitions(${t} PRIVATE REDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  catch_discover_tests(${t} TEST_PREFIX "${t}: " PROPERTIES LABELS unit
    ENVIRONMENT "OMP_NUM_THREADS=1;OMP_PROC_BIND=spread;OMP_PLACES=threads")
endforeach()
