// The true contact geometry (docs/definitions.md, "The true depth"): the minimum
// translation distance and the common normal.  In egg 2's frame, with the
// unit direction n = (cos phi, sin phi) from egg 1 towards egg 2,
//   s(phi) = h1(n) + h2(-n) - n.(c2 - c1) = n.(P1 - P2),
// P1 egg 1's support point along n, P2 egg 2's along -n, and
//   s'(phi) = n'.(P1 - P2),   s''(phi) = rho1 + rho2 - s
// (rho: the radii of curvature at the support points).  The depth is the
// global minimum of s, positive exactly when the eggs overlap (the
// separating-axis theorem; eggs are convex).  Starts: the normals of 8
// boundary samples of each egg (Rim), their separations bounded from below
// by the other egg's best sample; from the lowest, Newton on (phi, t1, t2)
// together (joint_mtd), or where that fails the nested search (Newton on
// phi, the method of the particular points, each support point by an inner
// Newton search: Separation); a second valley when its samples allow a lower
// minimum.  Support points come from the boundary parameter, not the
// potential: no ghost zone enters.
#include "query.hpp"

#include "gsl_solver.hpp"
#include "support.hpp"

#include <cmath>

namespace egg {
namespace {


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
    double floor(double) const { return -HUGE_VAL; }  // (no bound known)
    template <class P>
    bool suspicious(const P &) const { return false; }
};

// A sampled direction: n, its (approximate) separation, its support starts.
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

// Newton on (phi, t1, t2) together: the two support conditions (each
// tangent perpendicular to n) and s'(phi) = 0, from a sample's direction and
// support points.  The Jacobian is an arrow: eliminating t1 and t2 leaves
// the step in phi with s'' = rho1 + rho2 - s (at the answer).  Cheaper than
// the nested search (two curve evaluations per step, no inner loops), but
// less guarded: long steps are shortened, and it gives up (false) where its
// model fails (a support condition at a minimum instead of a maximum,
// s'' <= 0, max_iter); the caller then searches the nested way.
bool joint_mtd(const egg_shape &s1, const egg_shape &s2, const Frame &T, double nc, double ns, double c1,
               double sn1, double c2, double sn2, const Settings &set, MtdResult *out) {
    const int iterations = set.max_iter < 30 ? set.max_iter : 30;
    for (int it = 0; it < iterations; ++it) {
        const CurvePoint p = curve_point(s1, c1, sn1), q = curve_point(s2, c2, sn2);
        const double ux = T.r00 * nc + T.r10 * ns, uy = T.r01 * nc + T.r11 * ns;    // n in egg 1's frame
        const double vx = T.r10 * nc - T.r00 * ns, vy = T.r11 * nc - T.r01 * ns;    // n' in egg 1's frame
        const double G1 = p.dx * ux + p.dy * uy, H1 = p.ddx * ux + p.ddy * uy, M1 = p.dx * vx + p.dy * vy;
        const double G2 = q.dx * nc + q.dy * ns, H2 = q.ddx * nc + q.ddy * ns, M2 = q.dy * nc - q.dx * ns;
        double P1x, P1y;
        T.apply(p.x, p.y, &P1x, &P1y);
        const double Dx = P1x - q.x, Dy = P1y - q.y;
        const double depth = nc * Dx + ns * Dy, G3 = nc * Dy - ns * Dx;
        // n' . P1'(t1) = n'_1 . p'(t1), the same in egg 1's frame; n' . P2'(t2) = M2
        const double B1 = M1, B2 = -M2;
        if (!(H1 < 0.0) || !(H2 > 0.0)) return false;  // not at the supports' maxima
        const double S2 = -depth - B1 * M1 / H1 - B2 * M2 / H2;
        if (!(S2 > 0.0)) return false;
        double dphi = (-G3 + B1 * G1 / H1 + B2 * G2 / H2) / S2;
        double dt1 = (-G1 - M1 * dphi) / H1, dt2 = (-G2 - M2 * dphi) / H2;
        // a long step is shortened, all three alike (a trust region)
        const double longest = max2(std::fabs(dphi) / 0.2, max2(std::fabs(dt1), std::fabs(dt2)) / 0.4);
        if (!(longest < 1e3)) return false;
        if (longest > 1.0) {
            dphi /= longest;
            dt1 /= longest;
            dt2 /= longest;
        }
        rotate(&nc, &ns, dphi);
        rotate(&c1, &sn1, dt1);
        rotate(&c2, &sn2, dt2);
        out->evaluations += 2;
        if (std::fabs(dphi) < set.tol && std::fabs(dt1) < set.tol && std::fabs(dt2) < set.tol) {
            // converged: the points where the last step lands
            const CurvePoint pe = curve_point(s1, c1, sn1), qe = curve_point(s2, c2, sn2);
            T.apply(pe.x, pe.y, &out->P1x, &out->P1y);
            out->P2x = qe.x;
            out->P2y = qe.y;
            out->nc = nc;
            out->ns = ns;
            out->depth = nc * (out->P1x - out->P2x) + ns * (out->P1y - out->P2y);
            out->converged = true;
            return true;
        }
    }
    return false;
}

constexpr int kRim = 8;  // boundary samples per egg (a multiple of 4: tips, flanks, blunt end)

// kRim boundary points of an egg, in egg 2's frame (map T from the egg's
// own), with their outward unit normals, spread evenly in normal angle (the
// ellipse's support points of evenly spaced directions: the tips, the
// flanks and the blunt end among them, where the curvature radius is
// largest or smallest).
struct Rim {
    double x[kRim], y[kRim], nx[kRim], ny[kRim], c[kRim], s[kRim];
    double rho_max;  // the largest radius of curvature, about (the samples' times 1.25)
    Rim(const egg_shape &S, const Frame &T) {
        rho_max = 0.0;
        const double h = kTwoPi / kRim, ch = std::cos(h), sh = std::sin(h);
        double uc = 1.0, us = 0.0;
        for (int k = 0; k < kRim; ++k) {
            unit(S.a * uc, S.b * us, &c[k], &s[k]);
            const CurvePoint p = curve_point(S, c[k], s[k]);
            double mx, my;
            unit(p.dy, -p.dx, &mx, &my);  // outward: the boundary runs counter-clockwise
            rho_max = max2(rho_max, 1.25 * curvature_radius(p));
            T.apply(p.x, p.y, &x[k], &y[k]);
            nx[k] = T.r00 * mx + T.r01 * my;
            ny[k] = T.r10 * mx + T.r11 * my;
            const double t = uc * ch - us * sh;
            us = us * ch + uc * sh;
            uc = t;
        }
    }
    // the sample least far along (dx, dy): this egg's approximate support
    // point against it; a walk from `from` (d . p is unimodal around a convex
    // polygon), short when `from` is the answer for a nearby direction
    int lowest(double dx, double dy, int from) const {
        double v = dx * x[from] + dy * y[from];
        for (int step = 1, moves = 0; moves < kRim;) {
            const int k = (from + step + kRim) % kRim;
            const double w = dx * x[k] + dy * y[k];
            if (w < v) {
                v = w;
                from = k;
                ++moves;
            } else if (step == 1 && moves == 0) {
                step = -1;  // not forward: try backward
            } else {
                break;
            }
        }
        return from;
    }
};

// Where Newton does not converge on s(phi): a valley that is nearly a kink,
// as when an egg with K -> 1 turns its support point across the flat blunt
// face within a tiny angle (s' jumps there; s'' is huge on the face and
// negative at its corners).  s'(phi) = n' . (P1 - P2) is exact wherever the
// supports are, so its sign brackets the bottom: steps downhill, growing
// fourfold, until s' changes sign, then bisection, to 1e-5 tol in angle (a
// depth error below 1e-12 of the sizes at the default tol).  At most
// max_iter evaluations; from where Newton stopped.
Minimum kink_descent(const Separation &sep, const Minimum &from, const Settings &set) {
    const double c0 = from.c, s0 = from.s;
    auto at = [&](double x) {
        double c = c0, s = s0;
        rotate(&c, &s, x);
        return sep(c, s);
    };
    PotentialAlong ea = at(0.0), eb{};
    double xa = 0.0, xb = 0.0;
    int evaluations = 1;
    const double dir = ea.g1 > 0.0 ? -1.0 : 1.0;
    bool bracketed = false;
    for (double h = 1e-4; h < 2.0 && evaluations < set.max_iter; h *= 4.0) {
        xb = xa + dir * h;
        eb = at(xb);
        ++evaluations;
        if ((eb.g1 > 0.0) != (ea.g1 > 0.0)) {
            bracketed = true;
            break;
        }
        xa = xb;
        ea = eb;
    }
    Minimum m = from;
    m.evaluations += evaluations;
    if (!bracketed) return m;
    while (std::fabs(xb - xa) > 1e-5 * set.tol && evaluations < set.max_iter) {
        const double xm = 0.5 * (xa + xb);
        const PotentialAlong em = at(xm);
        ++evaluations;
        if ((em.g1 > 0.0) == (ea.g1 > 0.0)) {
            xa = xm;
            ea = em;
        } else {
            xb = xm;
            eb = em;
        }
    }
    const bool a_lower = ea.g <= eb.g;
    double c = c0, s = s0;
    rotate(&c, &s, a_lower ? xa : xb);
    m = Minimum{c, s, a_lower ? ea.g : eb.g, 0.0, 0.0, from.evaluations + evaluations,
                std::fabs(xb - xa) <= 1e-5 * set.tol};
    return m;
}

MtdResult newton_mtd(const egg_shape &s1, const egg_shape &s2, const Frame &T, const Settings &set) {
    Separation sep{s1, s2, T, set.tol, set.max_iter, {}, {}, 0.0, 0.0, 0.0, 0.0, 0, true};
    // Directions to start from: each boundary sample's normal, n for egg 1's
    // (its support point is the sample), -n for egg 2's, with the other egg's
    // support point approximated by its best sample.
    const Frame I{1.0, 0.0, 0.0, 1.0, 0.0, 0.0};
    const Rim r1(s1, T), r2(s2, I);
    Sample samples[2 * kRim];
    int n = 0;
    auto add = [&](double nc, double ns, int k, int j) {
        samples[n++] = Sample{nc, ns, nc * (r1.x[k] - r2.x[j]) + ns * (r1.y[k] - r2.y[j]), r1.c[k], r1.s[k], r2.c[j],
                              r2.s[j]};
    };
    // (the directions turn counter-clockwise sample by sample: each support
    // walk starts from the last one's answer)
    for (int k = 0, j = 0; k < kRim; ++k) {
        j = r2.lowest(r1.nx[k], r1.ny[k], j);
        add(r1.nx[k], r1.ny[k], k, j);
    }
    for (int j = 0, k = 0; j < kRim; ++j) {
        k = r1.lowest(r2.nx[j], r2.ny[j], k);
        add(-r2.nx[j], -r2.ny[j], k, j);
    }
    int best = 0;
    for (int k = 1; k < n; ++k)
        if (samples[k].g < samples[best].g) best = k;
    MtdResult r{};
    r.depth = HUGE_VAL;
    auto descend = [&](const Sample &m) {
        MtdResult j{};
        if (joint_mtd(s1, s2, T, m.nc, m.ns, m.c1, m.sn1, m.c2, m.sn2, set, &j)) {
            sep.evaluations += j.evaluations;
            if (j.depth < r.depth) r = j;
            return;
        }
        sep.evaluations += j.evaluations;
        sep.w1.c = m.c1;
        sep.w1.s = m.sn1;
        sep.w2.c = m.c2;
        sep.w2.s = m.sn2;
        const PotentialAlong e = sep(m.nc, m.ns);
        Minimum mm = newton_minimize(sep, e, m.nc, m.ns, set.tol, set.max_iter, Goal::kMinimum);
        if (!mm.converged) mm = kink_descent(sep, mm, set);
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
    // Another valley: the samples in angular order; among their local
    // minima other than the one nearest the minimum found, the lowest is
    // searched from too, unless it lies above that minimum by more than a
    // valley's bottom can lie below a sample: half the largest curvature of s
    // (rho1 + rho2 at most) times the square of the largest gap between
    // sampled directions.  (A sample's s is never above the true one: its
    // support points are boundary points, not the farthest ones.)
    // (each egg's samples already turn counter-clockwise: two cyclic runs
    // to merge, by a monotone stand-in for the angle in [0, 2 pi))
    int order[2 * kRim];
    double key[2 * kRim];
    int first[2] = {0, kRim};
    for (int k = 0; k < n; ++k) {
        key[k] = samples[k].ns >= 0.0 ? 1.0 - samples[k].nc : 3.0 + samples[k].nc;
        if (key[k] < key[first[k / kRim]]) first[k / kRim] = k;
    }
    for (int i = 0, a = 0, b = 0; i < n; ++i) {
        const int ka = (first[0] + a) % kRim, kb = kRim + (first[1] - kRim + b) % kRim;
        const bool take_a = b == kRim || (a < kRim && key[ka] <= key[kb]);
        order[i] = take_a ? ka : kb;
        a += take_a;
        b += !take_a;
    }
    double gap2 = 0.0;  // the largest gap between neighbours, squared (an upper bound)
    int near = -1, other = -1;
    for (int i = 0; i < n; ++i) {
        const Sample &m = samples[order[i]], &prev = samples[order[(i + n - 1) % n]],
                     &next = samples[order[(i + 1) % n]];
        gap2 = max2(gap2, 4.9348022005446793 * (1.0 - (m.nc * next.nc + m.ns * next.ns)));  // (pi^2 / 2)(1 - cos)
        if (m.g > prev.g || m.g > next.g) continue;
        const int k = order[i];
        if (near < 0 || m.nc * r.nc + m.ns * r.ns > samples[near].nc * r.nc + samples[near].ns * r.ns) {
            if (near >= 0 && (other < 0 || samples[near].g < samples[other].g)) other = near;
            near = k;
        } else if (other < 0 || m.g < samples[other].g) {
            other = k;
        }
    }
    if (max2(s1.K, s2.K) > 0.9) {
        // A flat face: the rim's samples (their normals bunch at the face's
        // corners) can miss the valley of the minimum.  s and s' exactly, at
        // 16 evenly spaced directions; each valley between two of them (s'
        // turning from negative to positive) searched from its lower side.
        constexpr int kEven = 16;
        Sample even[kEven];
        double slope[kEven];
        for (int i = 0, k = 0, j = 0; i < kEven; ++i) {
            const double nc = std::cos(kTwoPi * i / kEven), ns = std::sin(kTwoPi * i / kEven);
            k = r1.lowest(-nc, -ns, k);
            j = r2.lowest(nc, ns, j);
            sep.w1.c = r1.c[k];
            sep.w1.s = r1.s[k];
            sep.w2.c = r2.c[j];
            sep.w2.s = r2.s[j];
            const PotentialAlong e = sep(nc, ns);
            even[i] = Sample{nc, ns, e.g, sep.w1.c, sep.w1.s, sep.w2.c, sep.w2.s};
            slope[i] = e.g1;
        }
        for (int i = 0; i < kEven; ++i) {
            const int next = (i + 1) % kEven;
            if (slope[i] < 0.0 && slope[next] > 0.0) descend(even[i].g <= even[next].g ? even[i] : even[next]);
        }
        // and the V itself: the face's normal as the direction (n from egg 1
        // to egg 2, in egg 2's frame), the support point at the face's middle
        if (s1.K > 0.9) descend(Sample{-T.r00, -T.r10, 0.0, -1.0, 0.0, samples[best].c2, samples[best].sn2});
        if (s2.K > 0.9) descend(Sample{1.0, 0.0, 0.0, samples[best].c1, samples[best].sn1, -1.0, 0.0});
    } else if (other >= 0 && samples[other].g < r.depth + 0.5 * (r1.rho_max + r2.rho_max) * gap2) {
        descend(samples[other]);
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
    const CirclePoints c = circle_points(s1, s2, T);
    MtdResult r{};
    r.nc = c.ux;
    r.ns = c.uy;
    r.depth = s1.a + s2.a - norm2(T.ox, T.oy);
    r.P1x = c.p1x;
    r.P1y = c.p1y;
    r.P2x = c.p2x;
    r.P2y = c.p2y;
    r.converged = true;
    return r;
}

}  // namespace

int penetration_query(const egg_shape &s1, const egg_pose &q1, const egg_shape &s2, const egg_pose &q2,
                      const Settings &set, egg_contact *out, bool *circles_apart) {
    *out = egg_contact{};
    PairFrame f;
    const bool apart = !pair_frame(s1, q1, s2, q2, &f);
    if (circles_apart) *circles_apart = apart;
    // apart by the bounding circles or by the boxes (query.hpp: exact): no
    // search can then report an overlap (an ellipse with a/b = 1e48 has
    // defeated it)
    if (apart || boxes_apart(s1, s2, f.T12)) return EGG_OK;
    const bool circles = s1.kind == EGG_KIND_CIRCLE && s2.kind == EGG_KIND_CIRCLE;
    const MtdResult r = circles ? circles_mtd(s1, s2, f.T12)
                        : set.solver == EGG_SOLVER_GSL ? gsl_mtd(s1, s2, f.T12, set)
                                                       : newton_mtd(s1, s2, f.T12, set);
    int status = r.converged ? EGG_OK : EGG_ENOCONV;
    int evaluations = r.evaluations;
    if (set.solver == EGG_SOLVER_CHECKED && !circles) {
        const MtdResult g = gsl_mtd(s1, s2, f.T12, set);
        evaluations += g.evaluations;
        if (solvers_disagree(r.depth > 0.0, max2(r.depth, 0.0), g.depth > 0.0, max2(g.depth, 0.0), min2(s1.b, s2.b),
                             set))
            status = EGG_EMISMATCH;
    }
    out->status = status;
    out->iterations = evaluations;
    if (!(r.depth > 0.0)) return status;  // a separating direction: apart
    out->touching = 1;
    out->overlap = r.depth;
    write_points(s2, q2, f, r.nc, r.ns, r.P1x, r.P1y, r.P2x, r.P2y, out);
    return status;
}

}  // namespace egg
