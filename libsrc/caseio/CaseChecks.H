// Checks of a case's settings whose consequences are absurd or risky, with the numbers that show it (a speed of
// sound that makes the time step a million times shorter than the flow needs, or one too slow for the flow to stay
// weakly compressible). sphSolve prints them in its log header; they do not stop a run.
#pragma once
#include <string>
#include <vector>
#include "caseio/CaseSettings.H"
#include "solver/Parameters.H"

namespace sph {

// The largest speed the flow is expected to reach: sqrt(2 g H) of the fluid's height H (a dam break's front, a
// wave's crest), or a moving body's top speed, whichever is larger.
double expectedFlowSpeed(const PhysicsParameters& p);

// fromTime: where the run starts (steps are counted from there to endTime).
std::vector<std::string> caseWarnings(const PhysicsParameters& p, const ControlSettings& control, double fromTime);

} // namespace sph
