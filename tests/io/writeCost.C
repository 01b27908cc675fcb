// A benchmark, not a test: what sphSolve's writes of one time directory cost, with 1, 2, 4 and 8 of them written side
// by side as its writers do (core/BackgroundTask.H, solver/Run.C; NOTES "Time directories side by side"). Reads one
// time directory of a case, writes it again and again under a temporary folder, and prints milliseconds and bytes a
// directory for each writer count (and a CSV with -csv). A state in flow is the measure: a case at rest (sphMakeCase's
// 0/) compresses several times better.
//   sphWriteCost -case DIR [-time T] [-writes N] [-csv FILE]
#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include "caseio/ArgList.H"
#include "caseio/CaseSettings.H"
#include "core/BackgroundTask.H"
#include "core/FatalError.H"

namespace fs = std::filesystem;

static int writeCost(int argc, char** argv) {
    const sph::ArgList args(argc, argv, "What writing one time directory costs, with writers side by side.",
                            {{"time", "t", "The time directory to write again (default: the latest)"},
                             {"writes", "N", "Time directories written for each writer count (default 16)"},
                             {"csv", "file", "Also write the table as CSV"}});
    const std::string caseDir = args.caseDir();
    const sph::PhysicsParameters p = sph::readPhysics(caseDir);
    const std::string time = args.found("time") ? args.value("time") : sph::selectTimes(caseDir, "", true).front().name;
    const sph::CaseState state = sph::readTimeState(caseDir, time, p);
    const int writes = args.found("writes") ? static_cast<int>(args.scalar("writes")) : 16;
    if (writes < 1) throw sph::FatalError("option -writes: expected at least 1");
    const fs::path scratch = fs::temp_directory_path() / ("sphWriteCost." + std::to_string(::getpid()));

    std::printf("sphWriteCost: %s/%s, %zu particles, %d writes a row\n", caseDir.c_str(), time.c_str(),
                state.fluidCount() + state.solidCount(), writes);
    std::printf("%8s %12s %14s %12s\n", "writers", "wall_ms", "ms/directory", "MB/directory");
    std::ofstream csv;
    if (args.found("csv")) {
        csv.open(args.value("csv"));
        csv << "particles,writers,writes,wall_ms,ms_per_directory,MB_per_directory\n";
    }
    for (int writers : {1, 2, 4, 8}) {
        fs::remove_all(scratch);
        fs::create_directories(scratch);
        const auto start = std::chrono::steady_clock::now();
        {
            sph::BackgroundTask task(writers);
            for (int k = 0; k < writes; ++k) {
                task.makeRoom();
                sph::CaseState copy = state;   // as sphSolve hands each writer its own copy
                copy.time = 1000.0 + k;
                task.start([&scratch, &p, copy] { sph::writeParticleTime(scratch.string(), copy, p); });
            }
            task.wait();
        }
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        double bytes = 0;
        for (const auto& entry : fs::recursive_directory_iterator(scratch))
            if (entry.is_regular_file()) bytes += double(entry.file_size());
        const double perDirectory = bytes / writes / 1e6;
        std::printf("%8d %12.1f %14.2f %12.2f\n", writers, ms, ms / writes, perDirectory);
        if (csv) csv << state.fluidCount() + state.solidCount() << "," << writers << "," << writes << "," << ms << ","
                     << ms / writes << "," << perDirectory << "\n";
    }
    fs::remove_all(scratch);
    return 0;
}

int main(int argc, char** argv) { return sph::runGuarded(writeCost, argc, argv); }
