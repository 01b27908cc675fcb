// The backend choice: the engine registered for the backend, precision and dimension (solver/EngineTable.H).
#include "backends/HostBackend.H"
#include "core/FatalError.H"
#include "solver/EngineTable.H"

namespace sph {

namespace {

std::unique_ptr<Engine> registeredEngine(const char* backend, int precisionBytes, const PhysicsParameters& p) {
    if (p.dimension != 2 && p.dimension != 3) throw FatalError("dimension must be 2 or 3, got " + std::to_string(p.dimension));
    const EngineTable::Entry* entry = EngineTable::find(engineKey(backend, precisionBytes == 4 ? 4 : 8, p.dimension));
    if (!entry) throw FatalError(std::string("backend ") + backend + ": no engine built for this precision and dimension");
    return entry->make(p);
}

} // namespace

std::unique_ptr<Engine> makeHostEngine(int precisionBytes, const PhysicsParameters& p) {
    return registeredEngine(HostBackend::name, precisionBytes, p);
}

std::unique_ptr<Engine> makeEngine(Backend backend, int precisionBytes, const PhysicsParameters& p) {
    if (backend == Backend::cuda) return makeCudaEngine(precisionBytes, p);
    return makeHostEngine(precisionBytes, p);
}

#ifdef SPH_HAVE_CUDA
std::unique_ptr<Engine> makeCudaEngine(int precisionBytes, const PhysicsParameters& p) {
    if (cudaDeviceCount() == 0) throw FatalError("backend cuda: no CUDA device is available");
    return registeredEngine("cuda", precisionBytes, p);
}
#else
std::unique_ptr<Engine> makeCudaEngine(int, const PhysicsParameters&) {
    throw FatalError("backend cuda: this build has no CUDA support (nvcc was not found at configure time)");
}
int cudaDeviceCount() { return 0; }
void useCudaDevice(int) {}
std::string cudaDeviceName() { return ""; }
#endif

} // namespace sph
