#include "TestSupport.H"
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include "caseio/CaseState.H"
#include "setup/MakeCase.H"
#include "solver/Engine.H"
#include "solver/Parameters.H"

namespace fs = std::filesystem;

namespace sphtest {

TempDir::TempDir(const std::string& tag) {
    std::random_device rd;
    path = (fs::temp_directory_path() / ("sphtest_" + tag + "_" + std::to_string(rd()))).string();
    fs::remove_all(path);
    fs::create_directories(path);
}
TempDir::~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
}

void writeFile(const std::string& path, const std::string& text) {
    fs::create_directories(fs::path(path).parent_path());
    std::ofstream out(path);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + path);
}

std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string testBackend() {
    const char* b = std::getenv("SPH_TEST_BACKEND");
    return b && *b ? b : "cpu";
}

static std::string header(const std::string& location, const std::string& object) {
    return "FoamFile\n{\n    format ascii;\n    class dictionary;\n    location \"" + location + "\";\n    object " +
           object + ";\n}\n";
}

void writeTankCase(const std::string& c, double dp, double width, double depth, double endTime, double writeInterval,
                   const std::string& precision) {
    std::ostringstream control, make;
    control << header("system", "controlDict") << "application sphSolve;\nstartFrom latestTime;\nstartTime 0;\nendTime "
            << endTime << ";\nwriteInterval " << writeInterval << ";\nmaxCFL 0.2;\nprecision " << precision
            << ";\nbackend " << testBackend() << ";\n";
    writeFile(c + "/system/controlDict", control.str());
    writeFile(c + "/system/sphSchemes", header("system", "sphSchemes") +
                                            "kernel cubicSpline;\nviscosity artificial;\nartificialCoeffs { tau 0.05; "
                                            "epsilon 0.01; }\nboundary repulsive;\nintegrator rungeKutta2;\n");
    writeFile(c + "/constant/fluidProperties", header("constant", "fluidProperties") +
                                                   "rho0 1000;\ngamma 7;\nspeedOfSound 20;\nbackgroundPressure 0;\n"
                                                   "gravity (0 -9.81);\n");
    make << header("system", "sphMakeCaseDict") << "dimension 2;\ndp " << dp << ";\nhOverDp 1.3;\nboundarySpacing 0.5;\n"
         << "domain { min (-0.05 -0.05); max (" << width + 0.05 << " " << 2 * depth + 0.1 << "); }\n"
         << "fluid { water { type box; min (0 0); max (" << width << " " << depth << "); } }\n"
         << "walls { tank { type box; min (0 0); max (" << width << " " << 2 * depth << "); open (yMax); } }\n";
    writeFile(c + "/system/sphMakeCaseDict", make.str());
}

std::string sourceDir() {
    // SPH_SOURCE_DIR in the environment: a build carried away from its source tree (tests/gpu/packVariant).
    const char* source = std::getenv("SPH_SOURCE_DIR");
    return source ? source : SPH_SOURCE_DIR;
}

void copyTutorial(const std::string& name, const std::string& caseDir, double endTime, double writeInterval) {
    const fs::path from = fs::path(sourceDir()) / "tutorials" / name;
    for (const char* sub : {"system", "constant"}) {
        fs::create_directories(fs::path(caseDir) / sub);
        for (const auto& e : fs::directory_iterator(from / sub))
            if (e.path().filename() != "particleProperties")
                fs::copy_file(e.path(), fs::path(caseDir) / sub / e.path().filename(), fs::copy_options::overwrite_existing);
    }
    std::ostringstream e, w;
    e << endTime;
    w << writeInterval;
    setEntry(caseDir + "/system/controlDict", "endTime", e.str());
    setEntry(caseDir + "/system/controlDict", "writeInterval", w.str());
    setEntry(caseDir + "/system/controlDict", "backend", testBackend());
}

