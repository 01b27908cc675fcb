// The generic engine: one step of the whole particle system on backend B, for a dimension, precision and
// scheme (kernel, viscosity, density diffusion, boundary kind: interactions/Scheme.H) fixed at compile time;
// the integrator and the moving bodies are chosen at run time. Included by the host
// instantiation (solver/HostEngines.C, g++) and the CUDA one (solver/CudaEngines.cu, nvcc), so both
// backends run exactly these lines. The host touches particle data only in upload() and download().
#pragma once
#include <cmath>
#include <memory>
#include <sstream>
#include <type_traits>
#include <utility>
#include "backends/HostBackend.H"
#include "solver/BoundaryForces.H"
#include "bodies/BodyMotion.H"
#include "core/FatalError.H"
#include "solver/Engine.H"
#include "backends/Combinators.H"
#include "integrators/Integrators.H"
#include "solver/Guards.H"
#include "solver/PairOnceRates.H"
#include "solver/Rates.H"
#include "solver/Sampling.H"
#include "solver/SortFunctors.H"

namespace sph {

template <class B, class Real, int Dim, class S>
class EngineImpl final : public Engine {
    template <class T>
    using Array = typename B::template Array<T>;

public:
    explicit EngineImpl(const PhysicsParameters& p)
        : params_(p), eos_(p.rho0, p.P0, p.gamma, p.chi), pair_(p), wall_(p), integrator_(typeIndex<Integrators>(p.integrator)),
          traits_(integratorTraits(integrator_)) {
        if (integrator_ < 0)
            throw FatalError("unknown integrator '" + p.integrator + "'; expected " + choices<Integrators>());
        for (int d = 0; d < Dim; ++d) gravity_[d] = Real(p.gravity[d]);
        grid_ = CellGrid<Real, Dim>::forSupport(p.domainMin, p.domainMax, p.supportRadius(), p.cellsPerSupport);
    }

    void upload(const CaseState& s) override {
        try {
            uploadState(s);
        } catch (const FatalError& e) {
            throw FatalError(std::string(e.what()) + "\nwhile loading " + std::to_string(s.fluidCount()) + " fluid and " +
                             std::to_string(s.solidCount()) + " boundary particles: about " +
                             std::to_string(std::llround(bytesFor(params_, double(s.fluidCount()), double(s.solidCount())))) +
                             " bytes of " + B::name + " memory needed");
        }
    }

    // Bytes held per fluid particle: two records of 4 reals, 3 Dim + 3 reals (5 Dim + 3 in float: the
    // position remainders; one fewer in 2D, whose sound speed is in a record), 5 ints (see the members), and
    // Dim + 1 reals more for an integrator that keeps the previous step's start state (Verlet).
    static constexpr std::size_t bytesPerFluidParticle(bool keepsPreviousState) {
        return (8 + (FluidView<Real, Dim>::compensated ? 5 : 3) * Dim + (FluidView<Real, Dim>::soundSpeedInRecord ? 2 : 3) +
                (keepsPreviousState ? Dim + 1 : 0)) *
                   sizeof(Real) + 5 * sizeof(int);
    }

    // Per boundary particle: position and normal, the extrapolated rho, p, c and u of a boundary kind that
    // carries pressure, and the depth of one with ghost nodes.
    static constexpr std::size_t bytesPerBoundaryParticle() {
        return (2 * Dim + (S::Boundary::carriesPressure ? 3 + Dim : 0) + (S::Boundary::ghostNodes ? 1 : 0)) * sizeof(Real);
    }

    std::vector<int> particlesBehindWalls() const override {
        std::vector<int> flags, ids, found;
        B::download(behindWall_, flags);
        B::download(id_, ids);
        for (std::size_t i = 0; i < flags.size(); ++i)
            if (flags[i] && ids[i] >= 0) found.push_back(ids[i]);
        return found;
    }

    void replaceFluid(const CaseState& s) override { uploadFluid(s); }

    void setDecomposed(MaximaReduction reduceMaxima) override {
        if (traits_.keepsPreviousState)   // each step's exchange (replaceFluid) would drop the previous state
            throw FatalError("integrator " + params_.integrator + " is not available in decomposed runs yet: "
                             "its previous step's state does not cross the exchange; use rungeKutta2 or symplectic");
        decomposed_ = true;
        reduceMaxima_ = std::move(reduceMaxima);
    }

private:
    // Each fixed boundary particle's patch, in the order of uploadSolids (the fixed group first, from 0), on the
    // device: only once a forces call asks for a case with several patches, so nothing else pays for it.
    void uploadPatchSlots() {
        std::vector<int> slot(groupCount_[0]);
        for (int k = 0; k < groupCount_[0]; ++k) {
            slot[k] = patchOf(params_.patches, solidHost_.solidId[k]);
            if (slot[k] < 0)
                throw FatalError("boundary particle " + std::to_string(solidHost_.solidId[k]) +
                                 " is in none of the patches of constant/particleProperties (re-run sphMakeCase)");
        }
        B::upload(solidPatch_, slot);
    }

    void uploadState(const CaseState& s) {
        time_ = s.time;
        previousDeltaT_ = s.previousDeltaT;
        step_ = s.step;
        bodyHeight_ = s.bodyHeight;
        uploadFluid(s);
        uploadSolids(s);
    }

