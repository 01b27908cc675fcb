#include "solver/Benchmark.H"
#include <omp.h>
#include <sys/resource.h>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <tuple>
#include <utility>
#include "backends/Combinators.H"
#include "backends/HostBackend.H"
#include "caseio/CaseSettings.H"
#include "caseio/TimeDirectories.H"
#include "core/FatalError.H"
#include "core/Stopwatch.H"
#include "grid/CellGrid.H"
#include "setup/MakeCase.H"
#include "solver/Engine.H"

namespace sph {

std::vector<double> parseList(const std::string& text) {
    std::vector<double> values;
    std::stringstream s(text);
    std::string item;
    while (std::getline(s, item, ',')) {
        char* end = nullptr;
        const double v = std::strtod(item.c_str(), &end);
        if (item.empty() || *end != '\0') throw FatalError("expected a comma-separated list of numbers, got '" + text + "'");
        values.push_back(v);
    }
    return values;
}

std::vector<std::string> parseWords(const std::string& text) {
    std::vector<std::string> words;
    std::stringstream s(text);
    std::string item;
    while (std::getline(s, item, ',')) words.push_back(item);
    return words;
}

namespace {

// Every stride-th fluid particle's pairs, times stride (stride 1: all of them).
template <int Dim>
std::size_t countPairs(const CaseState& s, const PhysicsParameters& p, int stride) {
    const double support2 = p.supportRadius() * p.supportRadius();
    const CellGrid<double, Dim> grid = CellGrid<double, Dim>::forSupport(p.domainMin, p.domainMax, p.supportRadius(), 1);
    std::size_t total = 0;
    for (int set = 0; set < 2; ++set) {  // 0: fluid neighbours, 1: boundary neighbours (reference positions)
        const std::vector<double>* x = set == 0 ? s.position : s.solidPosition;
        const int n = static_cast<int>(x[0].size());
        std::vector<int> key(n);
#pragma omp parallel for
        for (int j = 0; j < n; ++j) {
            Vec<double, Dim> v;
            for (int d = 0; d < Dim; ++d) v[d] = x[d][j];
            key[j] = grid.clampedIndex(v);
        }
        HostBackend::Array<int> order, start;
        HostBackend::sortByKey(n, grid.cellCount(), key.data(), order, start);
#pragma omp parallel for reduction(+ : total) schedule(dynamic, 4096)
        for (int i = 0; i < static_cast<int>(s.fluidCount()); i += stride) {
            Vec<double, Dim> xi;
            for (int d = 0; d < Dim; ++d) xi[d] = s.position[d][i];
            int c[Dim];
            grid.decode(grid.clampedIndex(xi), c);
            grid.forNeighbourRanges(c, start.data(), [&](int b, int e) {
                for (int k = b; k < e; ++k) {
                    const int j = order.data()[k];
                    double r2 = 0;
                    for (int d = 0; d < Dim; ++d) r2 += (xi[d] - x[d][j]) * (xi[d] - x[d][j]);
                    if (r2 < support2 && !(set == 0 && j == i)) ++total;
                }
            });
        }
    }
    return total * std::size_t(stride);
}

} // namespace

TimedSample timeSteps(Engine& engine, const TimeStepControl& control, int warmUp, int steps, double maxSeconds,
                      const std::string& what) {
    // Steps that fail their guards do nothing after the first: time only steps that ran. The last step's guards
    // are read at the end, which also waits for the device.
    auto run = [&](int count, double seconds) {
        const Stopwatch watch;
        auto elapsed = [&] { return watch.seconds(); };
        int taken = 0;
        long evaluations = 0;
        bool failed = false;
        while (taken < count && !failed && (taken == 0 || elapsed() < seconds)) {
            const StepReport report = engine.step(control, 1e30);
            failed = report.earlierGuard != 0;
            taken += !failed;
            evaluations += failed ? 0 : report.evaluations;
        }
        if (failed || engine.guard()) throw FatalError(what + " failed its guards (solver/Guards.H)");
        return std::make_tuple(taken, evaluations, elapsed());
    };
    if (warmUp > 0) run(warmUp, 1e30);
    TimedSample sample;
    const double startTime = engine.time();
    std::tie(sample.steps, sample.evaluations, sample.seconds) = run(steps, maxSeconds);
    sample.simulated = engine.time() - startTime;
    return sample;
}

std::size_t countInteractions(const CaseState& s, const PhysicsParameters& p, int stride) {
    return p.dimension == 2 ? countPairs<2>(s, p, stride) : countPairs<3>(s, p, stride);
}

int runBenchmark(const BenchmarkOptions& o) {
    if (!o.scene.empty()) return runSceneBenchmark(o);
    const std::string caseDir = checkCaseDir(o.caseDir);
    std::vector<std::string> backends = o.backends;
    if (backends.empty()) {
        backends = {"cpu"};
        if (cudaDeviceCount() > 0) backends.push_back("cuda");
    }
    std::vector<int> threads = o.threads;
    if (threads.empty()) threads = {omp_get_num_procs()};
    std::vector<double> spacings = o.dp;
    if (spacings.empty()) spacings = {0};

    const std::string device = cudaDeviceCount() > 0 ? cudaDeviceName() : "none";
    std::cout << "sphBenchmark: " << caseDir << ", " << o.steps << " timed steps per row\n"
              << "CPU cores: " << omp_get_num_procs() << "   CUDA device: " << device << "\n\n";
    const char* head = "%-8s %2s %9s %9s %-6s %-5s %-11s %3s %3s %3s %6s %5s %3s %8s %9s %11s %9s %10s %8s\n";
    std::ofstream csv;
    if (!o.csv.empty()) {
        const bool fresh = !std::ifstream(o.csv).good();
        csv.open(o.csv, std::ios::app);
        if (!csv) throw FatalError("cannot write " + o.csv);
        if (fresh)
            csv << "case,dimension,dp,fluid,total,precision,backend,integrator,threads,cells_per_support,chunk,rows,pairs,threads_per_particle,steps,wall_s,ms_per_step,particle_steps_per_s,"
                   "ms_per_step_per_Mparticle,interactions_per_evaluation,interactions_per_s,bytes_per_particle,device\n";
    }
    const std::string name = std::filesystem::path(std::filesystem::absolute(caseDir)).lexically_normal().filename().string();
    // The process's peak resident memory so far: the set-up's cost at a large count.
    auto peakGiB = [] {
        rusage u{};
        getrusage(RUSAGE_SELF, &u);
        return u.ru_maxrss / 1048576.0;   // kB on Linux
    };
    for (double dp : spacings) {
        const Stopwatch making;
        MadeCase made = makeCase(caseDir, dp);
        const double madeSeconds = making.seconds();
        PhysicsParameters p = made.parameters;
        readSchemes(caseDir, p);
        const std::vector<int> cellChoices = o.cellsPerSupport.empty() ? std::vector<int>{p.cellsPerSupport} : o.cellsPerSupport;
        const std::vector<int> chunkChoices = o.chunks.empty() ? std::vector<int>{p.neighbourChunk} : o.chunks;
        const std::vector<int> rowChoices = o.cutRows.empty() ? std::vector<int>{p.cutRows} : o.cutRows;
        const std::vector<int> pairsChoices = o.pairsOnce.empty() ? std::vector<int>{p.pairsOnce ? 1 : 0} : o.pairsOnce;
        const std::vector<int> splitChoices = o.threadsPerParticle.empty() ? std::vector<int>{p.threadsPerParticle} : o.threadsPerParticle;
        for (int t : splitChoices)
            if (!validThreadsPerParticle(t))
                throw FatalError("-threadsPerParticle: expected 0 (the backend's choice) or a power of two up to " +
                                 std::to_string(maxThreadsPerParticle) + ", got " + std::to_string(t));
        for (int cells : cellChoices)
            if (cells != 1 && cells != 2) throw FatalError("-cellsPerSupport: expected 1 or 2, got " + std::to_string(cells));
        for (int chunk : chunkChoices)
            if (chunk < 0 || chunk > maxNeighbourChunk)
                throw FatalError("-chunk: expected 0 (the backend's choice) to " + std::to_string(maxNeighbourChunk) +
                                 ", got " + std::to_string(chunk));
        // Above pairSampleLimit fluid particles the pairs of every stride-th are counted: counting all of the 412M of
        // the scale run took 58 s on 16 cores (each candidate a random access), most of a device call's set-up; on a
        // lattice the sample's mean is the whole's to a per cent (tests/unit/testBenchmarkPairs.C).
        const Stopwatch counting;
        const int stride = std::max<int>(1, int(made.state.fluidCount() / pairSampleLimit));
        const std::size_t interactions = countInteractions(made.state, p, stride);
        std::printf("set-up dp %g: %zu particles made in %.2f s, pairs counted in %.2f s%s, host memory peak %.2f GiB\n", made.parameters.dp,
                    made.state.fluidCount() + made.state.solidCount(), madeSeconds, counting.seconds(),
                    stride > 1 ? (" (1 in " + std::to_string(stride) + " fluid particles', times " + std::to_string(stride) + ")").c_str() : "",
                    peakGiB());
        // The table's header after each spacing's set-up line, so that the rows follow their header.
        std::printf(head, "case", "D", "fluid", "total", "prec", "back", "integrator", "thr", "cps", "chk", "rows", "pairs", "tpp", "wall_s", "ms/step",
                    "ptcl-step/s", "ms/step/M", "pairs/s", "B/ptcl");
        const std::vector<std::string> integratorChoices = o.integrators.empty() ? std::vector<std::string>{p.integrator} : o.integrators;
        struct Row { std::string backend, precision, integrator; int cells, chunk, cutRows, pairsOnce, split, threads; };
        std::vector<Row> rows;
        for (const std::string& backendName : backends)
            for (const std::string& precision : o.precisions)
                for (const std::string& integrator : integratorChoices)
                    for (int cells : cellChoices)
                        for (int chunk : chunkChoices)
                            for (int cut : rowChoices)
                                for (int once : pairsChoices)
                                    for (int split : splitChoices)
                                        for (int t : backendName == "cpu" ? threads : std::vector<int>{0})
                                            rows.push_back({backendName, precision, integrator, cells, chunk, cut, once, split, t});
        for (const Row& row : rows) {
            p.integrator = row.integrator;
            p.cellsPerSupport = row.cells;
            p.neighbourChunk = row.chunk;
            p.cutRows = row.cutRows;
            p.threadsPerParticle = row.split;
            p.pairsOnce = row.pairsOnce == 1;
            if (row.threads > 0) omp_set_num_threads(row.threads);
            const Backend backend = row.backend == "cuda" ? Backend::cuda : Backend::cpu;
            auto engine = makeEngine(backend, row.precision == "float" ? 4 : 8, p);
            const Stopwatch uploading;
            engine->upload(made.state);
            const double uploadSeconds = uploading.seconds();
            const TimedSample sample = timeSteps(*engine, TimeStepControl(), 5, o.steps, 1e30,
                                                 "a benchmark step (" + row.precision + ", " + row.backend + ", " +
                                                     row.integrator + ", dp " + std::to_string(dp) + ")");
            const double wall = sample.seconds;
            const std::size_t nf = made.state.fluidCount(), total = nf + made.state.solidCount();
            const double msStep = 1e3 * wall / o.steps, pps = total * o.steps / wall;
            const double pairsPerSecond = double(interactions) * sample.evaluations / wall;   // per evaluation made
            const double bytes = double(engine->deviceBytes()) / total;
            const char* rowsName = row.cutRows < 0 ? "-" : rowsWords[row.cutRows];
            const int split = engine->threadsPerParticle();
            const char* pairsName = pairsWords[row.pairsOnce];
            std::printf("%-8.8s %2d %9zu %9zu %-6s %-5s %-11.11s %3d %3d %3d %6s %5s %3d %8.3f %9.3f %11.4g %9.3f %10.4g %8.1f\n", name.c_str(),
                        p.dimension, nf, total, row.precision.c_str(), row.backend.c_str(), row.integrator.c_str(), row.threads, row.cells,
                        row.chunk, rowsName, pairsName, split, wall, msStep, pps, msStep / (total / 1e6), pairsPerSecond, bytes);
            if (uploadSeconds > 0.5)   // a large case: what its loading cost
                std::printf("  (loaded in %.2f s, host memory peak %.2f GiB)\n", uploadSeconds, peakGiB());
            std::fflush(stdout);
            if (csv)
                csv << name << "," << p.dimension << "," << p.dp << "," << nf << "," << total << "," << row.precision << ","
                    << row.backend << "," << row.integrator << "," << row.threads << "," << row.cells << "," << row.chunk << "," << rowsName << "," << pairsName << "," << split << "," << o.steps << ","
                    << wall << "," << msStep << "," << pps << "," << msStep / (total / 1e6) << "," << interactions << ","
                    << pairsPerSecond << "," << bytes << ",\"" << (backend == Backend::cuda ? device : "cpu") << "\"\n";
        }
    }
    std::cout << "\nEnd\n";
    return 0;
}

} // namespace sph
