#include "solver/Run.H"
#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <mutex>
#include <sstream>
#include <thread>
#include "caseio/CaseChecks.H"
#include "caseio/CaseSettings.H"
#include "caseio/StateFile.H"
#include "caseio/TimeDirectories.H"
#include "core/BackgroundTask.H"
#include "core/FatalError.H"
#include "core/Stopwatch.H"
#include "core/Text.H"
#include "functionObjects/FunctionObjectList.H"
#include "solver/CaseCheck.H"
#include "solver/Engine.H"
#include "solver/Guards.H"
#include "solver/Partition.H"
#include "parallel/SlabPartition.H"

namespace sph {

namespace {

volatile std::sig_atomic_t stopSignal = 0;
extern "C" void onSignal(int signal) { stopSignal = signal; }

// The bytes of a copy of s, which each time directory in flight beside the loop holds.
double stateBytes(const CaseState& s) {
    const double fluid = double(s.fluidCount()) * (7 * sizeof(double) + sizeof(int));
    const double solid = double(s.solidCount()) * (7 * sizeof(double) + 2 * sizeof(int));
    return fluid + solid;
}

std::string nowString(const char* format) {
    const std::time_t t = std::time(nullptr);
    char buffer[64];
    std::strftime(buffer, sizeof buffer, format, std::localtime(&t));
    return buffer;
}

void banner(const SolveOptions& o, const std::string& caseDir) {
    char host[256] = "unknown";
    gethostname(host, sizeof host - 1);
    std::cout << "/*---------------------------------------------------------------------------*\\\n"
              << "  sph: weakly-compressible SPH          | CPU (OpenMP) and CUDA backends\n"
              << "\\*---------------------------------------------------------------------------*/\n"
              << "Build  : sph 0.1" <<
#ifdef SPH_HAVE_CUDA
        " (with CUDA)"
#else
        " (without CUDA)"
#endif
              << "\nExec   : " << o.commandLine << "\nDate   : " << nowString("%b %d %Y")
              << "\nTime   : " << nowString("%H:%M:%S") << "\nHost   : " << host << "\nPID    : " << getpid()
              << "\nCase   : " << std::filesystem::absolute(caseDir).lexically_normal().string() << "\n\n";
}

// For a particle behind a wall: the top, along -g, of the wall particles within the kernel's support of its
// vertical line, when the particle is at or above their top row (less than dp/2 below it): fluid that went over
// an open tank's wall, not through it (NaN otherwise, and without gravity).
double overTheTop(const CaseState& s, const PhysicsParameters& p, std::size_t i) {
    const std::array<double, 3> up = p.up();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (up[0] == 0 && up[1] == 0 && up[2] == 0) return nan;
    auto height = [&](const auto& position, std::size_t k) {
        double z = 0;
        for (int d = 0; d < s.dimension; ++d) z += position[d][k] * up[d];
        return z;
    };
    const double zi = height(s.position, i), reach2 = p.supportRadius() * p.supportRadius();
    double top = -std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < s.solidCount(); ++k) {
        double lateral2 = 0;
        const double dz = height(s.solidPosition, k) - zi;
        for (int d = 0; d < s.dimension; ++d) lateral2 += std::pow(s.solidPosition[d][k] - s.position[d][i] - dz * up[d], 2);
        if (lateral2 < reach2) top = std::max(top, zi + dz);
    }
    return zi > top - 0.5 * p.dp ? top : nan;
}

// Names the violated guard and the first offending particles (id, position, field and value), by the rule the
// device checked (solver/Guards.H).
std::string diagnoseGuard(const CaseState& s, const PhysicsParameters& p, double band, const std::vector<int>& behind) {
    std::ostringstream o;
    int shown = 0, count = 0;
    const double rhoMin = p.rho0 * (1 - band), rhoMax = p.rho0 * (1 + band);
    for (std::size_t i = 0; i < s.fluidCount(); ++i) {
        double x[3], u[3];
        for (int d = 0; d < s.dimension; ++d) {
            x[d] = s.position[d][i];
            u[d] = s.velocity[d][i];
        }
        const bool behindWall = std::find(behind.begin(), behind.end(), s.fluidId[i]) != behind.end();
        const int code = s.dimension == 2 ? guardCode<double, 2>(x, u, s.density[i], behindWall, p.domainMin, p.domainMax, rhoMin, rhoMax)
                                          : guardCode<double, 3>(x, u, s.density[i], behindWall, p.domainMin, p.domainMax, rhoMin, rhoMax);
        if (code == guardPassed) continue;
        ++count;
        if (shown++ < 5) {
            o << "\n    particle id " << s.fluidId[i] << ": "
              << (code == guardDensity ? "density outside rho0 (1 +- " + std::to_string(band) + ")" : guardMeaning(code))
              << ", position (";
            for (int d = 0; d < s.dimension; ++d) o << (d ? " " : "") << s.position[d][i];
            o << "), velocity (";
            for (int d = 0; d < s.dimension; ++d) o << (d ? " " : "") << s.velocity[d][i];
            o << "), density " << s.density[i];
            const double top = code == guardBehindWall ? overTheTop(s, p, i) : std::numeric_limits<double>::quiet_NaN();
            if (!std::isnan(top))
                o << ": above the wall particles beside it (their top at height " << top << " m), so over an open"
                  << " wall's top, not through it: spray; higher walls in system/sphMakeCaseDict keep it in";
        }
    }
    return std::to_string(count) + " particle(s) failed:" + o.str();
}

} // namespace

