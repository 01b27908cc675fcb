# One shared library, libsph, from folders of one idea each. Host sources are *.C; the CUDA backend's
# sources (*.cu) are added only when the CUDA language is on.
set(SPH_FOLDERS core kernels eos grid interactions viscosity diffusion boundaries bodies integrators backends dictionary caseio vtkio setup setup/shapes solver functionObjects post parallel)
set(SPH_SOURCES)
set(SPH_CUDA_SOURCES)
foreach(folder ${SPH_FOLDERS})
  file(GLOB folderSources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.C)
  file(GLOB folderCuda CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cu)
  list(APPEND SPH_SOURCES ${folderSources})
  list(APPEND SPH_CUDA_SOURCES ${folderCuda})
endforeach()
# The engines, one generated translation unit per backend, precision and dimension (solver/EngineInstances.in,
# each every scheme of solver/EngineFactory.H), so that a parallel build compiles them side by side.
set(SPH_ENGINE_BACKENDS Host)
if(SPH_HAVE_CUDA)
  list(APPEND SPH_ENGINE_BACKENDS Cuda)
endif()
foreach(backend ${SPH_ENGINE_BACKENDS})
  set(SPH_BACKEND_CLASS ${backend}Backend)
  foreach(SPH_REAL float double)
    foreach(SPH_DIM 2 3)
      if(backend STREQUAL Host)
        set(SPH_BACKEND_HEADER HostBackend.H)
        set(engineSource ${CMAKE_CURRENT_BINARY_DIR}/engines/HostEngines_${SPH_REAL}_${SPH_DIM}D.C)
        list(APPEND SPH_SOURCES ${engineSource})
      else()
        set(SPH_BACKEND_HEADER CudaBackend.cuh)
        set(engineSource ${CMAKE_CURRENT_BINARY_DIR}/engines/CudaEngines_${SPH_REAL}_${SPH_DIM}D.cu)
        list(APPEND SPH_CUDA_SOURCES ${engineSource})
      endif()
      configure_file(solver/EngineInstances.in ${engineSource} @ONLY)
    endforeach()
  endforeach()
endforeach()
set_source_files_properties(${SPH_SOURCES} PROPERTIES LANGUAGE CXX)

if(SPH_HAVE_CUDA)
  add_library(sph SHARED ${SPH_SOURCES} ${SPH_CUDA_SOURCES})
  target_compile_definitions(sph PUBLIC SPH_HAVE_CUDA=1)
  # Float division and square root by the hardware's approximations (a few ulp; double is unaffected):
  # 5 % off the 1M- and 4M-particle 3D float steps on an H100, the CPU = GPU float bounds still hold (NOTES).
  # Float denormals flushed to zero (--ftz=true): each approximate reciprocal and reciprocal square root otherwise
  # scales its operand into the normal range first, 15 of the float rates' 83 instructions a pair (NOTES; no
  # quantity of a particle lives below 1.2e-38).
  # The per-thread default stream, because the legacy one cannot be recorded as a graph (CudaBackend, Sequence).
  target_compile_options(sph PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:--extended-lambda --expt-relaxed-constexpr -lineinfo -Xptxas=-v
                                     --prec-div=false --prec-sqrt=false --ftz=true --default-stream per-thread>)
  target_link_libraries(sph PRIVATE CUDA::cudart)
  set_target_properties(sph PROPERTIES CUDA_SEPARABLE_COMPILATION OFF)
else()
  add_library(sph SHARED ${SPH_SOURCES})
endif()
target_include_directories(sph PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sph PUBLIC OpenMP::OpenMP_CXX PRIVATE Eigen3::Eigen Boost::program_options ZLIB::ZLIB ${VTK_LIBRARIES})
if(SPH_HAVE_MPI)
  target_compile_definitions(sph PRIVATE SPH_HAVE_MPI=1)
  target_link_libraries(sph PRIVATE MPI::MPI_CXX)
endif()
