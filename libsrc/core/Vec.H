// A small fixed-size vector for Dim = 2 or 3, used inside the physics functions. Storage in memory is
// structure-of-arrays (one array per component); a Vec lives only in registers.
#pragma once
#include "core/Qualifiers.H"

namespace sph {

template <class Real, int Dim>
struct Vec {
    Real c[Dim];

    SPH_HD SPH_INLINE static Vec zero() {
        Vec v;
        for (int d = 0; d < Dim; ++d) v.c[d] = Real(0);
        return v;
    }
    SPH_HD SPH_INLINE Real& operator[](int d) { return c[d]; }
    SPH_HD SPH_INLINE const Real& operator[](int d) const { return c[d]; }
    SPH_HD SPH_INLINE Vec& operator+=(const Vec& o) {
        for (int d = 0; d < Dim; ++d) c[d] += o.c[d];
        return *this;
    }
    SPH_HD SPH_INLINE Vec& operator-=(const Vec& o) {
        for (int d = 0; d < Dim; ++d) c[d] -= o.c[d];
        return *this;
    }
};

template <class Real, int Dim>
SPH_HD SPH_INLINE Vec<Real, Dim> operator+(Vec<Real, Dim> a, const Vec<Real, Dim>& b) { return a += b; }
template <class Real, int Dim>
SPH_HD SPH_INLINE Vec<Real, Dim> operator-(Vec<Real, Dim> a, const Vec<Real, Dim>& b) { return a -= b; }
template <class Real, int Dim>
SPH_HD SPH_INLINE Vec<Real, Dim> operator*(Real s, Vec<Real, Dim> a) {
    for (int d = 0; d < Dim; ++d) a.c[d] *= s;
    return a;
}
template <class Real, int Dim>
SPH_HD SPH_INLINE Real dot(const Vec<Real, Dim>& a, const Vec<Real, Dim>& b) {
    Real s = Real(0);
    for (int d = 0; d < Dim; ++d) s += a.c[d] * b.c[d];
    return s;
}

// Gather / scatter between a Vec and Dim separate component arrays.
template <class Real, int Dim>
SPH_HD SPH_INLINE Vec<Real, Dim> load(const Real* const* comp, int i) {
    Vec<Real, Dim> v;
    for (int d = 0; d < Dim; ++d) v.c[d] = comp[d][i];
    return v;
}
template <class Real, int Dim>
SPH_HD SPH_INLINE Vec<Real, Dim> load(Real* const* comp, int i) {
    return load<Real, Dim>(const_cast<const Real* const*>(comp), i);
}
template <class Real, int Dim>
SPH_HD SPH_INLINE void store(Real* const* comp, int i, const Vec<Real, Dim>& v) {
    for (int d = 0; d < Dim; ++d) comp[d][i] = v.c[d];
}

} // namespace sph
