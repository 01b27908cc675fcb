// The engines built, by backend, precision and dimension: each generated translation unit (solver/
// EngineInstances.in) registers its maker and its memory figure here, and makeEngine and engineBytes
// (solver/Engine.C) look them up.
#pragma once
#include <memory>
#include <string>
#include "core/RunTimeSelection.H"
#include "solver/Engine.H"

namespace sph {

using EngineMaker = std::unique_ptr<Engine> (*)(const PhysicsParameters&);
using EngineTable = SelectionTable<EngineMaker>;
// The same engines' memory for given counts, without building them (EngineImpl::bytesFor).
using EngineBytes = double (*)(const PhysicsParameters&, double fluid, double solid);
using EngineBytesTable = SelectionTable<EngineBytes>;

inline std::string engineKey(const std::string& backend, int precisionBytes, int dimension) {
    return backend + (precisionBytes == 4 ? " float " : " double ") + std::to_string(dimension) + "D";
}

} // namespace sph
