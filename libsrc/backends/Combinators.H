// Ways of combining per-particle functors into one launch, for both backends' forEach and max2Into.
#pragma once
#include "core/Qualifiers.H"

namespace sph {

// A per-particle step that does nothing once the step before has failed its guards (*failed > 0: the word
// that step's corrector reduced them into). The next step is queued before the host has read that word, and
// must leave the failed state, its start and its wall flags as they are, for the diagnosis and the restore.
template <class Real, class Step>
struct UnlessFailed {
    Step step;
    const Real* failed;
    SPH_HD void operator()(int i) const {
        if (!(*failed > Real(0))) step(i);
    }
};
template <class Real, class Step>
UnlessFailed<Real, Step> unlessFailed(const Step& step, const Real* failed) { return {step, failed}; }

// A per-particle step, then a per-particle reduction of what it wrote, in one pass: the particle's fresh
// state is read back from the cache instead of by another loop (the rates with the CFL maxima, the corrector
// with the guards). For the backends' max2Into.
template <class Step, class Reduction>
struct ThenReduce {
    Step step;
    Reduction reduction;
    template <class Real>
    SPH_HD void operator()(int i, Real& a, Real& b) const {
        step(i);
        reduction(i, a, b);
    }
};
template <class Step, class Reduction>
ThenReduce<Step, Reduction> thenReduce(const Step& step, const Reduction& reduction) { return {step, reduction}; }

} // namespace sph
