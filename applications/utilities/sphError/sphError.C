/*---------------------------------------------------------------------------*\
Application
    sphError

Description
    Compares the free surface detected by sphSurface with the analytic solution named in
    system/sphErrorDict (solitaryWave: seed Eq. 13 or, with theory thirdOrder, the third-order wave of
    Grimshaw 1971 / Fenton 1972; amplitude and crest given or fitted at each time)
    by the relative error of seed Eq. 15 on elevations above still water; or (referenceRun) with a finer
    run's surface, or (hydrostatic, 2D and 3D) the fluid particles' pressure with still water's. Writes
    postProcessing/sphError/error.csv, the profiles at plotTimes and PNG plots (gnuplot), and prints the
    mean relative error over the compared times. With a `gauges` entry, also each wave gauge's record in time
    (controlDict's waveGauges) against the solitary wave passing it: postProcessing/sphError/gauges.csv.

Usage
    sphError [-case dir] [-time t[,t2...] | -latestTime]
\*---------------------------------------------------------------------------*/
#include <chrono>
#include <cmath>
#include <iostream>
#include "caseio/ArgList.H"
#include "caseio/TimeDirectories.H"
#include "core/FatalError.H"
#include "core/Text.H"
#include "post/SurfaceError.H"

static int sphError(int argc, char** argv) {
    const sph::ArgList args(argc, argv, "Relative error (seed Eq. 15) of the detected free surface against an analytic solution.",
                            sph::ArgList::timeOptions());
    const auto start = std::chrono::steady_clock::now();
    const std::string caseDir = sph::checkCaseDir(args.caseDir());
    const sph::SurfaceErrorSettings settings = sph::readSurfaceErrorSettings(caseDir);
    const auto times = sph::selectTimes(caseDir, args.found("time") ? args.value("time") : "", args.found("latestTime"));
    std::cout << "sphError: " << caseDir << "\n  " << sph::describe(settings) << "\n\n";
    const sph::SurfaceErrorSummary s = sph::compareSurface(caseDir, times, settings, std::cout);
    std::cout << "\nMean relative error = " << s.meanError << " % over " << s.rows.size() << " times in ["
              << sph::timeName(s.rows.front().time) << ", " << sph::timeName(s.rows.back().time) << "]"
              << (settings.crestWindow > 0 ? " (|x - x_c| <= " + sph::number(settings.crestWindow) + "/k)" : std::string())
              << "\n";
    if (std::isfinite(s.meanShapeFloor))
        std::cout << "Mean least error of any sech^2 = " << s.meanShapeFloor
                  << " % (amplitude, width and crest free: the part of the error that is the wave's shape)\n";
    std::cout << "Wrote " << s.outputDir << "/error.csv" << (settings.writePlots ? " and plots" : "") << "\n";
    if (settings.gauges) sph::compareGaugesOfCase(caseDir, settings.gaugeSettings, std::cout);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "ExecutionTime = " << seconds << " s\n\nEnd\n";
    return 0;
}

int main(int argc, char** argv) { return sph::runGuarded(sphError, argc, argv); }