    void uploadFluid(const CaseState& s) {
        binning_ = Binning::none;
        n_ = static_cast<int>(s.fluidCount());
        threadsPerParticle_ = params_.threadsPerParticle > 0 ? params_.threadsPerParticle : B::threadsPerParticle(n_);
        std::vector<Packed4<Real>> xRho(n_), uP(n_);
        for (int i = 0; i < n_; ++i) {
            Vec<Real, Dim> x, u;
            for (int d = 0; d < Dim; ++d) {
                x[d] = Real(s.position[d][i]);
                u[d] = Real(s.velocity[d][i]);
            }
            xRho[i] = packed<Real, Dim>(x, Real(s.density[i]));
            uP[i] = packed<Real, Dim>(u, Real(0));   // the pressure comes with the first sort
        }
        B::upload(xRho_, xRho);
        B::upload(uP_, uP);
        for (int d = 0; d < Dim; ++d) {
            for (Array<Real>* a : {&x0_[d], &u0_[d], &a_[d]}) a->resize(n_);
            if (compensated) {
                std::vector<Real> low(n_);
                for (int i = 0; i < n_; ++i) low[i] = Real(s.position[d][i] - double(Real(s.position[d][i])));
                B::upload(xLow_[d], low);
                xLow0_[d].resize(n_);
            }
        }
        for (Array<Real>* a : {&rho0_, &drho_}) a->resize(n_);
        const int previous = traits_.keepsPreviousState ? n_ : 0;   // a scene pays only for its integrator
        for (int d = 0; d < Dim; ++d) uPrevious_[d].resize(previous);
        rhoPrevious_.resize(previous);
        previousHeld_ = false;   // the first step after a load is first order (NOTES: restarts)
        c_.resize(FluidView<Real, Dim>::soundSpeedInRecord ? 0 : n_);
        B::upload(id_, s.fluidId);
        for (Array<int>* a : {&idSpare_, &cell_, &behindWall_}) a->resize(n_);
        for (typename B::Sequence& sequence : sortSequence_) sequence.reset();   // new arrays, or a new count
        words_.resize(wordCount);
        B::zero(words_, 0, wordCount);
    }

public:
    void download(CaseState& s) const override {
        s.dimension = Dim;
        s.precisionBytes = sizeof(Real);
        s.time = time_;
        s.previousDeltaT = previousDeltaT_;
        s.step = step_;
        std::vector<Packed4<Real>> xRho, uP;
        B::download(xRho_, xRho);
        B::download(uP_, uP);
        s.density.resize(xRho.size());
        for (std::size_t i = 0; i < xRho.size(); ++i) s.density[i] = xRho[i].v[3];
        for (int d = 0; d < 3; ++d) {
            s.position[d].assign(d < Dim ? xRho.size() : 0, 0.0);
            s.velocity[d].assign(d < Dim ? uP.size() : 0, 0.0);
            if (d >= Dim) continue;
            const std::vector<double> low = compensated ? widened(xLow_[d]) : std::vector<double>(xRho.size(), 0.0);
            for (std::size_t i = 0; i < xRho.size(); ++i) {
                s.position[d][i] = double(xRho[i].v[d]) + low[i];
                s.velocity[d][i] = uP[i].v[d];
            }
        }
        B::download(id_, s.fluidId);
        s.bodyHeight = bodyHeight_;
        // Solids: the host copy in sorted order made at upload (walls never move; bodies move by height).
        for (int d = 0; d < 3; ++d) {
            s.solidPosition[d] = solidHost_.solidPosition[d];
            s.solidNormal[d] = solidHost_.solidNormal[d];
        }
        s.solidBody = solidHost_.solidBody;
        s.solidId = solidHost_.solidId;
        s.solidDepth = solidHost_.solidDepth;
    }

