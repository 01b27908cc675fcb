// Helpers of the function-object tests (testFunctionObjects.C, testProbes.C): a small tank case with a functions
// dictionary, its runs, and the series files read back.
#pragma once
#include <string>
#include <utility>
#include <vector>
#include "TestSupport.H"

namespace sphtest {

// controlDict's functions dictionary with one entry per (name, body) pair, appended to the tank's controlDict.
void addFunctions(const std::string& caseDir, const std::vector<std::pair<std::string, std::string>>& entries);
// The line of `file` on which `text` first appears (1-based; 0: nowhere).
int lineOf(const std::string& file, const std::string& text);
// A tank to 0.1 s (writes at 0.05 and 0.1), its 0/ made.
void makeTank(const std::string& caseDir, const std::string& precision = "double");
// sphSolve on the case, expected to succeed.
RunResult solve(const std::string& caseDir, const std::string& options = "");
// The steps a run took, from its log's "End of run: N steps".
long stepsTaken(const RunResult& r);

struct Series {
    std::vector<std::string> header;
    std::vector<std::vector<double>> rows;   // time, step, values (nan as NaN)
};
Series readSeries(const std::string& path);
// <case>/postProcessing/<name>/<startTime>/<file or name>.dat
std::string seriesPath(const std::string& caseDir, const std::string& name, const std::string& startTime,
                       const std::string& file = "");

} // namespace sphtest
