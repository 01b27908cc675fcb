// The CUDA instantiations of the generic engine (nvcc compiles solver/EngineImpl.H and every physics
// header it includes for the device), and the device queries.
#include "backends/CudaBackend.cuh"
#include "solver/EngineFactory.H"

namespace sph {

std::unique_ptr<Engine> makeCudaEngine(int precisionBytes, const PhysicsParameters& p) {
    if (cudaDeviceCount() == 0) throw FatalError("backend cuda: no CUDA device is available");
    return makeEngineOn<CudaBackend>(precisionBytes, p);
}

int cudaDeviceCount() {
    int count = 0;
    if (cudaGetDeviceCount(&count) != cudaSuccess) {
        cudaGetLastError();  // no driver or no device: the CPU backend is used
        return 0;
    }
    return count;
}

std::string cudaDeviceName() {
    cudaDeviceProp prop{};
    if (cudaGetDeviceProperties(&prop, 0) != cudaSuccess) return "unknown device";
    return std::string(prop.name) + ", " + std::to_string(prop.multiProcessorCount) + " SMs, " +
           std::to_string(prop.totalGlobalMem >> 20) + " MiB";
}

} // namespace sph
