// The function objects of a run, from system/controlDict's `functions`, owned by sphSolve's time loop
// (solver/Run.C): made at the start, executed on the start state and after steps, each every
// executeInterval steps (default 1), and once more at the end of the run where it has not recorded the last
// step. Steps count from the case's step 0, so a restart keeps the schedule (and, with SeriesFile's cut,
// the series). Without function objects the loop pays one test of an empty list a step.
#pragma once
#include <cstdint>
#include <memory>
#include <ostream>
#include <string>
#include <vector>
#include "core/Stopwatch.H"
#include "functionObjects/FunctionObject.H"

namespace sph {

// Where the entries are read from and which are made (sphProbes: a -dict file, and only the types that sample).
struct FunctionsSource {
    std::string dictFile;              // a file with a functions dictionary; empty: <case>/system/controlDict
    std::vector<std::string> types;    // the types made (every entry is still checked); empty: all
};

class FunctionObjectList {
public:
    FunctionObjectList() = default;
    // Every entry is read and checked before any is made, so a rejected controlDict leaves every series as
    // it was. parallel: a decomposed run, which refuses enabled entries for now (their reductions would have
    // to be combined over the ranks, ghosts left out).
    FunctionObjectList(const RunStart& start, bool parallel, const FunctionsSource& source = {});

    bool empty() const { return objects_.empty(); }

    // Whether a function object that must see a state known to have passed its guards executes at `step` (the loop
    // waits for the step's guards first; those that run a step behind do not need it).
    bool dueAfterGuards(std::int64_t step) const;
    // Executes those due at `step`, on the engine's state then.
    void execute(Engine& engine, std::int64_t step, double time);
    // The end of the run: executes those that have not recorded `step`, the last, and settles every record.
    void end(Engine& engine, std::int64_t step, double time);
    // A step failed its guards (or collapsed): what the objects hold of earlier steps is written, the rest dropped.
    void settle(Engine& engine, std::int64_t failedStep);
    // A line for the start banner (none without function objects).
    void describe(std::ostream& log) const;
    // A line for the end-of-run summary: each object's wall time in its executions (none without function objects).
    void summarise(std::ostream& log) const;

private:
    struct Scheduled {
        std::unique_ptr<FunctionObject> object;
        std::string type;
        long executeInterval = 1;
        std::int64_t lastStep = -1;   // the step it last recorded
        long executions = 0;
        double seconds = 0;           // wall time in execute
    };
    static bool due(const Scheduled& s, std::int64_t step) { return step % s.executeInterval == 0 && s.lastStep != step; }
    static void run(Scheduled& s, Engine& engine, std::int64_t step, double time);

    std::vector<Scheduled> objects_;
};

} // namespace sph
