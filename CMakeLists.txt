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

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)

add_compile_options(-Wall -Wextra -Wpedantic)
# GCC 12's libstdc++ raises a false -Wrestrict on std::string concatenation (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()

add_subdirectory(libsph)
add_subdirectory(solver)
add_subdirectory(bench)

if(SPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
