#include "caseio/CaseChecks.H"
#include <algorithm>
#include <cmath>
#include "core/Text.H"

namespace sph {

double bodyTopSpeed(const BodyMotion& b) {
    // The Scott Russell law's top speed: A sqrt(g d) max y sqrt(1 - y) = A sqrt(g d) 2 / (3 sqrt 3).
    return std::abs(b.A) * std::sqrt(b.gravity * b.depth) * 2 / (3 * std::sqrt(3.0));
}

double expectedFlowSpeed(const PhysicsParameters& p) {
    double speed = std::sqrt(2 * p.gravityMagnitude() * p.stillWaterDepth);
    for (const BodyMotion& b : p.bodies) speed = std::max(speed, bodyTopSpeed(b));
    return speed;
}

double firstTimeStep(const PhysicsParameters& p, const ControlSettings& control) {
    return std::min(control.timeStep.maxDeltaT, control.timeStep.maxCFL * p.h / p.soundSpeed());
}

double writesToEndTime(const ControlSettings& control, double fromTime) {
    if (!(fromTime < control.endTime)) return 0;
    // As the time loop lands on them (solver/Run.C): the multiples of writeInterval after fromTime that fall
    // short of endTime, and endTime itself; the tolerance keeps a multiple that rounds from being counted twice.
    const double wi = control.writeInterval;
    return std::max(1.0, std::ceil(control.endTime / wi - 1e-9) - std::floor(fromTime / wi + 1e-9));
}

std::vector<std::string> caseWarnings(const PhysicsParameters& p, const ControlSettings& control, double fromTime) {
    std::vector<std::string> warnings;
    const double c0 = p.soundSpeed(), speed = expectedFlowSpeed(p);
    const double firstDeltaT = firstTimeStep(p, control);
    const double steps = (control.endTime - fromTime) / firstDeltaT;
    // Weak compressibility wants c0 of about 10 x the flow speed (density errors of Mach^2, 1 %); the tutorials
    // sit at 10 x an upper estimate, so the warning starts a little below.
    if (speed > 0 && c0 < 8 * speed)
        warnings.push_back("speedOfSound " + number(c0, 3) + " m/s is only " + number(c0 / speed, 3) +
                           " x the expected flow speed " + number(speed, 3) + " m/s (sqrt(2 g H), H = " +
                           number(p.stillWaterDepth, 3) + " m, or a body's top speed; 10 x is the rule): density errors of about " +
                           number(100 * speed * speed / (c0 * c0), 3) + " %");
    if (speed > 0 && c0 > 100 * speed)
        warnings.push_back("speedOfSound " + number(c0, 3) + " m/s is " + number(c0 / speed, 3) +
                           " x the expected flow speed " + number(speed, 3) + " m/s: the time step " + number(firstDeltaT, 3) +
                           " s is " + number(c0 / (10 * speed), 3) + " x shorter than c0 = 10 x the flow speed would need");
    if (steps > 1e7)
        warnings.push_back("the first time step is " + number(firstDeltaT, 3) + " s (maxCFL h / c0 = " +
                           number(control.timeStep.maxCFL, 3) + " x " + number(p.h, 3) + " / " + number(c0, 3) + "): about " +
                           number(steps, 3) + " steps to endTime " + number(control.endTime, 3));
    return warnings;
}

void judgeResource(const ResourceNeed& need, CaseFindings& findings) {
    const std::string numbers = need.what + ": " + byteSize(need.needed) + " needed, ";
    if (need.needed > need.available)
        findings.problems.push_back(numbers + "more than the " + byteSize(need.available) + " available");
    else if (need.needed > 0.8 * need.available)
        findings.warnings.push_back(numbers + number(100 * need.needed / need.available, 3) + " % of the " +
                                    byteSize(need.available) + " available (80 % is the limit)");
}

void judgeRunTime(double seconds, CaseFindings& findings) {
    if (seconds > 24 * 3600)
        findings.warnings.push_back("the estimated run time is " + durationText(seconds) +
                                    ", more than a day: a coarser dp or a shorter endTime first?");
}

} // namespace sph
