// The backend choice: controlDict's word, then the engine registered for the backend, precision and dimension
// (solver/EngineTable.H).
#include <omp.h>
#include "backends/HostBackend.H"
#include "core/FatalError.H"
#include "solver/EngineTable.H"

namespace sph {

namespace {

// The entry of an engine table (the makers or their memory figures) for a backend, precision and dimension.
template <class Table>
const typename Table::Entry& registered(const char* backend, int precisionBytes, const PhysicsParameters& p) {
    if (p.dimension != 2 && p.dimension != 3) throw FatalError("dimension must be 2 or 3, got " + std::to_string(p.dimension));
    const typename Table::Entry* entry = Table::find(engineKey(backend, precisionBytes == 4 ? 4 : 8, p.dimension));
    if (!entry) throw FatalError(std::string("backend ") + backend + ": no engine built for this precision and dimension");
    return *entry;
}

std::unique_ptr<Engine> registeredEngine(const char* backend, int precisionBytes, const PhysicsParameters& p) {
    return registered<EngineTable>(backend, precisionBytes, p).make(p);
}

} // namespace

BackendChoice chooseBackend(const std::string& word, const std::string& controlDictPath) {
    if (word == "cpu") return {Backend::cpu, "backend cpu in controlDict"};
    const bool device = cudaDeviceCount() > 0;
    if (word == "cuda") {
        if (!device)
            throw FatalError(where(controlDictPath, 0) + "keyword 'backend': cuda requested but no CUDA device is available" +
#ifdef SPH_HAVE_CUDA
                             std::string("")
#else
                             std::string(" (this build has no CUDA support)")
#endif
            );
        return {Backend::cuda, "backend cuda in controlDict"};
    }
    return device ? BackendChoice{Backend::cuda, "auto: CUDA device found"} : BackendChoice{Backend::cpu, "auto: no CUDA device found"};
}

std::string describeBackend(Backend backend) {
    return backend == Backend::cuda ? "cuda (" + cudaDeviceName() + ")"
                                    : "cpu (OpenMP, " + std::to_string(omp_get_max_threads()) + " threads)";
}

std::unique_ptr<Engine> makeHostEngine(int precisionBytes, const PhysicsParameters& p) {
    return registeredEngine(HostBackend::name, precisionBytes, p);
}

std::unique_ptr<Engine> makeEngine(Backend backend, int precisionBytes, const PhysicsParameters& p) {
    if (backend == Backend::cuda) return makeCudaEngine(precisionBytes, p);
    return makeHostEngine(precisionBytes, p);
}

double engineBytes(Backend backend, int precisionBytes, const PhysicsParameters& p, double fluid, double solid) {
    const char* name = backend == Backend::cuda ? "cuda" : HostBackend::name;
    return registered<EngineBytesTable>(name, precisionBytes, p).make(p, fluid, solid);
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
double cudaFreeBytes() { return 0; }
#endif

} // namespace sph