    // The CFL maxima come with the first rates and the guards with the corrector (backends/Combinators.H,
    // ThenReduce): one pass each instead of two. The device is waited for once a step, for the CFL maxima,
    // which come back with the guards of the step before: its corrector reduced them into the other guard
    // word, and this step's sort and first rates, queued behind it, do nothing if it failed (UnlessFailed).
    // This call then undoes its own bookkeeping and reports that failure, the failed state still in place.
    StepReport step(const TimeStepControl& control, double writeTime) override {
        StepReport report;
        const unsigned parity = sorts_ & 1;
        const Real* earlierGuard = words_.data() + guardWord(parity ^ 1);
        B::zero(words_, parity ? 0 : 2, 4);   // this step's maxima and guard word, next to each other
        binning_ = Binning::none;
        sortFluid(earlierGuard);
        const SolidView<Real, Dim> solids = solidsAt(bodyHeight_);
        launchRates(solids, earlierGuard);
        Real words[wordCount];
        B::read(words_, words);
        report.earlierGuard = static_cast<int>(words[guardWord(parity ^ 1)]);
        if (report.earlierGuard) {
            --sorts_;
            swapSortedSets();
            previousHeld_ = false;   // the sort's order no longer maps the previous state
            B::zero(words_, guardWord(parity ^ 1), 1);   // a caller that steps on goes on from the failed state
            return report;
        }
        report.maxSignal = words[maximaWord];
        report.maxAcceleration = words[maximaWord + 1];
        if (reduceMaxima_) reduceMaxima_(report.maxSignal, report.maxAcceleration);
        const double untilWrite = writeTime - time_;
        const double dt = control.choose(params_.h, report.maxSignal, report.maxAcceleration, previousDeltaT_, untilWrite);
        if (!(dt > 0) || !std::isfinite(dt))
            throw FatalError("time step " + std::to_string(dt) + " at Time = " + std::to_string(time_) +
                             ": max(c + |u|) = " + std::to_string(report.maxSignal) +
                             ", max |a| = " + std::to_string(report.maxAcceleration));
        report.deltaT = dt;
        report.evaluations = traits_.evaluations;

        // The bodies move by the fluid's integrator: their heights at the midpoint rates and at the step's end.
        std::vector<double> midHeight(bodyHeight_.size()), endHeight(bodyHeight_.size());
        bool firstOrder = !previousHeld_;   // integrators that keep a previous state: none held, or the periodic step
        forEachType(Integrators{}, [&](auto integrator, int index) {
            using I = typename decltype(integrator)::type;
            if (index != integrator_) return;
            for (std::size_t b = 0; b < bodyHeight_.size(); ++b) {
                const BodyMotion& m = params_.bodies[b];
                endHeight[b] = I::advanceHeight(bodyHeight_[b], dt, [&m](double y) { return m.heightRate(y); }, midHeight[b]);
            }
            if constexpr (I::keepsPreviousState) firstOrder = firstOrder || I::firstOrderAt(params_.integratorCoeffs, step_);
        });
        if (traits_.evaluations == 2) {   // two-stage integrators: the predictor and the midpoint rates
            B::forEach(n_, PredictHalfStep<Real, Dim>{view(), Real(0.5 * dt), eos_});
            // The midpoint rates' kernel is the first rates' (one rates kernel per scheme and body shape, for a
            // block reduction's cost); its maxima, into the words already read, are not wanted.
            launchRates(solidsAt(midHeight), earlierGuard);
        }
        GuardCheck<Real, Dim> guard{view(), {}, {}, Real(params_.rho0 * (1 - params_.densityBand)),
                                    Real(params_.rho0 * (1 + params_.densityBand)), decomposed_};
        for (int d = 0; d < Dim; ++d) {
            guard.lo[d] = Real(params_.domainMin[d]);
            guard.hi[d] = Real(params_.domainMax[d]);
        }
        Real* guardOut = words_.data() + guardWord(parity);
        forEachType(Integrators{}, [&](auto integrator, int index) {
            using I = typename decltype(integrator)::type;
            if (index == integrator_) B::max2Into(n_, thenReduce(makeCorrector<I>(view(), Real(dt), firstOrder), guard), guardOut);
        });
        previousHeld_ = true;   // this step's start state, the next one's previous (swapped in by the sort)
        last_ = {time_, previousDeltaT_, bodyHeight_};
        bodyHeight_ = endHeight;

        time_ = dt == untilWrite ? writeTime : time_ + dt;
        previousDeltaT_ = dt;
        ++step_;
        // A particle moved by |u| dt + |a| dt^2 / 2 at most in the step (midpoint or not), below (c + |u|) dt while
        // the step changes no particle's speed by more than the sound speed (a weakly compressible run's premise).
        binning_ = Binning::stepStart;
        stepDisplacement_ = dt * report.maxSignal;
        return report;
    }

    int guard() override {
        Real words[wordCount];
        B::read(words_, words);
        return static_cast<int>(words[guardWord((sorts_ & 1) ^ 1)]);   // the last sort's step
    }

    // The start-of-step state is still in x0/u0/rho0 (the step only wrote the current state after it).
    void restorePreviousStep() override {
        binning_ = Binning::none;
        B::forEach(n_, LoadStartState<Real, Dim>{view(), eos_});
        B::zero(words_, 0, wordCount);
        time_ = last_.time;
        previousDeltaT_ = last_.previousDeltaT;
        bodyHeight_ = last_.bodyHeight;
        --step_;
        previousHeld_ = false;   // the previous state went with the step's sort
    }

    // Two reductions of maxima (the backends reduce non-negative values): rho and 1/rho, |u|. The words are the
    // maxima's own, between steps (a step zeroes them before it uses them).
    FieldExtremes extremes() override {
        Real words[wordCount];
        B::zero(words_, maximaWord, 2);
        B::max2Into(n_, DensityExtremes<Real, Dim>{view()}, words_.data() + maximaWord);
        B::read(words_, words);
        FieldExtremes e;
        e.maxDensity = words[maximaWord];
        e.minDensity = 1 / double(words[maximaWord + 1]);
        B::zero(words_, maximaWord, 2);
        B::max2Into(n_, SpeedMaximum<Real, Dim>{view()}, words_.data() + maximaWord);
        B::read(words_, words);
        e.maxSpeed = words[maximaWord];
        const Tait<double> eos(params_.rho0, params_.P0, params_.gamma, params_.chi);
        e.minPressure = eos.pressure(e.minDensity);
        e.maxPressure = eos.pressure(e.maxDensity);
        return e;
    }

    // ---- Sampling at points (Engine::sampleAhead, solver/Sampling.H) -----------------------------------------
    // Right after a step the cell arrays still bin the fluid as the step's sort left it, in cell order by the
    // step's start positions: the points search that binning as many cells wider as a particle can have moved
    // since (one at the tutorials' CFL numbers), and the call is two launches (a point's rows of cells, then their
    // sums: solver/Sampling.H) and a copy of the sums into the slot's host buffer, without a wait (a probe's line
    // is written after the next step has passed its guards). Otherwise (after an upload, a failed step, or a
    // displacement of more than two cells) the fluid is first binned by its current positions into cell_, order_,
    // cellStart_ and the sort's scratch, which nothing reads between steps and the next sort rewrites from the same
    // positions. Either way a run that samples is bit for bit the run that does not (test), and the sums are the
    // same to rounding (the order they are added in differs; test). Each slot keeps its own points on the device,
    // uploaded only when they differ from its last call's, so two objects that sample in turn do not upload theirs
    // at every call (an upload waits for the device). The small arrays grow to the largest call and are not counted
    // in deviceBytes (a few kB, the rows' sums up to a few MB).
    int sampleAhead(int slot, const std::vector<std::array<double, 3>>& points) override {
        AheadSlot& a = slotFor(aheadSlots_, slot);
        a.count = points.size();
        if (points.empty()) return slot;
        launchSample(points, a.points, a.uploaded);
        B::downloadAsync(sampleSums_, a.count * sampleWidth<Dim>, a.sums);
        return slot;
    }
    std::vector<PointSums> sampled(int slot) const override {
        const AheadSlot& a = *aheadSlots_.at(slot);
        return a.count ? unpackSums(a.sums.data(), a.count) : std::vector<PointSums>{};
    }
    void synchronize() override { B::synchronize(); }

