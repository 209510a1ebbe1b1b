cmake_minimum_required(VERSION 3.25)
project(annsph VERSION 0.1.0 LANGUAGES C CXX)

# Release unless told otherwise: the solver and the trainer are useless at -O0.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(ANNSPH_NATIVE "Compile for this CPU (-march=native); binaries then do not run on older CPUs" OFF)
# A build without ANNSPH_NATIVE compiles the hot kernels once per x86-64 level and runs the best
# one the CPU has (cmake/annsph_isa.cmake); ANNSPH_ISA=baseline|v2|v3|v4 forces a level.
set(_annsph_isa_default OFF)
if(NOT ANNSPH_NATIVE AND CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND CMAKE_SYSTEM_NAME STREQUAL "Linux"
   AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 11)
  set(_annsph_isa_default ON)
endif()
option(ANNSPH_ISA_DISPATCH "Compile the hot kernels for x86-64-v2/v3/v4 too and pick one at start-up" ${_annsph_isa_default})
if(ANNSPH_NATIVE)
  set(ANNSPH_ISA_DISPATCH OFF)  # a native build has one level, this CPU's
endif()
option(ANNSPH_WERROR "Treat warnings as errors" OFF)
option(ANNSPH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ANNSPH_BUILD_BENCH "Build the benchmark executables" ON)

# One interface target carries the project-wide flags so third-party code is not affected.
add_library(annsph_flags INTERFACE)
target_compile_options(annsph_flags INTERFACE -Wall -Wextra -Wpedantic)
# GCC 12 at -O3 reports -Wrestrict inside libstdc++'s std::string operator+ (GCC PR 105329),
# a false positive in code we do not own.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(annsph_flags INTERFACE -Wno-restrict)
endif()
if(ANNSPH_WERROR)
  target_compile_options(annsph_flags INTERFACE -Werror)
endif()
# -std=c++20 (no GNU extensions) turns off FMA contraction in GCC; the kernels want it.
target_compile_options(annsph_flags INTERFACE -ffp-contract=fast)
if(ANNSPH_NATIVE)
  # GCC 12 warns inside its own AVX-512 intrinsics headers (their _mm512_undefined_pd is `__Y = __Y`) when Eigen
  # or std::experimental::simd use them: false positives (a dispatched build keeps them below AVX-512).
  target_compile_options(annsph_flags INTERFACE -march=native -Wno-maybe-uninitialized -Wno-uninitialized)
endif()

include(cmake/annsph_isa.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)  # serial: md, trainer, eos-query (common/CMakeLists.txt)
# The solver's parallel snapshots and checkpoints: Debian's libhdf5-openmpi-dev.
find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HDF5_OPENMPI REQUIRED IMPORTED_TARGET hdf5-openmpi)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Threads REQUIRED)

# Commit id for provenance records written by every stage, refreshed on every build.
add_custom_target(annsph_git_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/annsph_git_commit.h
          -P ${CMAKE_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/annsph_git_commit.h)

add_subdirectory(common)
add_subdirectory(eos)
add_subdirectory(md)
add_subdirectory(trainer)
add_subdirectory(solver)
include(cmake/annsph_install.cmake)

if(ANNSPH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
