# GoogleTest suites registered with CTest. Unit and application tests run on the CPU; GPU tests are
# labelled "gpu" and skip themselves (GTEST_SKIP) when no CUDA device is present.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB unitSources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.C)
set_source_files_properties(${unitSources} PROPERTIES LANGUAGE CXX)
add_executable(sphUnitTests ${unitSources})
target_link_libraries(sphUnitTests PRIVATE sph GTest::gtest GTest::gtest_main ${VTK_LIBRARIES} Eigen3::Eigen)
target_compile_definitions(sphUnitTests PRIVATE
  SPH_BIN_DIR="${CMAKE_BINARY_DIR}/bin" SPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(sphUnitTests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cpu)

# The GPU tests need the CUDA runtime for their device-memory helper: built only with CUDA on.
file(GLOB gpuSources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gpu/*.C ${CMAKE_CURRENT_SOURCE_DIR}/gpu/*.cu)
if(SPH_HAVE_CUDA)
  list(FILTER gpuSources EXCLUDE REGEX "\\.cu$")
  set_source_files_properties(${gpuSources} PROPERTIES LANGUAGE CXX)
  list(APPEND gpuSources ${CMAKE_CURRENT_SOURCE_DIR}/gpu/DeviceMemory.cu ${CMAKE_CURRENT_SOURCE_DIR}/gpu/DeviceSort.cu)
  add_executable(sphGpuTests ${gpuSources} ${CMAKE_CURRENT_SOURCE_DIR}/unit/TestSupport.C)
  target_link_libraries(sphGpuTests PRIVATE sph GTest::gtest GTest::gtest_main CUDA::cudart)
  target_compile_definitions(sphGpuTests PRIVATE
    SPH_BIN_DIR="${CMAKE_BINARY_DIR}/bin" SPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(sphGpuTests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gpu)
  # A benchmark, not a test: what a scatter would cost a pair-once rates loop (NOTES; tests/gpu/run.sh scatter).
  add_executable(sphScatterCost ${CMAKE_CURRENT_SOURCE_DIR}/gpu/scatter/scatterCost.cu)
  target_compile_options(sphScatterCost PRIVATE --prec-div=false --prec-sqrt=false --ftz=true)
  target_link_libraries(sphScatterCost PRIVATE CUDA::cudart)
endif()

# A benchmark, not a test: what writing one time directory costs, with writers side by side (NOTES; run.sh writers).
add_executable(sphWriteCost ${CMAKE_CURRENT_SOURCE_DIR}/io/writeCost.C)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/io/writeCost.C PROPERTIES LANGUAGE CXX)
target_link_libraries(sphWriteCost PRIVATE sph)

# The stress suite's small versions (tests/stress/runStress ci): short runs that must stay stable.
add_test(NAME stress.ci COMMAND ${CMAKE_SOURCE_DIR}/tests/stress/runStress ci)
set_tests_properties(stress.ci PROPERTIES LABELS cpu TIMEOUT 600
  ENVIRONMENT "SPH_BUILD_DIR=${CMAKE_BINARY_DIR};OUT=${CMAKE_BINARY_DIR}/stress-ci;WORK=${CMAKE_BINARY_DIR}/stress-ci/work")

# The install as a user meets it: cmake --install into a temporary prefix, its etc/bashrc in a clean
# environment, a tutorial copied out of every tree and run there (tests/install/runInstall).
add_test(NAME install.tutorial COMMAND ${CMAKE_SOURCE_DIR}/tests/install/runInstall ${CMAKE_BINARY_DIR})
set_tests_properties(install.tutorial PROPERTIES LABELS cpu TIMEOUT 300)
