// What kind of pair this is, decided once: every choice of path that the
// pair query, the depth query and the batch make reads the facts below, and
// every threshold behind them is named here.
#pragma once

#include "eggcontact.h"
#include "pair.hpp"

#include <cmath>

namespace egg {

enum class Level {
    kTouching,  // yes/no only: stop as soon as it is certain
    kContact,   // particular points, overlap, point, normal
    kDepth,     // the true depth (penetration_query)
};

// ---- thresholds ----

// Beyond this aspect ratio the GP potential along the other egg's boundary
// can hold a valley at each place where one egg passes the other, narrower
// than the two cheap starts tell apart: the searches sample their starts
// (where the cheap starts' answer is not certain, kLightOverlap below).
constexpr double kElongatedAspect = 3.0;
// (sampled starts grow with the aspect ratio up to this one, then stay)
constexpr double kMostSampledAspect = 64.0;
// Sampled starts per unit of the larger aspect ratio: with 2 the verdict
// sweep (bench/verdicts.c) finds no disagreement in 4e6 pairs, with 1 it
// does (issue 24).
constexpr int kSamplesPerAspect = 2;
// Beyond this K the blunt end is nearly flat: its normals bunch at the
// face's corners (the depth) and a uniform grid in the boundary parameter
// can step over the face (the GP second look samples it densely).  The GP
// searches need no sampled starts for it: their one trap there, a stop on
// the other egg's ghost line just short of a valley, is searched past
// (query.cpp, search_best).
constexpr double kHighK = 0.9;
// Beyond this K on both eggs, two faces flat enough that one egg's 8
// sampled directions (with the other's 8 boundary samples, which do not
// resolve its face's corners) can miss the valley of a light depth: the
// depth searches from each face's own direction too.  Measured (issue 24,
// the light fan alone against the fan and the faces' starts, 1.2e7 random
// pairs of high K): the 137 pairs whose depth differed all had both K above
// 0.986; 3e6 pairs with one egg's K in [0.95, 0.986] gave none.  0.97 keeps
// a factor 2 in 1 - K, which sets the blunt end's curvature radius,
// b^2 / (a (1 - K)).
constexpr double kFlatFacesK = 0.97;
// The GP searches of elongated pairs start from the two cheap starts alone,
// and sample (above) only where what those find is not certain: a miss that
// no separating line proves (query.cpp, separated_at), or an overlap
// |P1 - P2| of kLightOverlap or more of the smaller b, where either
// boundary can hold several valleys inside the other egg.  Measured (issue
// 24): the tests' moderate pairs rotated through deeper contact and the
// extreme grid need the samples at 1 (overlaps of 1.3 b there), pass at 0.5;
// 8e5 random pairs (overlaps to 0.2 b, a/b to 20, K to 0.9999) gave the
// same verdicts and overlaps (to 1e-10 of the size) as the sampled search
// at 0.2 and at 0.05.
constexpr double kLightOverlap = 0.2;
// The first GP search runs along egg 1's boundary.  Along a larger egg
// elongated beyond kMissAspect (but not beyond kElongatedAspect: those are
// sampled), a smaller egg's overlap covers a narrow range of the boundary
// parameter, and the two cheap starts, placed from the centres' direction
// by the ellipse's geometry, can both lie outside its basin: the search
// ends in a positive valley.  A near miss there is confirmed by the second
// search, along the smaller egg, which finds the overlap.
constexpr double kMissAspect = 1.25;
// A pair is deep when a mass centre lies inside the other egg or near it:
// its nearness (below) under kDeepNearness, within about 1.2 of the egg's
// radii.  Only there can the potential along a boundary hold several valleys
// that the cheap starts cannot tell apart (a small egg at a large one's
// side, an elongated egg's tip at another's flank).  Under
// kDeepPointsNearness (within about 1.07 of the radii, a centre inside
// included) the particular points are checked too.
constexpr double kDeepNearness = 0.5;
constexpr double kDeepPointsNearness = 0.15;
// The depth query's light pairs: a first depth below kLightDepth of the
// smallest half-axis, where one egg's sampled directions find the valley and
// show that no other is lower.
constexpr double kLightDepth = 0.2;

// ---- facts of one shape, and of two ----

inline bool is_high_k(const egg_shape &s) { return s.K > kHighK; }
inline bool either_high_k(const egg_shape &s1, const egg_shape &s2) { return max2(s1.K, s2.K) > kHighK; }
inline bool both_circles(const egg_shape &s1, const egg_shape &s2) {
    return s1.kind == EGG_KIND_CIRCLE && s2.kind == EGG_KIND_CIRCLE;
}

// Sampled starts of a sampled GP search: for elongated pairs kSamplesPerAspect
// per unit of the larger aspect ratio; 0 for the rest.
inline int start_samples(const egg_shape &A, const egg_shape &B) {
    const double r = min2(max2(A.aspect, B.aspect), kMostSampledAspect);
    return r <= kElongatedAspect ? 0 : kSamplesPerAspect * static_cast<int>(std::ceil(r));
}

// How near a point of sh's frame is to the egg, for the test of deep pairs:
// the potential, but with the factor 1 + kx held at its least value on the
// egg, 1 - K, behind the blunt end, so that it grows with |y| there instead
// of opening into the ghost zones; and at least y^2 / 2b^2 - 1, for the egg
// lies within |y| <= bmax <= sqrt(2) b (docs/definitions.md), while near a
// flat blunt face (K -> 1, 1 + kx -> 0) the potential hardly grows with |y|
// at all: a point level with the face far to its side is not near.  Below 0
// exactly at the interior points; the tests against kDeepNearness and
// kDeepPointsNearness see the second term only where |y| > 1.5 b.
inline double nearness(const egg_shape &sh, double x, double y) {
    const double L = max2(1.0 + sh.K_over_a * x, 1.0 - sh.K), y2 = y * y * sh.inv_b2;
    return max2(x * x * sh.inv_a2 + y2 * L - 1.0, 0.5 * y2 - 1.0);
}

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

// An upper bound on an egg's support along the unit direction (vx, vy) of
// its frame, from its two halves: the pointed one (x >= 0, where
// 1 + K x / a >= 1) lies in the ellipse of radii a, b; the blunt one in the
// ellipse of radii a, b / sqrt(1 - K) (1 + K x / a >= 1 - K) and in the box
// [-a, 0] x [-bmax, bmax].  Exact for an ellipse, a circle and a tip.
// (Facing +x the box is the tighter: bmax <= b / sqrt(1 - K).)
inline double support_bound(const egg_shape &S, double bmax, double vx, double vy) {
    const double ax = S.a * vx, by = std::fabs(S.b * vy);
    const double pointed = vx > 0.0 ? std::sqrt(ax * ax + by * by) : by;
    const double blunt_box = S.a * max2(-vx, 0.0) + bmax * std::fabs(vy);
    const double blunt = vx < 0.0 ? min2(std::sqrt(ax * ax + by * by / (1.0 - S.K)), blunt_box) : blunt_box;
    return max2(pointed, blunt);  // (K < 1: egg_shape_init refuses the rest)
}

// Separating axes the eggs' bounds give: the boxes [-a, a] x [-bmax, bmax]
// about the two eggs' geometric centres (each egg lies in its own) along
// their four axes, and the line of the centres with support_bound.
// Separated along one, the eggs are apart.  Exact, and cheap next to a
// search: the batch and the depth query run it on every pair that passes
// the bounding circles; the GP pair queries, mostly asked about touching
// pairs, do without.  Two circles skip it: their circles are exact.  bmax
// comes from its closed form; the margin, far above the rounding of T12,
// keeps every pair that touches to within 1e-12 of the sizes.  Each axis
// hands `gap` the distance of the centres' shadows on it and the reach of
// the two bounds along it (margin included): apart by the difference when
// it is positive.  gap returns true to stop.
template <class Gap>
inline void axes_gaps(const egg_shape &s1, const egg_shape &s2, const Frame &T12, Gap gap) {
    if (both_circles(s1, s2)) return;
    const double h1 = widest_halfwidth(s1.b, s1.K), h2 = widest_halfwidth(s2.b, s2.K);
    const double margin = 1e-12 * (s1.a + s2.a + h1 + h2);
    const double ac = std::fabs(T12.r00), as = std::fabs(T12.r10);  // |cos|, |sin| of the relative angle
    // along egg 2's axes: egg 1's centre is T12's offset
    if (gap(std::fabs(T12.ox), s2.a + s1.a * ac + h1 * as + margin)) return;
    if (gap(std::fabs(T12.oy), h2 + s1.a * as + h1 * ac + margin)) return;
    // along egg 1's axes: the offset turned back into egg 1's frame
    const double u = T12.r00 * T12.ox + T12.r10 * T12.oy, v = T12.r01 * T12.ox + T12.r11 * T12.oy;
    if (gap(std::fabs(u), s1.a + s2.a * ac + h2 * as + margin)) return;
    if (gap(std::fabs(v), h1 + s2.a * as + h2 * ac + margin)) return;
    // along the line of the centres: egg 2's support towards egg 1, along
    // (ox, oy) / d in its frame, and egg 1's towards egg 2, along -(u, v) / d
    const double d = norm2(T12.ox, T12.oy);
    if (!(d > 0.0)) return;
    const double w = 1.0 / d;
    gap(d, support_bound(s2, h2, T12.ox * w, T12.oy * w) + support_bound(s1, h1, -u * w, -v * w) + margin);
}

inline bool axes_apart(const egg_shape &s1, const egg_shape &s2, const Frame &T12) {
    bool apart = false;
    axes_gaps(s1, s2, T12, [&](double shadow, double reach) { return apart = shadow > reach; });
    return apart;
}

// The gap of the first axis that separates the eggs, as axes_apart finds it
// (0 when none does): positive exactly when axes_apart holds.
inline double axes_gap(const egg_shape &s1, const egg_shape &s2, const Frame &T12) {
    double gap = 0.0;
    axes_gaps(s1, s2, T12, [&](double shadow, double reach) {
        if (shadow > reach) gap = shadow - reach;
        return shadow > reach;
    });
    return gap;
}

// What the two shapes alone decide (no pose).
struct PairKind {
    bool circles;      // both circles: closed forms
    bool high_k;       // either egg's K above kHighK
    bool flat_faces;   // both eggs' K above kFlatFacesK
    int samples;       // sampled starts of a GP search's sampled attempt (elongated), else 0
    bool hard() const { return samples != 0; }
};

inline PairKind classify_shapes(const egg_shape &s1, const egg_shape &s2) {
    PairKind k{};
    k.circles = both_circles(s1, s2);
    if (k.circles) return k;  // (K = 0, a = b: nothing more to decide)
    k.high_k = either_high_k(s1, s2);
    k.flat_faces = min2(s1.K, s2.K) > kFlatFacesK;
    k.samples = start_samples(s1, s2);
    return k;
}

// A near miss of the first GP search is confirmed by the second: for hard
// pairs, for high-K pairs (two flat faces meeting: the overlap can sit in a
// valley at one face's corner that the first search's starts miss), and
// where the first runs along a larger elongated egg (kMissAspect).  (Asked
// only of near misses: a function, not a field.)
inline bool confirms_miss(const PairKind &k, const egg_shape &s1, const egg_shape &s2) {
    return k.hard() || k.high_k || (s1.aspect > kMissAspect && s2.rbound < s1.rbound);
}

// What the particular-point searches start from: each mass centre's
// nearness to the other egg, and the directions between the centres.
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

inline bool is_deep(const PairStarts &st) { return min2(st.near21, st.near12) < kDeepNearness; }
inline bool has_deep_points(const PairStarts &st) { return min2(st.near21, st.near12) < kDeepPointsNearness; }

// The way a GP pair query (kTouching or kContact) goes.
enum class Path {
    kSameSet,  // kContact on the same set: no search (the tip, by convention)
    kGsl,      // GSL's global grid
    kCircles,  // two circles, closed form
    kNewton,   // Newton, with PairKind::samples sampled starts (hard pairs) or none
    kDeep,     // Newton on a deep pair: its verdict (and its deepest points) confirmed by sampled searches
};

struct PairClass {
    PairKind kind;
    Path path;
    bool cross_check;  // EGG_SOLVER_CHECKED: GSL runs after the Newton path
    bool deep_points;  // (kDeep) the particular points are checked too
};

// The common path: Newton from the two cheap starts alone, no cross-check.
// The batch runs these pairs' searches in lock-step (batch.cpp), the same
// steps as the pair query takes on them, and hands on a near miss that the
// second search must confirm (confirms_miss).
inline bool on_common_path(const PairClass &c) { return c.path == Path::kNewton && !c.kind.hard() && !c.cross_check; }

// What the classification computes on the way and the Newton searches
// start from (kNewton, kDeep).  (Apart from PairClass, which then
// stays in registers: this one is read through references.)
struct SearchSetup {
    Frame T21;  // egg 2's frame into egg 1's
    PairStarts st;
};

// The pair's class, from its frame T12 (egg 1's into egg 2's).
inline PairClass classify(const egg_shape &s1, const egg_shape &s2, const Frame &T12, Level level, int solver,
                          SearchSetup *setup) {
    PairClass c;
    c.kind = classify_shapes(s1, s2);
    c.cross_check = solver == EGG_SOLVER_CHECKED;
    c.deep_points = false;
    if (level == Level::kContact && same_set(s1, s2, T12)) {
        c.path = Path::kSameSet;
    } else if (solver == EGG_SOLVER_GSL) {
        c.path = Path::kGsl;
    } else if (c.kind.circles) {
        c.path = Path::kCircles;
    } else {
        setup->T21 = T12.inverse();
        setup->st = pair_starts(s1, s2, T12, setup->T21);
        const bool deep = is_deep(setup->st);
        c.path = deep ? Path::kDeep : Path::kNewton;
        c.deep_points = deep && has_deep_points(setup->st);
    }
    return c;
}

}  // namespace egg
