find_package(GTest REQUIRED)
find_package(EXPAT REQUIRED) # testVtkFormats parses written files as any XML tool does
include(GoogleTest)

# Unit tests: fast, run on every ctest.
add_executable(unitTests
  testKernels.cpp
  testNeighbourSearch.cpp
  testParticleShifting.cpp
  testDensityAndState.cpp
  testAdamiWall.cpp
  testWallVolume.cpp
  testViscosity.cpp
  testCaseReading.cpp
  testCaseReadingErrors.cpp
  testCaseReadingParts.cpp
  testMotion.cpp
  testVtkFormats.cpp
  testSurfaces.cpp
  testTutorialGeometry.cpp
  testDecomposition.cpp
  testFunctionObjectsParallel.cpp
  testThreadGovernor.cpp
  testPressureSensors.cpp
  testParticlesCsv.cpp
  testRigidBodyReading.cpp
  testRigidBodyEquations.cpp
)
target_link_libraries(unitTests PRIVATE sph GTest::gtest_main EXPAT::EXPAT)
target_compile_definitions(unitTests PRIVATE SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# ctest runs tests side by side (-j); each on one OpenMP thread, so that they do not
# oversubscribe the cores (spinning OpenMP threads slow down many times when they do).
gtest_discover_tests(unitTests DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS unit ENVIRONMENT OMP_NUM_THREADS=1)

# Physics validation and end-to-end tests: whole runs, seconds to minutes each.
add_executable(validationTests
  testHydrostatic.cpp
  testDamBreakMartinMoyce.cpp
  testDamBreakTutorial.cpp
  testWallSlip.cpp
  testFreeSloshing.cpp
  testDeterminism.cpp
  testStopping.cpp
  testBadInput.cpp
  testBlowUp.cpp
  testFaults.cpp
  testOutputFormats.cpp
  testRecommendedSetup.cpp
  testCouette.cpp
  testDataSafety.cpp
  testWorkflow.cpp
  testEnvironment.cpp
  testForces.cpp
  testSets.cpp
  testIsoSurface.cpp
  testWallPenetration.cpp
  testPressureSensorRuns.cpp
  testSphericP1.cpp
  testRigidBody.cpp
  testRigidBodyContact.cpp
)
target_link_libraries(validationTests PRIVATE sph GTest::gtest_main)
target_compile_definitions(validationTests PRIVATE
  SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SPH_SOLVER="$<TARGET_FILE:sphFoam>"
  SPH_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(validationTests sphFoam)
gtest_discover_tests(validationTests DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS validation TIMEOUT 600 ENVIRONMENT OMP_NUM_THREADS=1)

# bin/sphPlot (tests/testPlotting.py): tests/cases/plotting run by sphFoam, then a PNG from
# every function object's file. Needs a Python 3 with matplotlib and numpy: Debian's
# /usr/bin/python3 first (python3 on PATH may be a pyenv or venv one without them).
find_package(Python3 COMPONENTS Interpreter)
set(SPH_PLOT_PYTHON "")
set(_sphPlotPythons "")
if(EXISTS /usr/bin/python3)
  list(APPEND _sphPlotPythons /usr/bin/python3)
endif()
if(Python3_Interpreter_FOUND)
  list(APPEND _sphPlotPythons "${Python3_EXECUTABLE}")
endif()
foreach(_python IN LISTS _sphPlotPythons)
  execute_process(COMMAND "${_python}" -c "import matplotlib, numpy"
    RESULT_VARIABLE _hasMatplotlib OUTPUT_QUIET ERROR_QUIET)
  if(_hasMatplotlib EQUAL 0)
    set(SPH_PLOT_PYTHON "${_python}")
    break()
  endif()
endforeach()
if(SPH_PLOT_PYTHON)
  add_test(NAME sphPlot
    COMMAND "${SPH_PLOT_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/testPlotting.py"
      --solver "$<TARGET_FILE:sphFoam>" --source "${PROJECT_SOURCE_DIR}"
      --work "${CMAKE_CURRENT_BINARY_DIR}/plotting")
  set_tests_properties(sphPlot PROPERTIES
    LABELS validation TIMEOUT 300 ENVIRONMENT OMP_NUM_THREADS=1)
else()
  message(WARNING "No Python 3 with matplotlib and numpy (tried: ${_sphPlotPythons}): the "
    "sphPlot test is not registered; apt-get install python3-matplotlib python3-numpy")
endif()

# Parallel runs (MPI): sphFoam under mpirun --oversubscribe -np 2 and 4, against serial runs.
# Registered when sphFoam is built with MPI and mpirun is there (bin/installDependencies
# installs libopenmpi-dev and openmpi-bin).
if(SPH_MPI AND MPIEXEC_EXECUTABLE)
  add_executable(parallelTests
    testParallel.cpp
    testParallelFaults.cpp
    testParallelWorkflow.cpp
    testParallelRigidBody.cpp
  )
  target_link_libraries(parallelTests PRIVATE sph GTest::gtest_main)
  target_compile_definitions(parallelTests PRIVATE
    SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SPH_SOLVER="$<TARGET_FILE:sphFoam>"
    SPH_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(parallelTests sphFoam)
  # testParallelWorkflow: the tools around a parallel run.
  target_compile_definitions(parallelTests PRIVATE
    SPH_RECONSTRUCTPAR="$<TARGET_FILE:reconstructPar>"
    SPH_DECOMPOSEPAR="$<TARGET_FILE:decomposePar>")
  add_dependencies(parallelTests reconstructPar decomposePar)
  # Each test starts up to 4 processes of one thread each; RUN_SERIAL keeps ctest -j from
  # starting other tests beside them on a 2-core machine.
  gtest_discover_tests(parallelTests DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS parallel TIMEOUT 600 RUN_SERIAL TRUE ENVIRONMENT OMP_NUM_THREADS=1)
endif()
