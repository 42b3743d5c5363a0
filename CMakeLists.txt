cmake_minimum_required(VERSION 3.20)
project(sphFoam VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SPH_BUILD_TESTS "Build the GoogleTest suite" ON)
# The pair loops are vectorised (omp simd); -march=native lets them use the widest vectors and
# the gathers of the CPU that builds (AVX2, AVX-512). Turn it off for a binary that must run on
# another, older CPU.
option(SPH_NATIVE "Build for this machine's CPU (-march=native)" ON)
# Sanitizers (bin/sanitizerCheck): a comma-separated list for -fsanitize=, such as
# address,undefined; undefined behaviour then aborts (no recovery), so a test fails on it.
set(SPH_SANITIZE "" CACHE STRING "Build everything with -fsanitize=<list> (empty: none)")
# The libFuzzer target on the case reader (bin/fuzzCheck), with clang: everything is built for
# coverage (-fsanitize=fuzzer-no-link) and tests/fuzz is added.
option(SPH_FUZZ "Build the libFuzzer target on the case reader (clang only)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
# MPI for parallel runs (libopenmpi-dev); OFF, or not found, builds the one-process sphFoam.
option(SPH_USE_MPI "Build with MPI for parallel runs (mpirun -np N sphFoam -parallel)" ON)
set(SPH_MPI OFF)
if(SPH_USE_MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(SPH_MPI ON)
  else()
    message(WARNING "MPI not found: sphFoam is built without parallel runs (install libopenmpi-dev)")
  endif()
endif()
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel CommonTransforms FiltersCore
  FiltersGeneral FiltersModeling FiltersSources IOGeometry IOLegacy IOXML)

add_compile_options(-Wall -Wextra -Wpedantic)
# sqrt without errno (sphFoam never reads errno): otherwise every sqrt carries a branch to the
# library call, and the pair loops cannot be vectorised.
add_compile_options(-fno-math-errno)
if(SPH_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native SPH_HAS_MARCH_NATIVE)
  if(SPH_HAS_MARCH_NATIVE)
    add_compile_options(-march=native)
  endif()
endif()
# GCC 12's libstdc++ raises a false -Wrestrict on std::string concatenation (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()

if(SPH_SANITIZE)
  add_compile_options(-fsanitize=${SPH_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${SPH_SANITIZE})
  if(SPH_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
  # GCC 12 with -fsanitize=address warns falsely that std::regex's and std::function's
  # internals may be used uninitialized (in libstdc++'s headers).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  # Clang cannot vectorise the concentration-gradient sweep's `omp simd` loop under the
  # undefined-behaviour sanitizer's checks, and says so (-Wpass-failed): a lost optimisation in
  # a build that is for finding defects, not for speed (the Release build vectorises it).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    add_compile_options(-Wno-pass-failed)
  endif()
endif()
if(SPH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SPH_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

add_subdirectory(libsph)
add_subdirectory(solver)
add_subdirectory(bench)

if(SPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SPH_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
