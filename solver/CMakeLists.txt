add_executable(sphFoam sphFoam.cpp)
target_link_libraries(sphFoam PRIVATE sph)
target_compile_definitions(sphFoam PRIVATE SPH_VERSION="${PROJECT_VERSION}")
install(TARGETS sphFoam RUNTIME DESTINATION bin)
