# Benchmarks: built with the project, run on purpose (bench/README.md), never by CI.
add_executable(sphBench sphBench.cpp)
target_link_libraries(sphBench PRIVATE sph)

# Microbenchmarks of the neighbour search and the particle sweeps (Google Benchmark).
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(microBenchmarks microBenchmarks.cpp)
  target_link_libraries(microBenchmarks PRIVATE sph benchmark::benchmark)
else()
  message(STATUS "Google Benchmark (libbenchmark-dev) not found: bench/microBenchmarks is not built")
endif()

# Parallel runs (MPI): strong scaling, halo and migration volume (bench/README.md).
if(SPH_MPI)
  add_executable(parallelBench parallelBench.cpp)
  target_link_libraries(parallelBench PRIVATE sph)
endif()
