# One shared library, libsph, from folders of one idea each. Host sources are *.C; the CUDA backend's
# sources (*.cu) are added only when the CUDA language is on.
set(SPH_FOLDERS core kernels eos grid interactions bodies integrators backends dictionary caseio vtkio setup solver post parallel)
set(SPH_SOURCES)
set(SPH_CUDA_SOURCES)
foreach(folder ${SPH_FOLDERS})
  file(GLOB folderSources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.C)
  file(GLOB folderCuda CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cu)
  list(APPEND SPH_SOURCES ${folderSources})
  list(APPEND SPH_CUDA_SOURCES ${folderCuda})
endforeach()
set_source_files_properties(${SPH_SOURCES} PROPERTIES LANGUAGE CXX)

if(SPH_HAVE_CUDA)
  add_library(sph SHARED ${SPH_SOURCES} ${SPH_CUDA_SOURCES})
  target_compile_definitions(sph PUBLIC SPH_HAVE_CUDA=1)
  # Float division and square root by the hardware's approximations (a few ulp; double is unaffected):
  # 5 % off the 1M- and 4M-particle 3D float steps on an H100, the CPU = GPU float bounds still hold (NOTES).
  # The per-thread default stream, because the legacy one cannot be recorded as a graph (CudaBackend, Sequence).
  target_compile_options(sph PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:--extended-lambda --expt-relaxed-constexpr -lineinfo -Xptxas=-v
                                     --prec-div=false --prec-sqrt=false --default-stream per-thread>)
  target_link_libraries(sph PRIVATE CUDA::cudart)
  set_target_properties(sph PROPERTIES CUDA_SEPARABLE_COMPILATION OFF)
else()
  add_library(sph SHARED ${SPH_SOURCES})
endif()
target_include_directories(sph PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sph PUBLIC OpenMP::OpenMP_CXX PRIVATE Eigen3::Eigen Boost::program_options ${VTK_LIBRARIES})
if(SPH_HAVE_MPI)
  target_compile_definitions(sph PRIVATE SPH_HAVE_MPI=1)
  target_link_libraries(sph PRIVATE MPI::MPI_CXX)
endif()
