# sph: weakly-compressible SPH solver, OpenFOAM-style case folders, CPU (OpenMP) and CUDA backends.
cmake_minimum_required(VERSION 3.18)
project(sph VERSION 0.1 LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "In-source builds are not allowed: use cmake -S . -B build")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
# Binaries find libsph next to them, so build-*/bin + lib can be carried to another machine.
set(CMAKE_BUILD_RPATH "$ORIGIN/../lib")
# And so do the installed ones, in <prefix>/bin and <prefix>/lib (CMake strips the build RPATH on install).
set(CMAKE_INSTALL_RPATH "$ORIGIN/../lib")

# CUDA is optional: AUTO builds the CUDA backend when nvcc is found (also at /usr/local/cuda/bin).
set(SPH_CUDA AUTO CACHE STRING "Build the CUDA backend: AUTO, ON or OFF")
set_property(CACHE SPH_CUDA PROPERTY STRINGS AUTO ON OFF)
set(SPH_HAVE_CUDA OFF)
if(NOT SPH_CUDA STREQUAL "OFF")
  if(NOT DEFINED CMAKE_CUDA_COMPILER AND EXISTS /usr/local/cuda/bin/nvcc)
    set(CMAKE_CUDA_COMPILER /usr/local/cuda/bin/nvcc)
  endif()
  include(CheckLanguage)
  check_language(CUDA)
  if(CMAKE_CUDA_COMPILER)
    if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
      set(CMAKE_CUDA_ARCHITECTURES 90 CACHE STRING "CUDA architectures (90 = Hopper, sm_90)")
    endif()
    enable_language(CUDA)
    find_package(CUDAToolkit REQUIRED)
    set(CMAKE_CUDA_STANDARD 17)
    set(SPH_HAVE_CUDA ON)
  elseif(SPH_CUDA STREQUAL "ON")
    message(FATAL_ERROR "SPH_CUDA=ON but no CUDA compiler was found")
  endif()
endif()
if(SPH_HAVE_CUDA)
  message(STATUS "sph: CUDA backend ON (${CMAKE_CUDA_COMPILER}, architectures ${CMAKE_CUDA_ARCHITECTURES})")
else()
  message(STATUS "sph: CUDA backend OFF")
endif()

# MPI is optional: AUTO builds sphSolve -parallel (decomposed runs, parallel/) when MPI is found.
set(SPH_MPI AUTO CACHE STRING "Build decomposed runs over MPI: AUTO, ON or OFF")
set_property(CACHE SPH_MPI PROPERTY STRINGS AUTO ON OFF)
set(SPH_HAVE_MPI OFF)
if(NOT SPH_MPI STREQUAL "OFF")
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(SPH_HAVE_MPI ON)
  elseif(SPH_MPI STREQUAL "ON")
    message(FATAL_ERROR "SPH_MPI=ON but no MPI was found (Debian: libopenmpi-dev)")
  endif()
endif()
message(STATUS "sph: MPI (sphSolve -parallel) ${SPH_HAVE_MPI}")

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOGeometry)
# zlib for the .vtp's compressed blocks (vtkio/InlineBinary.C; Debian's zlib1g-dev, which libvtk9-dev needs too).
find_package(ZLIB REQUIRED)

add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wall> $<$<COMPILE_LANGUAGE:CXX>:-Wextra>)

add_subdirectory(libsrc)
add_subdirectory(applications)

# cmake --install build --prefix P: the executables in P/bin (applications/), libsph in P/lib, and in
# P/share/sph the environment (etc/bashrc, RunFunctions, ...) and the tutorials to copy, without the
# results of any run in this tree (what cleanCase removes, and constant/particleProperties).
install(TARGETS sph LIBRARY DESTINATION lib)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/etc/ DESTINATION share/sph/etc USE_SOURCE_PERMISSIONS
        PATTERN __pycache__ EXCLUDE)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/tutorials/ DESTINATION share/sph/tutorials USE_SOURCE_PERMISSIONS
        REGEX "/tutorials/[^/]+/(\\.?[0-9][^/]*|log\\.[^/]*|postProcessing|VTK|processor[0-9]+|[^/]*\\.pvd|[^/]*\\.png|constant/particleProperties)$"
        EXCLUDE)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
