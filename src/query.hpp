// Queries on validated input: pair contact (by level), and egg against wall.
// The C API edge (api.cpp) validates, then calls these.
#pragma once

#include "classify.hpp"
#include "eggcontact.h"
#include "pair.hpp"

#include <cfloat>
#include <cmath>
#include <cstring>

// The pair, depth and wall queries and the batch's chunks are compiled twice
// on x86-64 with GCC: for the baseline and for x86-64-v3 (AVX2), whose
// three-operand instructions need fewer instructions; the loader picks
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
// the hot path's (the baseline clone's costs more instructions).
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

// The GSL path's Brent tolerance for a setting.
// Newton's last step below tol leaves an error of about tol^2; Brent's
// bracket below tol leaves about tol.  Comparable accuracy from both (so that
// EGG_SOLVER_CHECKED compares like with like) needs Brent's bracket at tol^2,
// floored at 1e-12 rad (points to 1e-12 of the size, far inside the stated
// accuracy; tighter brackets stall on rounding near a kink).
inline double gsl_tolerance(const Settings &set) { return max2(set.tol * set.tol, 1e-12); }

// EGG_SOLVER_CHECKED: a query's answer by one solver, as compared.
struct Verdict {
    bool touching;
    double overlap;  // 0 when apart
};
// The status after the cross-check: EGG_EMISMATCH where the Newton and GSL
// answers differ in the verdict, or in their overlaps by more than
// check_tol times `scale` -- unless `tie`: both reached the same minimum
// values at different points (a minimum that is not unique), which is no
// disagreement; else the status as it was.
inline int cross_checked(int status, const Verdict &newton, const Verdict &gsl, double scale, const Settings &set,
                         bool tie = false) {
    const bool differ = newton.touching != gsl.touching ||
                        (std::fabs(newton.overlap - gsl.overlap) > set.check_tol * scale && !tie);
    return differ ? EGG_EMISMATCH : status;
}

// Status EGG_OK, EGG_ENOCONV or EGG_EMISMATCH; out fully written for
// kContact, only touching, status and iterations for kTouching.
int pair_query(const egg_shape &s1, const egg_pose &q1, const egg_shape &s2, const egg_pose &q2,
               const Settings &set, Level level, egg_contact *out);

// The true depth (minimum translation distance) and common normal
// (penetration.cpp); status as pair_query.  *circles_apart (for the batch's
// statistics): the bounding circles settled the pair.  *gap (when asked): the
// gap that proved the pair apart, 0 if it touches (proved_gap, query.hpp).
int penetration_query(const egg_shape &s1, const egg_pose &q1, const egg_shape &s2, const egg_pose &q2,
                      const Settings &set, egg_contact *out, bool *circles_apart = nullptr, double *gap = nullptr);

// *c = egg_contact{} in four vector stores, for the batches' every pair:
// GCC makes egg_contact{} (and a memset of it) a rep stosq, whose start-up
// costs far more than the stores.
inline void clear_contact(egg_contact *c) {
    typedef double Quad __attribute__((vector_size(4 * sizeof(double))));  // (not the lanes' Vd: any width)
    static_assert(sizeof(egg_contact) > 3 * sizeof(Quad) && sizeof(egg_contact) <= 4 * sizeof(Quad), "four stores");
    unsigned char *const p = reinterpret_cast<unsigned char *>(c);
    const Quad zero{};
    std::memcpy(p, &zero, sizeof zero);
    std::memcpy(p + sizeof zero, &zero, sizeof zero);
    std::memcpy(p + 2 * sizeof zero, &zero, sizeof zero);
    std::memcpy(p + sizeof(egg_contact) - sizeof zero, &zero, sizeof zero);  // (overlapping the third)
}

// A wall, point or segment so far from the egg that their coordinates'
// differences (or the contact's points) overflow: no answer can be formed
// (EGG_EINVAL, out zeroed), rather than an Inf one.
EGG_COLD inline int unformable(egg_contact *out) {
    *out = egg_contact{};
    out->status = EGG_EINVAL;
    return EGG_EINVAL;
}

// origin and normal finite, normal non-zero (normalised here).
int wall_query(const egg_shape &s, const egg_pose &q, const double origin[2], const double normal[2],
               const Settings &set, egg_contact *out);

// An egg against a point and against a segment (point.cpp); the point and
// the ends finite, the ends distinct.
int point_query(const egg_shape &s, const egg_pose &q, const double point[2], const Settings &set,
                egg_contact *out);
