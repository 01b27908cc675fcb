#include "DeviceMemory.H"
#include <cuda_runtime.h>

namespace sphtest {

std::vector<void*> hogDeviceMemory(std::size_t leaveFree) {
    std::vector<void*> blocks;
    for (std::size_t chunk = std::size_t(1) << 32; chunk >= (std::size_t(1) << 20); chunk /= 2) {
        for (;;) {
            std::size_t freeBytes = 0, total = 0;
            cudaMemGetInfo(&freeBytes, &total);
            if (freeBytes < leaveFree + chunk) break;
            void* p = nullptr;
            if (cudaMalloc(&p, chunk) != cudaSuccess) {
                cudaGetLastError();
                break;
            }
            blocks.push_back(p);
        }
    }
    return blocks;
}

void releaseDeviceMemory(std::vector<void*>& blocks) {
    for (void* p : blocks) cudaFree(p);
    blocks.clear();
}

} // namespace sphtest
