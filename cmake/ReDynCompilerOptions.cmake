# Warning flags for ReDyn's own targets (third-party headers are SYSTEM, see ReDynDependencies).
add_library(redyn_compiler_options INTERFACE)
target_compile_options(redyn_compiler_options INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow>
  $<$<BOOL:${REDYN_WARNINGS_AS_ERRORS}>:-Werror>)
# Code generation (docs/design.md, "Vectorised host loops"): the edge-flux and limiter loops are
# written for the vectoriser (kernels/simd_blocks.hpp). -fopenmp-simd honours their
# `omp simd` also without OpenMP; -fno-math-errno and -fno-trapping-math let sqrt and the
# selects between quotients vectorise (ReDyn neither reads errno nor traps floating-point
# exceptions); -ffp-contract=off keeps every product and sum separately rounded, so that the
# results are the same bits with and without FMA instructions (-march=native) and in vector and
# scalar code. GCC scalarises local structs (the edge states) only up to a size limit that the
# 3-D MUSCL states (two 5-variable primitives, 80 bytes) exceed: the aggregate copies left
# behind stopped the vectoriser in four 3-D edge-flux instantiations; a larger limit removes
# them (register allocation only, the same bits).
target_compile_options(redyn_compiler_options INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-fopenmp-simd -fno-math-errno -fno-trapping-math -ffp-contract=off>
  $<$<CXX_COMPILER_ID:GNU>:--param=sra-max-scalarization-size-Ospeed=256>
  $<$<AND:$<BOOL:${REDYN_NATIVE_ARCH}>,$<CXX_COMPILER_ID:GNU,Clang>>:-march=native>)
add_library(redyn::compiler_options ALIAS redyn_compiler_options)

find_program(CLANG_TIDY_EXECUTABLE NAMES clang-tidy clang-tidy-14)
if(CLANG_TIDY_EXECUTABLE)
  add_custom_target(clang-tidy
    COMMAND ${PROJECT_SOURCE_DIR}/scripts/clang-tidy.sh ${CMAKE_BINARY_DIR}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    COMMENT "clang-tidy over ReDyn's sources" VERBATIM)
endif()
add_custom_target(format-check
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/format.sh --check
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} COMMENT "clang-format check" VERBATIM)
