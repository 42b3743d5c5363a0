# Benchmarks: built with the project, run on purpose (bench/README.md), never by CI.
add_executable(sphBench sphBench.cpp)
target_link_libraries(sphBench PRIVATE sph)
