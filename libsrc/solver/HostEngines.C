// The OpenMP instantiations of the generic engine, and the backend choice.
#include "backends/HostBackend.H"
#include "solver/EngineFactory.H"

namespace sph {

std::unique_ptr<Engine> makeHostEngine(int precisionBytes, const PhysicsParameters& p) {
    return makeEngineOn<HostBackend>(precisionBytes, p);
}

std::unique_ptr<Engine> makeEngine(Backend backend, int precisionBytes, const PhysicsParameters& p) {
    if (backend == Backend::cuda) return makeCudaEngine(precisionBytes, p);
    return makeHostEngine(precisionBytes, p);
}

#ifndef SPH_HAVE_CUDA
std::unique_ptr<Engine> makeCudaEngine(int, const PhysicsParameters&) {
    throw FatalError("backend cuda: this build has no CUDA support (nvcc was not found at configure time)");
}
int cudaDeviceCount() { return 0; }
void useCudaDevice(int) {}
std::string cudaDeviceName() { return ""; }
#endif

} // namespace sph
