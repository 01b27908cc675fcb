// A float position far from the origin cannot take a small step: at x = 4 m its spacing is 4.8e-7 m,
// so a particle creeping at 1 mm/s with dt = 1e-4 s would never move. Float positions are therefore
// kept as a pair, x + low, where low is the rounding remainder (Knuth's TwoSum): x_{n+1} + low_{n+1} =
// (x_n + low_n) + step to about 48 bits. The remainder is rounded to what a double beside x holds, so
// (double) x + low is exact and a restart from the written state splits it back into the same pair.
// Every integrator's position update goes through it (FluidView::advancedPosition).
#pragma once
#include "core/Qualifiers.H"

namespace sph {

template <class Real>
SPH_HD SPH_INLINE void advanceCompensated(Real start, Real startLow, Real step, Real& x, Real& low) {
    const Real increment = step + startLow;
    const Real sum = start + increment;
    const Real taken = sum - start;
    const Real remainder = (start - (sum - taken)) + (increment - taken);
    x = sum;
    low = Real(double(sum) + double(remainder) - double(sum));
}

} // namespace sph
