// sphError's solution referenceRun (described in SurfaceError.H): the free surface of this run against
// that of a reference run of the same case, a finer one, at the same times. Eq. 13 measures how far a
// run is from the solitary wave; this measures whether the runs converge as the particles get finer,
// also while the generated wave is not yet a sech^2.
#pragma once
#include <string>
#include <vector>
#include "post/SurfaceError.H"
#include "post/SurfaceOutput.H"

namespace sph {

class Dictionary;

// referenceRunCoeffs.case: the reference folder (relative to caseDir unless absolute), which must be a
// case of this one's dimension; sets s.reference and, for crestWindow, s.wave (the reference's
// still-water depth and gravity, amplitude and crest fitted).
void readReferenceCase(const Dictionary& coeffs, const std::string& caseDir, int dimension, SurfaceErrorSettings& s);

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

// The solution kind referenceRun for compareSurface.
SolutionKind referenceRunSolution(const SurfaceErrorSettings& s);

} // namespace sph
