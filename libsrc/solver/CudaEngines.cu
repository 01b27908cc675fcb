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

void useCudaDevice(int index) {
    if (cudaSetDevice(index) != cudaSuccess)
        throw FatalError("backend cuda: cannot use device " + std::to_string(index) + ": " +
                         cudaGetErrorString(cudaGetLastError()));
}

std::string cudaDeviceName() {
    int device = 0;
    cudaGetDevice(&device);
    cudaDeviceProp prop{};
    if (cudaGetDeviceProperties(&prop, device) != cudaSuccess) return "unknown device";
    return std::string(prop.name) + ", " + std::to_string(prop.multiProcessorCount) + " SMs, " +
           std::to_string(prop.totalGlobalMem >> 20) + " MiB";
}

} // namespace sph
