// Shape metrics and the extents egg_shape_init needs, by closed forms and
// short searches (docs/definitions.md, "Metrics"): run once per shape, so at
// particle speed for polydisperse scenes, with no table or cache (reentrant).
//
//   mass properties   three Gauss hypergeometric functions of K^2
//   perimeter         adaptive 8-point Gauss on the pointed half in t and
//                     on the blunt half in a variable that opens the flat face
//   bounding radius,  the distance from an axis point to the boundary, whose
//   inscribed circle  shape in u = 1 + cos t is known (concave, then convex)
//   curvature radius  sampled in the same two variables, refined by golden section
#include "geometry.hpp"

#include <cmath>

namespace egg {
namespace {

constexpr double kSqrt2 = 1.41421356237309504880;
constexpr double kLn2 = 0.69314718055994530942;

// psi(x) + Euler's gamma for x a positive multiple of 1/4 that is not a half
// integer: psi(1) = -gamma, psi(1/4) = -gamma - pi/2 - 3 ln 2,
// psi(3/4) = -gamma + pi/2 - 3 ln 2, and psi(x + 1) = psi(x) + 1/x.
double digamma_shifted(double x) {
    double y = x - std::floor(x), v;
    if (y == 0.0) { y = 1.0; v = 0.0; }
    else if (y == 0.25) v = -0.5 * kPi - 3.0 * kLn2;
    else v = 0.5 * kPi - 3.0 * kLn2;  // y = 3/4
    for (; y < x; y += 1.0) v += 1.0 / y;
    return v;
}

// F(a, b; a + b + m; z), m = 1 or 2, for 0 <= z < 1, w = 1 - z given
// separately (exact as K -> 1).  For z <= 1/2 its Taylor series (positive
// terms); above, the degenerate z -> 1 - z transformation (Abramowitz and
// Stegun 15.3.11), a series in w with logarithmic terms, all of one sign:
//   F = c1 sum_{n<m} (a)_n (b)_n / (n! (1-m)_n) w^n
//       - (-w)^m c2 sum_n (a+m)_n (b+m)_n / (n! (n+m)!) w^n
//               [ln w - psi(n+1) - psi(n+m+1) + psi(a+n+m) + psi(b+n+m)],
//   c1 = G(m) G(a+b+m) / (G(a+m) G(b+m)),  c2 = G(a+b+m) / (G(a) G(b)).
// Both series converge at least as fast as 2^-n: at most about 60 terms.
struct Hypergeometric {
    double a, b;
    int m;
    double c1, c2;
};

double hyp2f1(const Hypergeometric &h, double z, double w, double log_w) {
    const double a = h.a, b = h.b, c = a + b + h.m;
    if (z <= 0.5) {
        double term = 1.0, sum = 1.0;
        for (int n = 0; n < 200 && term > 1e-17 * sum; ++n) {
            term *= (a + n) * (b + n) / ((c + n) * (n + 1)) * z;
            sum += term;
        }
        return sum;
    }
    const int m = h.m;
    double psi = -digamma_shifted(m + 1.0) + digamma_shifted(a + m) + digamma_shifted(b + m);  // (psi(1) + gamma = 0)
    double coef = m == 1 ? 1.0 : 0.5;                                                          // 1 / m!
    double sum = coef * (log_w + psi);
    for (int n = 0; n < 200; ++n) {
        psi += 1.0 / (a + n + m) + 1.0 / (b + n + m) - 1.0 / (n + 1) - 1.0 / (n + m + 1);
        coef *= (a + m + n) * (b + m + n) / ((n + 1.0) * (n + m + 1.0)) * w;
        const double term = coef * (log_w + psi);
        sum += term;
        if (std::fabs(term) <= 1e-17 * std::fabs(sum)) break;
    }
    const double finite = m == 1 ? 1.0 : 1.0 - a * b * w;
    return h.c1 * finite - (m == 1 ? -w : w * w) * h.c2 * sum;
}

// The three functions the mass properties need, with their Gamma factors
// from G(1/4) G(3/4) = pi sqrt 2 and G(x + 1) = x G(x):
//   area  = pi a b F(1/4, 3/4; 2; K^2)
//   int y^2 dA = (pi/4) a b^3 F(3/4, 5/4; 3; K^2)
//   int x^2 dA = a^3 b (pi F(1/4, 3/4; 2; K^2) - (3 pi/4) F(1/4, 3/4; 3; K^2))
//   int x dA = -(pi/8) K a^2 b F(3/4, 5/4; 3; K^2)
// (each the integral over the strips x = a cos t expanded in powers of K cos t).
constexpr Hypergeometric kArea{0.25, 0.75, 1, 16.0 / (3.0 * kPi * kSqrt2), 1.0 / (kPi * kSqrt2)};
constexpr Hypergeometric kMoment{0.75, 1.25, 1, 128.0 / (15.0 * kPi * kSqrt2), 8.0 / (kPi * kSqrt2)};
constexpr Hypergeometric kSecond{0.25, 0.75, 2, 512.0 / (105.0 * kPi * kSqrt2), 2.0 / (kPi * kSqrt2)};

// ---- the boundary in two variables ----------------------------------------

// The blunt half t in [pi/2, pi] by xi >= 0: sin((pi - t)/2) = sigma sinh xi,
// sigma = sqrt(q / 2K).  There 1 + K cos t = q cosh^2 xi, so the flat face's
// rounded corners (about sqrt(q) wide in t as K -> 1) spread over xi ~ 1.
struct BluntMap {
    double sigma, xi_max;  // xi_max: t = pi/2
};

BluntMap blunt_map(double K) {
    // (two roots, not the root of the quotient: q / 2K overflows for a
    // subnormal K, where sigma itself is only ~1e160)
    const double sigma = std::sqrt(1.0 - K) / std::sqrt(2.0 * K);
    return BluntMap{sigma, std::asinh(std::sqrt(0.5) / sigma)};
}

// (cos t, sin t, 1 + cos t) at xi, and dt/dxi's magnitude.
struct BluntPoint {
    double c, s, e, jacobian;
};

// sinh and cosh for xi >= 0, to a few roundings: below 1/2 the Taylor
// series of sinh (8 terms; the next is below 3e-18 of it), where
// (e^xi - e^-xi)/2 would cancel; above, from one exp.
void sinh_cosh(double xi, double *sh, double *ch) {
    if (xi < 0.5) {
        const double x2 = xi * xi;
        *sh = xi + xi * x2 * (1.0 / 6 + x2 * (1.0 / 120 + x2 * (1.0 / 5040 + x2 * (1.0 / 362880 +
              x2 * (1.0 / 39916800 + x2 * (1.0 / 6227020800.0 + x2 * (1.0 / 1307674368000.0)))))));
        *ch = std::sqrt(1.0 + *sh * *sh);
        return;
    }
    const double e = std::exp(xi), r = 1.0 / e;
    *sh = 0.5 * (e - r);
    *ch = 0.5 * (e + r);
}

BluntPoint blunt_point(const BluntMap &m, double xi) {
    double sh, ch;
    sinh_cosh(xi, &sh, &ch);
    const double r = m.sigma * sh, cr = std::sqrt((1.0 - r) * (1.0 + r));  // sin, cos of (pi - t)/2
    return BluntPoint{(r - cr) * (r + cr), 2.0 * r * cr, 2.0 * r * r, 2.0 * m.sigma * ch / cr};
}

// The pointed half by t itself, from the half angle: one sine and cosine,
// and 1 + cos t = 2 cos^2(t/2) exact near the blunt end.
CurvePoint pointed_curve(const egg_shape &sh, double t) {
    const double sh2 = std::sin(0.5 * t), ch2 = std::cos(0.5 * t);
    return egg_curve_point(sh, (ch2 - sh2) * (ch2 + sh2), 2.0 * sh2 * ch2, 2.0 * ch2 * ch2);
}

// ---- quadrature ------------------------------------------------------------

// 8-point Gauss-Legendre on [lo, hi] (nodes +-x, weights w).
template <class F>
double gauss8(F f, double lo, double hi) {
    static constexpr double x[4] = {0.183434642495649804939, 0.525532409916328985818, 0.796666477413626739592,
                                    0.960289856497536231684};
    static constexpr double w[4] = {0.362683783378361982965, 0.313706645877887287338, 0.222381034453374470544,
                                    0.101228536290376259153};
    const double h = 0.5 * (hi - lo), mid = 0.5 * (hi + lo);
    double sum = 0.0;
    for (int i = 0; i < 4; ++i) sum += w[i] * (f(mid - h * x[i]) + f(mid + h * x[i]));
    return sum * h;
}

// Adaptive: a panel is split until its two halves agree with it to the
// absolute tolerance (the halves' own error is far smaller: on the
// perimeter, 6e-16 relative at the worst of K to 1 - 1e-12 and a/b 1/20..20).
// Depth-first on a fixed stack: no heap.  The depth and the number of
// splits are bounded, so that absurd shapes (a/b = 1e100) still end soon.
template <class F>
double integrate(F f, double lo, double hi, double tol) {
    struct Panel {
        double lo, hi, value;
        int depth;
    };
    constexpr int kMaxDepth = 50, kMaxSplits = 2000;
    Panel stack[kMaxDepth + 2];
    int n = 0, splits = 0;
    stack[n++] = Panel{lo, hi, gauss8(f, lo, hi), 0};
    double total = 0.0;
    while (n > 0) {
        const Panel p = stack[--n];
        const double mid = 0.5 * (p.lo + p.hi), left = gauss8(f, p.lo, mid), right = gauss8(f, mid, p.hi);
        if (std::fabs(left + right - p.value) <= tol || p.depth == kMaxDepth || ++splits > kMaxSplits) {
            total += left + right;
        } else {
            stack[n++] = Panel{mid, p.hi, right, p.depth + 1};
            stack[n++] = Panel{p.lo, mid, left, p.depth + 1};
        }
    }
    return total;
}

double perimeter(const egg_shape &sh) {
    const double tol = 3e-14 * (sh.a + sh.b);
    auto speed = [&](const CurvePoint &p) { return std::sqrt(p.dx * p.dx + p.dy * p.dy); };
    const double pointed = integrate([&](double t) { return speed(pointed_curve(sh, t)); }, 0.0, 0.5 * kPi, tol);
    if (sh.kind != EGG_KIND_EGG) return 4.0 * pointed;  // symmetric about x = 0
    const BluntMap m = blunt_map(sh.K);
    const double blunt = integrate(
        [&](double xi) {
            const BluntPoint b = blunt_point(m, xi);
            return speed(egg_curve_point(sh, b.c, b.s, b.e)) * b.jacobian;
        },
        0.0, m.xi_max, tol);
    return 2.0 * (pointed + blunt);
}

// ---- searches ---------------------------------------------------------------

// Golden-section search for a minimum of f on [lo, hi].
template <class F>
double golden_min(F f, double lo, double hi, int iters) {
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
    return min2(f1, f2);
}

// Root of g on [lo, hi], where g(lo) and g(hi) differ in sign (g returns
// its value and derivative): Newton from x, bisection whenever a step would
// leave the bracket, until a step is below 1e-10 of x (relative, so also for
// roots near 0).  The callers want the value of a function whose slope g is,
// at that point, zero: its error is of the order of the step squared.
struct ValueSlope {
    double v, d;
};

template <class G>
double bracketed_root(G g, double lo, double hi, double x) {
    const bool rising = g(hi).v > 0.0;
    for (int i = 0; i < 200; ++i) {
        const ValueSlope y = g(x);
        if (y.v == 0.0) return x;
        if ((y.v > 0.0) == rising) hi = x; else lo = x;
        double next = x - y.v / y.d;
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        if (std::fabs(next - x) <= 1e-10 * std::fabs(x) || next == lo || next == hi) return next;
        x = next;
    }
    return x;
}

// Squared distance from the axis point (x0, 0) to the boundary point at
// u = 1 + cos t in [0, 2] (u = 0 the blunt end, 2 the pointed end):
//   F(u) = (a (u - 1) - x0)^2 + b^2 u (2 - u) / (q + K u),
//   F'(u) = 2a (a (u - 1) - x0) + b^2 (2q (1 - u) - K u^2) / (q + K u)^2,
//   F''(u) = 2a^2 - 2 b^2 q (1 + K) / (q + K u)^3,
// every term free of cancellation as u -> 0 and K -> 1.  F'' rises with u,
// so F is concave on [0, u*] and convex on [u*, 2], F''(u*) = 0: a largest
// distance lies at u = 2 or at the concave part's one maximum, a smallest at
// u = 0 or at the convex part's one minimum.
struct AxisDistance {
    double a, b, K, q, x0;
    double operator()(double u) const {
        const double dx = a * (u - 1.0) - x0;
        return dx * dx + b * b * u * (2.0 - u) / (q + K * u);
    }
    ValueSlope slope(double u) const {
        const double D = q + K * u, dx = a * (u - 1.0) - x0;
        return ValueSlope{2.0 * a * dx + b * b * (2.0 * q * (1.0 - u) - K * u * u) / (D * D),
                          2.0 * a * a - 2.0 * b * b * q * (1.0 + K) / (D * D * D)};
    }
    double inflection() const {  // u*, clamped to [0, 2]
        const double u = (std::cbrt((b / a) * (b / a) * q * (1.0 + K)) - q) / K;
        return u < 0.0 ? 0.0 : (u > 2.0 ? 2.0 : u);
    }
    // Extremum of F on [lo, hi], where F' changes sign once (a root of F'),
    // else the better end; `largest` chooses maximum or minimum.
    double extremum(double lo, double hi, bool largest, double *u_at) const {
        const ValueSlope slo = slope(lo), shi = slope(hi);
        double u;
        if (largest ? slo.v <= 0.0 : slo.v >= 0.0) u = lo;
        else if (largest ? shi.v >= 0.0 : shi.v <= 0.0) u = hi;
        else {
            const double guess = u_at && *u_at > lo && *u_at < hi ? *u_at : 0.5 * (lo + hi);
            u = bracketed_root([&](double v) { return slope(v); }, lo, hi, guess);
        }
        if (u_at) *u_at = u;
        return (*this)(u);
    }
};

AxisDistance axis_distance(const egg_shape &sh, double x0) {
    return AxisDistance{sh.a, sh.b, sh.K, 1.0 - sh.K, x0};
}

// Largest inscribed circle: centred on the axis (symmetry), at the x0 that
// maximises the distance to the boundary, which is concave in x0 (the least
// distance to the tangent lines of a convex curve); the inner minimum starts
// from the previous one.
double inscribed_radius(const egg_shape &sh) {
    double u_last = -1.0;
    auto neg_dist2 = [&](double x0) {
        const AxisDistance d = axis_distance(sh, x0);
        const double us = d.inflection();
        const double convex = d.extremum(us, 2.0, false, &u_last);
        return -min2(d(0.0), convex);
    };
    return std::sqrt(-golden_min(neg_dist2, -sh.a, sh.a, 60));
}

// K^2, 1 - K^2 and its logarithm, each to full precision as K -> 1.
struct Argument {
    double z, w, log_w;
};
Argument argument(double K) { return Argument{K * K, (1.0 - K) * (1.0 + K), std::log1p(-K) + std::log1p(K)}; }

}  // namespace

// Smallest radius of curvature: the boundary sampled by s in [0, 2]
// (t = s pi/2 on the pointed half, xi = (2 - s) xi_max on the blunt half,
// so the flat face's corners are sampled at every K), every sampled local
// minimum (ends included) refined by golden section.
double min_curvature_radius(const egg_shape &sh, int samples, int iterations) {
    const BluntMap m = blunt_map(sh.K);
    auto rho = [&](double s) {
        if (s <= 1.0) return curvature_radius(pointed_curve(sh, 0.5 * kPi * s));
        const BluntPoint b = blunt_point(m, (2.0 - s) * m.xi_max);
        return curvature_radius(egg_curve_point(sh, b.c, b.s, b.e));
    };
    const double h = 2.0 / samples;
    double best = rho(0.0), f2 = best, f1 = rho(h);  // f2 = rho(s_{i-2}), f1 = rho(s_{i-1})
    if (f2 <= f1) best = min2(best, golden_min(rho, 0.0, h, iterations));
    for (int i = 2; i <= samples; ++i) {
        const double f0 = rho(i * h);
        if (f1 <= f2 && f1 <= f0) best = min2(best, golden_min(rho, (i - 2) * h, i * h, iterations));
        best = min2(best, f0);
        f2 = f1;
        f1 = f0;
    }
    if (f1 <= f2) best = min2(best, golden_min(rho, 2.0 - h, 2.0, iterations));
    return best;
}

double mass_centre(double a, double K) {
    if (K == 0.0) return 0.0;
    const Argument g = argument(K);
    return -0.125 * K * a * hyp2f1(kMoment, g.z, g.w, g.log_w) / hyp2f1(kArea, g.z, g.w, g.log_w);
}

namespace {

// Area and polar moment about the mass centre, in closed form.
struct MassIntegrals {
    double area, J;
};

MassIntegrals mass_integrals(double a, double b, double K) {
    MassIntegrals r;
    if (K == 0.0) {
        r.area = kPi * a * b;
        r.J = 0.25 * r.area * (a * a + b * b);
        return r;
    }
    const Argument g = argument(K);
    const double f_area = hyp2f1(kArea, g.z, g.w, g.log_w), f_moment = hyp2f1(kMoment, g.z, g.w, g.log_w);
    const double f_second = hyp2f1(kSecond, g.z, g.w, g.log_w);
    const double area = kPi * f_area, xc = -0.125 * K * f_moment / f_area;  // in units of a and b
    const double ix = kPi * (f_area - 0.75 * f_second), iy = 0.25 * kPi * f_moment;
    r.area = a * b * area;
    r.J = a * b * (a * a * (ix - area * xc * xc) + b * b * iy);
    return r;
}

}  // namespace

double bounding_radius(const egg_shape &sh) {
    if (sh.kind != EGG_KIND_EGG) return max2(sh.a, sh.b);
    const AxisDistance d = axis_distance(sh, sh.xc);
    const double us = d.inflection();
    const double tip = d(2.0), side = us > 0.0 ? d.extremum(0.0, us, true, nullptr) : d(0.0);
    return std::sqrt(max2(tip, side));
}

int fill_metrics(const egg_shape &sh, egg_metrics *m) {
    const MassIntegrals mi = mass_integrals(sh.a, sh.b, sh.K);
    egg_metrics r{};
    r.area = mi.area;
    r.xc = sh.xc;
    r.J = mi.J;
    r.perimeter = perimeter(sh);
    r.sphericity = 4.0 * kPi * r.area / (r.perimeter * r.perimeter);
    if (sh.kind == EGG_KIND_CIRCLE) {
        r.roundness = 1.0;
    } else if (sh.kind == EGG_KIND_ELLIPSE) {
        // smallest curvature radius min(a,b)^2/max(a,b), inscribed radius min(a,b)
        r.roundness = min2(sh.a, sh.b) / max2(sh.a, sh.b);
    } else {
        r.roundness = min_curvature_radius(sh, 128, 40) / inscribed_radius(sh);
    }
    r.bmax = widest_halfwidth(sh.b, sh.K);
    r.xm = widest_x(sh.a, sh.K);
    r.rbound = sh.rbound;
    *m = r;
    return EGG_OK;
}

}  // namespace egg
