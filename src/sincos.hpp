// cos and sin of a pose angle, in a fraction of the instructions of the
// libm calls (which handle every argument up to 1e308): reduction by pi/2 in
// two parts, then Taylor series on [-pi/4, pi/4], whose truncation error
// (< 1e-19) is far below one rounding.  Angles beyond 1e5 rad go to libm.
#pragma once

#include "lanes.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>

namespace egg {

constexpr double kReducedAngle = 1e5;  // below it the reduction by pi/2 is exact (sincos_reduced)

// The quadrant's turn of the reduced angle's (cr, sr): t = x 2/pi + 1.5 2^52
// holds k mod 4 in its last two bits (1.5 2^52 is a multiple of 4).
inline void turn_by_quadrant(double t, double cr, double sr, double *c, double *s) {
    std::uint64_t q;
    std::memcpy(&q, &t, sizeof q);
    const double c1 = q & 1 ? -sr : cr, s1 = q & 1 ? cr : sr;
    *c = q & 2 ? -c1 : c1;
    *s = q & 2 ? -s1 : s1;
}
inline void turn_by_quadrant(Vd t, Vd cr, Vd sr, Vd *c, Vd *s) {
    const Vm q = bits(t);
    const Vm odd = (q & 1) != Vm{}, flip = ((q & 2) != Vm{}) & sign_mask();
    *c = from_bits(bits(select(odd, -sr, cr)) ^ flip);
    *s = from_bits(bits(select(odd, cr, sr)) ^ flip);
}

// cos and sin of |x| < kReducedAngle, for one angle or four (lanes.hpp): the
// same operations, so the same bits.
template <class T>
inline void sincos_reduced(T x, T *c, T *s) {
    // pi/2 = kPio2Hi + kPio2Lo; kPio2Hi has 33 significant bits, so k * kPio2Hi
    // is exact for |k| < 2^20 and the reduction loses nothing.
    const double kTwoOverPi = 0.63661977236758134308;
    const double kPio2Hi = 1.57079632673412561417e+00;
    const double kPio2Lo = 6.07710050650619224932e-11;
    // round to the nearest integer by adding 1.5 * 2^52 (|x 2/pi| < 2^51):
    // two instructions where nearbyint may be a library call
    const double kRound = 6755399441055744.0;
    const T t = x * kTwoOverPi + kRound;
    const T k = t - kRound;
    const T r = (x - k * kPio2Hi) - k * kPio2Lo;
    const T r2 = r * r;
    // Taylor coefficients 1/n!, Horner in r^2
    const T sr = r + r * r2 * (-1.0 / 6 + r2 * (1.0 / 120 + r2 * (-1.0 / 5040 + r2 * (1.0 / 362880 +
                 r2 * (-1.0 / 39916800 + r2 * (1.0 / 6227020800.0 + r2 * (-1.0 / 1307674368000.0 +
                 r2 * (1.0 / 355687428096000.0))))))));
    const T cr = 1.0 + r2 * (-0.5 + r2 * (1.0 / 24 + r2 * (-1.0 / 720 + r2 * (1.0 / 40320 +
                 r2 * (-1.0 / 3628800 + r2 * (1.0 / 479001600 + r2 * (-1.0 / 87178291200.0 +
                 r2 * (1.0 / 20922789888000.0))))))));
    turn_by_quadrant(t, cr, sr, c, s);
}

inline void sincos_angle(double x, double *c, double *s) {
    if (!(std::fabs(x) < kReducedAngle)) {
        *c = std::cos(x);
        *s = std::sin(x);
        return;
    }
    sincos_reduced(x, c, s);
}

// Each particle's cos and sin for a batch's chunk, where a particle meets
// several neighbours: a memo by particle index, 512 slots by a mask (a
// chunk's 128 pairs name at most 256 particles), on the caller's stack;
// sincos_angle's values, so the same bits.  ask() names a particle ahead,
// compute_asked() computes those four at a time; of(i) is the angle
// function of particle i, for frame_with_angles, and computes any particle
// not asked for, or whose slot another took.
struct AngleMemo {
    static constexpr int kSlots = 512, kAsked = 256;  // (a chunk's 128 pairs ask at most 256: a multiple of kWidth)
    int index[kSlots];
    double c[kSlots], s[kSlots];
    int asked = 0, slot[kAsked];
    double theta[kAsked];
    AngleMemo() {
        for (int m = 0; m < kSlots; ++m) index[m] = -1;
    }
    // (without a branch on the slot or on `wanted`: either is a coin toss)
    void ask(int i, double angle, bool wanted = true) {
        if (asked == kAsked) return;
        const int m = i & (kSlots - 1);
        const int held = index[m], free = wanted && held == -1;
        index[m] = held ^ ((held ^ i) & -free);  // (i where free: GCC branched on `free ? i : held`)
        slot[asked] = m;
        theta[asked] = angle;
        asked += free;
    }
    // the asked angles' values, before the first of()
    void compute_asked() {
        for (int k = asked; k < kAsked && k % kWidth != 0; ++k) theta[k] = 0.0;  // (the last vector's spare lanes)
        for (int k = 0; k < asked; k += kWidth) {
            Vd x;
            for (int l = 0; l < kWidth; ++l) x[l] = theta[k + l];
            Vd cv, sv;
            sincos_reduced(x, &cv, &sv);
            const bool reduced = !any_lane(not_of(abs_of(x) < kReducedAngle));
            for (int l = 0; l < kWidth && k + l < asked; ++l) {
                const int m = slot[k + l];
                c[m] = cv[l];
                s[m] = sv[l];
                if (!reduced) sincos_angle(theta[k + l], &c[m], &s[m]);
            }
        }
        asked = 0;
    }
    auto of(int i) {
        return [this, i](double angle, double *cos_out, double *sin_out) {
            const int m = i & (kSlots - 1);
            if (index[m] != i) {
                sincos_angle(angle, &c[m], &s[m]);
                index[m] = i;
            }
            *cos_out = c[m];
            *sin_out = s[m];
        };
    }
};

}  // namespace egg
