// The solitary wave of seed Eq. 13 (Lo & Shao 2002), the analytic solution of the Scott Russell case:
//     H(x, t) = a sech^2( sqrt(3a / (4 d^3)) (x - x_c(t)) ),   c = sqrt(g (d + a)),
// H the elevation above still water of depth d, a the amplitude, x_c the crest. Eq. 13 writes
// x_c = c t; a wave generated at a distance is x_c = x0 + c t. Amplitude and crest are each either
// given or fitted (least squares) to elevation samples of the detected free surface at one time.
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace sph {

struct SolitaryWave {
    double depth = 0, amplitude = 0, crest = 0, gravity = 9.81;

    double speed() const;                  // c = sqrt(g (d + a))
    double elevation(double x) const;      // H at x (a sech^2 of the distance to the crest)
    double inverseLength() const;          // k = sqrt(3a / (4 d^3)): H = a sech^2(k (x - x_c))
};

struct ElevationSample {
    double x = 0, eta = 0;  // position and elevation above still water
};

// How amplitude and crest are obtained at each time.
struct SolitaryWaveModel {
    double depth = 0, gravity = 9.81;
    bool fitAmplitude = true;
    double amplitude = 0;                  // the given a when !fitAmplitude
    enum class Crest { fit, moving, table } crest = Crest::fit;
    double crestOrigin = 0;                // moving: x_c = crestOrigin + c t
    std::vector<std::pair<double, double>> crestTable;  // table: (t, x_c), increasing t, linear between

    // x_c at time t for amplitude a (moving: c depends on a); table: a t outside the table is an error.
    double crestAt(double t, double a) const;
};

// The wave at time t: given parameters as they are, the others fitted to the samples by
// Levenberg-Marquardt from a start at the best crest position for the largest elevation. Throws
// FatalError when there are fewer samples than fitted parameters or the fit fails.
SolitaryWave fitSolitaryWave(const SolitaryWaveModel& model, double t, const std::vector<ElevationSample>& samples);

// The smallest seed Eq. 15 error [%] over these samples of any a sech^2(kappa (x - x_c)), with the amplitude a,
// the width kappa and the crest x_c all free (Eq. 13 ties kappa to a and d), searched by Nelder-Mead from
// `start`. What no solitary wave of Eq. 13's shape gets below: the part of the error that is the wave's
// shape (asymmetry, a tail riding on it), not its height or speed.
struct ShapeFloor {
    double percent = 0;                  // the least error
    double amplitude = 0, crest = 0, inverseLength = 0;   // the sech^2 that reaches it
};
ShapeFloor sech2ShapeFloor(const SolitaryWave& start, const std::vector<ElevationSample>& samples);

} // namespace sph
