// The device queries (the CUDA engines are generated translation units: solver/EngineInstances.in).
#include <string>
#include <cuda_runtime.h>
#include "core/FatalError.H"
#include "solver/Engine.H"

namespace sph {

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

double cudaFreeBytes() {
    std::size_t freeBytes = 0, totalBytes = 0;
    if (cudaMemGetInfo(&freeBytes, &totalBytes) != cudaSuccess) {
        cudaGetLastError();
        return 0;
    }
    return double(freeBytes);
}

} // namespace sph
