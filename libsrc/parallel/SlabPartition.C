#include "parallel/SlabPartition.H"
#include "core/FatalError.H"

#ifdef SPH_HAVE_MPI
#include <mpi.h>
#include <algorithm>
#include <iomanip>
#include "caseio/StateFile.H"
#include "parallel/SlabDecomposition.H"
#include "core/Stopwatch.H"
#include "vtkio/VtkWriter.H"

namespace sph {

namespace {

bool failedTogether = false;   // the last error was agreed by every rank (no abort needed)

// Fluid records between ranks: x, u (Dim each), density, id, as doubles (ids are exact below 2^53).
class FluidRecords {
public:
    explicit FluidRecords(int dim) : dim_(dim) {}
    int width() const { return 2 * dim_ + 2; }
    void add(const CaseState& s, std::size_t i, bool asGhost) {
        for (int d = 0; d < dim_; ++d) data.push_back(s.position[d][i]);
        for (int d = 0; d < dim_; ++d) data.push_back(s.velocity[d][i]);
        data.push_back(s.density[i]);
        data.push_back(asGhost ? ghostId(s.fluidId[i]) : s.fluidId[i]);
    }
    void appendTo(CaseState& s) const {
        for (std::size_t r = 0; r < data.size(); r += width()) {
            const double* q = &data[r];
            for (int d = 0; d < dim_; ++d) {
                s.position[d].push_back(q[d]);
                s.velocity[d].push_back(q[dim_ + d]);
            }
            s.density.push_back(q[2 * dim_]);
            s.fluidId.push_back(static_cast<int>(q[2 * dim_ + 1]));
        }
    }
    std::vector<double> data;

private:
    int dim_;
};

// The indices of the particles this rank owns (not the ghosts).
std::vector<std::size_t> ownedIndices(const CaseState& s) {
    std::vector<std::size_t> owned;
    for (std::size_t i = 0; i < s.fluidCount(); ++i)
        if (s.fluidId[i] >= 0) owned.push_back(i);
    return owned;
}

class SlabPartition final : public Partition {
public:
    SlabPartition() {
        MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
        MPI_Comm_size(MPI_COMM_WORLD, &size_);
        MPI_Comm host;
        MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &host);
        MPI_Comm_rank(host, &localRank_);
        MPI_Comm_free(&host);
    }

    int localRank() const override { return localRank_; }

    bool showsSolids() const override { return rank_ == 0; }

    bool master() const override { return rank_ == 0; }

    std::string timeRoot(const std::string& caseDir) const override { return processorDir(caseDir, rank_); }

    void configure(const std::string& caseDir, const PhysicsParameters& p) override {
        slabs_ = readDecomposition(caseDir, rank_);
        if (slabs_.subdomains() != size_)
            throw FatalError(where(processorDir(caseDir, rank_) + "/constant/decomposition", 0) + "the case is decomposed into " +
                             std::to_string(slabs_.subdomains()) + " subdomains, but sphSolve -parallel runs on " +
                             std::to_string(size_) + " ranks (mpirun -np " + std::to_string(slabs_.subdomains()) + ")");
        halo_ = haloWidth(p);
    }

