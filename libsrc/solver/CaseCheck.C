#include "solver/CaseCheck.H"
#include <unistd.h>
#include <algorithm>
#include <climits>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include "caseio/CaseSettings.H"
#include "caseio/StateFile.H"
#include "caseio/TimeDirectories.H"
#include "core/FatalError.H"
#include "core/Text.H"
#include "setup/MakeCase.H"
#include "solver/Benchmark.H"
#include "vtkio/VtkWriter.H"

namespace fs = std::filesystem;

namespace sph {

double hostAvailableBytes() {
    std::ifstream meminfo("/proc/meminfo");
    std::string line;
    while (std::getline(meminfo, line)) {
        std::istringstream fields(line);
        std::string key;
        double kB = 0;
        if (fields >> key >> kB && key == "MemAvailable:") return kB * 1024;
    }
    return double(sysconf(_SC_AVPHYS_PAGES)) * double(sysconf(_SC_PAGESIZE));
}

namespace {

// The case as a run of it would start: made (the start time directory's state), or counted from sphMakeCaseDict.
struct CheckedCase {
    bool made = false;
    std::string start;   // what the counts come from, for the summary
    PhysicsParameters p;
    std::vector<std::pair<std::string, double>> fluidBlocks;   // sphMakeCaseDict's lattices, when it is there
    double fluid = 0, walls = 0, bodies = 0;
    double fromTime = 0;
    CaseState state;     // made only
    double solid() const { return walls + bodies; }
};

CheckedCase madeCase(const std::string& caseDir, const ControlSettings& control) {
    CheckedCase c;
    c.made = true;
    c.p = readPhysics(caseDir);
    c.p.densityBand = control.densityBand;   // the timed sample's guards are the run's
    const TimeDirectory start = startDirectory(caseDir, caseDir, control, "", false);
    c.start = "made: " + start.name + "/" + stateFileName + " (startFrom " + control.startFrom + ") and constant/particleProperties";
    c.state = readTimeState(caseDir, start.name, c.p);
    c.fluid = double(c.state.fluidCount());
    c.walls = double(std::count(c.state.solidBody.begin(), c.state.solidBody.end(), -1));
    c.bodies = double(c.state.solidCount()) - c.walls;
    c.fromTime = c.state.time;
    if (fs::exists(caseDir + "/system/sphMakeCaseDict")) c.fluidBlocks = estimateCase(caseDir, c.p.dp).fluidBlocks;
    return c;
}

CheckedCase unmadeCase(const std::string& caseDir) {
    const CaseEstimate e = estimateCase(caseDir, 0);
    CheckedCase c;
    c.start = "not made yet (no time directory): counted from system/sphMakeCaseDict without filling";
    c.p = e.parameters;
    readSchemes(caseDir, c.p);
    c.fluidBlocks = e.fluidBlocks;
    c.fluid = e.fluid;
    c.walls = e.wallParticles;
    c.bodies = e.bodyParticles;
    return c;
}

std::string countText(double n) { return n < 1e15 ? number(n, 16) : number(n, 4); }

// One line of the summary: a name, its value and what it is, in columns.
void row(const std::string& name, const std::string& value, const std::string& note = "") {
    std::cout << "    " << std::left << std::setw(23) << name;
    if (note.empty()) std::cout << value << "\n";
    else std::cout << std::setw(19) << value << note << "\n";
}

void printParticles(const CheckedCase& c) {
    std::cout << "Particles" << (c.made ? "" : " (estimated)") << "\n";
    for (const auto& [name, points] : c.fluidBlocks)
        row("fluid block " + name, countText(points), "lattice points in sphMakeCaseDict (bodies' cover not taken out)");
    row("fluid", countText(c.fluid));
    row("walls", countText(c.walls), "boundary");
    for (const BoundaryPatch& patch : c.p.patches)
        row("  " + patch.type + " " + patch.name, countText(double(patch.particles)), "patch (forces' `patches`)");
    row("bodies", countText(c.bodies), "boundary");
    row("total", countText(c.fluid + c.solid()));
    std::cout << "\nSpacing\n";
    row("dimension", std::to_string(c.p.dimension));
    row("dp", number(c.p.dp, 4) + " m");
    row("h", number(c.p.h, 4) + " m");
    row("mass", number(c.p.mass, 4) + " kg");
}

void printTime(const CheckedCase& c, const ControlSettings& control) {
    const double dt = firstTimeStep(c.p, control), cfl = control.timeStep.maxCFL * c.p.h / c.p.soundSpeed();
    std::cout << "\nTime\n";
    row("first time step", number(dt, 3) + " s",
        dt < cfl ? "maxDeltaT" : "maxCFL h / c0 = " + number(control.timeStep.maxCFL, 3) + " x " + number(c.p.h, 3) + " / " + number(c.p.soundSpeed(), 3));
    row("steps to endTime", countText(std::ceil((control.endTime - c.fromTime) / dt)),
        "from Time = " + number(c.fromTime) + " to endTime " + number(control.endTime));
    row("writes", countText(writesToEndTime(control, c.fromTime)), "writeInterval " + number(control.writeInterval));
}

void printSpeeds(const CheckedCase& c) {
    const double c0 = c.p.soundSpeed(), speed = expectedFlowSpeed(c.p);
    std::cout << "\nSpeed of sound\n";
    row("c0", number(c0, 4) + " m/s");
    row("flow speed", number(std::sqrt(2 * c.p.gravityMagnitude() * c.p.stillWaterDepth), 3) + " m/s",
        "sqrt(2 g H), H = " + number(c.p.stillWaterDepth, 3) + " m");
    for (const BodyMotion& b : c.p.bodies) row("body " + b.name, number(bodyTopSpeed(b), 3) + " m/s", "top speed, " + b.law);
    row("10 x largest speed", number(10 * speed, 3) + " m/s", speed > 0 ? "c0 is " + number(c0 / (10 * speed), 3) + " x that" : "");
}

// The run time from a short timed sample of the made case on the chosen backend, extrapolated to endTime.
void timeSample(const CheckedCase& c, const ControlSettings& control, Backend backend, const CheckCaseOptions& o,
                CaseFindings& findings) {
    CaseState state = c.state;
    state.precisionBytes = control.precisionBytes;
    try {
        const std::unique_ptr<Engine> engine = makeEngine(backend, control.precisionBytes, c.p);
        engine->upload(state);
        const TimedSample s = timeSteps(*engine, control.timeStep, 2, o.sampleSteps, o.sampleSeconds, "a step of the timed sample");
        const double seconds = (control.endTime - c.fromTime) / s.simulated * s.seconds;
        row("run time", "about " + durationText(seconds),
            std::to_string(s.steps) + " steps of " + number(s.simulated / s.steps, 3) + " s in " + number(s.seconds, 3) +
                " s; an estimate: the step shrinks when the flow speeds up");
        judgeRunTime(seconds, findings);
    } catch (const FatalError& e) {
        row("run time", "not estimated", "the timed sample failed");
        findings.problems.push_back(std::string("the timed sample: ") + e.what());
    }
}

} // namespace

ResourceNeed memoryNeed(Backend backend, int precisionBytes, const PhysicsParameters& p, double fluid, double solid) {
    const bool device = backend == Backend::cuda;
    return {device ? "device memory (the cuda engine's particle data)" : "memory (the cpu engine's particle data)",
            engineBytes(backend, precisionBytes, p, fluid, solid), device ? cudaFreeBytes() : hostAvailableBytes()};
}

ResourceNeed diskNeed(const std::string& caseDir, double bytesPerWrite, const ControlSettings& control, double fromTime) {
    const double writes = writesToEndTime(control, fromTime);
    return {"disk (" + number(writes) + " writes of " + byteSize(bytesPerWrite) + " to endTime)", writes * bytesPerWrite,
            double(fs::space(caseDir).available)};
}

double bytesPerWrite(int dimension, int precisionBytes, double fluid, double solid, double bodies) {
    return stateFileBytes(dimension, precisionBytes, fluid, solid, bodies) + vtpBytesEstimate(fluid + solid, dimension);
}

int runCheckCase(const CheckCaseOptions& o) {
    const std::string caseDir = checkCaseDir(o.caseDir);
    const ControlSettings control = readControlDict(caseDir);
    const bool made = fs::exists(caseDir + "/constant/particleProperties") && !listTimes(caseDir).empty();
    const CheckedCase c = made ? madeCase(caseDir, control) : unmadeCase(caseDir);
    const BackendChoice choice = chooseBackend(control.backend, caseDir + "/system/controlDict");

    std::cout << "sphCheckCase: " << fs::absolute(caseDir).lexically_normal().string() << "\n\n"
              << "Case       : " << c.start << "\n"
              << "Backend    : " << describeBackend(choice.backend) << "  [" << choice.why << "]\n"
              << "Precision  : " << (control.precisionBytes == 4 ? "float" : "double") << "\n\n";
    printParticles(c);
    printTime(c, control);
    printSpeeds(c);

    CaseFindings findings;
    findings.warnings = caseWarnings(c.p, control, c.fromTime);
    if (c.fluid == 0) findings.problems.push_back("no fluid particles");
    const bool countable = c.fluid + c.solid() <= INT_MAX;
    if (!countable)
        findings.problems.push_back(countText(c.fluid + c.solid()) + " particles: more than the " + std::to_string(INT_MAX) +
                                    " an engine counts (int indices); a coarser dp");
    const ResourceNeed memory = memoryNeed(choice.backend, control.precisionBytes, c.p, c.fluid, c.solid());
    const double writeBytes = bytesPerWrite(c.p.dimension, control.precisionBytes, c.fluid, c.solid(), double(c.p.bodies.size()));
    const ResourceNeed disk = diskNeed(caseDir, writeBytes, control, c.fromTime);
    std::cout << "\nResources\n";
    row("memory", byteSize(memory.needed),
        number(memory.needed / std::max(1.0, c.fluid + c.solid()), 4) + " B/particle, of " + byteSize(memory.available) + " available");
    row("disk", byteSize(disk.needed), number(writesToEndTime(control, c.fromTime)) + " writes of about " + byteSize(writeBytes) +
                                           ", of " + byteSize(disk.available) + " free");
    judgeResource(memory, findings);
    judgeResource(disk, findings);
    if (!made) row("run time", "not estimated", "the timed sample needs the particles: sphMakeCase, then sphCheckCase");
    else if (!countable || memory.needed > memory.available) row("run time", "not estimated", "the particles do not fit");
    else if (c.fluid > 0) timeSample(c, control, choice.backend, o, findings);

    std::cout << "\n";
    for (const std::string& w : findings.warnings) std::cout << "--> SPH Warning : " << w << "\n";
    for (const std::string& p : findings.problems) std::cout << " ***" << p << "\n";   // as checkMesh marks a failed check
    if (findings.problems.empty()) std::cout << (findings.warnings.empty() ? "" : "\n") << "Case OK.\n\nEnd\n";
    else std::cout << "\n*** Case has problems: " << findings.problems.size() << " (it cannot run as it is)\n\nEnd\n";
    return findings.problems.empty() ? 0 : 1;
}

} // namespace sph
