#include "functionObjects/PostProcess.H"
#include <filesystem>
#include <iostream>
#include "caseio/CaseSettings.H"
#include "caseio/TimeDirectories.H"
#include "core/FatalError.H"
#include "functionObjects/FunctionObjectList.H"
#include "solver/Engine.H"

namespace sph {

int runProbesPostProcess(const PostProcessOptions& o) {
    const std::string caseDir = checkCaseDir(o.caseDir);
    const ControlSettings control = readControlDict(caseDir);
    const PhysicsParameters params = readPhysics(caseDir);
    FunctionsSource source;
    source.types = {"probes", "waveGauges"};
    if (!o.dictFile.empty())
        source.dictFile = std::filesystem::path(o.dictFile).is_absolute() ? o.dictFile : caseDir + "/" + o.dictFile;
    const std::vector<TimeDirectory> times = selectTimes(caseDir, o.times, o.latestTime);
    if (times.empty()) throw FatalError("no time directory in " + caseDir + " (run sphMakeCase first)");
    CaseState state = readTimeState(caseDir, times.front().name, params);
    FunctionObjectList functions({caseDir, state.time, state.step, params}, false, source);
    const std::string dictName = source.dictFile.empty() ? caseDir + "/system/controlDict" : source.dictFile;
    if (functions.empty())
        throw FatalError(dictName + ": no enabled probes or waveGauges in its functions dictionary");
    const BackendChoice choice = chooseBackend(control.backend, caseDir + "/system/controlDict");
    const std::unique_ptr<Engine> engine = makeEngine(choice.backend, control.precisionBytes, params);
    std::cout << "sphProbes: " << caseDir << " (" << dictName << ")\nBackend    : " << describeBackend(choice.backend)
              << "\nEngine     : " << engine->describe() << "\n";
    functions.describe(std::cout);
    std::cout << "\n";
    for (std::size_t k = 0; k < times.size(); ++k) {
        if (k > 0) state = readTimeState(caseDir, times[k].name, params);
        state.precisionBytes = control.precisionBytes;
        engine->upload(state);
        functions.end(*engine, state.step, state.time);   // every selected time, whatever the schedule
        std::cout << "Time = " << times[k].name << " (step " << state.step << ")\n";
    }
    std::cout << "\nWrote " << times.size() << " time(s) to " << caseDir << "/postProcessing\n\nEnd\n";
    return 0;
}

} // namespace sph
