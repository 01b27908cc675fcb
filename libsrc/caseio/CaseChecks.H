// Checks of a case's settings whose consequences are absurd or risky, with the numbers that show it (a speed of
// sound that makes the time step a million times shorter than the flow needs, or one too slow for the flow to stay
// weakly compressible), and of what a run will take of the machine (memory, disk, time) against what it has.
// sphSolve prints them in its log header; they do not stop a run. sphCheckCase prints them too, and fails a case
// whose needs exceed the machine's.
#pragma once
#include <string>
#include <vector>
#include "caseio/CaseSettings.H"
#include "solver/Parameters.H"

namespace sph {

// The largest speed the flow is expected to reach: sqrt(2 g H) of the fluid's height H (a dam break's front, a
// wave's crest), or a moving body's top speed, whichever is larger.
double expectedFlowSpeed(const PhysicsParameters& p);
// A moving body's top speed by its law.
double bodyTopSpeed(const BodyMotion& b);

// The CFL step at rest (the flow's speed only shortens it): what the run costs at least.
double firstTimeStep(const PhysicsParameters& p, const ControlSettings& control);

// The time directories a run from fromTime writes: one at each multiple of writeInterval after it, the last at endTime.
double writesToEndTime(const ControlSettings& control, double fromTime);

// fromTime: where the run starts (steps are counted from there to endTime).
std::vector<std::string> caseWarnings(const PhysicsParameters& p, const ControlSettings& control, double fromTime);

// What a run takes of one of the machine's resources against what there is of it, in bytes.
struct ResourceNeed {
    std::string what;       // the resource and what takes it: "memory (the cpu engine's particle data)"
    double needed = 0;
    double available = 0;
};

// What a check found: warnings (the run would go ahead, its numbers say why it should not) and problems (it cannot).
struct CaseFindings {
    std::vector<std::string> warnings, problems;
};

// Above 80 % of what is available: a warning (other processes need some, and an estimate can be short); above
// all of it: a problem.
void judgeResource(const ResourceNeed& need, CaseFindings& findings);
// An estimated run time above a day: a warning (try a coarser dp or a shorter endTime first).
void judgeRunTime(double seconds, CaseFindings& findings);

} // namespace sph
