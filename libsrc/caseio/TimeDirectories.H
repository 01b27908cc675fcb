// Time directories of a case (0/, 0.05/, ...): naming, listing, selection (-time, -latestTime), and
// writing so that an interrupted run never leaves a half-written one: everything goes into a hidden
// temporary directory first, which is renamed into place only when complete.
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace sph {

struct TimeDirectory {
    double value;
    std::string name;
};

// OpenFOAM-style name: shortest of %.6g .. %.12g that reads back as the value (so 0.15, 2.15, 1e-05).
std::string timeName(double t);
// A folder name that is a time (0, 0.05, 1e-05): its value; false for any other name.
bool parseTime(const std::string& name, double& value);

// Numeric directories holding a particle file, in increasing time.
std::vector<TimeDirectory> listTimes(const std::string& caseDir);

// -time NAME[,NAME...] / -latestTime / all: a name that is not a time directory is an error.
std::vector<TimeDirectory> selectTimes(const std::string& caseDir, const std::string& timeOption, bool latestTime);

// Checks the case folder exists and has system/ (error naming it otherwise); returns it without a
// trailing slash.
std::string checkCaseDir(const std::string& caseDir);

// Writes a time directory atomically: fill(tempDir) writes the files, then the directory is renamed
// to caseDir/name (replacing an older one of that name only after the new one is complete).
void writeTimeDirectory(const std::string& caseDir, const std::string& name,
                        const std::function<void(const std::string&)>& fill);

// The case's name: its folder's (also for "." or a trailing slash).
std::string caseName(const std::string& caseDir);

// Rewrites <case>/<caseName>.pvd listing <time>/particles.vtp for every time directory.
std::string writeSeries(const std::string& caseDir);

} // namespace sph
