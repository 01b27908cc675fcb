#include "caseio/CaseChecks.H"
#include <algorithm>
#include <cmath>
#include <sstream>

namespace sph {

namespace {

std::string number(double x) {
    std::ostringstream o;
    o.precision(3);
    o << x;
    return o.str();
}

} // namespace

double expectedFlowSpeed(const PhysicsParameters& p) {
    double speed = std::sqrt(2 * p.gravityMagnitude() * p.stillWaterDepth);
    // The Scott Russell law's top speed: A sqrt(g d) max y sqrt(1 - y) = A sqrt(g d) 2 / (3 sqrt 3).
    for (const BodyMotion& b : p.bodies)
        speed = std::max(speed, std::abs(b.A) * std::sqrt(b.gravity * b.depth) * 2 / (3 * std::sqrt(3.0)));
    return speed;
}

std::vector<std::string> caseWarnings(const PhysicsParameters& p, const ControlSettings& control, double fromTime) {
    std::vector<std::string> warnings;
    const double c0 = p.soundSpeed(), speed = expectedFlowSpeed(p);
    // The CFL step at rest (the flow's speed only shortens it): what the run costs at least.
    const double firstDeltaT = std::min(control.timeStep.maxDeltaT, control.timeStep.maxCFL * p.h / c0);
    const double steps = (control.endTime - fromTime) / firstDeltaT;
    // Weak compressibility wants c0 of about 10 x the flow speed (density errors of Mach^2, 1 %); the tutorials
    // sit at 10 x an upper estimate, so the warning starts a little below.
    if (speed > 0 && c0 < 8 * speed)
        warnings.push_back("speedOfSound " + number(c0) + " m/s is only " + number(c0 / speed) +
                           " x the expected flow speed " + number(speed) + " m/s (sqrt(2 g H), H = " +
                           number(p.stillWaterDepth) + " m, or a body's top speed; 10 x is the rule): density errors of about " +
                           number(100 * speed * speed / (c0 * c0)) + " %");
    if (speed > 0 && c0 > 100 * speed)
        warnings.push_back("speedOfSound " + number(c0) + " m/s is " + number(c0 / speed) +
                           " x the expected flow speed " + number(speed) + " m/s: the time step " + number(firstDeltaT) +
                           " s is " + number(c0 / (10 * speed)) + " x shorter than c0 = 10 x the flow speed would need");
    if (steps > 1e7)
        warnings.push_back("the first time step is " + number(firstDeltaT) + " s (maxCFL h / c0 = " +
                           number(control.timeStep.maxCFL) + " x " + number(p.h) + " / " + number(c0) + "): about " +
                           number(steps) + " steps to endTime " + number(control.endTime));
    return warnings;
}

} // namespace sph
