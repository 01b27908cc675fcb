// The engines built, by backend, precision and dimension: each generated translation unit (solver/
// EngineInstances.in) registers its maker here, and makeEngine (solver/Engine.C) looks it up.
#pragma once
#include <memory>
#include <string>
#include "core/RunTimeSelection.H"
#include "solver/Engine.H"

namespace sph {

using EngineMaker = std::unique_ptr<Engine> (*)(const PhysicsParameters&);
using EngineTable = SelectionTable<EngineMaker>;

inline std::string engineKey(const std::string& backend, int precisionBytes, int dimension) {
    return backend + (precisionBytes == 4 ? " float " : " double ") + std::to_string(dimension) + "D";
}

} // namespace sph
