// Queries on validated input: pair contact (by level), and egg against wall.
// The C API edge (api.cpp) validates, then calls these.
#pragma once

#include "eggcontact.h"
#include "pair.hpp"

#include <cmath>

// The pair, depth and wall queries and the batch's chunks are compiled twice
// on x86-64 with GCC: for the baseline and for x86-64-v3 (AVX2), whose
// three-operand instructions need ~15% fewer instructions; the loader picks
// one per CPU (an ifunc: no state of ours).  Everything they call is inlined
// into them (flatten), so the whole hot path gets the better code and no
// call boundaries.  Floating-point contraction is off in every build
// (-ffp-contract=off), so both clones give the same bits (the tests
// clones_same_bits and no_fused_multiply_add).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) && \
    !defined(EGG_NO_CLONES)
#define EGG_CLONES flatten, target_clones("arch=x86-64-v3", "default")
#define EGG_HOT_CLONES __attribute__((EGG_CLONES))
#else
#define EGG_HOT_CLONES
#endif
// Off the hot path (and not inlined into it by flatten): the GSL solver, rare branches.
#if defined(__GNUC__)
#define EGG_COLD __attribute__((noinline, cold))
#else
#define EGG_COLD
#endif
// Off the hot path but still searching (deep pairs): not inlined into the hot
// clone, and cloned and flattened itself, so that it runs the same code as
// the hot path's (the baseline clone's would cost 20% more instructions).
#if defined(EGG_CLONES)
#define EGG_SIDE_CLONES __attribute__((noinline, EGG_CLONES))
#elif defined(__GNUC__)
#define EGG_SIDE_CLONES __attribute__((noinline))
#else
#define EGG_SIDE_CLONES
#endif

