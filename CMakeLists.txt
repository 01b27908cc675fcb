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

# CUDA is optional: switched on when nvcc is found (or SPH_CUDA=ON forces it).
option(SPH_CUDA "Build the CUDA backend" AUTO)
include(CheckLanguage)
if(NOT DEFINED CMAKE_CUDA_COMPILER AND EXISTS /usr/local/cuda/bin/nvcc)
  set(CMAKE_CUDA_COMPILER /usr/local/cuda/bin/nvcc)
endif()
check_language(CUDA)
if(CMAKE_CUDA_COMPILER AND NOT SPH_CUDA STREQUAL "OFF")
  if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
    set(CMAKE_CUDA_ARCHITECTURES 90 CACHE STRING "CUDA architectures (sm_90 = Hopper)")
  endif()
  enable_language(CUDA)
  find_package(CUDAToolkit REQUIRED)
  set(CMAKE_CUDA_STANDARD 17)
  set(SPH_HAVE_CUDA ON)
  message(STATUS "sph: CUDA backend ON (${CMAKE_CUDA_COMPILER}, arch ${CMAKE_CUDA_ARCHITECTURES})")
else()
  set(SPH_HAVE_CUDA OFF)
  message(STATUS "sph: CUDA backend OFF (nvcc not found)")
endif()

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)

add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wall> $<$<COMPILE_LANGUAGE:CXX>:-Wextra>)

add_subdirectory(libsrc)
add_subdirectory(applications)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
