add_executable(sphFoam sphFoam.cpp)
target_link_libraries(sphFoam PRIVATE sph)
target_compile_definitions(sphFoam PRIVATE SPH_VERSION="${PROJECT_VERSION}")
install(TARGETS sphFoam RUNTIME DESTINATION bin)

# OpenFOAM's tools around a parallel run (simulation/DecomposeReconstruct.hpp): split a serial case for
# mpirun -np N sphFoam -parallel, and merge its time directories back into serial ones.
add_executable(decomposePar decomposePar.cpp)
target_link_libraries(decomposePar PRIVATE sph)
add_executable(reconstructPar reconstructPar.cpp)
target_link_libraries(reconstructPar PRIVATE sph)
install(TARGETS decomposePar reconstructPar RUNTIME DESTINATION bin)
