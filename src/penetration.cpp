// The true contact geometry (docs/definitions.md, "The true depth"): the minimum
// translation distance and the common normal.  In egg 2's frame, with the
// unit direction n = (cos phi, sin phi) from egg 1 towards egg 2,
//   s(phi) = h1(n) + h2(-n) - n.(c2 - c1) = n.(P1 - P2),
// P1 egg 1's support point along n, P2 egg 2's along -n, and
//   s'(phi) = n'.(P1 - P2),   s''(phi) = rho1 + rho2 - s
// (rho: the radii of curvature at the support points).  The depth is the
// global minimum of s, positive exactly when the eggs overlap (the
// separating-axis theorem; eggs are convex).  The search, in phases
// (newton_mtd):
//  0. centre_line_descent, every pair: the joint Newton from the line of
//     centres (where s'' <= 0, the longest step downhill: joint_mtd's
//     downhill).  A separating direction, or a minimum below the sum of the
//     eggs' curvature floors (the only valley there: docs/definitions.md,
//     "One valley below the curvature floor"), settles the pair: most near
//     misses and light pairs end here, before any sample is made (in the
//     batch, 8 pairs at a time in lock-step: penetration_chunk).  The
//     rest go on from 8 boundary samples of each egg spread in normal
//     angle (Rim), its minimum a candidate:
//  1. light_fan: s at the normals of one egg's samples (Fan),
//     that egg's support point exact, the other's its best sample; from the
//     lowest, Newton on (phi, t1, t2) together (joint_mtd; where it gives
//     up, the nested search nested_mtd).  A minimum below the sum of the
//     eggs' curvature floors is the only valley there is: light pairs, the
//     common case, end here.  Other light pairs search from the lowest
//     other sampled valley that may hide a lower minimum and from every
//     sample below the minimum found (with two flat faces, phase 4 too);
//  2. merged_valleys, deep pairs (beyond kLightDepth): both eggs' 16
//     directions, a descent from every sampled valley that may hide a lower
//     minimum (with a flat face, high K in classify.hpp, from the lowest);
//  3. even_directions: s and s' exactly at 32 even directions, every valley
//     between them searched;
//  4. flat_face_starts: from the middle of each flat face.
// Support points come from the boundary parameter, not the potential: no
// ghost zone enters.
#include "query.hpp"

#include "batch.hpp"
#include "gsl_solver.hpp"
#include "lanes.hpp"
#include "sincos.hpp"
#include "support.hpp"

#include <cmath>
#include <utility>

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

// The near-miss bound at two boundary points facing a direction n (joint_mtd's
// names: G the tangent's part along n, M across it; M1 > 0, M2 < 0): each
// point lies below its egg's support along n by at most rho sin^2 theta, rho
// the curvature ceiling, so s(n) <= n.(P1 - P2) + slack / room.  (No division:
// callers compare slack with room times a depth.)  For the scalar search, the
// lanes and the gaps alike (docs/definitions.md, "Gaps").
template <class T>
struct NearMiss {
    T slack, room;
};
template <class T>
inline NearMiss<T> near_miss(T G1, T M1, T G2, T M2, T rho1, T rho2) {
    const T v1 = G1 * G1 + M1 * M1, v2 = G2 * G2 + M2 * M2;  // |p'|^2, |q'|^2
    return NearMiss<T>{rho1 * (G1 * G1) * v2 + rho2 * (G2 * G2) * v1, v1 * v2};
}

// Newton on (phi, t1, t2) together: the two support conditions (each
// tangent perpendicular to n) and s'(phi) = 0, from a sample's direction and
// support points.  The Jacobian is an arrow: eliminating t1 and t2 leaves
// the step in phi with s'' = rho1 + rho2 - s (at the answer).  Cheaper than
// the nested search (two curve evaluations per step, no inner loops), but
// less guarded: long steps are shortened, and it gives up (false) where its
// model fails (a support condition at a minimum instead of a maximum,
// s'' <= 0, max_iter); the caller then searches the nested way.  (Going on
// past s'' <= 0 by a longest step downhill, a modified Newton step, halves
// the cost of the flat faces' starts, but from their deep directions it
// can settle in a higher valley than the nested search: 2 in 4e5 pairs of
// K > 0.999 did, issue 24.)  downhill: take that step, for phase 0, whose
// answer counts only where it is proved (a separating direction, or a
// minimum below the curvature floors' sum: the only valley there); from
// the line of centres of two elongated eggs crossing, s'' < 0 at the start.
// joint_mtd's model at (n, t1, t2), all in egg 2's frame: the points, the
// depth s = n.(P1 - P2) and its derivatives' parts (G along n, H the second
// derivative's, M across it), and the step to its stationary point.
struct JointPoint {
    double G1, H1, M1, G2, H2, M2;
    double P1x, P1y, P2x, P2y, depth, G3;
};
inline JointPoint joint_point(const egg_shape &s1, const egg_shape &s2, const Frame &T, double nc, double ns,
                              double c1, double sn1, double c2, double sn2) {
    const CurvePoint p = curve_point(s1, c1, sn1), q = curve_point(s2, c2, sn2);
    const double ux = T.r00 * nc + T.r10 * ns, uy = T.r01 * nc + T.r11 * ns;    // n in egg 1's frame
    const double vx = -uy, vy = ux;  // n' in egg 1's frame (T turns by a rotation: the same bits)
    JointPoint j;
    j.G1 = p.dx * ux + p.dy * uy;
    j.H1 = p.ddx * ux + p.ddy * uy;
    j.M1 = p.dx * vx + p.dy * vy;
    j.G2 = q.dx * nc + q.dy * ns;
    j.H2 = q.ddx * nc + q.ddy * ns;
    j.M2 = q.dy * nc - q.dx * ns;
    T.apply(p.x, p.y, &j.P1x, &j.P1y);
    j.P2x = q.x;
    j.P2y = q.y;
    const double Dx = j.P1x - q.x, Dy = j.P1y - q.y;
    j.depth = nc * Dx + ns * Dy;
    j.G3 = nc * Dy - ns * Dx;
    return j;
}

// Apart, proved at j: a point whose normal makes an angle theta with n lies
// below its support by at most rho (1 - cos theta) <= rho sin^2 theta (an
// egg lies inside the disc of its curvature ceiling tangent at any of its
// points), so s(n) is below 0 too (a near miss needs no convergence).
// (|p'|^2 = G1^2 + M1^2; M1 > 0, M2 < 0: the points face the direction,
// cos theta > 0.)  The true s lies between j.depth and 0.
inline bool proves_apart(const JointPoint &j, const egg_shape &s1, const egg_shape &s2, NearMiss<double> *b) {
    if (!(j.depth < 0.0 && j.M1 > 0.0 && j.M2 < 0.0)) return false;
    *b = near_miss(j.G1, j.M1, j.G2, j.M2, curvature_radius_ceiling(s1), curvature_radius_ceiling(s2));
    return b->slack < -j.depth * b->room;
}

// The step from j (dphi, dt1, dt2), shortened to the trust region (longest
// above 1; newton: a Newton step, not downhill); false where the model
// fails (not at the supports' maxima, s'' <= 0 without downhill, too long).
inline bool joint_step(const JointPoint &j, bool downhill, double &dphi, double &dt1, double &dt2, bool &newton,
                       double &longest) {
    // n' . P1'(t1) = n'_1 . p'(t1), the same in egg 1's frame; n' . P2'(t2) = M2
    // (each division once, as a reciprocal: the divider is what the lanes
    // wait on; the lanes make the same operations, for the same bits)
    const double B1 = j.M1, B2 = -j.M2;
    if (!(j.H1 < 0.0) || !(j.H2 > 0.0)) return false;  // not at the supports' maxima
    const double iH1 = 1.0 / j.H1, iH2 = 1.0 / j.H2;
    const double S2 = -j.depth - B1 * j.M1 * iH1 - B2 * j.M2 * iH2;
    newton = S2 > 0.0;
    if (!newton && !downhill) return false;
    const double descent = -j.G3 + B1 * j.G1 * iH1 + B2 * j.G2 * iH2;  // -ds/dphi, the supports kept
    dphi = newton ? descent / S2 : std::copysign(0.2, descent);
    dt1 = (-j.G1 - j.M1 * dphi) * iH1;
    dt2 = (-j.G2 - j.M2 * dphi) * iH2;
    // a long step is shortened, all three alike (a trust region: 0.2 in
    // phi, 0.4 in t1 and t2)
    longest = max2(std::fabs(dphi) * 5.0, max2(std::fabs(dt1), std::fabs(dt2)) * 2.5);
    if (!(longest < 1e3)) return false;
    if (longest > 1.0) {
        const double shorter = 1.0 / longest;
        dphi *= shorter;
        dt1 *= shorter;
        dt2 *= shorter;
    }
    return true;
}

