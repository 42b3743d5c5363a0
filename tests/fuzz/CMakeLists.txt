# libFuzzer target on the case reader: configured by bin/fuzzCheck (CXX=clang++, SPH_FUZZ=ON).
#
# It links its own library of the sources the reader can reach rather than sph: clang 14 cannot
# compile physics/FluidEquations.cpp with OpenMP (a lambda inside an omp parallel for inside a
# generic lambda: "reference to local variable declared in enclosing function"), and the
# equations and the time loop are not the reader's. The wall models are: the reader checks the
# wallModel name against their registry (boundary/WallModel.cpp).
file(GLOB readerSources ${PROJECT_SOURCE_DIR}/libsph/*/*.cpp)
list(FILTER readerSources EXCLUDE REGEX "/libsph/simulation/")
list(FILTER readerSources EXCLUDE REGEX "/libsph/physics/FluidEquations.cpp$")
add_library(sphReader STATIC ${readerSources})
target_include_directories(sphReader PUBLIC ${PROJECT_SOURCE_DIR}/libsph)
target_link_libraries(sphReader PUBLIC Eigen3::Eigen yaml-cpp OpenMP::OpenMP_CXX ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS sphReader MODULES ${VTK_LIBRARIES})

add_executable(fuzzCaseReader fuzzCaseReader.cpp)
target_link_libraries(fuzzCaseReader PRIVATE sphReader)
target_link_options(fuzzCaseReader PRIVATE -fsanitize=fuzzer)
