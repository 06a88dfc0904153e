// Geometry of one egg in its local frame: the boundary curve and its
// derivatives, the clamped potential, and the shape's derived data.
// Formulas: docs/definitions.md ("The boundary and its derivatives", "The egg").
#pragma once

#include "eggcontact.h"
#include "lanes.hpp"  // (before the templated formulas: the vector overloads)

#include <cmath>
#include <cstdint>
#include <cstring>

namespace egg {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 6.28318530717958647692;

// std::fmax / std::hypot are library calls (NaN and overflow care that the
// validated inputs do not need); these inline to one or two instructions.
inline double max2(double a, double b) { return a > b ? a : b; }
inline double min2(double a, double b) { return a < b ? a : b; }
inline double norm2(double x, double y) { return std::sqrt(x * x + y * y); }

// The few operations the hot formulas need beyond arithmetic, for double
// here and for the lock-step vectors (lanes.hpp): the formulas are written
// once, as templates, for both.
inline double select(bool m, double a, double b) { return m ? a : b; }
inline double sqrt_of(double x) { return std::sqrt(x); }
inline double abs_of(double x) { return std::fabs(x); }
inline double copysign_of(double magnitude, double sign) { return std::copysign(magnitude, sign); }
inline bool all_of(bool m, bool n) { return m && n; }
inline bool any_of(bool m, bool n) { return m || n; }

// Point of the boundary x = a cos t, y = b sin t / sqrt(1 + K cos t) and its
// first two derivatives in t, at (c, s) = (cos t, sin t).
template <class T>
struct CurvePointT {
    T x, y, dx, dy, ddx, ddy;
};
using CurvePoint = CurvePointT<double>;

// y of the egg's boundary for b = `scale`, u = scale sin t / sqrt(D), and its
// first two derivatives in t (docs/definitions.md: y' = b N / D^3/2), for K, q = 1 - K,
// e = 1 + cos t given separately: callers that know t take e from the half
// angle, which keeps D = q + K e accurate at the blunt end as K -> 1.  The
// one place these formulas live (the boundary, the Newton evaluation).
template <class T>
struct HalfWidthT {
    T u, u1, u2;
};
using HalfWidth = HalfWidthT<double>;

template <class T, class Scale>
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
inline HalfWidthT<T> egg_half_width(T K, T q, T c, T s, T e, Scale scale) {
    // On the curve D >= 1 - K; the clamp keeps a (c, s) that rounding moved
    // off the unit circle from reaching sqrt of a negative number.
    const T D = max2(q + K * e, q);
    const T rs = 1.0 / sqrt_of(D);  // D^-1/2
    const T rD = rs * rs;           // D^-1
    const T N = q * c + 0.5 * K * e * e;  // = c + (K/2)(1 + c^2), no cancellation
    return HalfWidthT<T>{scale * s * rs, scale * N * rs * rD, scale * s * (1.5 * K * N - D * D) * rs * rD * rD};
}

// The egg's boundary point and its derivatives, e = 1 + cos t as above,
// for a, b, K and q = 1 - K given (also a lane's: the depth's lock-step).
template <class T>
inline CurvePointT<T> egg_curve_point_of(T a, T b, T K, T q, T c, T s, T e) {
    const HalfWidthT<T> h = egg_half_width(K, q, c, s, e, b);
    CurvePointT<T> p;
    p.x = a * c;
    p.dx = -a * s;
    p.ddx = -p.x;
    p.y = h.u;
    p.dy = h.u1;
    p.ddy = h.u2;
    return p;
}
inline CurvePoint egg_curve_point(const egg_shape &sh, double c, double s, double e) {
    return egg_curve_point_of(sh.a, sh.b, sh.K, 1.0 - sh.K, c, s, e);
}

// IsEgg = false compiles the ellipse (K = 0) without the sqrt and divisions.
template <bool IsEgg>
inline CurvePoint curve_point(const egg_shape &sh, double c, double s) {
    if (IsEgg) return egg_curve_point(sh, c, s, 1.0 + c);
    CurvePoint p;
    p.x = sh.a * c;
    p.dx = -sh.a * s;
    p.ddx = -p.x;
    p.y = sh.b * s;
    p.dy = sh.b * c;
    p.ddy = -p.y;
    return p;
}

inline CurvePoint curve_point(const egg_shape &sh, double c, double s) {
    return sh.kind == EGG_KIND_EGG ? curve_point<true>(sh, c, s) : curve_point<false>(sh, c, s);
}

// Radius of curvature of the boundary at a point, and at (c, s).
inline double curvature_radius(const CurvePoint &p) {
    const double v2 = p.dx * p.dx + p.dy * p.dy;
    return v2 * std::sqrt(v2) / std::fabs(p.dx * p.ddy - p.dy * p.ddx);
}
inline double curvature_radius(const egg_shape &S, double c, double s) { return curvature_radius(curve_point(S, c, s)); }

// A floor under the boundary's radius of curvature (docs/definitions.md,
// "Curvature floor"): egg_shape_init's rcurv_min.
inline double curvature_radius_floor(const egg_shape &S) { return S.rcurv_min; }

// A ceiling over it: that egg's largest radius is the blunt tip's, 1 / (1 -
// K) (tests/test_internals.cpp), and the stretch multiplies a radius by at
// most max(a, b)^3 / (a b).  Exact for an ellipse.
inline double curvature_radius_ceiling(const egg_shape &S) {
    const double lo = min2(S.a, S.b), hi = max2(S.a, S.b);
    return hi * (hi / lo) / (1.0 - S.K);
}

// Clamped potential x^2/a^2 + (y^2/b^2) max(1 + kx, 0) - 1 (docs/definitions.md): equal
// to f wherever a contact can be, >= 1/K^2 - 1 > 0 in the ghost zones.
inline double potential(const egg_shape &sh, double x, double y) {
    const double L = max2(1.0 + sh.K_over_a * x, 0.0);
    return x * x * sh.inv_a2 + y * y * sh.inv_b2 * L - 1.0;
}

// Fingerprint of the fields egg_shape_init sets; a shape whose check does not
// match was not made (or was changed after being made) by egg_shape_init.
// The inputs and the two fields the pre-check and poses rest on, mixed by
// independent multiplications (cheap on every query: inline), folded to 32
// bits.
inline std::uint64_t bits_of(double x) {
    std::uint64_t u;
    std::memcpy(&u, &x, sizeof u);
    return u;
}
inline unsigned int shape_fingerprint(const egg_shape &sh) {
    const std::uint64_t h = bits_of(sh.a) * 0x9e3779b97f4a7c15ull ^ bits_of(sh.b) * 0xc2b2ae3d27d4eb4full ^
                            bits_of(sh.K) * 0x165667b19e3779f9ull ^ bits_of(sh.xc) * 0xd6e8feb86659fd93ull ^
                            bits_of(sh.rcheck) * 0xff51afd7ed558ccdull ^ bits_of(sh.rcurv_min) * 0xc4ceb9fe1a85ec53ull ^
                            static_cast<std::uint64_t>(sh.kind);
    return static_cast<unsigned int>(h >> 32) ^ static_cast<unsigned int>(h) ^ 0x2545f491u;
}

inline bool shape_valid(const egg_shape *sh) {
    return sh != nullptr && sh->check == shape_fingerprint(*sh);
}

// The mass centre's local abscissa xc, in closed form (metrics.cpp).
double mass_centre(double a, double K);

// Largest distance from the mass centre to the boundary.
double bounding_radius(const egg_shape &sh);

// The egg's smallest radius of curvature, from `samples` samples of the
// boundary and golden sections of `iterations` steps (metrics.cpp).
double min_curvature_radius(const egg_shape &sh, int samples, int iterations);

// The paper's widest point: xm = -K a / (1 + sqrt(1 - K^2)) (no cancellation
// at small K) and bmax = b sqrt(2 / (1 + sqrt(1 - K^2))) (docs/definitions.md).
inline double widest_x(double a, double K) { return -K * a / (1.0 + std::sqrt((1.0 - K) * (1.0 + K))); }
inline double widest_halfwidth(double b, double K) {
    return b * std::sqrt(2.0 / (1.0 + std::sqrt((1.0 - K) * (1.0 + K))));
}

int fill_shape(egg_shape *sh, double a, double b, double K);
int fill_metrics(const egg_shape &sh, egg_metrics *m);

}  // namespace egg