bool joint_mtd(const egg_shape &s1, const egg_shape &s2, const Frame &T, double nc, double ns, double c1,
               double sn1, double c2, double sn2, const Settings &set, bool downhill, MtdResult *out) {
    const int iterations = set.max_iter < 30 ? set.max_iter : 30;
    double last_step = 0.0;  // the last step, when not shortened
    for (int it = 0; it < iterations; ++it) {
        const JointPoint j = joint_point(s1, s2, T, nc, ns, c1, sn1, c2, sn2);
        NearMiss<double> b;
        if (proves_apart(j, s1, s2, &b)) {
            *out = MtdResult{nc, ns, j.depth, j.P1x, j.P1y, j.P2x, j.P2y, out->evaluations + 2, true};
            return true;
        }
        double dphi, dt1, dt2, longest;
        bool newton;
        if (!joint_step(j, downhill, dphi, dt1, dt2, newton, longest)) return false;
        rotate(&nc, &ns, dphi);
        rotate(&c1, &sn1, dt1);
        rotate(&c2, &sn2, dt2);
        out->evaluations += 2;
        // Converged when the step is below tol, or (quadratic convergence:
        // each step about the last one squared times a constant, which the
        // last two steps measure) when the step after this one would be below
        // 1e-3 tol.  Either leaves an error far below tol.
        const double step = max2(std::fabs(dphi), max2(std::fabs(dt1), std::fabs(dt2)));
        const bool quadratic = step < 0.1 * last_step;  // (last_step is 0 after a shortened step)
        if (step < set.tol || (quadratic && step * step * step < 1e-3 * set.tol * last_step * last_step)) {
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
        last_step = newton && longest <= 1.0 ? step : 0.0;
    }
    return false;
}

constexpr int kRim = 8;  // boundary samples per egg (tips, flanks, blunt end; a power of 2: indices wrap by a mask)

// kRim boundary points of an egg with their outward unit normals, spread
// evenly in normal angle (the ellipse's support points of evenly spaced
// directions: the tips, the flanks and the blunt end among them, where the
// curvature radius is largest or smallest).  Made in the egg's own frame,
// where they mirror in pairs across the axis and the tips are closed forms
// (three curve points, not eight), then moved into egg 2's frame.
struct Rim {
    double x[kRim], y[kRim], nx[kRim], ny[kRim], c[kRim], s[kRim];
    double rho_max;  // the largest radius of curvature, about (the samples' times 1.25)
    const Frame *moved = nullptr;
    explicit Rim(const egg_shape &S) {
        static_assert(kRim == 8, "the samples below are the eight directions k pi / 4");
        // the tips, in closed form: the curvature radius there is
        // b^2 / (a (1 + K)) at the pointed one, b^2 / (a (1 - K)) at the blunt
        const double r0 = S.b * S.b / S.a;
        rho_max = 1.25 * r0 / (1.0 - S.K);
        for (int k = 0; k < kRim; k += 4) {
            x[k] = k == 0 ? S.a : -S.a;
            c[k] = k == 0 ? 1.0 : -1.0;
            y[k] = s[k] = 0.0;
        }
        // between them, (cos t, sin t) of the ellipse's support point along
        // (cos u, sin u) is unit(a cos u, b sin u): at u = pi/4 it is unit(a, b)
        double ca, sb;
        unit(S.a, S.b, &ca, &sb);
        const double cs[3] = {ca, 0.0, -ca}, es[3] = {1.0 + ca, 1.0, sb * sb / (1.0 + ca)};  // 1 + cos t, no cancellation
        for (int k = 1; k < 4; ++k) {
            const double ck = cs[k - 1];
            const double sk = k == 2 ? 1.0 : sb;
            const CurvePoint p = S.kind == EGG_KIND_EGG ? egg_curve_point(S, ck, sk, es[k - 1])
                                                        : curve_point<false>(S, ck, sk);
            nx[k] = p.dy;  // outward (the boundary runs counter-clockwise), made unit by normals()
            ny[k] = -p.dx;
            rho_max = max2(rho_max, 1.25 * curvature_radius(p));
            const int m = kRim - k;  // the mirror image across the axis
            x[k] = x[m] = p.x;
            y[k] = p.y;
            y[m] = -p.y;
            c[k] = c[m] = ck;
            s[k] = sk;
            s[m] = -sk;
        }
    }
    // the points into egg 2's frame (the normals follow in normals())
    void move(const Frame &T) {
        for (int k = 0; k < kRim; ++k) T.apply(x[k], y[k], &x[k], &y[k]);
        moved = &T;
    }
    // the unit outward normals, made only for the rims whose directions are used
    void normals() {
        nx[0] = 1.0;
        nx[4] = -1.0;
        ny[0] = ny[4] = 0.0;
        for (int k = 1; k < 4; ++k) {
            unit(nx[k], ny[k], &nx[k], &ny[k]);
            nx[kRim - k] = nx[k];
            ny[kRim - k] = -ny[k];
        }
        if (!moved) return;
        for (int k = 0; k < kRim; ++k) {
            const double mx = nx[k], my = ny[k];
            nx[k] = moved->r00 * mx + moved->r01 * my;
            ny[k] = moved->r10 * mx + moved->r11 * my;
        }
    }
    // The sample least far along (dx, dy), walking forward only from
    // `from`, the answer for a direction that turned counter-clockwise into
    // (dx, dy) (rotating calipers); *v its value d . p.
    int forward_lowest(double dx, double dy, int from, double *v) const {
        double at = dx * x[from] + dy * y[from];
        for (int moves = 0; moves < kRim; ++moves) {
            const int next = (from + 1) & (kRim - 1);
            const double w = dx * x[next] + dy * y[next];
            if (!(w < at)) break;
            at = w;
            from = next;
        }
        *v = at;
        return from;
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

// s at the directions of one egg's sample normals ("own": n is its normal
// when own is egg 1, the opposite when egg 2), own's support point exact,
// the other's its sample lowest along the normal, found by a walk that
// only moves forward as the normals turn counter-clockwise (rotating
// calipers).  In angular order.
struct Fan {
    const Rim &own, &far;
    bool own_is_1;
    double g[kRim];
    int j[kRim];  // far's sample at each direction
    int best;     // the lowest
    Fan(const Rim &own_, const Rim &far_, bool own_is_1_) : own(own_), far(far_), own_is_1(own_is_1_), best(0) {
        for (int k = 0, at = far.lowest(own.nx[0], own.ny[0], 0); k < kRim; ++k) {
            const double ux = own.nx[k], uy = own.ny[k];
            double v;
            at = j[k] = far.forward_lowest(ux, uy, at, &v);
            g[k] = ux * own.x[k] + uy * own.y[k] - v;
            if (g[k] < g[best]) best = k;
        }
    }
    double nc(int k) const { return own_is_1 ? own.nx[k] : -own.nx[k]; }
    double ns(int k) const { return own_is_1 ? own.ny[k] : -own.ny[k]; }
    // for sampled_valleys, which takes the directions up to one sign: own's normals
    struct Normals {
        const Fan &f;
        double nc(int k) const { return f.own.nx[k]; }
        double ns(int k) const { return f.own.ny[k]; }
        double value(int k) const { return f.g[k]; }
    };
    // the start from direction k: own's support point exact, the other's
    // where an ellipse of its radii has its support point along the
    // direction (exact for an ellipse, near for an egg)
    Sample sample(int k, const egg_shape &other, const Frame &T) const {
        const double n1 = nc(k), n2 = ns(k);
        double c, s;
        if (own_is_1) {
            unit(-other.a * n1, -other.b * n2, &c, &s);  // egg 2's support against n, in its frame
            return Sample{n1, n2, g[k], own.c[k], own.s[k], c, s};
        }
        unit(other.a * (T.r00 * n1 + T.r10 * n2), other.b * (T.r01 * n1 + T.r11 * n2), &c, &s);  // egg 1's along n
        return Sample{n1, n2, g[k], c, s, own.c[k], own.s[k]};
    }
};

// Both eggs' sample directions together, in angular order: each egg's run
// already turns counter-clockwise; the two cyclic runs merged by a monotone
// stand-in for the angle in [0, 2 pi), each support walk forward from the
// last one's answer.  Returns the lowest.
int merged_samples(const Rim &r1, const Rim &r2, Sample *out) {
    auto angle_key = [](double nc, double ns) { return ns >= 0.0 ? 1.0 - nc : 3.0 + nc; };
    double key1[kRim], key2[kRim];
    int f1 = 0, f2 = 0;  // each run's first direction
    for (int k = 0; k < kRim; ++k) {
        key1[k] = angle_key(r1.nx[k], r1.ny[k]);
        key2[k] = angle_key(-r2.nx[k], -r2.ny[k]);
        if (key1[k] < key1[f1]) f1 = k;
        if (key2[k] < key2[f2]) f2 = k;
    }
    // the supports along the first direction: egg 1's highest sample, egg 2's lowest
    int k1 = f1, j2 = f2;
    if (key1[f1] <= key2[f2])
        j2 = r2.lowest(r1.nx[f1], r1.ny[f1], f2);
    else
        k1 = r1.lowest(r2.nx[f2], r2.ny[f2], f1);
    int best = 0;
    for (int i = 0, a = 0, b = 0; i < 2 * kRim; ++i) {
        const int ka = (f1 + a) & (kRim - 1), kb = (f2 + b) & (kRim - 1);
        double nc, ns, v;
        if (b == kRim || (a < kRim && key1[ka] <= key2[kb])) {
            nc = r1.nx[ka];
            ns = r1.ny[ka];
            k1 = ka;
            j2 = r2.forward_lowest(nc, ns, j2, &v);  // egg 2's lowest along n
            ++a;
        } else {
            nc = -r2.nx[kb];
            ns = -r2.ny[kb];
            j2 = kb;
            k1 = r1.forward_lowest(-nc, -ns, k1, &v);  // egg 1's highest along n
            ++b;
        }
        out[i] = Sample{nc, ns, nc * (r1.x[k1] - r2.x[j2]) + ns * (r1.y[k1] - r2.y[j2]), r1.c[k1], r1.s[k1],
                        r2.c[j2], r2.s[j2]};
        if (out[i].g < out[best].g) best = i;
    }
    return best;
}

// The samples' local minima (cyclic, angular order): `near`, the one
// nearest the direction (nc, ns) of the minimum found, and the others, the
// lowest first; gap2 bounds the square of the largest gap between
// neighbouring directions; `below`, the samples below the depth found.
// (Only dot products of directions enter: all may be given turned by pi.)
struct Valleys {
    int near, count;
    int others[2 * kRim];
    double gap2;
    unsigned below;  // the samples below `depth`
};
// (the samples of merged_samples, seen as a Fan is)
struct SampleList {
    const Sample *m;
    double nc(int k) const { return m[k].nc; }
    double ns(int k) const { return m[k].ns; }
    double value(int k) const { return m[k].g; }
};
template <int n, class Samples>
Valleys sampled_valleys(const Samples &m, double nc, double ns, double depth) {
    static_assert((n & (n - 1)) == 0, "n a power of 2: the indices wrap by a mask");
    Valleys v;  // (others[] is written up to count)
    v.near = -1;
    v.count = 0;
    v.below = 0u;
    double min_cos = 1.0;
    for (int i = 0; i < n; ++i) {
        const int prev = (i - 1) & (n - 1), next = (i + 1) & (n - 1);
        min_cos = min2(min_cos, m.nc(i) * m.nc(next) + m.ns(i) * m.ns(next));
        v.below |= static_cast<unsigned>(m.value(i) < depth) << i;
        if (m.value(i) > m.value(prev) || m.value(i) > m.value(next)) continue;
        int k = i;
        if (v.near < 0 || m.nc(k) * nc + m.ns(k) * ns > m.nc(v.near) * nc + m.ns(v.near) * ns) std::swap(k, v.near);
        if (k < 0) continue;
        int at = v.count++;  // insertion by value
        for (; at > 0 && m.value(v.others[at - 1]) > m.value(k); --at) v.others[at] = v.others[at - 1];
        v.others[at] = k;
    }
    v.gap2 = 4.9348022005446793 * (1.0 - min_cos);  // (pi^2 / 2)(1 - cos gap) >= gap^2
    return v;
}

// The nested search from a sample, where the joint one gave up (after
// `joint`'s evaluations): Newton on phi, each support point by its own
// Newton search; where that does not converge, bisection on the sign of s'.
EGG_SIDE_CLONES MtdResult nested_mtd(const egg_shape &s1, const egg_shape &s2, const Frame &T, const Sample &m,
                                     const Settings &set, const MtdResult &joint) {
    Separation sep{s1, s2, T, set.tol, set.max_iter, {}, {}, 0.0, 0.0, 0.0, 0.0, 0, true};
    sep.w1.c = m.c1;
    sep.w1.s = m.sn1;
    sep.w2.c = m.c2;
    sep.w2.s = m.sn2;
    const PotentialAlong e = sep(m.nc, m.ns);
    Minimum mm = newton_minimize(sep, e, m.nc, m.ns, set.tol, set.max_iter, Goal::kMinimum);
    if (!mm.converged) mm = kink_descent(sep, mm, set);
    sep.supports(mm.c, mm.s);  // (the points where it stopped, to the search's tolerance)
    const double depth = mm.c * (sep.P1x - sep.P2x) + mm.s * (sep.P1y - sep.P2y);
    return MtdResult{mm.c, mm.s, depth, sep.P1x, sep.P1y, sep.P2x, sep.P2y,
                     joint.evaluations + sep.evaluations + mm.evaluations, mm.converged && sep.converged};
}

// One depth search: the two eggs' rims, the lowest minimum found, and the
// evaluations spent.
struct MtdSearch {
    const egg_shape &s1, &s2;
    const Frame &T;
    const Settings &set;
    Rim r1, r2;
    MtdResult r;
    int evaluations;

    // (from phase 0's descent, when it found a minimum: a candidate, and its evaluations)
    MtdSearch(const egg_shape &a, const egg_shape &b, const Frame &T12, const Settings &st, const MtdResult &first,
              bool found)
        : s1(a), s2(b), T(T12), set(st), r1(a), r2(b), r(found ? first : MtdResult{}), evaluations(first.evaluations) {
        r1.move(T);
        if (!found) r.depth = HUGE_VAL;
    }
    // a descent from a sample: the joint search, or where it gives up the nested one
    void descend(const Sample &m) {
        MtdResult j;  // (joint_mtd sets every field when it converges; nested_mtd when not)
        j.evaluations = 0;
        if (!joint_mtd(s1, s2, T, m.nc, m.ns, m.c1, m.sn1, m.c2, m.sn2, set, false, &j)) j = nested_mtd(s1, s2, T, m, set, j);
        evaluations += j.evaluations;
        if (j.depth < r.depth)
            r = j;
        else if (!j.converged)
            r.converged = false;
    }
    // Another valley is searched from a sampled one unless that lies above
    // the minimum found by more than a valley's bottom can lie below a
    // sample: half the largest curvature of s (rho1 + rho2 at most) times
    // the square of the largest gap between sampled directions.  (A sample's
    // s is never above the true one: its support points are boundary
    // points, not the farthest ones.)
    bool may_hide(double g, double gap2) const { return g < r.depth + 0.5 * (r1.rho_max + r2.rho_max) * gap2; }
    MtdResult finish() {
        r.evaluations = evaluations;
        return r;
    }
};

// What phase 1 leaves to search.
enum class Left {
    kNothing,    // apart, or the one valley below the curvature floor
    kFlatFaces,  // a light depth: with two flat faces, phase 4's descents
    kDeep,       // phases 2 to 4
};

// Phase 1: one egg's 8 directions, that of the larger curvature radius, so
// that the other's samples approximate its support the better.  The first
// descent settles the pair if it finds a separating direction, or a
// minimum below the sum of the eggs' curvature floors: s has one critical
// point below that sum (docs/definitions.md, "One valley below the
// curvature floor").  A light depth (kLightDepth) above it is settled
// after a descent from the lowest other sampled valley that may hide a
// lower minimum and from every sample below the minimum found.
Left light_fan(MtdSearch &q, bool from1, Sample *start) {
    (from1 ? q.r1 : q.r2).normals();
    const Fan fan = from1 ? Fan(q.r1, q.r2, true) : Fan(q.r2, q.r1, false);
    const egg_shape &other = from1 ? q.s2 : q.s1;
    *start = fan.sample(fan.best, other, q.T);
    q.descend(*start);
    if (!(q.r.depth > 0.0)) return Left::kNothing;  // a separating direction: apart, whatever the other valleys
    if (q.r.converged && q.r.depth < curvature_radius_floor(q.s1) + curvature_radius_floor(q.s2)) return Left::kNothing;
    const double size = min2(min2(q.s1.a, q.s1.b), min2(q.s2.a, q.s2.b));
    if (!(q.r.depth < kLightDepth * size)) return Left::kDeep;
    const double sign = from1 ? 1.0 : -1.0;  // (the fan's directions are sign times own's normals)
    const Valleys v = sampled_valleys<kRim>(Fan::Normals{fan}, sign * q.r.nc, sign * q.r.ns, q.r.depth);
    if (v.count > 0 && q.may_hide(fan.g[v.others[0]], v.gap2)) q.descend(fan.sample(v.others[0], other, q.T));
    const unsigned below = v.below & ~(1u << fan.best);
    for (int k = 0; below != 0u && k < kRim; ++k)
        if ((below >> k & 1u) && fan.g[k] < q.r.depth) q.descend(fan.sample(k, other, q.T));
    return Left::kFlatFaces;
}

// Phase 2: both eggs' directions, 16 in all, merged in angular order (phase
// 1 turned one egg's into normals: the other's now; normals() turns them in
// place, once).  With a flat face, a descent from the lowest; else from
// every sampled valley that may hide a lower minimum, the lowest first (the
// nearest too: it may lie in another valley; not phase 1's start again).
void merged_valleys(MtdSearch &q, bool flat, bool from1, Sample *start) {
    (from1 ? q.r2 : q.r1).normals();
    Sample samples[2 * kRim];
    const int best = merged_samples(q.r1, q.r2, samples);
    if (flat) {
        *start = samples[best];
        q.descend(*start);
        return;
    }
    const Valleys v = sampled_valleys<2 * kRim>(SampleList{samples}, q.r.nc, q.r.ns, q.r.depth);
    const bool again = v.near >= 0 && samples[v.near].nc == start->nc && samples[v.near].ns == start->ns;
    if (v.near >= 0 && !again && q.may_hide(samples[v.near].g, v.gap2)) q.descend(samples[v.near]);
    for (int i = 0; i < v.count; ++i)
        if (q.may_hide(samples[v.others[i]].g, v.gap2)) q.descend(samples[v.others[i]]);
}

// Phase 3 (deep pairs and flat faces): the rim's samples can miss the valley
// of the minimum (several valleys of nearly one height; a flat face's
// normals bunch at its corners).  s and s' exactly, at kEven evenly spaced
// directions; each valley between two of them (s' turning from negative to
// positive) searched from its lower side.  Returns what the exact
// evaluations spent (accounted by the caller, after phase 4, as the search
// always has).
struct Spent {
    int evaluations;
    bool converged;
};
Spent even_directions(MtdSearch &q) {
    constexpr int kEven = 32;
    Sample even[kEven];
    double slope[kEven];
    Separation sep{q.s1, q.s2, q.T, q.set.tol, q.set.max_iter, {}, {}, 0.0, 0.0, 0.0, 0.0, 0, true};
    for (int i = 0, k = 0, j = 0; i < kEven; ++i) {
        const double nc = std::cos(kTwoPi * i / kEven), ns = std::sin(kTwoPi * i / kEven);
        k = q.r1.lowest(-nc, -ns, k);
        j = q.r2.lowest(nc, ns, j);
        sep.w1.c = q.r1.c[k];
        sep.w1.s = q.r1.s[k];
        sep.w2.c = q.r2.c[j];
        sep.w2.s = q.r2.s[j];
        const PotentialAlong e = sep(nc, ns);
        even[i] = Sample{nc, ns, e.g, sep.w1.c, sep.w1.s, sep.w2.c, sep.w2.s};
        slope[i] = e.g1;
    }
    for (int i = 0; i < kEven; ++i) {
        const int next = (i + 1) % kEven;
        if (slope[i] < 0.0 && slope[next] > 0.0) q.descend(even[i].g <= even[next].g ? even[i] : even[next]);
    }
    return Spent{sep.evaluations, sep.converged};
}

// Phase 4 (deep high-K pairs, light ones with two flat faces): the V of a
// flat face itself, the face's normal as the direction (n from egg 1 to egg
// 2, in egg 2's frame), the support point at the face's middle, the other
// egg's at its sample farthest along -n (so that the joint search starts at
// a support's maximum, not at the point some other direction chose).
void flat_face_starts(MtdSearch &q) {
    if (is_high_k(q.s1)) {
        const double nc = -q.T.r00, ns = -q.T.r10;  // egg 1's local -x
        const int j = q.r2.lowest(nc, ns, 0);
        q.descend(Sample{nc, ns, 0.0, -1.0, 0.0, q.r2.c[j], q.r2.s[j]});
    }
    if (is_high_k(q.s2)) {
        const int k = q.r1.lowest(-1.0, 0.0, 0);
        q.descend(Sample{1.0, 0.0, 0.0, q.r1.c[k], q.r1.s[k], -1.0, 0.0});
    }
}

// Phase 0's start: the line of the centres, each egg's support point where
// an ellipse of its radii has it.
struct CentreLine {
    double nc, ns, c1, sn1, c2, sn2;
};
// (false: coincident centres, no line; a deep pair)
bool centre_line_start(const egg_shape &s1, const egg_shape &s2, const Frame &T, CentreLine *st) {
    if (T.ox == 0.0 && T.oy == 0.0) return false;
    // from egg 1 to egg 2 (egg 1 at T's offset), scaled first: an offset
    // of 1e-160, whose square is subnormal, still gives a unit vector
    unit_scaled(-T.ox, -T.oy, &st->nc, &st->ns);
    const double nc = st->nc, ns = st->ns;
    unit(s1.a * (T.r00 * nc + T.r10 * ns), s1.b * (T.r01 * nc + T.r11 * ns), &st->c1, &st->sn1);  // egg 1's along n
    unit(-s2.a * nc, -s2.b * ns, &st->c2, &st->sn2);                                              // egg 2's along -n
    return true;
}
// Phase 0 settles the pair at this depth of its minimum.
inline bool settles(const egg_shape &s1, const egg_shape &s2, double depth) {
    return !(depth > 0.0) || depth < curvature_radius_floor(s1) + curvature_radius_floor(s2);
}

// Phase 0: the joint search from the line of centres, each egg's start
// where an ellipse of its radii has its support point (no rim yet).  It
// settles the pair, as phase 1's first descent does, at a separating
// direction (a near miss) or at a minimum below the sum of the curvature
// floors (a light depth); either holds whatever the start.  Otherwise its
// minimum, if it found one, is a candidate for the phases.  (false: not
// settled; *found: r is a minimum.)
bool centre_line_descent(const egg_shape &s1, const egg_shape &s2, const Frame &T, const Settings &set,
                         MtdResult *r, bool *found) {
    r->evaluations = 0;
    *found = false;
    CentreLine st;
    if (!centre_line_start(s1, s2, T, &st)) return false;
    *found = joint_mtd(s1, s2, T, st.nc, st.ns, st.c1, st.sn1, st.c2, st.sn2, set, true, r);
    return *found && settles(s1, s2, r->depth);
}

MtdResult newton_mtd(const egg_shape &s1, const egg_shape &s2, const Frame &T, const PairKind &kind,
                     const Settings &set) {
    MtdResult first;
    bool found;
    if (centre_line_descent(s1, s2, T, set, &first, &found)) return first;
    MtdSearch q(s1, s2, T, set, first, found);
    const bool from1 = q.r1.rho_max >= q.r2.rho_max;
    Sample start{};
    const Left left = light_fan(q, from1, &start);
    if (left != Left::kDeep) {
        if (left == Left::kFlatFaces && kind.flat_faces) flat_face_starts(q);  // two flat faces: their own Vs
        return q.finish();
    }
    merged_valleys(q, kind.high_k, from1, &start);
    const Spent even = even_directions(q);
    flat_face_starts(q);
    q.evaluations += even.evaluations;
    q.r.converged = q.r.converged && even.converged;
    return q.finish();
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
    const int samples = 64 + static_cast<int>(min2(16.0 * (s1.aspect + s2.aspect) + (K > kHighK ? 8.0 / std::sqrt(1.0 - K) : 0.0), 4096.0));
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

// EGG_SOLVER_CHECKED compares verdicts and depths (0 when apart).
Verdict mtd_verdict(const MtdResult &r) { return Verdict{r.depth > 0.0, max2(r.depth, 0.0)}; }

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

// The gap the near-miss bound proves at j (proved_gap), 0 where it proves none.
inline double joint_gap(const JointPoint &j, const egg_shape &s1, const egg_shape &s2) {
    NearMiss<double> b;
    return proves_apart(j, s1, s2, &b) ? proved_gap(-j.depth - b.slack / b.room, s1, s2) : 0.0;
}

// The gap that the direction n (egg 2's frame, from egg 1 towards egg 2)
// proves at egg 1's boundary point (c1, sn1) and egg 2's (c2, sn2), its
// local (cos t, sin t): the near-miss bound, which holds at any two points
// facing along n (docs/definitions.md, "Gaps"); 0 where they do not face
// along it or it does not separate them.
double facing_gap(const egg_shape &s1, const egg_shape &s2, const Frame &T, double nc, double ns, double c1,
                  double sn1, double c2, double sn2) {
    return joint_gap(joint_point(s1, s2, T, nc, ns, c1, sn1, c2, sn2), s1, s2);
}

// The gap that the direction n of a search's answer proves: the bound at
// the two eggs' support points along it, made afresh (the answer keeps no
// tangents).
double direction_gap(const egg_shape &s1, const egg_shape &s2, const Frame &T, double nc, double ns,
                     const Settings &set) {
    const double ux = T.r00 * nc + T.r10 * ns, uy = T.r01 * nc + T.r11 * ns;  // n in egg 1's frame
    double c1, sn1, c2, sn2;
    unit(s1.a * ux, s1.b * uy, &c1, &sn1);  // (started where an ellipse of the radii has them)
    unit(-s2.a * nc, -s2.b * ns, &c2, &sn2);
    const Support w1 = support_of(s1, ux, uy, c1, sn1, set.tol, set.max_iter);
    const Support w2 = support_of(s2, -nc, -ns, c2, sn2, set.tol, set.max_iter);
    return facing_gap(s1, s2, T, nc, ns, w1.c, w1.s, w2.c, w2.s);
}

// A pair's state as its hint: the direction (egg 2's frame) turned into
// the world's, of `length` kApartHint for a separating one and
// kTouchingHint for a touching pair's normal (the next call then goes
// straight to the search: the bound would not prove), the points'
// (cos t, sin t) as they are.
constexpr double kApartHint = 1.0, kTouchingHint = 1.5;
inline void write_hint(const PairFrame &f, double nc, double ns, double c1, double sn1, double c2, double sn2,
                       double length, double *h) {
    h[0] = (f.c2 * nc - f.sn2 * ns) * length;
    h[1] = (f.sn2 * nc + f.c2 * ns) * length;
    h[2] = c1;
    h[3] = sn1;
    h[4] = c2;
    h[5] = sn2;
}

// A touching pair's contact from the whole search (penetration_impl) as
// its hint: the normal, and each point's (cos t, sin t) on its own egg
// (x = a cos t in the egg's frame; sin t from cos t, to the hint's
// accuracy: none is needed).
inline void answer_hint(const egg_shape &s1, const egg_pose &q1, const egg_shape &s2, const egg_pose &q2,
                        const PairFrame &f, const egg_contact &c, double *h) {
    auto parameter = [](const egg_shape &S, const egg_pose &q, double cs, double sn, const double g[2], double *t) {
        double p[2];
        to_local(S, q, cs, sn, g, p);
        const double ct = max2(-1.0, min2(1.0, p[0] / S.a));
        t[0] = ct;
        t[1] = std::copysign(std::sqrt(1.0 - ct * ct), p[1]);
    };
    h[0] = kTouchingHint * c.normal[0];
    h[1] = kTouchingHint * c.normal[1];
    parameter(s1, q1, f.c1, f.sn1, c.p1, h + 2);
    parameter(s2, q2, f.c2, f.sn2, c.p2, h + 4);
}

// A hint's pair of numbers (x, y), x^2 + y^2 = r2, is used only if its
// length is from 0.5 to 2, and then made unit unless it is already, to a
// few roundings (hint_start): a hint is a caller's guess, and whatever it
// holds, only boundary points and a unit direction enter the bound.
inline bool unit_length(double r2) { return r2 > 0.25 && r2 < 4.0; }

// A hint as a start of the first descent (egg 2's frame); false where it
// holds none.  *touching: it is a touching pair's (its direction longer
// than the mean of kApartHint and kTouchingHint).
bool hint_start(const PairFrame &f, const double *h, CentreLine *st, bool *touching) {
    // (the three lengths tested first, then made unit side by side: tested
    // one by one, each square root waited on the last)
    const double r2 = h[0] * h[0] + h[1] * h[1], r2p1 = h[2] * h[2] + h[3] * h[3], r2p2 = h[4] * h[4] + h[5] * h[5];
    if (!(unit_length(r2) && unit_length(r2p1) && unit_length(r2p2))) return false;
    constexpr double kBetween = 0.5 * (kApartHint + kTouchingHint);
    *touching = r2 > kBetween * kBetween;
    // A hint this library wrote is of its length to a few roundings, and is
    // taken as it is (the direction scaled back by a constant): its points
    // lie off the boundary by about 2e-15 of the egg's size, far inside
    // the 1e-12 that gaps give up for rounding (proved_gap) and the
    // search's accuracy.  Any other is made unit.  (The square roots and
    // divisions, on the way to the lanes, were 5% of a pack's step.)
    constexpr double kInvTouching = 1.0 / kTouchingHint, kInvApart = 1.0 / kApartHint, kNearUnit = 4e-15;
    const double inv = *touching ? kInvTouching : kInvApart;
    const bool as_written = max2(std::fabs(r2 * (inv * inv) - 1.0), max2(std::fabs(r2p1 - 1.0), std::fabs(r2p2 - 1.0))) <
                            kNearUnit;
    const double r = as_written ? inv : 1.0 / std::sqrt(r2);
    const double rp1 = as_written ? 1.0 : 1.0 / std::sqrt(r2p1), rp2 = as_written ? 1.0 : 1.0 / std::sqrt(r2p2);
    const double nx = h[0] * r, ny = h[1] * r;
    st->c1 = h[2] * rp1;
    st->sn1 = h[3] * rp1;
    st->c2 = h[4] * rp2;
    st->sn2 = h[5] * rp2;
    st->nc = f.c2 * nx + f.sn2 * ny;
    st->ns = f.c2 * ny - f.sn2 * nx;
    return true;
}

// A hint's gap (egg_batch_contacts_hinted): the bound at its points along
// its direction, in today's poses (hint_gap_lanes).  A gap below
// kHintFloor of the smaller b does not count: there the pair is left to its
// search, so that a hint can never answer where the search's own verdict
// could differ from it.  A hint that proves a gap moves on by a step of
// joint_mtd's (downhill, as phase 0), so that from call to call it follows
// the pair's separating direction (the next call proves it anew).
constexpr double kHintFloor = 1e-9;

// The depth query, cloned as the pair query is (query.hpp), and internal
// for the same reason: the clones' dispatcher stays out of the symbols.
EGG_HOT_CLONES int penetration_impl(const egg_shape &s1, const egg_pose &q1, const egg_shape &s2,
                                    const egg_pose &q2, const Settings &set, egg_contact *out, bool *circles_apart,
                                    double *gap) {
    clear_contact(out);
    if (gap) *gap = 0.0;
    PairFrame f;
    const bool apart = !pair_frame(s1, q1, s2, q2, &f);
    if (circles_apart) *circles_apart = apart;
    // apart by the bounding circles or by the bounds' axes (classify.hpp: exact):
    // no search can then report an overlap, however thin the eggs
    if (gap && apart) *gap = circles_gap(s1, q1, s2, q2);
    if (apart || axes_settle(s1, s2, f.T12, gap)) return EGG_OK;
    const PairKind kind = classify_shapes(s1, s2);
    const bool circles = kind.circles;
    const MtdResult r = circles ? circles_mtd(s1, s2, f.T12)
                        : set.solver == EGG_SOLVER_GSL ? gsl_mtd(s1, s2, f.T12, set)
                                                       : newton_mtd(s1, s2, f.T12, kind, set);
    int status = r.converged ? EGG_OK : EGG_ENOCONV;
    int evaluations = r.evaluations;
    if (set.solver == EGG_SOLVER_CHECKED && !circles) {
        const MtdResult g = gsl_mtd(s1, s2, f.T12, set);
        evaluations += g.evaluations;
        status = cross_checked(status, mtd_verdict(r), mtd_verdict(g), min2(s1.b, s2.b), set);
    }
    out->status = status;
    out->iterations = evaluations;
    if (!(r.depth > 0.0)) {  // a separating direction: apart
        if (gap) *gap = direction_gap(s1, s2, f.T12, r.nc, r.ns, set);
        return status;
    }
    out->touching = 1;
    out->overlap = r.depth;
    write_points(s2, q2, f, r.nc, r.ns, r.P1x, r.P1y, r.P2x, r.P2y, out);
    return status;
}

}  // namespace

int penetration_query(const egg_shape &s1, const egg_pose &q1, const egg_shape &s2, const egg_pose &q2,
                      const Settings &set, egg_contact *out, bool *circles_apart, double *gap) {
    return penetration_impl(s1, q1, s2, q2, set, out, circles_apart, gap);
}

// ---- phase 0 in lock-step, for the batch ------------------------------------
//
// kDepthLanes pairs' centre-line descents advanced together, one joint
// Newton step per lane and round, every decision a lane mask (lanes.hpp):
// joint_mtd's operations in the same order, so that each lane gives the
// bits of the one-at-a-time query (ellipses and circles as eggs with K = 0,
// the same values: lockstep.hpp).  One pair's steps wait on their divisions
// and square roots; other pairs' steps fill that wait.  A pair that phase 0
// does not settle goes through the one-at-a-time query.
namespace {

constexpr int kDepthLanes = 8, kDepthGroups = kDepthLanes / kWidth;

// Lane states.
constexpr double kDescending = 0.0;
constexpr double kApart = 1.0;      // the near-miss stop: the result is written
constexpr double kConverged = 2.0;  // the last step's points still to compute
constexpr double kGivenUp = 3.0;    // joint_mtd's false: the one-at-a-time query
constexpr double kRiding = 4.0;     // apart (written); descends on for a wider gap while its group works

struct DepthLanes {
    // per lane: the shapes, egg 1's frame into egg 2's, the curvature ceilings
    Vd a1[kDepthGroups], b1[kDepthGroups], K1[kDepthGroups], q1[kDepthGroups];
    Vd a2[kDepthGroups], b2[kDepthGroups], K2[kDepthGroups], q2[kDepthGroups];
    Vd r00[kDepthGroups], r01[kDepthGroups], r10[kDepthGroups], r11[kDepthGroups], ox[kDepthGroups], oy[kDepthGroups];
    Vd rho1[kDepthGroups], rho2[kDepthGroups];
    // the descent, and the result of a lane that ended (egg 2's frame)
    Vd nc[kDepthGroups], ns[kDepthGroups], c1[kDepthGroups], sn1[kDepthGroups], c2[kDepthGroups], sn2[kDepthGroups];
    Vd last[kDepthGroups], evals[kDepthGroups], state[kDepthGroups];
    Vd depth[kDepthGroups], P1x[kDepthGroups], P1y[kDepthGroups], P2x[kDepthGroups], P2y[kDepthGroups];
    // a separating direction's near-miss bound, slack / room (room 0: none)
    Vd slack[kDepthGroups], room[kDepthGroups];

    static double &at(Vd *v, int l) { return reinterpret_cast<double *>(v)[l]; }
    static double at(const Vd *v, int l) { return reinterpret_cast<const double *>(v)[l]; }
    void fill(int l, const egg_shape &s1, const egg_shape &s2, const Frame &T, const CentreLine &st) {
        at(a1, l) = s1.a; at(b1, l) = s1.b; at(K1, l) = s1.K; at(q1, l) = 1.0 - s1.K;
        at(a2, l) = s2.a; at(b2, l) = s2.b; at(K2, l) = s2.K; at(q2, l) = 1.0 - s2.K;
        at(r00, l) = T.r00; at(r01, l) = T.r01; at(r10, l) = T.r10; at(r11, l) = T.r11; at(ox, l) = T.ox; at(oy, l) = T.oy;
        at(rho1, l) = curvature_radius_ceiling(s1);
        at(rho2, l) = curvature_radius_ceiling(s2);
        at(nc, l) = st.nc; at(ns, l) = st.ns; at(c1, l) = st.c1; at(sn1, l) = st.sn1; at(c2, l) = st.c2; at(sn2, l) = st.sn2;
        at(last, l) = 0.0;
        at(evals, l) = 0.0;
        at(state, l) = kDescending;
        at(room, l) = 0.0;
    }
    // the two eggs' boundary points at the lanes' parameters, group v
    CurvePointT<Vd> point1(int v) const {
        return egg_curve_point_of(a1[v], b1[v], K1[v], q1[v], c1[v], sn1[v], 1.0 + c1[v]);
    }
    CurvePointT<Vd> point2(int v) const {
        return egg_curve_point_of(a2[v], b2[v], K2[v], q2[v], c2[v], sn2[v], 1.0 + c2[v]);
    }
    // lane l's direction and points as its pair's hint (f: its frame)
    void hint(int l, const PairFrame &f, double length, double *h) const {
        write_hint(f, at(nc, l), at(ns, l), at(c1, l), at(sn1, l), at(c2, l), at(sn2, l), length, h);
    }
    // lanes [n, kDepthLanes) repeat lane 0 (valid numbers; depth_lanes_run idles them)
    void pad(int n) {
        Vd *const fields[] = {a1, b1, K1, q1, a2, b2, K2, q2, r00, r01, r10, r11, ox, oy, rho1, rho2,
                              nc, ns, c1, sn1, c2, sn2, last, evals, state, room};
        for (Vd *f : fields)
            for (int l = n; l < kDepthLanes; ++l) at(f, l) = at(f, 0);
    }
};

// joint_mtd's model and step (joint_point, proves_apart, joint_step with
// downhill) for the lanes of group v: the same operations in the same
// order, so each lane has the bits of the one-at-a-time search.
struct LaneStep {
    CurvePointT<Vd> q;                  // egg 2's point
    Vd P1x, P1y, depth;                 // egg 1's point, the depth along n
    NearMiss<Vd> b;                     // the near-miss bound at the points
    Vm apart;                           // proves_apart
    Vd dphi, dt1, dt2, longest;         // the step, shortened to the trust region
    Vm newton, model;                   // a Newton step; joint_step's true
};
EGG_INLINE LaneStep lane_step(const DepthLanes &L, int v) {
    LaneStep j;
    const Vd nc = L.nc[v], ns = L.ns[v];
    const CurvePointT<Vd> p = L.point1(v);
    const CurvePointT<Vd> &q = j.q = L.point2(v);
    const Vd ux = L.r00[v] * nc + L.r10[v] * ns, uy = L.r01[v] * nc + L.r11[v] * ns;
    const Vd vx = -uy, vy = ux;
    const Vd G1 = p.dx * ux + p.dy * uy, H1 = p.ddx * ux + p.ddy * uy, M1 = p.dx * vx + p.dy * vy;
    const Vd G2 = q.dx * nc + q.dy * ns, H2 = q.ddx * nc + q.ddy * ns, M2 = q.dy * nc - q.dx * ns;
    j.P1x = L.r00[v] * p.x + L.r01[v] * p.y + L.ox[v];
    j.P1y = L.r10[v] * p.x + L.r11[v] * p.y + L.oy[v];
    const Vd Dx = j.P1x - q.x, Dy = j.P1y - q.y;
    const Vd depth = j.depth = nc * Dx + ns * Dy, G3 = nc * Dy - ns * Dx;
    j.b = near_miss(G1, M1, G2, M2, L.rho1[v], L.rho2[v]);
    j.apart = all_of(all_of(depth < 0.0, all_of(M1 > 0.0, M2 < 0.0)), j.b.slack < -depth * j.b.room);
    const Vd B1 = M1, B2 = -M2;
    const Vd iH1 = 1.0 / H1, iH2 = 1.0 / H2;
    const Vd S2 = -depth - B1 * M1 * iH1 - B2 * M2 * iH2;
    j.newton = S2 > 0.0;  // (else the longest step downhill: joint_mtd's downhill)
    const Vd descent = -G3 + B1 * G1 * iH1 + B2 * G2 * iH2;
    Vd dphi = select(j.newton, descent / S2, copysign_of(splat(0.2), descent));
    Vd dt1 = (-G1 - M1 * dphi) * iH1, dt2 = (-G2 - M2 * dphi) * iH2;
    const Vd longest = j.longest = max2(abs_of(dphi) * 5.0, max2(abs_of(dt1), abs_of(dt2)) * 2.5);
    j.model = all_of(all_of(H1 < 0.0, H2 > 0.0), longest < 1e3);
    const Vm shorten = longest > 1.0;
    if (any_lane(shorten)) {  // (rare near an answer: the steps then need not wait on this division)
        const Vd shorter = 1.0 / longest;
        dphi = select(shorten, dphi * shorter, dphi);
        dt1 = select(shorten, dt1 * shorter, dt1);
        dt2 = select(shorten, dt2 * shorter, dt2);
    }
    j.dphi = dphi;
    j.dt1 = dt1;
    j.dt2 = dt2;
    return j;
}

// joint_mtd's loop over lanes [0, n) (the rest idle); kGaps: and each
// separating direction's bound (egg_batch_contacts_gaps)
template <bool kGaps>
EGG_INLINE void depth_lanes_run(DepthLanes &L, int n, const Settings &set) {
    const Vd lane0 = {0.0, 1.0, 2.0, 3.0};
    for (int v = 0; v < kDepthGroups; ++v) {
        const Vm used = lane0 + static_cast<double>(v * kWidth) < static_cast<double>(n);
        L.state[v] = select(used, L.state[v], splat(kGivenUp));
    }
    const int iterations = set.max_iter < 30 ? set.max_iter : 30;
    const double tol = set.tol;
    bool any = true;
    for (int it = 0; it < iterations && any; ++it) {
        any = false;
        for (int v = 0; v < kDepthGroups; ++v) {
            const Vm active = L.state[v] == kDescending;
            if (!any_lane(active)) continue;
            const Vd nc = L.nc[v], ns = L.ns[v];
            const LaneStep j = lane_step(L, v);
            const Vd depth = j.depth, slack = j.b.slack, room = j.b.room, P1x = j.P1x, P1y = j.P1y;
            const CurvePointT<Vd> &q = j.q;
            const Vm apart = j.apart, newton = j.newton, model = j.model;
            const Vd dphi = j.dphi, dt1 = j.dt1, dt2 = j.dt2, longest = j.longest;
            Vd ncn = nc, nsn = ns, c1n = L.c1[v], sn1n = L.sn1[v], c2n = L.c2[v], sn2n = L.sn2[v];
            rotate(&ncn, &nsn, dphi);
            rotate(&c1n, &sn1n, dt1);
            rotate(&c2n, &sn2n, dt2);
            const Vd step = max2(abs_of(dphi), max2(abs_of(dt1), abs_of(dt2))), last = L.last[v];
            const Vm quadratic = step < 0.1 * last;
            const Vm converged = any_of(step < tol, all_of(quadratic, step * step * step < 1e-3 * tol * last * last));
            const Vm stop = all_of(active, apart), move = all_of(all_of(active, not_of(apart)), model);
            const Vm given_up = all_of(all_of(active, not_of(apart)), not_of(model));
            L.depth[v] = select(stop, depth, L.depth[v]);
            if constexpr (kGaps) {
                L.slack[v] = select(stop, slack, L.slack[v]);
                L.room[v] = select(stop, room, L.room[v]);
            }
            L.P1x[v] = select(stop, P1x, L.P1x[v]);
            L.P1y[v] = select(stop, P1y, L.P1y[v]);
            L.P2x[v] = select(stop, q.x, L.P2x[v]);
            L.P2y[v] = select(stop, q.y, L.P2y[v]);
            L.nc[v] = select(move, ncn, nc);
            L.ns[v] = select(move, nsn, ns);
            L.c1[v] = select(move, c1n, L.c1[v]);
            L.sn1[v] = select(move, sn1n, L.sn1[v]);
            L.c2[v] = select(move, c2n, L.c2[v]);
            L.sn2[v] = select(move, sn2n, L.sn2[v]);
            L.evals[v] = select(any_of(stop, move), L.evals[v] + 2.0, L.evals[v]);
            const Vd next_last = select(all_of(newton, longest <= 1.0), step, splat(0.0));
            L.last[v] = select(move, next_last, last);
            if constexpr (kGaps) {
                // a lane proved apart rides on with its group's steps (free:
                // the vectors compute every lane), keeping the widest gap
                // proved on its way (the depth there, for the gap alone);
                // its evaluations stay those of the stop (its own selects
                // in this branch: one set shared with `move` cost the gaps
                // batch 2% of its instructions)
                const Vm riding = L.state[v] == kRiding;
                if (any_lane(riding)) {
                    const Vm wider = all_of(all_of(riding, apart),
                                            -depth - slack / room > -L.depth[v] - L.slack[v] / L.room[v]);
                    L.depth[v] = select(wider, depth, L.depth[v]);
                    L.slack[v] = select(wider, slack, L.slack[v]);
                    L.room[v] = select(wider, room, L.room[v]);
                    const Vm ride = all_of(riding, all_of(model, not_of(converged)));
                    L.nc[v] = select(ride, ncn, L.nc[v]);
                    L.ns[v] = select(ride, nsn, L.ns[v]);
                    L.c1[v] = select(ride, c1n, L.c1[v]);
                    L.sn1[v] = select(ride, sn1n, L.sn1[v]);
                    L.c2[v] = select(ride, c2n, L.c2[v]);
                    L.sn2[v] = select(ride, sn2n, L.sn2[v]);
                    L.last[v] = select(ride, next_last, L.last[v]);
                    L.state[v] = select(all_of(riding, not_of(ride)), splat(kApart), L.state[v]);
                }
            }
            L.state[v] = select(stop, splat(kGaps ? kRiding : kApart),
                                select(given_up, splat(kGivenUp),
                                       select(all_of(move, converged), splat(kConverged), L.state[v])));
            any = any || any_lane(L.state[v] == kDescending);
        }
    }
    // the converged lanes' points, where the last step lands; the rest give up
    for (int v = 0; v < kDepthGroups; ++v) {
        const Vm done = L.state[v] == kConverged;
        L.state[v] = select(L.state[v] == kDescending, splat(kGivenUp), L.state[v]);
        if (!any_lane(done)) continue;
        const CurvePointT<Vd> p = L.point1(v);
        const CurvePointT<Vd> q = L.point2(v);
        const Vd P1x = L.r00[v] * p.x + L.r01[v] * p.y + L.ox[v], P1y = L.r10[v] * p.x + L.r11[v] * p.y + L.oy[v];
        L.P1x[v] = select(done, P1x, L.P1x[v]);
        L.P1y[v] = select(done, P1y, L.P1y[v]);
        L.P2x[v] = select(done, q.x, L.P2x[v]);
        L.P2y[v] = select(done, q.y, L.P2y[v]);
        L.depth[v] = select(done, L.nc[v] * (P1x - q.x) + L.ns[v] * (P1y - q.y), L.depth[v]);
        if constexpr (!kGaps) continue;
        // a minimum below 0 at points facing its direction separates: its
        // bound as at the near-miss stop
        const Vd nc = L.nc[v], ns = L.ns[v];
        const Vd ux = L.r00[v] * nc + L.r10[v] * ns, uy = L.r01[v] * nc + L.r11[v] * ns;
        const Vd G1 = p.dx * ux + p.dy * uy, M1 = p.dx * -uy + p.dy * ux;
        const Vd G2 = q.dx * nc + q.dy * ns, M2 = q.dy * nc - q.dx * ns;
        const NearMiss<Vd> b = near_miss(G1, M1, G2, M2, L.rho1[v], L.rho2[v]);
        const Vm faces = all_of(all_of(done, L.depth[v] < 0.0), all_of(M1 > 0.0, M2 < 0.0));
        L.slack[v] = select(faces, b.slack, L.slack[v]);
        L.room[v] = select(faces, b.room, L.room[v]);
    }
}

// The bound at each apart hint's points and the step that moves the hint
// on, for the lanes [0, n) of G at once (the rest idle; ellipses as eggs
// with K = 0: lockstep.hpp): lane_step's bits, as one at a time.  Per
// lane, G.depth holds the gap the bound proves before proved_gap (-1
// where it proves none), G.state 1 where the step is taken (joint_step's
// true), and G's descent the moved hint.  In a gas most candidates are
// such hints: one at a time, each waited on its square roots and divisions
// (side by side, 4% of an extreme gas's step).
EGG_INLINE void hint_gap_lanes(DepthLanes &G, int n) {
    G.pad(n);
    for (int v = 0; v < kDepthGroups && v * kWidth < n; ++v) {
        const LaneStep j = lane_step(G, v);
        G.depth[v] = select(j.apart, -j.depth - j.b.slack / j.b.room, splat(-1.0));
        rotate(&G.nc[v], &G.ns[v], j.dphi);
        rotate(&G.c1[v], &G.sn1[v], j.dt1);
        rotate(&G.c2[v], &G.sn2[v], j.dt2);
        G.state[v] = select(j.model, splat(1.0), splat(0.0));
    }
}

// The chunk, cloned as the pair query is (query.hpp), and internal for the
// same reason: the clones' dispatcher stays out of the symbols.  kGaps: gap
// is written (a separate instance: the plain batch's code stays as it was).
template <bool kGaps>
EGG_INLINE void chunk(const Scene &sc, const egg_pair *pairs, int begin, int end, const Settings &set,
                      egg_contact *out, bool *rejected, double *gap, double *hints, bool warm) {
    if constexpr (kGaps)
        for (int k = begin; k < end; ++k) gap[k - begin] = 0.0;
    auto one_at_a_time = [&](int k) {
        const egg_pair &p = pairs[k];
        penetration_query(sc.shapes[sc.shape_of[p.i]], sc.poses[p.i], sc.shapes[sc.shape_of[p.j]], sc.poses[p.j], set,
                          &out[k - begin], &rejected[k - begin], kGaps ? &gap[k - begin] : nullptr);
    };
    if (set.solver != EGG_SOLVER_NEWTON) {
        for (int k = begin; k < end; ++k) one_at_a_time(k);
        return;
    }
    AngleMemo angles;  // (each particle's cos and sin once per chunk)
    circles_and_angles(angles, sc, pairs, begin, end, rejected);
    DepthLanes L;
    PairFrame frames[kDepthLanes];
    int which[kDepthLanes], n = 0;
    auto lane_hint = [&](int l, double length) { L.hint(l, frames[l], length, hints + EGG_HINT_DOUBLES * which[l]); };
    // the lanes' results, as penetration_impl writes them
    auto flush = [&]() {
        L.pad(n);
        depth_lanes_run<kGaps>(L, n, set);
        for (int l = 0; l < n; ++l) {
            const egg_pair &p = pairs[which[l]];
            const egg_shape &s1 = sc.shapes[sc.shape_of[p.i]], &s2 = sc.shapes[sc.shape_of[p.j]];
            const double depth = DepthLanes::at(L.depth, l), state = DepthLanes::at(L.state, l);
            if (state == kGivenUp || !settles(s1, s2, depth)) {
                one_at_a_time(which[l]);
                // a touching pair the first descent gave up on (elongated
                // eggs crossing) may settle from its answer next time
                if constexpr (kGaps)
                    if (hints && warm && state == kGivenUp && out[which[l] - begin].touching)
                        answer_hint(s1, sc.poses[p.i], s2, sc.poses[p.j], frames[l], out[which[l] - begin],
                                    hints + EGG_HINT_DOUBLES * which[l]);
                continue;
            }
            egg_contact &c = out[which[l] - begin];
            c.status = EGG_OK;
            c.iterations = static_cast<int>(DepthLanes::at(L.evals, l));
            if (!(depth > 0.0)) {  // a separating direction: apart
                // the gap its direction proves (docs/definitions.md, "Gaps")
                if constexpr (kGaps) {
                    const double room = DepthLanes::at(L.room, l);
                    if (room > 0.0) gap[which[l] - begin] = proved_gap(-depth - DepthLanes::at(L.slack, l) / room, s1, s2);
                    if (hints && gap[which[l] - begin] > 0.0) lane_hint(l, kApartHint);  // (the next call's guess)
                }
                continue;
            }
            if constexpr (kGaps)
                if (hints && warm) lane_hint(l, kTouchingHint);  // (the next call's start)
            c.touching = 1;
            c.overlap = depth;
            write_points(s2, sc.poses[p.j], frames[l], DepthLanes::at(L.nc, l), DepthLanes::at(L.ns, l),
                         DepthLanes::at(L.P1x, l), DepthLanes::at(L.P1y, l), DepthLanes::at(L.P2x, l),
                         DepthLanes::at(L.P2y, l), &c);
        }
        n = 0;
    };
    // pairs[k] (eggs s1, s2) on its way to the lanes (not apart by the
    // circles), st its start if hinted
    auto descend = [&](int k, const egg_shape &s1, const egg_shape &s2, const PairFrame &f, CentreLine st,
                       bool hinted) EGG_LAMBDA_INLINE {
        // (a warm start skips the axes: its pair was touching or nearly so
        // at the last call, and the descent settles a miss as well)
        if (!hinted && axes_settle(s1, s2, f.T12, kGaps ? &gap[k - begin] : nullptr)) return;
        if (both_circles(s1, s2) || (!hinted && !centre_line_start(s1, s2, f.T12, &st))) {
            one_at_a_time(k);
            return;
        }
        L.fill(n, s1, s2, f.T12, st);
        frames[n] = f;
        which[n++] = k;
        if (n == kDepthLanes) flush();
    };
    // The apart hints wait for hint_gap_lanes, kDepthLanes at a time: a
    // hint that proves its pair apart settles it; any other is spent (its
    // direction made zero: none), or with warm the first descent's start.
    DepthLanes G;
    PairFrame gap_frames[kDepthLanes];
    CentreLine gap_starts[kDepthLanes];  // (G's descent moves on from them)
    int gap_which[kDepthLanes], ng = 0;
    auto gap_flush = [&]() EGG_LAMBDA_INLINE {
        hint_gap_lanes(G, ng);
        for (int l = 0; l < ng; ++l) {
            const int k = gap_which[l];
            const egg_pair &p = pairs[k];
            const egg_shape &s1 = sc.shapes[sc.shape_of[p.i]], &s2 = sc.shapes[sc.shape_of[p.j]];
            double *const h = hints + EGG_HINT_DOUBLES * k;
            const double bound = DepthLanes::at(G.depth, l);
            const double g = bound >= 0.0 ? proved_gap(bound, s1, s2) : 0.0;  // (joint_gap)
            if (g >= kHintFloor * min2(s1.b, s2.b)) {
                gap[k - begin] = g;
                if (DepthLanes::at(G.state, l) != 0.0) G.hint(l, gap_frames[l], kApartHint, h);
                continue;
            }
            h[0] = h[1] = 0.0;
            descend(k, s1, s2, gap_frames[l], gap_starts[l], warm);
        }
        ng = 0;
    };
    for (int k = begin; k < end; ++k) {
        const egg_pair &p = pairs[k];
        const egg_shape &s1 = sc.shapes[sc.shape_of[p.i]], &s2 = sc.shapes[sc.shape_of[p.j]];
        clear_contact(&out[k - begin]);
        CentreLine st{};  // (written by hint_start or centre_line_start before the lanes read it)
        bool hinted = false;  // st holds the pair's hint
        PairFrame f;
        const bool apart = rejected[k - begin];
        if (!apart) frame_with_angles(s1, sc.poses[p.i], s2, sc.poses[p.j], angles.of(p.i), angles.of(p.j), &f);
        // (as penetration_impl: apart by the circles or the axes, out stays zero)
        if constexpr (kGaps) {
            double *const h = hints ? hints + EGG_HINT_DOUBLES * k : nullptr;
            if (h && (h[0] != 0.0 || h[1] != 0.0)) {
                bool touching = false;
                hinted = !apart && hint_start(f, h, &st, &touching);
                if (hinted && !touching) {
                    G.fill(ng, s1, s2, f.T12, st);
                    gap_frames[ng] = f;
                    gap_starts[ng] = st;
                    gap_which[ng++] = k;
                    if (ng == kDepthLanes) gap_flush();
                    continue;
                }
                h[0] = h[1] = 0.0;
                hinted = hinted && warm;
            }
        }
        if (apart) {
            if constexpr (kGaps) gap[k - begin] = circles_gap(s1, sc.poses[p.i], s2, sc.poses[p.j]);
            continue;
        }
        descend(k, s1, s2, f, st, hinted);
    }
    if constexpr (kGaps)
        if (ng > 0) gap_flush();
    if (n > 0) flush();
}

EGG_HOT_CLONES void chunk_impl(const Scene &sc, const egg_pair *pairs, int begin, int end, const Settings &set,
                               egg_contact *out, bool *rejected) {
    chunk<false>(sc, pairs, begin, end, set, out, rejected, nullptr, nullptr, false);
}
EGG_HOT_CLONES void chunk_gaps_impl(const Scene &sc, const egg_pair *pairs, int begin, int end, const Settings &set,
                                    egg_contact *out, bool *rejected, double *gap, double *hints, bool warm) {
    chunk<true>(sc, pairs, begin, end, set, out, rejected, gap, hints, warm);
}

}  // namespace

void penetration_chunk(const Scene &sc, const egg_pair *pairs, int begin, int end, const Settings &set,
                       egg_contact *out, bool *rejected, double *gap, double *hints, bool warm) {
    if (gap) chunk_gaps_impl(sc, pairs, begin, end, set, out, rejected, gap, hints, warm);
    else chunk_impl(sc, pairs, begin, end, set, out, rejected);
}

}  // namespace egg
