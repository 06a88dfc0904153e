// The true contact geometry (CONTRACT.md, "Penetration"): the minimum
// translation distance and the common normal.  In egg 2's frame, with the
// unit direction n = (cos phi, sin phi) from egg 1 towards egg 2,
//   s(phi) = h1(n) + h2(-n) - n.(c2 - c1) = n.(P1 - P2),
// P1 egg 1's support point along n, P2 egg 2's along -n, and
//   s'(phi) = n'.(P1 - P2),   s''(phi) = rho1 + rho2 - s
// (rho: the radii of curvature at the support points).  The depth is the
// global minimum of s, positive exactly when the eggs overlap (the
// separating-axis theorem; eggs are convex).  It is found by the safeguarded
// Newton method of the particular points (newton.hpp), now on phi, from the
// lowest of 25 sampled directions (uniform, the eggs' axes, the line of
// centres), each support point by an inner Newton search warm-started from
// the last.  s can have several local minima; a second search runs from the
// lowest sample of another valley when that sample is close to the first
// minimum.  Support points come from the boundary parameter, not the
// potential: no ghost zone enters.
#include "query.hpp"

#include "gsl_solver.hpp"
#include "support.hpp"

#include <cmath>

namespace egg {
namespace {

constexpr int kUniform = 16;  // uniformly spaced directions sampled
constexpr double kSampleTol = 1e-3;  // support points of the samples: to pick a valley, no more

// The ellipse's support point along (ux, uy): a start for the egg's.
inline void support_start(const egg_shape &S, double ux, double uy, double *c, double *s) {
    unit(S.a * ux, S.b * uy, c, s);
}

inline Support support_of(const egg_shape &S, double ux, double uy, double c, double s, double tol, int max_iter) {
    if (S.kind == EGG_KIND_CIRCLE) return Support{ux, uy, S.a * ux, S.a * uy, 0, true};
    return S.kind == EGG_KIND_EGG ? support_along<true>(S, ux, uy, c, s, tol, max_iter)
                                  : support_along<false>(S, ux, uy, c, s, tol, max_iter);
}

// s(phi) and its derivatives at n = (c, s) in egg 2's frame, for
// newton_minimize; each evaluation warm-starts the support searches from
// the last ones and keeps the points.
struct Separation {
    const egg_shape &s1, &s2;
    const Frame &T12;  // egg 1's frame into egg 2's
    double tol;
    int max_iter;
    mutable Support w1, w2;
    mutable double P1x, P1y, P2x, P2y;
    mutable int evaluations;
    mutable bool converged;