void setEntry(const std::string& path, const std::string& key, const std::string& value) {
    std::istringstream in(readFile(path));
    std::ostringstream out;
    std::string line;
    bool done = false;
    while (std::getline(in, line)) {
        const bool match = !done && line.rfind(key, 0) == 0 && line.size() > key.size() &&
                           (line[key.size()] == ' ' || line[key.size()] == '\t');
        out << (match ? key + " " + value + ";" : line) << "\n";
        done = done || match;
    }
    if (!done) out << key << " " << value << ";\n";
    writeFile(path, out.str());
}

RunResult runCommand(const std::string& shellCommand) {
    const std::string command = shellCommand + " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) throw std::runtime_error("cannot run " + command);
    std::string output;
    char buffer[4096];
    std::size_t n;
    while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) output.append(buffer, n);
    const int status = pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), output};
}

RunResult runApp(const std::string& app, const std::string& args) {
    return runCommand(std::string(SPH_BIN_DIR) + "/" + app + " " + args);
}

RunResult runMpi(int ranks, const std::string& app, const std::string& args) {
    // Open MPI refuses root unless told (containers, CI), and more ranks than cores unless oversubscribed.
    return runCommand("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1 mpirun --oversubscribe -np " +
                      std::to_string(ranks) + " " + std::string(SPH_BIN_DIR) + "/" + app + " " + args);
}

bool mpiAvailable() {
    static const bool available = std::system("command -v mpirun > /dev/null 2>&1") == 0 &&
                                  runApp("sphSolve", "-parallel -case /nonexistent").output.find("no MPI support") == std::string::npos;
    return available;
}

void expectRejected(const RunResult& r, const std::vector<std::string>& mentions) {
    EXPECT_NE(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("--> SPH FATAL ERROR"), std::string::npos) << r.output;
    for (const std::string& m : mentions)
        EXPECT_NE(r.output.find(m), std::string::npos) << "missing '" << m << "' in\n" << r.output;
}

std::string resultsDigest(const std::string& caseDir) {
    std::vector<std::string> files;
    for (const auto& e : fs::recursive_directory_iterator(caseDir)) {
        if (!e.is_regular_file()) continue;
        const std::string rel = fs::relative(e.path(), caseDir).string();
        if (rel.rfind("system", 0) == 0) continue;  // the inputs the test itself edits
        files.push_back(rel);
    }
    std::sort(files.begin(), files.end());
    std::ostringstream digest;
    for (const std::string& f : files) {
        const std::string content = readFile(caseDir + "/" + f);
        std::uint64_t h = 1469598103934665603ull;
        for (char ch : content) h = (h ^ static_cast<unsigned char>(ch)) * 1099511628211ull;
        digest << f << ":" << content.size() << ":" << h << "\n";
    }
    return digest.str();
}

StateDifference stateDifference(const sph::CaseState& a, const sph::CaseState& b, const sph::PhysicsParameters& p) {
    StateDifference d;
    double fastest = 0;
    for (std::size_t i = 0; i < a.fluidCount(); ++i) {
        double speed2 = 0;
        for (int k = 0; k < a.dimension; ++k) {
            d.position = std::max(d.position, std::abs(a.position[k][i] - b.position[k][i]) / p.dp);
            d.velocity = std::max(d.velocity, std::abs(a.velocity[k][i] - b.velocity[k][i]));
            speed2 += a.velocity[k][i] * a.velocity[k][i];
        }
        fastest = std::max(fastest, std::sqrt(speed2));
        d.density = std::max(d.density, std::abs(a.density[i] - b.density[i]) / p.rho0);
    }
    d.velocity /= fastest;
    return d;
}

sph::CaseState hostSteps(const sph::MadeCase& made, const sph::PhysicsParameters& p, int steps,
                         const std::function<void(const sph::Engine&)>& check) {
    auto engine = sph::makeHostEngine(8, p);
    engine->upload(made.state);
    if (check) check(*engine);
    sph::TimeStepControl control;
    for (int n = 0; n < steps; ++n) engine->step(control, 1e9);
    sph::CaseState s = made.state;
    engine->download(s);
    return s;
}

} // namespace sphtest
