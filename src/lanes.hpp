// Four doubles in one vector (GCC/Clang vector extensions): the number type
// of the lock-step searches.  The operations the templated hot formulas
// (geometry.hpp, pair.hpp, newton.hpp) need, lane by lane, each exactly the
// IEEE operation of the scalar code, so that every lane gives the scalar
// bits.  On x86-64 the AVX2 clone uses one ymm register per vector, the
// baseline two xmm registers.
#pragma once

// (vectors passed by value between inline functions: no ABI concern)
#if defined(__clang__)
#pragma clang diagnostic ignored "-Wpsabi"
#elif defined(__GNUC__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

#include <cmath>

namespace egg {

constexpr int kWidth = 4;
typedef double Vd __attribute__((vector_size(kWidth * sizeof(double))));
using Vm = decltype(Vd{} < Vd{});  // lane masks: all bits set (true) or clear

// (bits, not values: a cast between vector types converts values in C++)
inline Vm bits(Vd x) { return __builtin_bit_cast(Vm, x); }
inline Vd from_bits(Vm m) { return __builtin_bit_cast(Vd, m); }

inline Vd splat(double v) { return Vd{v, v, v, v}; }  // (not Vd{} + v: 0 + -0 is +0)
inline Vd select(Vm m, Vd a, Vd b) { return from_bits((bits(a) & m) | (bits(b) & ~m)); }
inline Vm all_of(Vm m, Vm n) { return m & n; }
inline Vm any_of(Vm m, Vm n) { return m | n; }
inline Vm not_of(Vm m) { return ~m; }
inline bool any_lane(Vm m) {
    long long r = 0;
    for (int i = 0; i < kWidth; ++i) r |= m[i];
    return r != 0;
}
inline Vm sign_mask() { return bits(splat(-0.0)); }
inline Vd abs_of(Vd x) { return from_bits(bits(x) & ~sign_mask()); }
inline Vd copysign_of(Vd magnitude, Vd sign) {
    return from_bits((bits(magnitude) & ~sign_mask()) | (bits(sign) & sign_mask()));
}
inline Vd sqrt_of(Vd x) {  // (one sqrtpd per register: GCC joins the lanes)
    Vd r;
    for (int i = 0; i < kWidth; ++i) r[i] = std::sqrt(x[i]);
    return r;
}
inline Vd max2(Vd a, Vd b) { return select(a > b, a, b); }
inline Vd min2(Vd a, Vd b) { return select(a < b, a, b); }

// unit() of pair.hpp, lane by lane: (1, 0) for a zero vector
inline void unit(Vd x, Vd y, Vd *c, Vd *s) {
    const Vd r2 = x * x + y * y;
    const Vm ok = r2 > 0.0;
    const Vd r = 1.0 / sqrt_of(r2);
    *c = select(ok, x * r, splat(1.0));
    *s = select(ok, y * r, splat(0.0));
}

}  // namespace egg