    void supports(double nc, double ns) const {
        const double ux = T12.r00 * nc + T12.r10 * ns, uy = T12.r01 * nc + T12.r11 * ns;  // n in egg 1's frame
        w1 = support_of(s1, ux, uy, w1.c, w1.s, tol, max_iter);
        w2 = support_of(s2, -nc, -ns, w2.c, w2.s, tol, max_iter);
        evaluations += 1 + w1.evaluations + w2.evaluations;
        converged = converged && w1.converged && w2.converged;
        T12.apply(w1.x, w1.y, &P1x, &P1y);
        P2x = w2.x;
        P2y = w2.y;
    }
    PotentialAlong operator()(double nc, double ns) const {
        supports(nc, ns);
        const double dx = P1x - P2x, dy = P1y - P2y;
        PotentialAlong r{};
        r.g = nc * dx + ns * dy;
        r.g1 = nc * dy - ns * dx;
        r.g2 = curvature_radius(s1, w1.c, w1.s) + curvature_radius(s2, w2.c, w2.s) - r.g;
        return r;
    }
    void point(double nc, double ns, double *X, double *Y) const {
        supports(nc, ns);
        *X = P1x;
        *Y = P1y;
    }
    template <class P>
    bool suspicious(const P &) const { return false; }
};

// A sampled direction: n, its (loose) separation, its support starts.
struct Sample {
    double nc, ns, g;
    double c1, sn1, c2, sn2;
};

struct MtdResult {
    double nc, ns, depth;
    double P1x, P1y, P2x, P2y;  // egg 2's frame
    int evaluations;
    bool converged;
};

MtdResult newton_mtd(const egg_shape &s1, const egg_shape &s2, const Frame &T, const Settings &set) {
    Separation sep{s1, s2, T, kSampleTol, set.max_iter, {}, {}, 0.0, 0.0, 0.0, 0.0, 0, true};
    Sample samples[kUniform + 9];
    int n = 0;
    auto sample = [&](double nc, double ns) {
        Sample &m = samples[n++];
        m.nc = nc;
        m.ns = ns;
        support_start(s1, T.r00 * nc + T.r10 * ns, T.r01 * nc + T.r11 * ns, &sep.w1.c, &sep.w1.s);
        support_start(s2, -nc, -ns, &sep.w2.c, &sep.w2.s);
        m.g = sep(nc, ns).g;
        m.c1 = sep.w1.c;
        m.sn1 = sep.w1.s;
        m.c2 = sep.w2.c;
        m.sn2 = sep.w2.s;
    };
    {
        const double h = 6.28318530717958647692 / kUniform, ch = std::cos(h), sh = std::sin(h);
        double c = 1.0, s = 0.0;
        for (int k = 0; k < kUniform; ++k) {
            sample(c, s);
            const double t = c * ch - s * sh;
            s = s * ch + c * sh;
            c = t;
        }
    }
    // the eggs' axes and their normals (the flat faces' normals as K -> 1),
    // and the line of centres
    sample(T.r00, T.r10);
    sample(-T.r00, -T.r10);
    sample(-T.r10, T.r00);
    sample(T.r10, -T.r00);
    sample(1.0, 0.0);
    sample(-1.0, 0.0);
    sample(0.0, 1.0);
    sample(0.0, -1.0);
    {
        double c1x, c1y, c, s;
        T.apply(s1.xc, 0.0, &c1x, &c1y);
        unit(s2.xc - c1x, -c1y, &c, &s);
        sample(c, s);
    }
    // the lowest sample, and the lowest of the uniform ones in another valley
    int best = 0;
    for (int k = 1; k < n; ++k)
        if (samples[k].g < samples[best].g) best = k;
    sep.tol = set.tol;
    MtdResult r{};
    r.depth = HUGE_VAL;
    auto descend = [&](const Sample &m) {
        sep.w1.c = m.c1;
        sep.w1.s = m.sn1;
        sep.w2.c = m.c2;
        sep.w2.s = m.sn2;
        const PotentialAlong e = sep(m.nc, m.ns);
        const Minimum mm = newton_minimize(sep, e, m.nc, m.ns, set.tol, set.max_iter, Goal::kMinimum);
        sep.supports(mm.c, mm.s);  // (the points where it stopped, to the search's tolerance)
        const double depth = mm.c * (sep.P1x - sep.P2x) + mm.s * (sep.P1y - sep.P2y);
        sep.evaluations += mm.evaluations;
        if (depth < r.depth) {
            r = MtdResult{mm.c, mm.s, depth, sep.P1x, sep.P1y, sep.P2x, sep.P2y, 0, mm.converged};
        } else if (!mm.converged) {
            r.converged = false;
        }
    };
    descend(samples[best]);
    // Another valley: a uniform sample below both its neighbours, other than
    // the one descended from, and below the minimum found plus the spread
    // of the samples near it (a valley the sampling may have underrated).
    int other = -1;
    for (int k = 0; k < kUniform; ++k) {
        const double g = samples[k].g;
        if (!(g <= samples[(k + 1) % kUniform].g && g <= samples[(k + kUniform - 1) % kUniform].g)) continue;
        const double dot = samples[k].nc * r.nc + samples[k].ns * r.ns;
        if (dot > 0.9) continue;  // (the same valley)
        if (other < 0 || g < samples[other].g) other = k;
    }
    if (other >= 0) {
        double spread = 0.0;
        for (int k = 0; k < kUniform; ++k) spread = max2(spread, std::fabs(samples[k].g - samples[other].g));
        if (samples[other].g < r.depth + 0.25 * spread) descend(samples[other]);
    }
    r.evaluations = sep.evaluations;
    r.converged = r.converged && sep.converged;
    return r;
}

// ---- the GSL path: a global grid in phi, each support point by GSL too ----

struct GslSepCtx {
    const egg_shape *s1, *s2;
    const Frame *T;
    const Settings *set;
    mutable int evaluations;
};

Minimum gsl_support(const egg_shape &S, double ux, double uy, const Settings &set, int *evaluations) {
    const GslWallCtx ctx{&S, -ux, -uy, 0.0};
    const Objective1D f{&gsl_wall_value, &gsl_wall_slope, &ctx};
    const Minimum m = gsl_minimize(f, 16, gsl_tolerance(set), set.tol, set.max_iter);
    *evaluations += m.evaluations;
    return m;
}

// P1 - P2 at direction phi, in egg 2's frame
void gsl_separation(const GslSepCtx &q, double phi, double *dx, double *dy, double *P1x, double *P1y) {
    const double nc = std::cos(phi), ns = std::sin(phi);
    const Frame &T = *q.T;
    const Minimum a = gsl_support(*q.s1, T.r00 * nc + T.r10 * ns, T.r01 * nc + T.r11 * ns, *q.set, &q.evaluations);
    const Minimum b = gsl_support(*q.s2, -nc, -ns, *q.set, &q.evaluations);
    T.apply(a.X, a.Y, P1x, P1y);
    *dx = *P1x - b.X;
    *dy = *P1y - b.Y;
}

double gsl_sep_value(const void *p, double phi, double *X, double *Y) {
    double dx, dy;
    gsl_separation(*static_cast<const GslSepCtx *>(p), phi, &dx, &dy, X, Y);
    return std::cos(phi) * dx + std::sin(phi) * dy;
}

double gsl_sep_slope(const void *p, double phi) {
    double dx, dy, X, Y;
    gsl_separation(*static_cast<const GslSepCtx *>(p), phi, &dx, &dy, &X, &Y);
    return std::cos(phi) * dy - std::sin(phi) * dx;
}

EGG_COLD MtdResult gsl_mtd(const egg_shape &s1, const egg_shape &s2, const Frame &T, const Settings &set) {
    const GslSepCtx ctx{&s1, &s2, &T, &set, 0};
    const Objective1D f{&gsl_sep_value, &gsl_sep_slope, &ctx};
    // finer for elongated eggs and flat faces, whose s has sharper valleys
    const double K = max2(s1.K, s2.K);
    const int samples = 64 + static_cast<int>(min2(16.0 * (s1.aspect + s2.aspect) + (K > 0.9 ? 8.0 / std::sqrt(1.0 - K) : 0.0), 4096.0));
    const Minimum m = gsl_minimize(f, samples, gsl_tolerance(set), set.tol, set.max_iter);
    double dx, dy, P1x, P1y;
    const double phi = std::atan2(m.s, m.c);
    gsl_separation(ctx, phi, &dx, &dy, &P1x, &P1y);
    MtdResult r{};
    r.nc = std::cos(phi);
    r.ns = std::sin(phi);
    r.depth = r.nc * dx + r.ns * dy;
    r.P1x = P1x;
    r.P1y = P1y;
    r.P2x = P1x - dx;
    r.P2y = P1y - dy;
    r.evaluations = m.evaluations + ctx.evaluations;
    r.converged = m.converged;
    return r;
}

// Two circles: on the line of centres, closed form.
MtdResult circles_mtd(const egg_shape &s1, const egg_shape &s2, const Frame &T) {
    MtdResult r{};
    unit(-T.ox, -T.oy, &r.nc, &r.ns);  // from 1 to 2
    r.depth = s1.a + s2.a - norm2(T.ox, T.oy);
    r.P1x = T.ox + s1.a * r.nc;
    r.P1y = T.oy + s1.a * r.ns;
    r.P2x = -s2.a * r.nc;
    r.P2y = -s2.a * r.ns;
    r.converged = true;
    return r;
}

}  // namespace

int penetration_query(const egg_shape &s1, const egg_pose &q1, const egg_shape &s2, const egg_pose &q2,
                      const Settings &set, egg_contact *out) {
    *out = egg_contact{};
    PairFrame f;
    if (!pair_frame(s1, q1, s2, q2, &f)) return EGG_OK;  // apart
    const bool circles = s1.kind == EGG_KIND_CIRCLE && s2.kind == EGG_KIND_CIRCLE;
    const MtdResult r = circles ? circles_mtd(s1, s2, f.T12)
                        : set.solver == EGG_SOLVER_GSL ? gsl_mtd(s1, s2, f.T12, set)
                                                       : newton_mtd(s1, s2, f.T12, set);
    int status = r.converged ? EGG_OK : EGG_ENOCONV;
    int evaluations = r.evaluations;
    if (set.solver == EGG_SOLVER_CHECKED && !circles) {
        const MtdResult g = gsl_mtd(s1, s2, f.T12, set);
        evaluations += g.evaluations;
        const double scale = min2(s1.b, s2.b);
        if ((r.depth > 0.0) != (g.depth > 0.0) ||
            std::fabs(max2(r.depth, 0.0) - max2(g.depth, 0.0)) > set.check_tol * scale)
            status = EGG_EMISMATCH;
    }
    out->status = status;
    out->iterations = evaluations;
    if (!(r.depth > 0.0)) return status;  // a separating direction: apart
    out->touching = 1;
    out->overlap = r.depth;
    out->normal[0] = f.c2 * r.nc - f.sn2 * r.ns;
    out->normal[1] = f.sn2 * r.nc + f.c2 * r.ns;
    to_global(s2, q2, f.c2, f.sn2, r.P1x, r.P1y, out->p1);
    to_global(s2, q2, f.c2, f.sn2, r.P2x, r.P2y, out->p2);
    to_global(s2, q2, f.c2, f.sn2, 0.5 * (r.P1x + r.P2x), 0.5 * (r.P1y + r.P2y), out->point);
    return status;
}

}  // namespace egg