    // ---- Boundary forces (Engine::boundaryForcesAhead, solver/BoundaryForces.H) -----------------------------------
    // The state between steps is made what a rates evaluation would see: each particle's pressure from its current
    // density (the corrector leaves the midpoint's), and for a boundary kind that carries pressure the wall state
    // extrapolated from the fluid as it is now, through the binning of its current positions (as sampleAhead). The
    // next step's sort and extrapolation rewrite all of it from the same state, so the run is unchanged.
    // Cost a call: one pass, and with dummy walls one binning of the fluid and the wall extrapolation; then one pass
    // over the fluid's boundary neighbours (two with a viscosity: the pressure part apart), a thread a particle or,
    // in a small scene on the device, a share of one (forceSharesFor), its sums added 64 at a time on the device;
    // groups x 12 doubles per 64 items come back, copied without a wait into the slot's pinned buffer, as
    // sampleAhead's sums. Not in deviceBytes: 1.5 B an item and group, and 96 B an item and group for at most
    // forceBatch items.
    int boundaryForcesAhead(int slot, const std::array<double, 3>& centre) override {
        B::forEach(n_, CurrentEquationOfState<Real, Dim>{view(), eos_});
        const int* order = nullptr;
        if constexpr (S::Boundary::carriesPressure) {
            binByCurrentPositions();
            order = order_.data();
        }
        const SolidView<Real, Dim> solids = solidsAt(bodyHeight_, order);
        const int patches = std::max<int>(1, static_cast<int>(params_.patches.size()));
        if (patches > 1 && solidPatch_.size() != std::size_t(groupCount_[0])) uploadPatchSlots();
        const int groups = patches + solids.groups - 1;
        if (groups > maxForceGroups)
            throw FatalError(where("constant/particleProperties", 0) + std::to_string(patches) + " patches and " +
                             std::to_string(solids.groups - 1) + " bodies: forces reports at most " +
                             std::to_string(maxForceGroups) + " groups");
        // A split keeps shares within the resident threads, so n x parts stays an int.
        const int parts = forceSharesFor(n_, B::residentThreads()), shares = n_ * parts;
        const int items = (shares + forceChunk - 1) / forceChunk, width = groups * forceWidth;
        if (forceSums_.size() < std::size_t(items) * width) forceSums_.resize(std::size_t(items) * width);
        const int batch = std::min(shares, forceBatch);
        if (forceRows_.size() < std::size_t(batch) * width) forceRows_.resize(std::size_t(batch) * width);
        BoundaryForceSums<Real, Dim, S> sums{view(), solids, pair_, FluidPair<Real, Dim, InviscidScheme<Real, Dim, S>>(params_),
                                             wall_, {centre[0], centre[1], centre[2]}, params_.mass, 0, parts,
                                             forceRows_.data(), patches > 1 ? solidPatch_.data() : nullptr, patches};
        for (; sums.first < shares; sums.first += batch) {
            const int count = std::min(batch, shares - sums.first);
            B::forEach(count, sums);
            const SumRows add{forceRows_.data(), forceSums_.data() + std::size_t(sums.first / forceChunk) * width, width, forceChunk, count};
            B::forEach(add.items(), add);
        }
        ForceSlot& a = slotFor(forceSlots_, slot);
        a.items = items;
        a.groups = groups;
        B::downloadAsync(forceSums_, std::size_t(items) * width, a.sums);
        return slot;
    }
    std::vector<BoundaryForce> boundaryForcesSampled(int slot) const override {
        const ForceSlot& a = *forceSlots_.at(slot);
        const std::size_t width = std::size_t(a.groups) * forceWidth;
        std::vector<BoundaryForce> result(a.groups);
        for (int item = 0; item < a.items; ++item)
            for (int g = 0; g < a.groups; ++g) {
                const double* o = a.sums.data() + std::size_t(item) * width + g * forceWidth;
                for (int d = 0; d < 3; ++d) {
                    result[g].force[d] += o[d];
                    result[g].moment[d] += o[3 + d];
                    result[g].pressureForce[d] += o[6 + d];
                    result[g].pressureMoment[d] += o[9 + d];
                }
            }
        return result;
    }

private:
    // The fluid binned by its current positions into cell_, order_, cellStart_ (sorted position s holds particle
    // order_[s]), which nothing reads between steps and the next sort rewrites from the same positions.
    void binByCurrentPositions() {
        B::forEach(n_, AssignCell<Real, Dim>{view(), grid_});
        B::sortByKey(n_, grid_.cellCount(), cell_.data(), order_, cellStart_, sortScratch_);
        binning_ = Binning::current;
    }