int segment_query(const egg_shape &s, const egg_pose &q, const double end0[2], const double end1[2],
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

// A point of s's local frame, in global coordinates (pose angle's cos c, sin sn).
inline void to_global(const egg_shape &s, const egg_pose &q, double c, double sn, double x, double y, double g[2]) {
    x -= s.xc;
    g[0] = q.x + c * x - sn * y;
    g[1] = q.y + sn * x + c * y;
}
// and back: a global point in s's local frame
inline void to_local(const egg_shape &s, const egg_pose &q, double c, double sn, const double g[2], double p[2]) {
    const double dx = g[0] - q.x, dy = g[1] - q.y;
    p[0] = c * dx + sn * dy + s.xc;
    p[1] = c * dy - sn * dx;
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

// The bounding-circle test of egg_precheck (false: apart, nothing to solve),
// then the frame.
bool pair_frame(const egg_shape &s1, const egg_pose &q1, const egg_shape &s2, const egg_pose &q2, PairFrame *f);

// The bounding circles meet (egg_precheck's test).
inline bool circles_meet(const egg_shape &s1, const egg_pose &q1, const egg_shape &s2, const egg_pose &q2) {
    const double dx = q1.x - q2.x, dy = q1.y - q2.y, rs = s1.rcheck + s2.rcheck;
    return !(dx * dx + dy * dy > rs * rs);
}

// The frame of a pair whose circles meet, each pose's cos and sin from
// angle1(theta, &c, &s) and angle2 (sincos_angle, or the batch's memo of
// its values).
template <class Angle1, class Angle2>
inline void frame_with_angles(const egg_shape &s1, const egg_pose &q1, const egg_shape &s2, const egg_pose &q2,
                              Angle1 angle1, Angle2 angle2, PairFrame *f) {
    angle1(q1.theta, &f->c1, &f->sn1);
    angle2(q2.theta, &f->c2, &f->sn2);
    f->T12 = frame_between(s1, q1, f->c1, f->sn1, s2, q2, f->c2, f->sn2);
}
// pair_frame: the angles asked for only when the circles meet.
template <class Angle1, class Angle2>
inline bool frame_from_angles(const egg_shape &s1, const egg_pose &q1, const egg_shape &s2, const egg_pose &q2,
                              Angle1 angle1, Angle2 angle2, PairFrame *f) {
    if (!circles_meet(s1, q1, s2, q2)) return false;  // apart: nothing to solve
    frame_with_angles(s1, q1, s2, q2, angle1, angle2, f);
    return true;
}

// A gap as egg_batch_contacts_gaps reports it (docs/definitions.md, "Gaps"):
// less the rounding of the arithmetic that proved it (1e-12 of the sizes)
// and of the caller's sum of motions (1e-9 of itself); 0 for none.
inline double proved_gap(double gap, const egg_shape &s1, const egg_shape &s2) {
    const double g = (gap - 1e-12 * (s1.rbound + s2.rbound)) * (1.0 - 1e-9);
    return g > 0.0 ? g : 0.0;
}

// The gap between the bounding circles of a pair they settle (rcheck is at
// least rbound).  Scaled before squaring, and at most the largest double:
// centres 1e200 apart (or with a difference beyond it) have a finite gap,
// as true as a smaller one.
inline double circles_gap(const egg_shape &s1, const egg_pose &q1, const egg_shape &s2, const egg_pose &q2) {
    const double ax = std::fabs(q1.x - q2.x), ay = std::fabs(q1.y - q2.y), m = max2(ax, ay);
    const double d = m > 0.0 ? m * std::sqrt((ax / m) * (ax / m) + (ay / m) * (ay / m)) : 0.0;
    return proved_gap(min2(d, DBL_MAX) - (s1.rcheck + s2.rcheck), s1, s2);
}

// The bounds settle a pair their circles did not (axes_apart), its gap
// written when asked for (gap not NULL).
inline bool axes_settle(const egg_shape &s1, const egg_shape &s2, const Frame &T12, double *gap) {
    if (!gap) return axes_apart(s1, s2, T12);
    const double g = axes_gap(s1, s2, T12);  // (> 0 exactly when axes_apart holds)
    *gap = proved_gap(g, s1, s2);
    return g > 0.0;
}

// A touching pair's contact from its particular points (level kContact):
// overlap, normal (made continuous below a tiny overlap), global points.
int pair_finish(const egg_shape &s1, const egg_shape &s2, const egg_pose &q2, const PairFrame &f,
                const GpResult &r, int status, int evaluations, const Settings &set, egg_contact *out);

}  // namespace egg
