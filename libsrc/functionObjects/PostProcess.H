// sphProbes: the probes and wave gauges of a case's functions dictionary evaluated afterwards on its written time
// directories, by the same function objects sphSolve runs (functionObjects/Probes.C, WaveGauges.C) on an engine
// loaded with each time's state (the backend and precision of controlDict), so a written time's line equals the
// line sphSolve wrote at that step. The series go where sphSolve's go, postProcessing/<name>/<startTime>/, the
// first selected time standing for the run's start: a series continued from an earlier start keeps its lines
// before that time's step and has the rest replaced (functionObjects/SeriesFile.H).
#pragma once
#include <string>

namespace sph {

struct PostProcessOptions {
    std::string caseDir = ".";
    std::string times;          // -time: names or a comma-separated list; empty: every time (or latest)
    bool latestTime = false;
    std::string dictFile;       // -dict: a file with the functions dictionary (relative to the case); empty: controlDict
};

// Returns the exit status; a bad case or dictionary is a FatalError naming its file and line.
int runProbesPostProcess(const PostProcessOptions& options);

} // namespace sph
