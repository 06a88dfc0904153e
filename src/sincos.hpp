// cos and sin of a pose angle, in a fraction of the instructions of the
// libm calls (which handle every argument up to 1e308): reduction by pi/2 in
// two parts, then Taylor series on [-pi/4, pi/4], whose truncation error
// (< 1e-19) is far below one rounding.  Angles beyond 1e5 rad go to libm.
#pragma once

#include <cmath>

namespace egg {

inline void sincos_angle(double x, double *c, double *s) {
    if (!(std::fabs(x) < 1e5)) {
        *c = std::cos(x);
        *s = std::sin(x);
        return;
    }
    // pi/2 = kPio2Hi + kPio2Lo; kPio2Hi has 33 significant bits, so k * kPio2Hi
    // is exact for |k| < 2^20 and the reduction loses nothing.
    const double kTwoOverPi = 0.63661977236758134308;
    const double kPio2Hi = 1.57079632673412561417e+00;
    const double kPio2Lo = 6.07710050650619224932e-11;
    // round to the nearest integer by adding 1.5 * 2^52 (|x 2/pi| < 2^51):
    // two instructions where nearbyint may be a library call
    const double kRound = 6755399441055744.0;
    const double k = (x * kTwoOverPi + kRound) - kRound;
    const double r = (x - k * kPio2Hi) - k * kPio2Lo;
    const double r2 = r * r;
    // Taylor coefficients 1/n!, Horner in r^2
    const double sr = r + r * r2 * (-1.0 / 6 + r2 * (1.0 / 120 + r2 * (-1.0 / 5040 + r2 * (1.0 / 362880 +
                      r2 * (-1.0 / 39916800 + r2 * (1.0 / 6227020800.0 + r2 * (-1.0 / 1307674368000.0 +
                      r2 * (1.0 / 355687428096000.0))))))));
    const double cr = 1.0 + r2 * (-0.5 + r2 * (1.0 / 24 + r2 * (-1.0 / 720 + r2 * (1.0 / 40320 +
                      r2 * (-1.0 / 3628800 + r2 * (1.0 / 479001600 + r2 * (-1.0 / 87178291200.0 +
                      r2 * (1.0 / 20922789888000.0))))))));
    switch (static_cast<long>(k) & 3) {
    case 0: *c = cr; *s = sr; break;
    case 1: *c = -sr; *s = cr; break;
    case 2: *c = -cr; *s = -sr; break;
    default: *c = sr; *s = -cr; break;
    }
}

// Each particle's cos and sin for a batch's chunk, where a particle meets
// several neighbours: a memo by particle index, 64 slots by a mask, on the
// caller's stack; sincos_angle's values, so the same bits.  of(i) is the
// angle function of particle i, for frame_from_angles.
struct AngleMemo {
    static constexpr int kSlots = 64;
    int index[kSlots];
    double c[kSlots], s[kSlots];
    AngleMemo() {
        for (int m = 0; m < kSlots; ++m) index[m] = -1;
    }
    auto of(int i) {
        return [this, i](double theta, double *cos_out, double *sin_out) {
            const int m = i & (kSlots - 1);
            if (index[m] != i) {
                sincos_angle(theta, &c[m], &s[m]);
                index[m] = i;
            }
            *cos_out = c[m];
            *sin_out = s[m];
        };
    }
};

}  // namespace egg
