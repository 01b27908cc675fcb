/*---------------------------------------------------------------------------*\
Application
    sphSurface

Description
    Detects the free surface of the fluid at each selected time with the fast method of Marrone et al.
    (2010), seed section 4.1: the smallest eigenvalue lambda of the renormalisation matrix (seed
    Eq. 14), then the scan-region test with local normals. Settings in system/sphSurfaceDict. Writes
    postProcessing/sphSurface/<time>/surface.csv (the surface particles with normals and lambda),
    surface.vtp (every particle with the scalars freeSurface and lambda), in 2D elevation.csv (surface
    height per bin), and postProcessing/sphSurface/sphSurface.pvd over the times.

Usage
    sphSurface [-case dir] [-time t[,t2...] | -latestTime]
\*---------------------------------------------------------------------------*/
#include <chrono>
#include <iostream>
#include "caseio/ArgList.H"
#include "caseio/CaseSettings.H"
#include "caseio/TimeDirectories.H"
#include "core/FatalError.H"
#include "post/SurfaceOutput.H"

static int sphSurface(int argc, char** argv) {
    const sph::ArgList args(argc, argv, "Detects the free surface (Marrone et al. 2010) at the selected times.",
                            sph::ArgList::timeOptions());
    const auto start = std::chrono::steady_clock::now();
    const std::string caseDir = sph::checkCaseDir(args.caseDir());
    const sph::FreeSurfaceSettings settings = sph::readFreeSurfaceSettings(caseDir);
    const sph::PhysicsParameters p = sph::readPhysics(caseDir);
    const auto times = sph::selectTimes(caseDir, args.found("time") ? args.value("time") : "", args.found("latestTime"));
    std::cout << "sphSurface: " << caseDir << "\n  lambda <= " << settings.lambdaSurface << ": surface, > "
              << settings.lambdaInterior << ": interior, scan region " << (settings.scanRegion ? "on" : "off")
              << "\n\n";
    for (const sph::TimeDirectory& t : times) {
        const sph::SurfaceTimeSummary s = sph::writeSurfaceTime(caseDir, t, p, settings);
        std::cout << "Time = " << t.name << "  surface particles " << s.surfaceParticles << " of " << s.fluidParticles;
        if (p.dimension == 2) std::cout << ", elevation bins " << s.elevationBins;
        std::cout << "\n";
    }
    const std::string pvd = sph::writeSurfaceSeries(caseDir);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "\nWrote " << times.size() << " time(s) to " << sph::surfaceOutputDir(caseDir) << "\nSeries: " << pvd
              << "\nExecutionTime = " << seconds << " s\n\nEnd\n";
    return 0;
}

int main(int argc, char** argv) { return sph::runGuarded(sphSurface, argc, argv); }