int writersBeside(Backend backend, int cores, double availableBytes, double stateBytes) {
    if (backend != Backend::cuda) return 1;
    const double byCores = std::max(1, std::min(4, cores / 4));
    const double byMemory = std::floor(0.25 * availableBytes / std::max(1.0, stateBytes));
    return static_cast<int>(std::max(1.0, std::min(byCores, byMemory)));
}

int runSolve(const SolveOptions& o) {
    const std::unique_ptr<Partition> partition = o.parallel ? makeSlabPartition() : std::make_unique<Partition>();
    std::string caseDir, root;
    std::ostream nowhere(nullptr);
    std::ostream& log = partition->master() ? std::cout : nowhere;
    ControlSettings control;
    PhysicsParameters params;
    TimeDirectory start;
    CaseState state;
    BackendChoice choice;
    CaseFindings resources;
    std::unique_ptr<Engine> engine;
    FunctionObjectList functions;
    partition->agreeOnSetup([&] {
        caseDir = checkCaseDir(o.caseDir);
        root = partition->timeRoot(caseDir);
        control = readControlDict(caseDir);
        params = readPhysics(caseDir);
        params.densityBand = control.densityBand;
        partition->configure(caseDir, params);
        start = startDirectory(caseDir, root, control, o.startTime, o.latestTime);
        state = readTimeState(root, start.name, params);
        choice = chooseBackend(control.backend, caseDir + "/system/controlDict");
        if (choice.backend == Backend::cuda) useCudaDevice(partition->localRank() % cudaDeviceCount());
        // What the run will take of the machine, judged before the engine takes it, as sphCheckCase judges it. The
        // ranks of a decomposed run share the machine: sphCheckCase judges its serial run.
        if (!o.parallel) {
            judgeResource(memoryNeed(choice.backend, control.precisionBytes, params, double(state.fluidCount()),
                                     double(state.solidCount())), resources);
            const double writeBytes = bytesPerWrite(state.dimension, control.precisionBytes, double(state.fluidCount()),
                                                    double(state.solidCount()), double(state.bodyHeight.size()));
            judgeResource(diskNeed(caseDir, writeBytes, control, state.time), resources);
        }
        engine = makeEngine(choice.backend, control.precisionBytes, params);
        functions = FunctionObjectList({caseDir, state.time, state.step, params}, o.parallel);
    });
    if (partition->master()) banner(o, caseDir);
    state.precisionBytes = control.precisionBytes;
    partition->load(*engine, state);

    const std::size_t nf = partition->total(state.fluidCount()), ns = state.solidCount(), total = nf + ns;
    log << "Backend    : " << describeBackend(choice.backend) << "  [" << choice.why << "]\n"
        << "Precision  : " << (control.precisionBytes == 4 ? "float" : "double") << "\n"
        << "Engine     : " << engine->describe() << "\n"
        << "Particles  : " << nf << " fluid, " << ns << " boundary (" << total << " total)\n"
        << "dp, h      : " << params.dp << ", " << params.h << "   c0 = " << params.soundSpeed() << " m/s\n"
        << "Memory     : " << engine->deviceBytes() / 1048576.0 << " MiB particle data ("
        << (total ? engine->deviceBytes() / total : 0) << " bytes/particle" << (o.parallel ? ", rank 0" : "") << ")\n";
    partition->describe(log);
    functions.describe(log);
    std::vector<std::string> warnings = caseWarnings(params, control, state.time);
    for (const std::vector<std::string>* found : {&resources.warnings, &resources.problems})
        warnings.insert(warnings.end(), found->begin(), found->end());
    const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    const int writers = o.parallel ? 1
                        : o.writers > 0 ? o.writers
                                        : writersBeside(choice.backend, cores, hostAvailableBytes(), stateBytes(state));
    log << "Writes     : " << (o.parallel ? "in the loop (decomposed)" : "beside the loop, " + std::to_string(writers) + " at a time") << "\n";
    for (const std::string& warning : warnings) log << "--> SPH Warning : " << warning << "\n";
    log << "Start      : Time = " << start.name << " (" << start.name << "/" << stateFileName << ")\n\n"
        << "Starting time loop to endTime " << control.endTime << ", writeInterval " << control.writeInterval << "\n"
        << std::endl;   // flushed: whoever watches the log (or signals the run) sees that the loop has started

    stopSignal = 0;
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    const Stopwatch wallClock;
    const std::clock_t cpuStart = std::clock();
    auto wall = [&] { return wallClock.seconds(); };
    const double startTime = engine->time();
    const std::int64_t startStep = state.step;
    std::int64_t steps = 0, stepsSinceWrite = 0;
    double lastWriteWall = 0, lastProgressWall = 0;
    StepReport last;

    auto report = [&](bool written) {
        const double w = wall();
        const double rate = stepsSinceWrite / std::max(1e-9, w - lastWriteWall);
        const double simulatedPerWall = (engine->time() - startTime) / std::max(1e-9, w);
        const double remaining = simulatedPerWall > 0 ? (control.endTime - engine->time()) / simulatedPerWall : 0;
        log << "Time = " << timeName(engine->time()) << "\n"
                  << "deltaT = " << last.deltaT << "  steps = " << steps << "  steps/s = " << std::setprecision(4)
                  << rate << "  particle-steps/s = " << rate * total << std::setprecision(6) << "\n"
                  << "max(c+|u|) = " << last.maxSignal << "  max|a| = " << last.maxAcceleration << "\n"
                  << "ExecutionTime = " << double(std::clock() - cpuStart) / CLOCKS_PER_SEC
                  << " s  ClockTime = " << std::lround(w) << " s  ETA = " << durationText(remaining) << "\n"
                  << (written ? "Writing " + timeName(engine->time()) + "\n" : "") << std::endl;
        if (written) {
            lastWriteWall = w;
            stepsSinceWrite = 0;
        }
        lastProgressWall = w;
    };

    // Where the wall time went, for the end-of-run summary (Stopwatch::add times each part).
    double firstDeltaT = 0, stepSeconds = 0, writeSeconds = 0, functionSeconds = 0;
    // A serial run writes its time directories beside the loop (core/BackgroundTask.H): the loop downloads the
    // state, hands a copy over and steps on; on a GPU several at once (writersBeside), each time directory whole
    // when it appears, the series rewritten by one writer at a time from those on disk. A decomposed run's ranks
    // meet in written(), so it writes in the loop.
    std::mutex seriesLock;
    // The .vtp's blocks compress on the cores the loop leaves: on a GPU the host's cores shared by the writers, on
    // the CPU one (the loop's threads have the rest).
    const int compressThreads = choice.backend == Backend::cuda ? std::max(1, cores / writers) : 1;
    auto writeNow = [&](const CaseState& s) {
        writeParticleTime(root, s, params, partition->showsSolids(), compressThreads);
        const std::lock_guard<std::mutex> one(seriesLock);
        partition->written(caseDir);
    };
    BackgroundTask writer(o.parallel ? 1 : writers);
    auto writeTime = [&] {
        Stopwatch::add(writeSeconds, [&] {
            partition->owned(*engine, state);
            if (o.parallel) return writeNow(state);
            writer.makeRoom();
            writer.start([&writeNow, copy = state] { writeNow(copy); });
        });
    };
    Stopwatch::add(functionSeconds, [&] { functions.execute(*engine, startStep, startTime); });
    while (engine->time() < control.endTime) {
        const double wi = control.writeInterval;
        const double k = std::floor(engine->time() / wi * (1 + 1e-12) + 1e-9) + 1;
        const double nextWrite = std::min(k * wi, control.endTime);
        const Stopwatch stepWatch;
        const StepReport taken = engine->step(control.timeStep, nextWrite);
        // A step's guards come with the next step's CFL maxima (one wait for the device a step): non-zero,
        // the step before failed and this call did nothing; `last` is still that step's report.
        int guard = taken.earlierGuard;
        if (!guard) {
            last = taken;
            ++steps;
            ++stepsSinceWrite;
        }
        if (firstDeltaT == 0) firstDeltaT = last.deltaT;
        const bool landing = engine->time() == nextWrite;  // a landing step may be legitimately short
        const bool collapsed = !guard && !landing && last.deltaT < control.timeStep.minDeltaTFraction * firstDeltaT;
        const int signal = stopSignal;
        // What is written, recorded by a function object or sent to the other ranks, must have passed its guards:
        // wait for them (a function object executes only after a step whose guards are known to have passed, or,
        // sampling a step behind, writes a step's record once the next step has passed them).
        if (!guard && (landing || signal || o.parallel || functions.dueAfterGuards(startStep + steps))) guard = engine->guard();
        stepSeconds += stepWatch.seconds();
        // Every rank must take the same branch below: the guard, a signal and the master's progress
        // clock are combined over the ranks (dt, and with it `collapsed`, is already the same on all).
        int flags[3] = {guard, signal, partition->master() && wall() - lastProgressWall > 30};
        const int localGuard = guard;
        partition->agree(flags, 3);
        if (flags[0] || collapsed) {
            partition->owned(*engine, state);
            const std::string diagnosis =
                collapsed ? "the time step collapsed: deltaT = " + std::to_string(last.deltaT) + " < " +
                                std::to_string(control.timeStep.minDeltaTFraction) + " x the first deltaT " +
                                std::to_string(firstDeltaT) + " (max|a| = " + std::to_string(last.maxAcceleration) +
                                ", max(c+|u|) = " + std::to_string(last.maxSignal) + ")"
                          : diagnoseGuard(state, params, control.densityBand, engine->particlesBehindWalls());
            functions.settle(*engine, startStep + steps);   // the failed (or undone) step's records go
            engine->restorePreviousStep();
            partition->owned(*engine, state);
            writer.wait();   // the last good state may have the name of the time directory in flight
            writeNow(state);
            if (localGuard || (collapsed && partition->master()))
                std::cerr << "\n" << fatalPrefix() << "\nguard failed at step " << state.step + 1 << " (Time = "
                          << timeName(state.time) << " + " << last.deltaT << "): " << diagnosis
                          << "\nThe last good state is written to " << root << "/" << timeName(state.time) << "\n"
                          << std::endl;
            return 3;
        }
        partition->exchange(*engine);
        Stopwatch::add(functionSeconds, [&] { functions.execute(*engine, startStep + steps, engine->time()); });
        if (engine->time() == nextWrite || flags[1]) {
            writeTime();
            report(true);
            if (control.runTimeModifiable)
                for (const std::string& change : rereadControlDict(caseDir, control)) log << change << "\n" << std::endl;
        } else if (flags[2]) {
            report(false);
        }
        if (flags[1]) {
            functions.end(*engine, startStep + steps, engine->time());
            writer.wait();
            if (partition->master())
                std::cerr << "\n" << fatalPrefix() << "\nstopped by signal "
                          << (flags[1] == SIGINT ? "SIGINT" : "SIGTERM") << " at Time = " << timeName(engine->time())
                          << "; the state is written to " << root << "/" << timeName(engine->time())
                          << " (restart with startFrom latestTime)\n" << std::endl;
            return 128 + flags[1];
        }
    }

    Stopwatch::add(functionSeconds, [&] { functions.end(*engine, startStep + steps, engine->time()); });
    Stopwatch::add(writeSeconds, [&] { writer.wait(); });
    const double w = wall();
    const std::string series = partition->written(caseDir);
    log << "End of run: " << steps << " steps to Time = " << timeName(engine->time()) << ", " << total
        << " particles\nMean steps/s = " << steps / std::max(1e-9, w) << "  particle-steps/s = "
        << steps * double(total) / std::max(1e-9, w) << "\nExecutionTime = "
        << double(std::clock() - cpuStart) / CLOCKS_PER_SEC << " s  ClockTime = " << std::lround(w) << " s\n"
        << std::fixed << std::setprecision(2) << "Wall time in steps " << stepSeconds << " s, writing " << writeSeconds
        << " s (and " << writer.seconds() << " s beside the steps" << (writer.capacity() > 1 ? ", " + std::to_string(writer.capacity()) + " writers" : "")
        << "), function objects " << functionSeconds << " s, other " << w - stepSeconds - writeSeconds - functionSeconds
        << " s\n" << std::defaultfloat << std::setprecision(6);
    functions.summarise(log);
    partition->summary(log, stepSeconds);
    log << "Results: " << series << "\n\nEnd\n" << std::endl;
    return 0;
}

} // namespace sph
