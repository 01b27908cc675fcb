// A small fixed-size vector for Dim = 2 or 3, used inside the physics functions, and the two layouts of
// particle data in memory: structure-of-arrays (one array per component) and four-real records. A Vec
// lives only in registers.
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
SPH_HD SPH_INLINE Vec<Real, Dim> operator-(Vec<Real, Dim> a) {
    for (int d = 0; d < Dim; ++d) a.c[d] = -a.c[d];
    return a;
}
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

// Four reals in one aligned record: a vector of Dim <= 3 components in the first slots and a scalar in the
// last (position and density, velocity and pressure). A neighbour's record is one 16-byte load on a GPU (two
// in double) where separate arrays take Dim + 1 loads and as many address computations (NOTES: benchmarks).
template <class Real>
struct alignas(4 * sizeof(Real)) Packed4 {
    Real v[4];
};

// Record i of a read-only array. On the device one 16-byte load through the read-only cache per 16 bytes,
// whatever slots the caller uses: the compiler would otherwise split the record into the loads of the
// slots it reads (the rates loop's candidate test reads three of four).
template <class Real>
SPH_HD SPH_INLINE Packed4<Real> loadRecord(const Packed4<Real>* records, int i) {
#if defined(__CUDA_ARCH__)
    if constexpr (sizeof(Real) == sizeof(float)) {
        const float4 r = __ldg(reinterpret_cast<const float4*>(records) + i);
        return Packed4<Real>{{r.x, r.y, r.z, r.w}};
    } else {
        const double2 a = __ldg(reinterpret_cast<const double2*>(records) + 2 * i);
        const double2 b = __ldg(reinterpret_cast<const double2*>(records) + 2 * i + 1);
        return Packed4<Real>{{a.x, a.y, b.x, b.y}};
    }
#else
    return records[i];
#endif
}

template <class Real, int Dim>
SPH_HD SPH_INLINE Vec<Real, Dim> vectorPart(const Packed4<Real>& r) {
    static_assert(Dim <= 3, "the last slot of a record holds the scalar");
    Vec<Real, Dim> v;
    for (int d = 0; d < Dim; ++d) v.c[d] = r.v[d];
    return v;
}
// Record r with its vector part replaced by v (the other slots kept).
template <class Real, int Dim>
SPH_HD SPH_INLINE Packed4<Real> withVectorPart(const Packed4<Real>& record, const Vec<Real, Dim>& v) {
    Packed4<Real> r = record;
    for (int d = 0; d < Dim; ++d) r.v[d] = v.c[d];
    return r;
}
// The record of vector v and scalar s (an unused slot in 2D is zero).
template <class Real, int Dim>
SPH_HD SPH_INLINE Packed4<Real> packed(const Vec<Real, Dim>& v, Real s) {
    Packed4<Real> r;
    for (int d = 0; d < Dim; ++d) r.v[d] = v.c[d];
    for (int d = Dim; d < 3; ++d) r.v[d] = Real(0);
    r.v[3] = s;
    return r;
}

} // namespace sph
