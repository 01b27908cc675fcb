// Helpers shared by the test files: temporary case folders written from dictionary text, running the
// applications and capturing their output and exit code, and hashing a case's results.
#pragma once
#include <gtest/gtest.h>
#include <functional>
#include <string>
#include <vector>
#include "core/FatalError.H"

namespace sph {
struct CaseState;
struct PhysicsParameters;
struct MadeCase;
class Engine;
}

namespace sphtest {

// A fresh, empty directory under the system temp dir (removed by the caller's TempDir destructor).
struct TempDir {
    explicit TempDir(const std::string& tag);
    ~TempDir();
    std::string path;
};

// The backend the application tests write into controlDict: $SPH_TEST_BACKEND (cpu when unset), so
// tests/gpu/run.sh can run the same suite on the CUDA backend.
std::string testBackend();

void writeFile(const std::string& path, const std::string& text);
std::string readFile(const std::string& path);

// A small 2D hydrostatic tank case (fluid width x depth in a tank), every dictionary written.
void writeTankCase(const std::string& caseDir, double dp = 0.02, double width = 0.4, double depth = 0.2,
                   double endTime = 0.1, double writeInterval = 0.05, const std::string& precision = "double");

// The source tree: $SPH_SOURCE_DIR where set (a build carried away from it), else the one it was built from.
std::string sourceDir();

// The Scott Russell tutorial's dictionaries copied into caseDir, with controlDict endTime/writeInterval replaced.
void copyTutorial(const std::string& name, const std::string& caseDir, double endTime, double writeInterval);

// Replace the first line starting with `key` in a dictionary file by "key value;".
void setEntry(const std::string& path, const std::string& key, const std::string& value);

struct RunResult {
    int exitCode;
    std::string output;  // stdout and stderr together
};
// Runs a shell command line (its output: stdout and stderr together).
RunResult runCommand(const std::string& shellCommand);
// Runs an application from the build's bin directory with arguments (a shell-quoted string).
RunResult runApp(const std::string& app, const std::string& args);

// Runs an application on `ranks` MPI ranks (mpirun, oversubscribed, one OpenMP thread a rank).
RunResult runMpi(int ranks, const std::string& app, const std::string& args);
// Decomposed runs can be tested here: mpirun is on the PATH and sphSolve was built with MPI.
bool mpiAvailable();

// A rejected command: non-zero exit, the fatal-error prefix, and each of `mentions` in the output
// (the file, line and keyword a message must name). GoogleTest expectations.
void expectRejected(const RunResult& r, const std::vector<std::string>& mentions);

// A digest of every regular file under the case's time directories, constant/ and the .pvd: used to
// prove that a rejected command left every result untouched.
std::string resultsDigest(const std::string& caseDir);

// The largest difference between two states of the same particles: of position in dp, of velocity in the fastest
// particle's speed (a's), of density in rho0.
struct StateDifference {
    double position = 0, velocity = 0, density = 0;
};
StateDifference stateDifference(const sph::CaseState& a, const sph::CaseState& b, const sph::PhysicsParameters& p);

// made's state after `steps` double-precision CPU steps with parameters p; check sees the engine first.
sph::CaseState hostSteps(const sph::MadeCase& made, const sph::PhysicsParameters& p, int steps,
                         const std::function<void(const sph::Engine&)>& check = {});

// The message of the sph::FatalError thrown by f; a test failure if nothing (or something else) is thrown.
template <class F>
std::string errorOf(F f) {
    try {
        f();
    } catch (const sph::FatalError& e) {
        return e.what();
    }
    ADD_FAILURE() << "expected a FatalError";
    return "";
}

} // namespace sphtest
