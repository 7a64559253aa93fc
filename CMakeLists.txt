cmake_minimum_required(VERSION 3.18)
project(ReDyn VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(REDYN_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(REDYN_BUILD_TESTS "Build the Catch2 test suite" ON)
option(REDYN_BUILD_PERF "Build the benchmarks in perf/" ON)
option(REDYN_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(REDYN_NATIVE_ARCH
       "Compile ReDyn's code for the building machine's instruction set (-march=native: AVX2 for the vectorised edge and limiter loops); OFF for binaries that must run elsewhere"
       ON)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(ReDynDependencies)
include(ReDynCompilerOptions)

add_subdirectory(kernels)
add_subdirectory(mesh)
add_subdirectory(chimera)
add_subdirectory(dynamics)
add_subdirectory(apps)

if(REDYN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(REDYN_BUILD_PERF)
  add_subdirectory(perf)
endif()

include(FeatureSummary)
feature_summary(WHAT ALL INCLUDE_QUIET_PACKAGES FATAL_ON_MISSING_REQUIRED_PACKAGES)
redyn_print_configuration()
