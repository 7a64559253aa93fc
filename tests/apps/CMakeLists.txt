# Command-line tests of the redyn executable (driven by Debian's /usr/bin/python3).
foreach(case json_report threads_identical generate_cgnscheck bad_inputs divergence
             residual_growth state_growth)
  add_test(NAME "redyn_cli.${case}"
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_redyn_cli.py $<TARGET_FILE:redyn>
            "${CGNSCHECK_EXECUTABLE}" "${REDYN_SHARED_MESHES}" ${case})
  set_tests_properties("redyn_cli.${case}" PROPERTIES LABELS unit TIMEOUT 600
    ENVIRONMENT "OMP_PROC_BIND=spread;OMP_PLACES=threads")
endforeach()
redyn_add_test(NAME test_case_config SOURCES test_case_config.cpp LABELS unit LINK redyn_case_config)
# `redyn derivatives` and `redyn plot` on synthetic histories; `redyn run` stopping a forced
# oscillation once periodic; forced yaw against forced pitch of a 3-D capsule (about 25 s).
foreach(case pitch pitch_plunge free bad_inputs plot run_periodicity yaw_symmetry)
  add_test(NAME "redyn_derivatives.${case}"
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_redyn_derivatives.py
            $<TARGET_FILE:redyn> ${case})
  set_tests_properties("redyn_derivatives.${case}" PROPERTIES LABELS unit TIMEOUT 300
    ENVIRONMENT "OMP_PROC_BIND=spread;OMP_PLACES=threads")
endforeach()
# `redyn sweep`: kill and resume of a 12-case sweep, steady pre-runs and restarts, the columns of
# a forced-oscillation sweep's derivatives.csv, bad sweep files.
foreach(case resume steady_start forced bad_inputs)
  add_test(NAME "redyn_sweep.${case}"
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_redyn_sweep.py
            $<TARGET_FILE:redyn> ${case})
  set_tests_properties("redyn_sweep.${case}" PROPERTIES LABELS unit TIMEOUT 600)
endforeach()
