// Function objects, OpenFOAM style: code that sphSolve's time loop runs on the state after a step, named in
// system/controlDict:
//     functions { minMax { type fieldMinMax; executeInterval 10; enabled yes; } }
// Each type registers itself from its own file (functionObjects/<Type>.C) in FunctionObjectTable, with the
// keywords it reads beyond the ones every entry takes (type, executeInterval, enabled), so a new type is that
// file and nothing else. They run on the host and ask the engine for what they need reduced where the
// particles are (Engine::extremes: a few numbers back from the device), never for the particles themselves.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include "core/RunTimeSelection.H"
#include "solver/Parameters.H"

namespace sph {

class Engine;

// Where the run starts: the case, the time and step of the state it starts from (a restart's, or 0), and the
// case's physics (dimension, dp, h, domain: what sampling needs).
struct RunStart {
    std::string caseDir;
    double time = 0;
    std::int64_t step = 0;
    PhysicsParameters physics;
};

class FunctionObject {
public:
    explicit FunctionObject(std::string name) : name_(std::move(name)) {}
    virtual ~FunctionObject() = default;
    FunctionObject(const FunctionObject&) = delete;
    FunctionObject& operator=(const FunctionObject&) = delete;

    // Its name in the functions dictionary (also the name of its postProcessing folder).
    const std::string& name() const { return name_; }
    // Records the state the engine holds at `step` (counted from the case's start, so a restart goes on
    // counting) and `time`. Called only on a state that passed its guards, except for an object that runs a step
    // behind (below), which is called before they are known and keeps the step's record until they are.
    virtual void execute(Engine& engine, std::int64_t step, double time) = 0;
    // An object that may run a step behind (sampling: Engine::sampleAhead) says so; sphSolve's loop then does not
    // wait for a step's guards before executing it, and the object writes a step's record only once a later step
    // has passed them: at its next execute, or at settle.
    virtual bool stepBehind() const { return false; }
    // Writes what it holds of steps before failedStep, after a wait for the device, and drops the rest (the record
    // of a step that failed its guards, or of the step a collapse undid). The end of a run settles everything.
    virtual void settle(Engine&, std::int64_t /*failedStep*/) {}

private:
    std::string name_;
};

// The table the types register in: a maker from the entry's name, its dictionary (read there: it does not
// outlive the call) and the run's start.
using FunctionObjectMaker = std::unique_ptr<FunctionObject> (*)(const std::string& name, const Dictionary& dict,
                                                                const RunStart& start);
using FunctionObjectTable = SelectionTable<FunctionObjectMaker>;

} // namespace sph
