// Shape set-up: validation, the derived fields and their fingerprint (the
// metrics and extents it uses are in metrics.cpp).
#include "geometry.hpp"

namespace egg {

constexpr int kCurvatureSamples = 16, kCurvatureIterations = 30;

int fill_shape(egg_shape *sh, double a, double b, double K) {
    // !(x >= lo) also catches NaN.  The range (README, "The range"): what a
    // scene can need; no query carries a special case for shapes beyond it.
    if (!(a >= 1e-50 && a <= 1e50) || !(b >= 1e-50 && b <= 1e50) || !(K >= 0.0 && K <= EGG_MAX_K))
        return EGG_EINVAL;
    const double aspect = a > b ? a / b : b / a;
    if (!(aspect <= EGG_MAX_ASPECT)) return EGG_EINVAL;
    egg_shape s{};
    s.a = a;
    s.b = b;
    s.K = K;
    s.kind = K > 0.0 ? EGG_KIND_EGG : (a == b ? EGG_KIND_CIRCLE : EGG_KIND_ELLIPSE);
    s.K_over_a = K / a;
    s.inv_a2 = 1.0 / (a * a);
    s.inv_b2 = 1.0 / (b * b);
    s.aspect = aspect;
    s.xc = s.kind == EGG_KIND_EGG ? mass_centre(a, K) : 0.0;
    s.rbound = bounding_radius(s);
    const double bm = widest_halfwidth(b, K);
    s.rmax = std::hypot(a - s.xc, bm);  // the corner of [-a, a] x [-bmax, bmax] farthest from the mass centre
    // Two such radii sum to at least (r1 + r2)(1 + 5e-13): the pre-check's
    // margin for the rounding of the distance and the radii.
    s.rcheck = s.rbound * (1.0 + 5e-13);
    // The depth search's curvature floor (docs/definitions.md): an
    // ellipse's min(a, b)^2 / max(a, b); an egg's sampled, 1% under (the
    // sampler's error against the reference, tests/test_internals.cpp,
    // is below 2e-5 of it).
    const double lo = min2(a, b), hi = max2(a, b);
    s.rcurv_min = s.kind == EGG_KIND_EGG ? 0.99 * min_curvature_radius(s, kCurvatureSamples, kCurvatureIterations)
                                         : lo * (lo / hi);
    s.check = shape_fingerprint(s);
    *sh = s;
    return EGG_OK;
}

}  // namespace egg