    // The points' sums into sampleSums_ (sampleWidth numbers a point), the points uploaded into pointsOnDevice when
    // they differ from `uploaded` (what it holds): sampleAhead's launches.
    void launchSample(const std::vector<std::array<double, 3>>& points, Array<Real>& pointsOnDevice, std::vector<Real>& uploaded) {
        CellGrid<Real, Dim> grid = grid_;
        const int* order = nullptr;   // the fluid in cell order
        const double widen = binning_ == Binning::stepStart ? std::ceil(stepDisplacement_ * double(grid_.invCellSize)) : 3;
        if (widen <= 2) {
            grid.reach += static_cast<int>(widen);
        } else {
            if (binning_ != Binning::current) binByCurrentPositions();
            order = order_.data();
        }
        constexpr int width = sampleWidth<Dim>;
        std::vector<Real> xs(std::max(points.size() * Dim, pointsOnDevice.size()));   // the array never shrinks
        for (std::size_t k = 0; k < points.size(); ++k)
            for (int d = 0; d < Dim; ++d) xs[k * Dim + d] = Real(points[k][d]);
        if (xs != uploaded) {
            B::upload(pointsOnDevice, xs);
            uploaded = xs;
        }
        // A point's rows first (sampleRows_), then the rows of each point in order (sampleSums_).
        const int count = static_cast<int>(points.size()), rows = grid.rowCount();
        if (sampleRows_.size() < std::size_t(count) * rows * width) sampleRows_.resize(std::size_t(count) * rows * width);
        if (sampleSums_.size() < std::size_t(count) * width) sampleSums_.resize(std::size_t(count) * width);
        const Real support = Real(params_.supportRadius());
        B::forEach(count * rows, SamplePointRow<Real, Dim, typename S::Kernel>{
                                     view(), grid, cellStart_.data(), order, pointsOnDevice.data(), sampleRows_.data(), pair_.kernel,
                                     support * support, Real(params_.mass), Tait<double>(params_.rho0, params_.P0, params_.gamma, params_.chi)});
        const SumRows add{sampleRows_.data(), sampleSums_.data(), width, rows, count * rows};
        B::forEach(add.items(), add);
    }
    static std::vector<PointSums> unpackSums(const double* sums, std::size_t count) {
        constexpr int width = sampleWidth<Dim>;
        std::vector<PointSums> result(count);
        for (std::size_t k = 0; k < count; ++k) {
            const double* s = sums + k * width;
            result[k].weight = s[0];
            result[k].pressure = s[1];
            result[k].density = s[2];
            for (int d = 0; d < Dim; ++d) result[k].velocity[d] = s[3 + d];
        }
        return result;
    }

    // What the cell arrays bin between steps (sampleAhead): the step's sort (each particle since moved by at most
    // stepDisplacement_), the current positions through order_, or nothing sampleAhead can use.
    enum class Binning { none, stepStart, current };
    Binning binning_ = Binning::none;
    double stepDisplacement_ = 0;
    Array<double> sampleRows_, sampleSums_, forceRows_, forceSums_;
    Array<int> solidPatch_;   // uploadPatchSlots
    struct AheadSlot {   // sampleAhead's: the caller's points on the device, and its last sums on the host
        Array<Real> points;
        std::vector<Real> uploaded;
        typename B::template HostBuffer<double> sums;
        std::size_t count = 0;
    };
    std::vector<std::unique_ptr<AheadSlot>> aheadSlots_;
    struct ForceSlot {   // boundaryForcesAhead's: its last per-item sums on the host
        typename B::template HostBuffer<double> sums;
        int items = 0, groups = 0;
    };
    std::vector<std::unique_ptr<ForceSlot>> forceSlots_;
    // The caller's slot, or a new one (slot < 0, or not one of these), whose index slot becomes.
    template <class Slot>
    static Slot& slotFor(std::vector<std::unique_ptr<Slot>>& slots, int& slot) {
        if (slot < 0 || slot >= static_cast<int>(slots.size())) {
            slot = static_cast<int>(slots.size());
            slots.push_back(std::make_unique<Slot>());
        }
        return *slots[slot];
    }

public:
    // ---- end of sampling and boundary forces -------------------------------------------------------------------

    double time() const override { return time_; }

    std::string describe() const override {
        std::ostringstream o;
        o << B::name << ", " << (sizeof(Real) == 4 ? "float" : "double") << ", " << Dim << "D, kernel "
          << S::Kernel::name << ", viscosity " << S::Viscosity::name << ", density diffusion " << S::Diffusion::name
          << ", boundary " << S::Boundary::name << ", " << params_.integrator << ", " << params_.bodies.size()
          << " moving bod" << (params_.bodies.size() == 1 ? "y" : "ies");
        if (params_.pairsOnce) o << ", each pair once";
        if (threadsPerParticle() > 1) o << ", rates on " << threadsPerParticle() << " threads a particle";
        return o.str();
    }
    // Each pair once takes one thread a particle (launchRates); threadsPerParticle_ still splits the walls' extrapolation.
    int threadsPerParticle() const override { return params_.pairsOnce ? 1 : threadsPerParticle_; }

    std::size_t deviceBytes() const override {
        std::size_t bytes = xRho_.bytes() + uP_.bytes() + rho0_.bytes() + rhoPrevious_.bytes() + c_.bytes() + drho_.bytes() +
                            id_.bytes() + idSpare_.bytes() + cell_.bytes() + order_.bytes() + cellStart_.bytes() +
                            behindWall_.bytes() + solidCellStart_.bytes() + solidOccupied_.bytes() + pairSums_.bytes() +
                            pairDiffusion_.bytes() + wallRho_.bytes() + wallP_.bytes() +
                            wallC_.bytes() + solidDepth_.bytes();
        for (int d = 0; d < Dim; ++d)
            bytes += x0_[d].bytes() + u0_[d].bytes() + uPrevious_[d].bytes() + a_[d].bytes() +
                     xLow_[d].bytes() + xLow0_[d].bytes() +
                     solidX_[d].bytes() + solidNormal_[d].bytes() + wallU_[d].bytes();
        return bytes + sortScratch_.bytes() + words_.bytes();
    }

