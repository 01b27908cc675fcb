// sphBenchmark -scene: time to solution of a fixed scene for each integrator, in one run (issue 20).
#include <omp.h>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include "caseio/CaseSettings.H"
#include "core/FatalError.H"
#include "core/Stopwatch.H"
#include "integrators/Integrators.H"
#include "setup/MakeCase.H"
#include "solver/Benchmark.H"

namespace sph {

namespace {

namespace fs = std::filesystem;

// DualSPHysics v5.0's CaseDambreak without its small building: a tank 1.6 x 0.67 x 0.4 m, open top, water
// 0.4 x 0.67 x 0.3 m at one end, dp 0.02 (9900 fluid particles), cubic spline, c0 34.3 m/s, CFL 0.2, artificial
// viscosity 0.1, delta-SPH 0.1, to 0.2 s; h/dp 1.3 and 1.732 (DualSPHysics' coefh 0.75 in 3D is h = 0.75 sqrt(3) dp).
struct Scene {
    const char* name;
    const char* makeCaseDict;   // %g: h/dp
    const char* schemes;
    const char* fluid;
    double endTime, maxCFL;
    std::vector<double> hOverDp;
};

const Scene damBreakScene{
    "damBreakDualSPHysics",
    "dimension 3; dp 0.02; hOverDp %g; boundarySpacing 1;\n"
    "domain { min (-0.05 -0.05 -0.05); max (1.65 0.72 0.8); }\n"
    "fluid { water { type box; min (0 0 0); max (0.4 0.67 0.3); } }\n"
    "walls { tank { type box; min (0 0 0); max (1.6 0.67 0.4); open (zMax); } }\n",
    "kernel cubicSpline; viscosity artificial; artificialCoeffs { tau 0.1; }\n"
    "densityDiffusion deltaSPH; deltaSPHCoeffs { delta 0.1; }\n"
    "boundary repulsive; repulsiveCoeffs { strength hydrostatic; coefficient 1; }\n"
    "integrator rungeKutta2;\n",
    "rho0 1000; gamma 7; speedOfSound 34.3; backgroundPressure 0; gravity (0 0 -9.81);\n",
    0.2,
    0.2,
    {1.3, 1.732}};

void writeFile(const fs::path& path, const std::string& object, const std::string& body) {
    fs::create_directories(path.parent_path());
    std::ofstream out(path);
    out << "FoamFile { format ascii; class dictionary; location \"" << path.parent_path().filename().string()
        << "\"; object " << object << "; }\n"
        << body;
    if (!out) throw FatalError("cannot write " + path.string());
}

// The scene's case at this h/dp, in a fresh folder under the system's temporary one.
fs::path writeScene(const Scene& scene, double hOverDp) {
    const fs::path dir = fs::temp_directory_path() / ("sphBenchmark_" + std::string(scene.name) + "_" + std::to_string(std::random_device()()));
    char dict[1024];
    std::snprintf(dict, sizeof dict, scene.makeCaseDict, hOverDp);
    writeFile(dir / "system" / "sphMakeCaseDict", "sphMakeCaseDict", dict);
    writeFile(dir / "system" / "sphSchemes", "sphSchemes", scene.schemes);
    writeFile(dir / "constant" / "fluidProperties", "fluidProperties", scene.fluid);
    return dir;
}

} // namespace

int runSceneBenchmark(const BenchmarkOptions& o) {
    if (o.scene != damBreakScene.name) throw FatalError("-scene: expected " + std::string(damBreakScene.name) + ", got '" + o.scene + "'");
    const Scene& scene = damBreakScene;
    const std::vector<std::string> integrators = o.integrators.empty() ? std::vector<std::string>{"rungeKutta2", "verlet"} : o.integrators;
    const std::string precision = o.precisions.size() == 1 ? o.precisions[0] : "float";
    const Backend backend = !o.backends.empty() && o.backends[0] == "cuda" ? Backend::cuda : Backend::cpu;
    if (!o.threads.empty()) omp_set_num_threads(o.threads[0]);
    std::cout << "sphBenchmark -scene " << scene.name << ": to " << scene.endTime << " s, " << precision << ", "
              << describeBackend(backend) << "\n\n";
    const char* head = "%-12s %6s %6s %6s %6s %9s %10s %12s\n";
    std::printf(head, "integrator", "h/dp", "fluid", "solid", "steps", "wall_s", "evals/s", "sim_s/wall_s");
    std::ofstream csv;
    if (!o.csv.empty()) {
        const bool fresh = !std::ifstream(o.csv).good();
        csv.open(o.csv, std::ios::app);
        if (!csv) throw FatalError("cannot write " + o.csv);
        if (fresh) csv << "scene,integrator,h_over_dp,fluid,solid,precision,backend,steps,evaluations,wall_s,evaluations_per_s,simulated_s_per_wall_s\n";
    }
    for (double hOverDp : scene.hOverDp) {
        const fs::path dir = writeScene(scene, hOverDp);
        MadeCase made = makeCase(dir.string(), 0);
        readSchemes(dir.string(), made.parameters);
        fs::remove_all(dir);
        for (const std::string& integrator : integrators) {
            PhysicsParameters p = made.parameters;
            p.integrator = integrator;
            auto engine = makeEngine(backend, precision == "double" ? 8 : 4, p);
            CaseState state = made.state;
            state.precisionBytes = precision == "double" ? 8 : 4;
            engine->upload(state);
            TimeStepControl control;
            control.maxCFL = scene.maxCFL;
            long steps = 0, evaluations = 0;
            const Stopwatch watch;
            while (engine->time() < scene.endTime) {
                const StepReport r = engine->step(control, scene.endTime);
                if (r.earlierGuard) throw FatalError(integrator + " failed its guards at t = " + std::to_string(engine->time()));
                ++steps;
                evaluations += r.evaluations;
            }
            if (engine->guard()) throw FatalError(integrator + " failed its guards at the end");
            const double wall = watch.seconds();
            std::printf("%-12s %6.3f %6zu %6zu %6ld %9.2f %10.1f %12.5f\n", integrator.c_str(), hOverDp, state.fluidCount(),
                        state.solidCount(), steps, wall, evaluations / wall, scene.endTime / wall);
            std::fflush(stdout);
            if (csv)
                csv << scene.name << "," << integrator << "," << hOverDp << "," << state.fluidCount() << "," << state.solidCount() << ","
                    << precision << "," << (backend == Backend::cuda ? "cuda" : "cpu") << "," << steps << "," << evaluations << ","
                    << wall << "," << evaluations / wall << "," << scene.endTime / wall << "\n";
        }
    }
    std::cout << "\nEnd\n";
    return 0;
}

} // namespace sph
