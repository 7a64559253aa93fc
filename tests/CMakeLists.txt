include(Catch)

# One Catch2 main that initialises Kokkos once for every test executable.
add_library(redyn_test_main STATIC test_main.cpp)
target_link_libraries(redyn_test_main PUBLIC Catch2::Catch2 Kokkos::kokkos)
target_include_directories(redyn_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

set(REDYN_SHARED_MESHES "${PROJECT_SOURCE_DIR}/tests/data/su2_testcases" CACHE PATH
    "Folder with the external SU2 test meshes")

# redyn_add_test(NAME <name> SOURCES <files> LABELS <labels> [LINK <targets>])
# One executable per test file; every Catch2 test case becomes a CTest test with the labels.
function(redyn_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LABELS;LINK" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE redyn_test_main redyn::compiler_options ${T_LINK})
  target_compile_definitions(${T_NAME} PRIVATE
    REDYN_SHARED_MESHES="${REDYN_SHARED_MESHES}"
    REDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    REDYN_CGNSCHECK="${CGNSCHECK_EXECUTABLE}")
  catch_discover_tests(${T_NAME} TEST_PREFIX "${T_NAME}: "
    PROPERTIES LABELS "${T_LABELS}" ENVIRONMENT "OMP_PROC_BIND=spread;OMP_PLACES=threads")
endfunction()

add_subdirectory(mesh)
add_subdirectory(kernels)
add_subdirectory(apps)
add_subdirectory(dynamics)
add_subdirectory(chimera)
add_subdirectory(cases)

# Undefined names in the Python test, plot and benchmark scripts: the validation checks run only
# with `-L validation`, so the default suite must catch a name they lost.
file(GLOB_RECURSE REDYN_PYTHON_SOURCES CONFIGURE_DEPENDS
     "${PROJECT_SOURCE_DIR}/tests/*.py" "${PROJECT_SOURCE_DIR}/scripts/*.py"
     "${PROJECT_SOURCE_DIR}/perf/*.py")
add_test(NAME lint.python_names COMMAND /usr/bin/python3 -m pyflakes ${REDYN_PYTHON_SOURCES})
set_tests_properties(lint.python_names PROPERTIES LABELS unit)

if(REDYN_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