    // What deviceBytes() will say, once the first step has sized the sort, for these counts and without building the
    // engine: sphCheckCase's memory figure. The same arrays; a moving body's grid (the cells around it) is left out.
    static double bytesFor(const PhysicsParameters& p, double fluid, double solid) {
        const double fluidCells = gridCells(p, p.cellsPerSupport), wallCells = gridCells(p, 1);
        using Sums = PairSums<Real, Dim, S>;
        const double pairRecords = p.pairsOnce ? double(Sums::recordsFor(std::size_t(fluid))) : 0;
        return fluid * bytesPerFluidParticle(integratorTraits(typeIndex<Integrators>(p.integrator)).keepsPreviousState) +
               solid * bytesPerBoundaryParticle() +
               (fluidCells + 1 + wallCells + 1) * sizeof(int) + wallCells * sizeof(unsigned char) + B::SortScratch::bytesFor(fluid, fluidCells) +
               pairRecords * Sums::bytesPerRecord() +
               wordCount * sizeof(Real);
    }

private:
    FluidView<Real, Dim> view() {
        FluidView<Real, Dim> v;
        v.n = n_;
        v.xRho = xRho_.data();
        v.uP = uP_.data();
        for (int d = 0; d < Dim; ++d) {
            v.x0[d] = x0_[d].data();
            v.u0[d] = u0_[d].data();
            v.a[d] = a_[d].data();
            v.xLow[d] = xLow_[d].data();
            v.xLow0[d] = xLow0_[d].data();
            v.uPrevious[d] = uPrevious_[d].data();
        }
        v.rhoPrevious = rhoPrevious_.data();
        v.order = order_.data();
        v.c = c_.data();
        v.rho0 = rho0_.data();
        v.drho = drho_.data();
        v.id = id_.data();
        v.cell = cell_.data();
        v.behindWall = behindWall_.data();
        return v;
    }

    // Sort the fluid by cell (stable, so the order, and with it every sum, is reproducible) and gather
    // all fields into that order, as the start of the step; neighbours are then close in memory. The same
    // launches every step, so the device replays them as one (backends/CudaBackend.cuh, Sequence): one
    // sequence for each way round the two id arrays are. While the step before has failed (earlierGuard,
    // UnlessFailed) nothing of the state changes; the sort of the unchanged cells is harmless.
    void sortFluid(const Real* earlierGuard) {
        swapSortedSets();
        sortSequence_[sorts_++ & 1].run([this, earlierGuard] {
            B::forEach(n_, unlessFailed(AssignCell<Real, Dim>{view(), grid_}, earlierGuard));
            B::sortByKey(n_, grid_.cellCount(), cell_.data(), order_, cellStart_, sortScratch_);
            B::forEach(n_, unlessFailed(GatherSorted<Real, Dim>{view(), order_.data(), idSpare_.data(), grid_}, earlierGuard));
            B::forEach(n_, unlessFailed(LoadStartState<Real, Dim>{view(), eos_}, earlierGuard));
        });
    }

    // Before the sort: the ids of the unsorted state become the spare ones, which the gather reads; with an integrator
    // that keeps the previous state, the start state's u0, rho0 (the step before's) likewise become the previous ones
    // (read through the sort's order), and the gather writes the new start state over the older ones.
    void swapSortedSets() {
        id_.swap(idSpare_);
        if (!traits_.keepsPreviousState) return;
        for (int d = 0; d < Dim; ++d) u0_[d].swap(uPrevious_[d]);
        rho0_.swap(rhoPrevious_);
    }

    // The boundary particles with the bodies at these heights; a boundary kind that carries pressure gets its
    // wall particles' state from the fluid as it is now (boundaries/DummyWall.H), one launch per group.
    // order: null in a step (the fluid in cell order), else the binning of binByCurrentPositions().
    SolidView<Real, Dim> solidsAt(const std::vector<double>& heights, const int* order = nullptr) {
        SolidView<Real, Dim> s = solidView_;
        Vec<Real, Dim> acceleration[maxSolidGroups] = {};
        for (std::size_t b = 0; b < heights.size(); ++b) {
            const BodyMotion& m = params_.bodies[b];
            const double shift = heights[b] - m.initialHeight;
            const double speed = m.heightRate(heights[b]);
            // d2Y/dt2 = (dV/dY) V, the derivative by central differences (the law is smooth where it moves).
            const double dy = 1e-6 * m.depth;
            const double rise = (m.heightRate(heights[b] + dy) - m.heightRate(heights[b] - dy)) / (2 * dy) * speed;
            for (int d = 0; d < Dim; ++d) {
                s.group[b + 1].displacement[d] = Real(shift * up_[d]);
                s.group[b + 1].velocity[d] = Real(speed * up_[d]);
                acceleration[b + 1][d] = Real(rise * up_[d]);
            }
        }
        if constexpr (S::Boundary::carriesPressure) {
            using Extrapolation = typename S::Boundary::template Extrapolation<typename S::Kernel>;
            for (int g = 0; g < s.groups; ++g)
                if (groupCount_[g] > 0)
                    B::forEachSplit(groupCount_[g], threadsPerParticle_,
                                    Extrapolation{view(), grid_, cellStart_.data(), s, s.group[g], gravity_ - acceleration[g],
                                                  groupFirst_[g], pair_.kernel, eos_, wall_, order});
        }
        return s;
    }

