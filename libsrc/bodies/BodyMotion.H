// Prescribed rigid-body motion laws. A body translates along the vertical (against gravity) with a
// height Y(t) integrated by the same RK2 scheme as the particles; the motion is a scalar ODE solved on
// the host in double precision, and the particles of the body follow as a rigid displacement.
#pragma once
#include <cmath>
#include <string>

namespace sph {

struct BodyMotion {
    // scottRussell: the falling box of Monaghan & Kos (2000), seed Eq. 12:
    //   V / sqrt(g d) = A (Y/d) (1 - Y/d)^(1/2),  Y the height of the box bottom above the tank bottom,
    //   d the still-water depth, V the falling speed. The box starts just below the surface (Y < d).
    std::string name;
    std::string law = "scottRussell";
    double A = 0.7;
    double depth = 0;   // d
    double bottom = 0;  // vertical coordinate of the tank bottom
    double gravity = 9.81;
    double initialHeight = 0;  // Y(0)
    // The box stops this far above the bottom (sphMakeCase: one particle spacing by default). Eq. 12
    // lets Y fall towards 0 for ever, and once the gap is below a particle spacing the fluid layer
    // under the box cannot be resolved: its particles are pinched into the box or the floor. The box
    // is then moving at V = A sqrt(g d) Y/d, 5 cm/s at Y = 0.01 m, d = 0.21 m.
    double clearance = 0;

    // dY/dt for the current height: the box falls, so this is -V.
    double heightRate(double Y) const {
        const double y = Y / depth;
        if (Y <= clearance || y <= 0 || y >= 1) return 0;
        return -A * std::sqrt(gravity * depth) * y * std::sqrt(1 - y);
    }
};

} // namespace sph
