// sphError's solution referenceRun (2D only): the free surface of this run against that of a reference run
// of the same case, a finer one, at the same times. Eq. 13 measures how far a run is from the solitary
// wave; this measures whether the runs converge as the particles get finer, also while the generated wave
// is not yet a sech^2. In referenceRunCoeffs:
//     case         the reference case folder (a relative path is relative to this case folder); it
//                  must hold sphSurface output at every compared time
//     window, startTime, surface   the sampling keywords (SurfaceError.H), for both runs (no heightOffset:
//                  an offset common to both runs would only shift the reference's elevations)
//     crestWindow  optional, as in solitaryWaveCoeffs, with x_c and k of a solitary wave fitted to the
//                  REFERENCE's samples (the same body of the wave for every run compared with it)
// y_i is the reference's elevation at this run's sample x_i: the reference's samples (same surface,
// same window) binned by the reference's dp, the highest per bin, linear between the bin centres;
// samples outside the first and last centre are dropped. Each run's elevations are measured from its
// own still-water level (constant/particleProperties). error.csv's column: reference_case.
#pragma once
#include <vector>
#include "post/SolitaryWave.H"
#include "post/SurfaceOutput.H"

namespace sph {

// The reference's elevation profile at one time: its samples binned by binWidth from x = 0 (as
// sphSurface bins), the highest sample per bin, linear between the bin centres.
class ReferenceProfile {
public:
    ReferenceProfile(const std::vector<ElevationSample>& samples, double binWidth);
    bool covers(double x) const;       // x between the first and the last bin centre
    double elevation(double x) const;  // at a covered x
private:
    std::vector<ElevationPoint> bins_;
};

} // namespace sph
