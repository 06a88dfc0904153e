// Shape set-up and shape metrics (run once per shape, not per query).
#include "geometry.hpp"

#include <cstdint>
#include <cstring>

namespace egg {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Boundary at parameter t, with 1 + cos t from the half angle (see
// egg_curve_point): full relative accuracy at the blunt end as K -> 1.
CurvePoint curve_at(const egg_shape &sh, double t) {
    const double ch = std::cos(0.5 * t);
    return egg_curve_point(sh, std::cos(t), std::sin(t), 2.0 * ch * ch);
}

// Golden-section search for a minimum of f on [lo, hi].
template <class F>
double golden_min(F f, double lo, double hi, int iters, double *argmin) {
    const double r = 0.61803398874989484820;
    double x1 = hi - r * (hi - lo), x2 = lo + r * (hi - lo);
    double f1 = f(x1), f2 = f(x2);
    for (int i = 0; i < iters; ++i) {
        if (f1 <= f2) {
            hi = x2; x2 = x1; f2 = f1;
            x1 = hi - r * (hi - lo); f1 = f(x1);
        } else {
            lo = x1; x1 = x2; f1 = f2;
            x2 = lo + r * (hi - lo); f2 = f(x2);
        }
    }
    if (argmin) *argmin = f1 <= f2 ? x1 : x2;
    return f1 <= f2 ? f1 : f2;
}

// Global minimum of f on [lo, hi]: M + 1 samples, and every sampled local
// minimum (ends included) refined by golden section, so that two minima that
// nearly tie are both resolved (the inscribed circle touches at two or three
// points at once).
template <class F>
double sampled_min(F f, double lo, double hi, int M) {
    const double h = (hi - lo) / M;
    double best = f(lo), f2 = best, f1 = f(lo + h);  // f2 = f(t_{i-2}), f1 = f(t_{i-1})
    if (f2 <= f1) best = golden_min(f, lo, lo + h, 64, nullptr);
    for (int i = 2; i <= M; ++i) {
        const double f0 = f(lo + i * h);
        if (f1 <= f2 && f1 <= f0) best = std::fmin(best, golden_min(f, lo + (i - 2) * h, lo + i * h, 64, nullptr));
        best = std::fmin(best, f0);
        f2 = f1;
        f1 = f0;
    }
    if (f1 <= f2) best = std::fmin(best, golden_min(f, hi - h, hi, 64, nullptr));
    return best;
}

// Samples for the sampled searches over t in [0, pi] (the egg is symmetric
// about its axis); fine enough for the flat blunt face at K = 0.9999, whose
// rounded corners span about sqrt(2 (1 - K)) = 0.014 rad.
constexpr int kSamples = 4096;

double min_curvature_radius(const egg_shape &sh) {
    auto rho = [&](double t) {
        const CurvePoint p = curve_at(sh, t);
        const double sp2 = p.dx * p.dx + p.dy * p.dy;
        return sp2 * std::sqrt(sp2) / std::fabs(p.dx * p.ddy - p.dy * p.ddx);
    };
    return sampled_min(rho, 0.0, kPi, kSamples);
}

// Largest inscribed circle: by symmetry its centre is on the axis, and the
// distance to the boundary is concave along the axis, so a golden search over
// the centre abscissa with an inner global search over t finds it.
double inscribed_radius(const egg_shape &sh) {
    auto dist2 = [&](double x0) {
        auto d2 = [&](double t) {
            const CurvePoint p = curve_at(sh, t);
            return (p.x - x0) * (p.x - x0) + p.y * p.y;
        };
        return -sampled_min(d2, 0.0, kPi, 1024);  // maximise via minimising
    };
    const double v = golden_min(dist2, -sh.a, sh.a, 90, nullptr);
    return std::sqrt(-v);
}

// Trapezoidal rule on [0, L] for integrands that are even about both ends
// (so periodic with period 2L: the rule converges geometrically), doubling
// the nodes until two successive values agree to 1e-14.
template <int NQ, class F>
void trapezoid(F integrand, double out[NQ], double L) {
    double sum[NQ], prev[NQ], v[NQ];
    integrand(0.0, v);
    for (int q = 0; q < NQ; ++q) sum[q] = 0.5 * v[q];
    integrand(L, v);
    for (int q = 0; q < NQ; ++q) sum[q] += 0.5 * v[q];
    for (int q = 0; q < NQ; ++q) prev[q] = sum[q] * L;
    for (int n = 1; n <= (1 << 22); n *= 2) {
        const double h = L / n;  // add the midpoints of the n current intervals
        for (int i = 0; i < n; ++i) {
            integrand((i + 0.5) * h, v);
            for (int q = 0; q < NQ; ++q) sum[q] += v[q];
        }
        bool settled = n >= 16;
        for (int q = 0; q < NQ; ++q) {
            const double cur = sum[q] * (0.5 * h);
            if (std::fabs(cur - prev[q]) > 1e-14 * std::fabs(cur)) settled = false;
            prev[q] = cur;
        }
        if (settled) break;
    }
    for (int q = 0; q < NQ; ++q) out[q] = prev[q];
}

std::uint64_t bits(double x) {
    std::uint64_t u;
    std::memcpy(&u, &x, sizeof u);
    return u;
}

}  // namespace

MassIntegrals mass_integrals(double a, double b, double K) {
    MassIntegrals m;
    if (K == 0.0) {
        m.area = kPi * a * b;
        m.xc = 0.0;
        m.J = 0.25 * m.area * (a * a + b * b);
        return m;
    }
    // Strips across the axis, x = a cos t, half-width b sin t / sqrt(D): every
    // integrand is positive, so nothing cancels.  In units of a and b:
    //   A = 2 int_0^pi s^2 D^-1/2,  int x^2 dA = 2 int_0^pi c^2 s^2 D^-1/2,
    //   int y^2 dA = (2/3) int_0^pi s^4 D^-3/2,
    // and the first moment pairs the strips at +x and -x, whose half-widths
    // differ by 1/sqrt(1 + Kc) - 1/sqrt(1 - Kc) = -2Kc / ((sqrt(1-Kc) +
    // sqrt(1+Kc)) sqrt(1 - K^2 c^2)): int x dA = -4K int_0^pi/2 c^2 s^2 / (...),
    // exact to the last bits even at K = 1e-12 (where xc ~ -K a / 8).
    const double q = 1.0 - K;
    double I[3], F[1];
    trapezoid<3>(
        [&](double t, double *v) {
            const double c = std::cos(t), s = std::sin(t), ch = std::cos(0.5 * t);
            const double D = q + K * 2.0 * ch * ch;  // 1 + K cos t, exact near t = pi
            const double rs = 1.0 / std::sqrt(D), s2 = s * s;
            v[0] = s2 * rs;
            v[1] = c * c * s2 * rs;
            v[2] = s2 * s2 * rs / D;
        },
        I, kPi);
    trapezoid<1>(
        [&](double t, double *v) {
            const double c = std::cos(t), s = std::sin(t), sh = std::sin(0.5 * t);
            const double lo = q + K * 2.0 * sh * sh, hi = 1.0 + K * c;  // 1 -/+ K cos t
            v[0] = c * c * s * s / ((std::sqrt(lo) + std::sqrt(hi)) * std::sqrt(lo * hi));
        },
        F, 0.5 * kPi);
    const double area = 2.0 * I[0], mx = -4.0 * K * F[0];
    const double xc = mx / area;  // in units of a
    m.area = a * b * area;
    m.xc = a * xc;
    m.J = a * b * (a * a * (2.0 * I[1] - area * xc * xc) + b * b * (2.0 / 3.0) * I[2]);
    return m;
}

double bounding_radius(const egg_shape &sh) {
    if (sh.kind != EGG_KIND_EGG) return std::fmax(sh.a, sh.b);
    auto neg_d2 = [&](double t) {
        const CurvePoint p = curve_at(sh, t);
        return -((p.x - sh.xc) * (p.x - sh.xc) + p.y * p.y);
    };
    return std::sqrt(-sampled_min(neg_d2, 0.0, kPi, kSamples));
}

unsigned int shape_fingerprint(const egg_shape &sh) {
    // The inputs and the two fields the pre-check and poses rest on, mixed by
    // independent multiplications (cheap on every query), folded to 32 bits.
    const std::uint64_t h = bits(sh.a) * 0x9e3779b97f4a7c15ull ^ bits(sh.b) * 0xc2b2ae3d27d4eb4full ^
                            bits(sh.K) * 0x165667b19e3779f9ull ^ bits(sh.xc) * 0xd6e8feb86659fd93ull ^
                            bits(sh.rcheck) * 0xff51afd7ed558ccdull ^ static_cast<std::uint64_t>(sh.kind);
    return static_cast<unsigned int>(h >> 32) ^ static_cast<unsigned int>(h) ^ 0x2545f491u;
}

int fill_shape(egg_shape *sh, double a, double b, double K) {
    // !(x >= lo) also catches NaN.
    if (!(a >= 1e-50 && a <= 1e50) || !(b >= 1e-50 && b <= 1e50) || !(K >= 0.0 && K < 1.0))
        return EGG_EINVAL;
    egg_shape s{};
    s.a = a;
    s.b = b;
    s.K = K;
    s.kind = K > 0.0 ? EGG_KIND_EGG : (a == b ? EGG_KIND_CIRCLE : EGG_KIND_ELLIPSE);
    s.K_over_a = K / a;
    s.inv_a2 = 1.0 / (a * a);
    s.inv_b2 = 1.0 / (b * b);
    s.aspect = a > b ? a / b : b / a;
    s.xc = s.kind == EGG_KIND_EGG ? mass_integrals(a, b, K).xc : 0.0;
    s.rbound = bounding_radius(s);
    const double bm = widest_halfwidth(b, K);
    s.rmax = std::hypot(a - s.xc, bm);  // the corner of [-a, a] x [-bmax, bmax] farthest from the mass centre
    // Two such radii sum to at least (r1 + r2)(1 + 5e-13): the pre-check's
    // margin for the rounding of the distance and the radii.
    s.rcheck = s.rbound * (1.0 + 5e-13);
    s.check = shape_fingerprint(s);
    *sh = s;
    return EGG_OK;
}

int fill_metrics(const egg_shape &sh, egg_metrics *m) {
    const MassIntegrals mi = mass_integrals(sh.a, sh.b, sh.K);
    egg_metrics r{};
    r.area = mi.area;
    r.xc = sh.xc;
    r.J = mi.J;
    double P[1];
    trapezoid<1>(
        [&](double t, double *v) {
            const CurvePoint p = curve_at(sh, t);
            v[0] = std::hypot(p.dx, p.dy);
        },
        P, kPi);
    r.perimeter = 2.0 * P[0];
    r.sphericity = 4.0 * kPi * r.area / (r.perimeter * r.perimeter);
    if (sh.kind == EGG_KIND_CIRCLE) {
        r.roundness = 1.0;
    } else if (sh.kind == EGG_KIND_ELLIPSE) {
        // smallest curvature radius min(a,b)^2/max(a,b), inscribed radius min(a,b)
        r.roundness = std::fmin(sh.a, sh.b) / std::fmax(sh.a, sh.b);
    } else {
        r.roundness = min_curvature_radius(sh) / inscribed_radius(sh);
    }
    r.bmax = widest_halfwidth(sh.b, sh.K);
    r.xm = widest_x(sh.a, sh.K);
    r.rbound = sh.rbound;
    *m = r;
    return EGG_OK;
}

}  // namespace egg