    // The rates with the CFL maxima into their words (backends' max2IntoSplit, each particle's sums split over
    // threadsPerParticle_ threads): the kernel without the body loop where the scene has no bodies (solver/Rates.H,
    // withBodies).
    // Each pair once (params_.pairsOnce, solver/PairOnceRates.H): the sums zeroed, the pairs with their atomics, then
    // the rates from the sums with the maxima; one thread a particle.
    void launchRates(const SolidView<Real, Dim>& solids, const Real* earlierGuard) {
        const auto launch = [&](auto withBodies) {
            const EvaluateRates<Real, Dim, S, decltype(withBodies)::value> rates{
                view(), grid_, cellStart_.data(), solids, pair_, wall_,
                Real(params_.supportRadius() * params_.supportRadius()), gravity_,
                params_.neighbourChunk > 0 ? params_.neighbourChunk : B::neighbourChunk,
                params_.cutRows >= 0 ? params_.cutRows == 1 : B::cutRows};
            if (params_.pairsOnce) {
                using Sums = PairSums<Real, Dim, S>;
                if (pairSums_.size() < std::size_t(n_)) {
                    pairSums_.resize(Sums::recordsFor(n_));
                    if constexpr (Sums::diffusionArray) pairDiffusion_.resize(Sums::recordsFor(n_));
                }
                B::zero(pairSums_, 0, n_);
                if constexpr (Sums::diffusionArray) B::zero(pairDiffusion_, 0, n_);
                const Sums sums{pairSums_.data(), pairDiffusion_.data()};
                B::forEach(n_, unlessFailed(PairOnceRates<Real, Dim, S, decltype(withBodies)::value>{rates, sums}, earlierGuard));
                B::max2Into(n_, thenReduce(unlessFailed(FinishPairRates<Real, Dim, S>{view(), sums, gravity_}, earlierGuard),
                                           SignalAndAcceleration<Real, Dim>{view(), decomposed_}),
                            words_.data() + maximaWord);
                return;
            }
            B::max2IntoSplit(n_, threadsPerParticle_, splitThenReduce(rates, SignalAndAcceleration<Real, Dim>{view(), decomposed_}, earlierGuard),
                             words_.data() + maximaWord);
        };
        if (solids.groups > 1) launch(std::true_type{});
        else launch(std::false_type{});
    }

    // Walls and each body become a group sorted by the group's own grid: walls on the domain grid, a body
    // on a grid around its particles in its reference position (it only translates, so its grid never
    // needs rebuilding).
    void uploadSolids(const CaseState& s) {
        const int groups = 1 + static_cast<int>(params_.bodies.size());
        if (groups > maxSolidGroups)
            throw FatalError("at most " + std::to_string(maxSolidGroups - 1) + " moving bodies are supported");
        solidHost_ = CaseState();
        solidPatch_.resize(0);
        std::vector<int> groupCellStart;
        std::vector<unsigned char> groupOccupied;
        SolidView<Real, Dim> view{};
        view.groups = groups;
        for (int group = 0; group < groups; ++group) {
            std::vector<int> members;
            for (std::size_t k = 0; k < s.solidCount(); ++k)
                if (s.solidBody[k] == group - 1) members.push_back(static_cast<int>(k));
            // Support-wide cells whatever the fluid grid's: the wall loop is short, and the fixed walls'
            // cellStart spans the whole domain, so finer cells would cost memory for little gain.
            const CellGrid<Real, Dim> grid =
                group > 0 ? boundingGrid(s, members)
                          : CellGrid<Real, Dim>::forSupport(params_.domainMin, params_.domainMax, params_.supportRadius(), 1);
            // Counting sort of this group's members by cell, on the host (once per run).
            const int cells = grid.cellCount();
            std::vector<int> key(members.size());
            for (std::size_t m = 0; m < members.size(); ++m) {
                Vec<Real, Dim> x;
                for (int d = 0; d < Dim; ++d) x[d] = Real(s.solidPosition[d][members[m]]);
                key[m] = grid.clampedIndex(x);
            }
            HostBackend::Array<int> order, start;
            HostBackend::sortByKey(static_cast<int>(members.size()), cells, key.data(), order, start);
            const int offset = static_cast<int>(solidHost_.solidBody.size());
            for (std::size_t m = 0; m < members.size(); ++m) {
                const int k = members[order.data()[m]];
                for (int d = 0; d < Dim; ++d) {
                    solidHost_.solidPosition[d].push_back(s.solidPosition[d][k]);
                    solidHost_.solidNormal[d].push_back(s.solidNormal[d][k]);
                }
                solidHost_.solidBody.push_back(s.solidBody[k]);
                solidHost_.solidId.push_back(s.solidId[k]);
                solidHost_.solidDepth.push_back(std::size_t(k) < s.solidDepth.size() ? s.solidDepth[k] : 0.0);
            }
            groupOffsets_[group] = static_cast<int>(groupCellStart.size());
            groupFirst_[group] = offset;
            groupCount_[group] = static_cast<int>(members.size());
            for (int c = 0; c <= cells; ++c) groupCellStart.push_back(offset + start.data()[c]);
            occupiedOffsets_[group] = groupOccupied.size();
            const std::vector<unsigned char> occupied = grid.occupiedAround(start.data());
            groupOccupied.insert(groupOccupied.end(), occupied.begin(), occupied.end());
            view.group[group].grid = grid;
            view.group[group].displacement = Vec<Real, Dim>::zero();
            view.group[group].velocity = Vec<Real, Dim>::zero();
        }
        for (int d = 0; d < Dim; ++d) {
            B::upload(solidX_[d], converted(solidHost_.solidPosition[d]));
            B::upload(solidNormal_[d], converted(solidHost_.solidNormal[d]));
            view.x[d] = solidX_[d].data();
            view.normal[d] = solidNormal_[d].data();
        }
        B::upload(solidCellStart_, groupCellStart);
        B::upload(solidOccupied_, groupOccupied);
        if constexpr (S::Boundary::ghostNodes) {
            // A particle with no depth would be its own ghost node: a case made before the depths were written.
            for (double depth : solidHost_.solidDepth)
                if (!(depth > 0))
                    throw FatalError(where("system/sphSchemes", 0) + "`boundary " + S::Boundary::name + ";` mirrors each "
                                     "boundary particle through its surface, and this case's particles carry no depth behind "
                                     "it (a particle file of format version 2, or a repulsive wall's layer): run sphMakeCase again");
            B::upload(solidDepth_, converted(solidHost_.solidDepth));
            view.depth = solidDepth_.data();
        }
        if constexpr (S::Boundary::carriesPressure) {
            const int solids = static_cast<int>(solidHost_.solidBody.size());
            for (Array<Real>* a : {&wallRho_, &wallP_, &wallC_}) a->resize(solids);
            view.wallRho = wallRho_.data();
            view.wallP = wallP_.data();
            view.wallC = wallC_.data();
            for (int d = 0; d < Dim; ++d) {
                wallU_[d].resize(solids);
                view.wallU[d] = wallU_[d].data();
            }
        }
        for (int group = 0; group < groups; ++group) {
            view.group[group].cellStart = solidCellStart_.data() + groupOffsets_[group];
            view.group[group].occupiedAround = solidOccupied_.data() + occupiedOffsets_[group];
        }
        solidView_ = view;
    }

