// The exact particle state in a time directory (<time>/particles.bin): a small header (magic, format
// version, dimension, precision, counts, time, last time step, step number, payload size, checksum)
// followed by the arrays. Fluid fields are stored in the run's precision, so a restart continues bit
// for bit; the reference geometry of the solids is always double. A truncated or corrupt file is
// rejected with a message naming it.
#pragma once
#include <string>
#include "caseio/CaseState.H"

namespace sph {

constexpr const char* stateFileName = "particles.bin";
constexpr const char* vtkFileName = "particles.vtp";

// The size of the particle file of a state with these counts (what a write of it takes on disk); doubles, as
// sphCheckCase's counts for an absurd spacing exceed any integer type.
double stateFileBytes(int dimension, int precisionBytes, double fluid, double solid, double bodies);

void writeStateFile(const std::string& path, const CaseState& state);
CaseState readStateFile(const std::string& path);

} // namespace sph