namespace egg {

struct Settings {
    int solver;
    int max_iter;
    double tol;
    double check_tol;
};

enum class Level {
    kTouching,  // yes/no only: stop as soon as it is certain
    kContact,   // particular points, overlap, point, normal
    kDepth,     // the true depth (penetration_query)
};

// The GSL path's Brent tolerance for a setting.
// Newton's last step below tol leaves an error of about tol^2; Brent's
// bracket below tol leaves about tol.  Comparable accuracy from both (so that
// EGG_SOLVER_CHECKED compares like with like) needs Brent's bracket at tol^2,
// floored at 1e-12 rad (points to 1e-12 of the size, far inside the stated
// accuracy; tighter brackets stall on rounding near a kink).
inline double gsl_tolerance(const Settings &set) { return max2(set.tol * set.tol, 1e-12); }

// EGG_SOLVER_CHECKED: the Newton and GSL answers differ in the verdict, or
// in their overlaps (0 when apart) by more than check_tol times `scale`.
inline bool solvers_disagree(bool touching_n, double overlap_n, bool touching_g, double overlap_g, double scale,
                             const Settings &set) {
    return touching_n != touching_g || std::fabs(overlap_n - overlap_g) > set.check_tol * scale;
}

// Status EGG_OK, EGG_ENOCONV or EGG_EMISMATCH; out fully written for
// kContact, only touching, status and iterations for kTouching.
int pair_query(const egg_shape &s1, const egg_pose &q1, const egg_shape &s2, const egg_pose &q2,
               const Settings &set, Level level, egg_contact *out);

// The true depth (minimum translation distance) and common normal
// (penetration.cpp); status as pair_query.  *circles_apart (for the batch's
// statistics): the bounding circles settled the pair.
int penetration_query(const egg_shape &s1, const egg_pose &q1, const egg_shape &s2, const egg_pose &q2,
                      const Settings &set, egg_contact *out, bool *circles_apart = nullptr);

// origin and normal finite, normal non-zero (normalised here).
int wall_query(const egg_shape &s, const egg_pose &q, const double origin[2], const double normal[2],
               const Settings &set, egg_contact *out);


// ---- shared with the batch path (batch.cpp) ----

// The two particular points, in egg 2's local frame.
struct GpResult {
    bool touching;
    bool converged;
    int evaluations;
    double p1x, p1y;  // P1 on egg 1's boundary
    double p2x, p2y;  // P2 on egg 2's boundary
};

// Sampled starts for elongated pairs, whose potentials can have a valley at
// each place where one egg passes the other, narrower than the two cheap
// starts can tell apart, and for K > 0.9, whose potential is nearly flat
// behind the flattened blunt end.  Rounder, milder pairs need none.
inline int start_samples(const egg_shape &A, const egg_shape &B) {
    const double r = min2(max2(A.aspect, B.aspect), 64.0);  // (beyond a/b = 64: 512 starts, no more)
    const int n = r <= 3.0 ? 0 : 8 * static_cast<int>(std::ceil(r));
    return max2(A.K, B.K) > 0.9 && n < 32 ? 32 : n;
}

// How near a point of sh's frame is to the egg, for the test of deep pairs:
// the potential, but with the factor 1 + kx held at its least value on the
// egg, 1 - K, behind the blunt end, so that it grows with |y| there instead
// of opening into the ghost zones.  Below 0 exactly at the interior points
// (docs/definitions.md); equal to the potential wherever x >= -a.
inline double nearness(const egg_shape &sh, double x, double y) {
    const double L = max2(1.0 + sh.K_over_a * x, 1.0 - sh.K);
    return x * x * sh.inv_a2 + y * y * sh.inv_b2 * L - 1.0;
}

// A pair is deep when a mass centre lies inside the other egg or near it
// (nearness below kDeepNearness: within about 1.2 of its radii).  Only there
// can the potential along a boundary hold several valleys that the cheap
// starts cannot tell apart.  Light and moderate overlaps of comparable eggs
// rarely come this close (3 at first touch for equal circles); a small egg
// at a large one's side, or the tip of an elongated egg at another's flank,
// does: a near miss there pays for a second search.
constexpr double kDeepNearness = 0.5;
// ... and closer still (within about 1.07 of its radii, a centre inside
// included), where the particular points are checked too: a deep pair's
// verdict is what a near miss can get wrong, its points what an overlap can.
constexpr double kDeepPointsNearness = 0.15;

// The pair is deep (near21: egg 2's mass centre's nearness to egg 1, near12
// the reverse): the one test of the pair query and the batch.
inline bool deep_pair(double near21, double near12) { return min2(near21, near12) < kDeepNearness; }

// What the two particular-point searches start from (the pair query's and
// the batch's set-up): each mass centre's nearness to the other egg, and the
// directions between the centres.
struct PairStarts {
    double near21, near12;  // egg 2's mass centre's nearness to egg 1, and the reverse
    double u1x, u1y;        // from egg 1's mass centre towards egg 2's, in egg 1's frame
    double u2x, u2y;        // and the reverse, in egg 2's frame
};

inline PairStarts pair_starts(const egg_shape &s1, const egg_shape &s2, const Frame &T12, const Frame &T21) {
    // the mass centres (xc, 0): egg 2's in egg 1's frame, egg 1's in egg 2's
    const double c2x = T21.r00 * s2.xc + T21.ox, c2y = T21.r10 * s2.xc + T21.oy;
    const double c1x = T12.r00 * s1.xc + T12.ox, c1y = T12.r10 * s1.xc + T12.oy;
    return PairStarts{nearness(s1, c2x, c2y), nearness(s2, c1x, c1y), c2x - s1.xc, c2y, c1x - s2.xc, c1y};
}

// Starts of a search along A's boundary, as directions (x, y) ~ (cos t,
// sin t).  Facing u (A's frame, towards the other egg): the point whose
// (ellipse) normal is along u, and the point in direction u.
struct TwoStarts {
    double x1, y1, x2, y2;
};
inline TwoStarts facing_starts(const egg_shape &A, double ux, double uy) {
    return TwoStarts{A.a * ux, A.b * uy, A.b * ux, A.a * uy};
}
// From a hint h (a point of A's frame near the answer): the boundary point
// it projects to, x = a cos t, y = b sin t / sqrt(1 + K cos t) solved for t
// from h's x and y (exact on the boundary, sound on the flat blunt face).
// The second start is then the first facing one.
inline TwoStarts hint_starts(const egg_shape &A, double hx, double hy, double ux, double uy) {
    const double r = A.kind == EGG_KIND_EGG ? std::sqrt(max2(1.0 + A.K_over_a * hx, 0.0)) : 1.0;
    return TwoStarts{A.b * hx, A.a * hy * r, A.a * ux, A.b * uy};
}

// Egg 1's boundary enters egg 2 (f2(P1) = m1g < 0) but P2 is not inside egg
// 1 (m2g): unless egg 1 lies inside egg 2 (near12 < 0) the boundaries cross,
// so egg 2's enters egg 1 too, and P2 sits in a valley the search missed.
inline bool missed_valley(double m1g, double m2g, double near12) {
    return !(m2g < 0.0) && m1g < 0.0 && !(near12 < 0.0);
}

// Beyond this aspect ratio the GP pair queries test the boxes too: along a
// needle the boundary parameter cannot resolve the other egg (query.cpp).
constexpr double kNeedleAspect = 1e6;
// and beyond this K (a blunt face flat to 1e-9): near the face the potential
// is rounding noise (K = 1 - 4e-15 made a false contact).
constexpr double kFlatFaceK = 1.0 - 1e-9;

// Same shape at the same pose (an ellipse also turned by pi, a circle turned
// by anything): both minima are 0 and the particular points are anywhere.
inline bool same_set(const egg_shape &s1, const egg_shape &s2, const Frame &T) {
    if (s1.a != s2.a || s1.b != s2.b || s1.K != s2.K) return false;
    const double eps = 1e-15;
    if (std::fabs(T.ox) > eps * s1.a || std::fabs(T.oy) > eps * s1.a) return false;
    if (s1.kind == EGG_KIND_CIRCLE) return true;
    if (std::fabs(T.r10) > eps) return false;
    return T.r00 > 0.0 || s1.kind == EGG_KIND_ELLIPSE;
}

// A point of s's local frame, in global coordinates (pose angle's cos c, sin sn).
inline void to_global(const egg_shape &s, const egg_pose &q, double c, double sn, double x, double y, double g[2]) {
    x -= s.xc;
    g[0] = q.x + c * x - sn * y;
    g[1] = q.y + sn * x + c * y;
}

// What a pair query computes from the poses before solving.
struct PairFrame {
    double c1, sn1, c2, sn2;  // cos and sin of the two pose angles
    Frame T12;                // egg 1's local frame into egg 2's
};

// A touching pair's normal (ux, uy) and points P1, P2, all in egg 2's frame,
// written to out in global coordinates; the contact point is the midpoint
// taken in the local frame, then moved (no cancellation far from the origin).
inline void write_points(const egg_shape &s2, const egg_pose &q2, const PairFrame &f, double ux, double uy,
                         double p1x, double p1y, double p2x, double p2y, egg_contact *out) {
    const double c2 = f.c2, sn2 = f.sn2;
    out->normal[0] = c2 * ux - sn2 * uy;
    out->normal[1] = sn2 * ux + c2 * uy;
    to_global(s2, q2, c2, sn2, p1x, p1y, out->p1);
    to_global(s2, q2, c2, sn2, p2x, p2y, out->p2);
    to_global(s2, q2, c2, sn2, 0.5 * (p1x + p2x), 0.5 * (p1y + p2y), out->point);
}

// Two circles: the particular points (as the deepest points, the same two)
// on the line of centres, in egg 2's frame; (ux, uy) from egg 1 to egg 2.
struct CirclePoints {
    double ux, uy, p1x, p1y, p2x, p2y;
};
inline CirclePoints circle_points(const egg_shape &s1, const egg_shape &s2, const Frame &T12) {
    CirclePoints r;
    unit_scaled(-T12.ox, -T12.oy, &r.ux, &r.uy);  // egg 1's centre is T12's offset; egg 2's the origin
    r.p1x = T12.ox + s1.a * r.ux;
    r.p1y = T12.oy + s1.a * r.uy;
    r.p2x = -s2.a * r.ux;
    r.p2y = -s2.a * r.uy;
    return r;
}

// The boxes [-a, a] x [-bmax, bmax] about the two eggs' geometric centres
// (each egg lies in its own): separated along one of their four axes, the
// eggs are apart.  Exact, and cheap next to a Newton search: the batch runs
// it on every pair that passes the bounding circles (in a granular gas a
// fifth of the near misses end here), and so does the depth query (1% of
// its cost); the GP pair queries, mostly asked about touching pairs, do
// without it, but for needles and flat faces (kNeedleAspect, kFlatFaceK).
// Two circles skip it: their circles are exact.
// bmax from its closed form (geometry.hpp; recovering it from rmax, the box
// corner's distance, cancels to 0 when b is below the rounding of a: a/b =
// 4e9 made a touching pair "apart"); the margin, far above the rounding of
// T12, keeps every pair that touches to within 1e-12 of the sizes.
inline bool boxes_apart(const egg_shape &s1, const egg_shape &s2, const Frame &T12) {
    if (s1.kind == EGG_KIND_CIRCLE && s2.kind == EGG_KIND_CIRCLE) return false;
    const double h1 = widest_halfwidth(s1.b, s1.K), h2 = widest_halfwidth(s2.b, s2.K);
    const double margin = 1e-12 * (s1.a + s2.a + h1 + h2);
    const double ac = std::fabs(T12.r00), as = std::fabs(T12.r10);  // |cos|, |sin| of the relative angle
    // along egg 2's axes: egg 1's centre is T12's offset
    if (std::fabs(T12.ox) > s2.a + s1.a * ac + h1 * as + margin) return true;
    if (std::fabs(T12.oy) > h2 + s1.a * as + h1 * ac + margin) return true;
    // along egg 1's axes: the offset turned back into egg 1's frame
    const double u = T12.r00 * T12.ox + T12.r10 * T12.oy, v = T12.r01 * T12.ox + T12.r11 * T12.oy;
    if (std::fabs(u) > s1.a + s2.a * ac + h2 * as + margin) return true;
    return std::fabs(v) > h1 + s2.a * as + h2 * ac + margin;
}

// The bounding-circle test of egg_precheck (false: apart, nothing to solve),
// then the frame.
bool pair_frame(const egg_shape &s1, const egg_pose &q1, const egg_shape &s2, const egg_pose &q2, PairFrame *f);

// A touching pair's contact from its particular points (level kContact):
// overlap, normal (made continuous below a tiny overlap), global points.
int pair_finish(const egg_shape &s1, const egg_shape &s2, const egg_pose &q2, const PairFrame &f,
                const GpResult &r, int status, int evaluations, const Settings &set, egg_contact *out);

}  // namespace egg