    // The cells of the domain's grid at cellsPerSupport; one too large to build (its cells overflow an int) by its
    // extent alone.
    static double gridCells(const PhysicsParameters& p, int cellsPerSupport) {
        double cells = 1;
        for (int d = 0; d < Dim; ++d) cells *= (p.domainMax[d] - p.domainMin[d]) * cellsPerSupport / p.supportRadius() + 1;
        if (cells > 1e9) return cells;
        return CellGrid<Real, Dim>::forSupport(p.domainMin, p.domainMax, p.supportRadius(), cellsPerSupport).cellCount();
    }

    CellGrid<Real, Dim> boundingGrid(const CaseState& s, const std::vector<int>& members) const {
        double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
        for (int k : members)
            for (int d = 0; d < Dim; ++d) {
                lo[d] = std::min(lo[d], s.solidPosition[d][k]);
                hi[d] = std::max(hi[d], s.solidPosition[d][k]);
            }
        return CellGrid<Real, Dim>::forSupport(lo, hi, params_.supportRadius(), 1);
    }

    static std::vector<Real> converted(const std::vector<double>& v) { return std::vector<Real>(v.begin(), v.end()); }
    static std::vector<double> widened(const Array<Real>& a) {
        std::vector<Real> host;
        B::download(a, host);
        return std::vector<double>(host.begin(), host.end());
    }

    PhysicsParameters params_;
    Tait<Real> eos_;
    FluidPair<Real, Dim, S> pair_;
    typename S::Boundary wall_;
    int integrator_;   // its place in Integrators
    IntegratorTraits traits_;
    Vec<Real, Dim> gravity_{};
    bool decomposed_ = false;
    MaximaReduction reduceMaxima_;
    CellGrid<Real, Dim> grid_{};
    std::array<double, 3> up_ = params_.up();

    double time_ = 0, previousDeltaT_ = 0;
    std::int64_t step_ = 0;
    int n_ = 0;
    int threadsPerParticle_ = 1;   // threads that share a particle's rates, and a wall particle's extrapolation (forEachSplit)
    Array<Packed4<Real>> xRho_, uP_;   // the current state (solver/FluidView.H)
    Array<Real> x0_[Dim], u0_[Dim], a_[Dim];
    static constexpr bool compensated = FluidView<Real, Dim>::compensated;
    Array<Real> xLow_[Dim], xLow0_[Dim];   // float only: remainders of x and x0 (empty in double)
    Array<Real> rho0_, c_, drho_;
    // Integrators that keep the previous step's start state only (else empty): u_{n-1}, rho_{n-1} (integrators/Verlet.H)
    Array<Real> uPrevious_[Dim], rhoPrevious_;
    bool previousHeld_ = false;   // they hold the step before's start state (not after a load, a restore, a failure)
    Array<int> id_, idSpare_, cell_, order_, cellStart_, behindWall_;
    typename B::SortScratch sortScratch_;
    typename B::Sequence sortSequence_[2];
    unsigned sorts_ = 0;   // its parity picks the sort's sequence and the step's guard word
    // What the host reads of a step: the guards of the odd steps, the CFL maxima, the guards of the even ones
    // (each with an unused word beside it, max2Into's second maximum). A step zeroes its maxima and guard word
    // with one call and keeps the word of the step before, which it reads with its maxima.
    static constexpr int wordCount = 6, maximaWord = 2;
    static constexpr int guardWord(unsigned parity) { return parity ? 0 : 4; }
    Array<Real> words_;
    std::vector<double> bodyHeight_;
    struct { double time; double previousDeltaT; std::vector<double> bodyHeight; } last_{};

    Array<Real> solidX_[Dim], solidNormal_[Dim];
    Array<int> solidCellStart_;
    Array<unsigned char> solidOccupied_;
    Array<Packed4<Real>> pairSums_;   // each pair once: the sums of each particle (solver/PairOnceRates.H)
    Array<Real> pairDiffusion_;       // and in 3D their density diffusion
    int groupOffsets_[maxSolidGroups] = {};
    std::size_t occupiedOffsets_[maxSolidGroups] = {};
    int groupFirst_[maxSolidGroups] = {}, groupCount_[maxSolidGroups] = {};   // each group's boundary particles
    Array<Real> wallRho_, wallP_, wallC_, wallU_[Dim];   // a boundary kind that carries pressure: their state
    Array<Real> solidDepth_;   // a boundary kind with ghost nodes: each boundary particle's depth (CaseState)
    SolidView<Real, Dim> solidView_{};
    CaseState solidHost_;
};

} // namespace sph
