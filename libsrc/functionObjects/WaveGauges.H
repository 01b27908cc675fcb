// waveGauges: the free-surface elevation along vertical lines,
//     functions { gauges { type waveGauges; executeInterval 1; gaugeLocations ((1.0) (2.0)); zMin 0; zMax 0.5; } }
// a location a line's horizontal position, (x) in 2D, (x y) in 3D; the vertical is y in 2D and z in 3D, and zMin,
// zMax (default: the domain's) bound the line. The fluid fraction sum_j W_j V_j (V_j = m / rho_j; about 1 inside the
// fluid, 1/2 on its surface, 0 beyond a support from it: Engine::sampleAhead) is sampled down the line every dp/4, and the
// elevation is surfaceLevel's. One file, postProcessing/<name>/<startTime>/<name>.dat: time, step, a column a gauge
// (the surface's height, NaN where the line holds no fluid).
#pragma once
#include <vector>

namespace sph {

// The surface's height on a line sampled from the top down (fraction[s] at zTop - s spacing): the highest point
// where the fraction, going down, reaches 1/2 and stays at or above it for at least minThickness (or down to the
// line's end), linearly interpolated between the two samples around the crossing; zTop where the top sample is
// already fluid; NaN where no such point exists. Spray does not count: one drop's own fraction is below 1/2
// (0.27 in 2D and 0.15 in 3D at h/dp 1.3), and a small cluster of drops is thinner than minThickness (the
// gauges take h).
double surfaceLevel(const std::vector<double>& fraction, double zTop, double spacing, double minThickness);

} // namespace sph
