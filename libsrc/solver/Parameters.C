#include "solver/Parameters.H"
#include <algorithm>
#include <cmath>

namespace sph {

double PhysicsParameters::soundSpeed() const { return std::sqrt(gamma * P0 / rho0); }

double PhysicsParameters::gravityMagnitude() const {
    return std::sqrt(gravity[0] * gravity[0] + gravity[1] * gravity[1] + gravity[2] * gravity[2]);
}

std::array<double, 3> PhysicsParameters::up() const {
    const double g = gravityMagnitude();
    std::array<double, 3> u{0, 0, 0};
    for (int d = 0; d < 3; ++d) u[d] = g > 0 ? -gravity[d] / g : 0.0;
    return u;
}

double TimeStepControl::choose(double h, double maxSignal, double maxAcceleration, double previous,
                               double untilWrite) const {
    double dt = maxDeltaT;
    if (maxSignal > 0) dt = std::min(dt, maxCFL * h / maxSignal);
    if (maxAcceleration > 0) dt = std::min(dt, maxCFL * std::sqrt(h / maxAcceleration));
    if (previous > 0) dt = std::min(dt, growth * previous);
    // Land on the write time in one or two even steps, never leaving a sliver of a step behind.
    if (untilWrite <= dt) dt = untilWrite;
    else if (untilWrite < 2 * dt) dt = 0.5 * untilWrite;
    return dt;
}

} // namespace sph