    void agreeOnSetup(const std::function<void()>& setup) const override {
        std::string failure;
        try {
            setup();
        } catch (const FatalError& e) {
            failure = e.what();
        }
        int failed = failure.empty() ? 0 : 1;
        MPI_Allreduce(MPI_IN_PLACE, &failed, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
        if (!failed) return;
        failedTogether = true;
        throw FatalError(failure.empty() ? "rank " + std::to_string(rank_) + ": stopped because another rank failed (see its message)"
                                         : "rank " + std::to_string(rank_) + ": " + failure);
    }

    void load(Engine& engine, const CaseState& owned) override {
        // -latestTime picks each processor folder's own latest time: they must be the same one.
        double range[2] = {owned.time, -owned.time};
        MPI_Allreduce(MPI_IN_PLACE, range, 2, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
        agreeOnSetup([&] {
            if (range[0] != -range[1])
                throw FatalError("the processor folders start from different times (" + timeName(-range[1]) + " to " +
                                 timeName(range[0]) + "): remove the later ones or start with -time");
        });
        owned_ = owned;
        startCount_ = owned.fluidCount();
        CaseState local = owned_;
        keepFluid(local, {});
        appendLocal(local);
        agreeOnSetup([&] { engine.upload(local); });
        engine.setDecomposed([this](double& maxSignal, double& maxAcceleration) {
            const Stopwatch watch;
            double m[2] = {maxSignal, maxAcceleration};
            MPI_Allreduce(MPI_IN_PLACE, m, 2, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
            maxSignal = m[0];
            maxAcceleration = m[1];
            waitSeconds_ += watch.seconds();
        });
    }

    void exchange(Engine& engine) override {
        const Stopwatch watch;
        engine.download(owned_);
        keepFluid(owned_, ownedIndices(owned_));
        migrate();
        CaseState local;
        local.dimension = owned_.dimension;
        appendLocal(local);
        engine.replaceFluid(local);
        exchangeSeconds_ += watch.seconds();
        ++exchanges_;
    }

    // In id order, as the processor folders store them.
    void owned(const Engine& engine, CaseState& state) const override {
        engine.download(state);
        keepFluid(state, inIdOrder(state, ownedIndices(state)));
    }

    void agree(int* flags, int count) const override {
        MPI_Allreduce(MPI_IN_PLACE, flags, count, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    }

    std::size_t total(std::size_t local) const override {
        unsigned long long n = local;
        MPI_Allreduce(MPI_IN_PLACE, &n, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
        return n;
    }

    void describe(std::ostream& log) const override {
        log << "Parallel   : " << size_ << " ranks, slabs along x, cuts (";
        for (std::size_t c = 0; c < slabs_.cuts.size(); ++c) log << (c ? " " : "") << slabs_.cuts[c];
        log << "), halo " << halo_ << " m\n";
    }

    // The load of every rank, gathered to the master: fluid particles at the start and end, mean
    // ghosts, seconds computing (the steps less the wait for the dt reduction inside them) and in the
    // exchanges (with the wait for the neighbours). Imbalance = slowest / mean compute time.
    void summary(std::ostream& log, double stepSeconds) const override {
        const double mine[5] = {double(startCount_), double(owned_.fluidCount()),
                                exchanges_ ? double(ghostSum_) / exchanges_ : double(ghostSum_),
                                stepSeconds - waitSeconds_, exchangeSeconds_};
        std::vector<double> all(5 * size_);
        MPI_Gather(mine, 5, MPI_DOUBLE, all.data(), 5, MPI_DOUBLE, 0, MPI_COMM_WORLD);
        if (!master()) return;
        double slowest = 0, sum = 0;
        for (int r = 0; r < size_; ++r) {
            slowest = std::max(slowest, all[5 * r + 3]);
            sum += all[5 * r + 3];
        }
        log << "Load balance (" << size_ << " ranks):\n"
            << "  rank  fluid at start  fluid at end  ghosts (mean)  compute [s]  exchange [s]\n";
        for (int r = 0; r < size_; ++r)
            log << std::setw(6) << r << std::setw(16) << std::lround(all[5 * r]) << std::setw(14) << std::lround(all[5 * r + 1])
                << std::setw(15) << std::lround(all[5 * r + 2]) << std::setw(13) << std::fixed << std::setprecision(2)
                << all[5 * r + 3] << std::setw(14) << all[5 * r + 4] << std::defaultfloat << std::setprecision(6) << "\n";
        log << "  imbalance (slowest / mean compute time) " << std::setprecision(3) << slowest / std::max(1e-12, sum / size_)
            << std::setprecision(6) << "\n";
    }

    std::string written(const std::string& caseDir) const override {
        writeSeries(processorDir(caseDir, rank_));
        const std::string path = caseDir + "/" + caseName(caseDir) + "-parallel.pvd";
        if (!master()) return path;
        std::vector<PvdEntry> series;
        for (const TimeDirectory& t : listTimes(processorDir(caseDir, 0)))
            for (int k = 0; k < size_; ++k)
                series.push_back({t.value, "processor" + std::to_string(k) + "/" + t.name + "/" + vtkFileName, k});
        writePvd(path, series);
        return path;
    }

private:
    int left() const { return rank_ > 0 ? rank_ - 1 : MPI_PROC_NULL; }
    int right() const { return rank_ + 1 < size_ ? rank_ + 1 : MPI_PROC_NULL; }

    // Sends to one neighbour while receiving from the other (MPI_PROC_NULL at the ends: nothing).
    FluidRecords shift(const FluidRecords& out, int to, int from) const {
        long sent = static_cast<long>(out.data.size()), count = 0;
        MPI_Sendrecv(&sent, 1, MPI_LONG, to, 0, &count, 1, MPI_LONG, from, 0, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        FluidRecords in(owned_.dimension);
        in.data.resize(count);
        MPI_Sendrecv(out.data.data(), static_cast<int>(sent), MPI_DOUBLE, to, 1, in.data.data(), static_cast<int>(count),
                     MPI_DOUBLE, from, 1, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        return in;
    }

    // Owned particles beyond a cut go to the next rank (a step moves a particle less than h, and every
    // inner slab is wider than that).
    void migrate() {
        const double lo = slabs_.lower(rank_), hi = slabs_.upper(rank_);
        FluidRecords toLeft(owned_.dimension), toRight(owned_.dimension);
        std::vector<std::size_t> stay;
        for (std::size_t i = 0; i < owned_.fluidCount(); ++i) {
            const double x = owned_.position[0][i];
            if (x < lo) toLeft.add(owned_, i, false);
            else if (x >= hi) toRight.add(owned_, i, false);
            else stay.push_back(i);
        }
        keepFluid(owned_, stay);
        shift(toRight, right(), left()).appendTo(owned_);
        shift(toLeft, left(), right()).appendTo(owned_);
    }

    // local's fluid (empty before) := the owned fluid and the ghosts from both neighbours, in global id order.
    void appendLocal(CaseState& local) {
        const double lo = slabs_.lower(rank_), hi = slabs_.upper(rank_);
        FluidRecords toLeft(owned_.dimension), toRight(owned_.dimension);
        for (std::size_t i = 0; i < owned_.fluidCount(); ++i) {
            const double x = owned_.position[0][i];
            if (x < lo + halo_) toLeft.add(owned_, i, true);
            if (x >= hi - halo_) toRight.add(owned_, i, true);
        }
        appendFluid(local, owned_);
        shift(toRight, right(), left()).appendTo(local);
        shift(toLeft, left(), right()).appendTo(local);
        ghostSum_ += local.fluidCount() - owned_.fluidCount();
        keepFluid(local, inIdOrder(local));
    }

    int rank_ = 0, size_ = 1, localRank_ = 0;
    SlabDecomposition slabs_;
    double halo_ = 0;
    CaseState owned_;
    std::size_t startCount_ = 0, ghostSum_ = 0, exchanges_ = 0;
    double exchangeSeconds_ = 0, waitSeconds_ = 0;
};

} // namespace

std::unique_ptr<Partition> makeSlabPartition() { return std::make_unique<SlabPartition>(); }

int runGuardedOverMpi(int (*body)(int, char**), int argc, char** argv) {
    MPI_Init(&argc, &argv);
    const int code = runGuarded(body, argc, argv);
    int ranks = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &ranks);
    if (code == 1 && !failedTogether && ranks > 1) MPI_Abort(MPI_COMM_WORLD, code);
    MPI_Finalize();
    return code;
}

} // namespace sph

#else

namespace sph {

namespace {
int noMpi(int, char**) {
    throw FatalError("-parallel: this build has no MPI support (etc/installDependencies installs Open MPI; rebuild)");
}
} // namespace

std::unique_ptr<Partition> makeSlabPartition() {
    noMpi(0, nullptr);
    return nullptr;
}

int runGuardedOverMpi(int (*)(int, char**), int argc, char** argv) { return runGuarded(noMpi, argc, argv); }

} // namespace sph

#endif
