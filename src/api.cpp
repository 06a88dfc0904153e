// The C API edge: validate every argument, then call the C++ core.  Built
// with -fno-exceptions: nothing can throw, so nothing crosses this edge.
#include "eggcontact.h"

#include "batch.hpp"
#include "geometry.hpp"
#include "query.hpp"

#include <cfloat>
#include <cmath>
#include <cstdint>

namespace {

bool finite_pose(const egg_pose *q) {
    return q != nullptr && std::isfinite(q->x) && std::isfinite(q->y) && std::isfinite(q->theta);
}

bool finite2(const double *v) { return v != nullptr && std::isfinite(v[0]) && std::isfinite(v[1]); }

constexpr double kMaxTol = 0.1;  // rad

// The settings of egg_options_default.
constexpr egg::Settings kDefaults{EGG_SOLVER_NEWTON, 50, 1e-7, 1e-6};

// NULL means the defaults; anything else must be a valid setting.
bool read_options(const egg_options *o, egg::Settings *set) {
    if (o == nullptr) {
        *set = kDefaults;
        return true;
    }
    if (o->solver != EGG_SOLVER_NEWTON && o->solver != EGG_SOLVER_GSL && o->solver != EGG_SOLVER_CHECKED)
        return false;
    // max_iter is bounded so that no setting can make a query run away
    if (o->max_iter < 1 || o->max_iter > EGG_MAX_ITER_LIMIT || !(o->tol > 0.0) || !std::isfinite(o->tol) ||
        !(o->check_tol >= 0.0) || !std::isfinite(o->check_tol))
        return false;
    // A step below tol ends a search with the value extrapolated over it; a
    // tol of 1 rad or more (the trust region's step) would end every search
    // at its start with an extrapolation over a whole radian, which can
    // report a false contact: tolerances above kMaxTol are taken as kMaxTol.
    *set = egg::Settings{o->solver, o->max_iter, o->tol < kMaxTol ? o->tol : kMaxTol, o->check_tol};
    return true;
}

int fail(egg_contact *out, int status) {
    if (out) {
        *out = egg_contact{};
        out->status = status;
    }
    return status;
}

// A pair query's arguments: shapes made by egg_shape_init, finite poses, valid options.
bool read_pair(const egg_shape *s1, const egg_pose *q1, const egg_shape *s2, const egg_pose *q2,
               const egg_options *opt, egg::Settings *set) {
    return egg::shape_valid(s1) && egg::shape_valid(s2) && finite_pose(q1) && finite_pose(q2) &&
           read_options(opt, set);
}

// A scene: shapes made by egg_shape_init, indices in range, finite poses.
// The high bit of not_finite(v) is set for an Inf or a NaN (its exponent
// bits all ones: then ~bits & exponent is 0, and 0 - 1 wraps), else clear.
inline std::uint64_t not_finite(double v) {
    constexpr std::uint64_t kExponent = 0x7ff0000000000000ULL;
    return (~egg::bits_of(v) & kExponent) - 1;
}

bool read_scene(int n, const egg_shape *shapes, int nshapes, const int *shape_of, const egg_pose *poses,
                egg::Scene *sc) {
    if (n < 0 || (n > 0 && (!shapes || nshapes < 1 || !shape_of || !poses))) return false;
    for (int k = 0; k < nshapes && n > 0; ++k)
        if (!egg::shape_valid(&shapes[k])) return false;
    // Without a branch per particle (every step of a DEM code reads them
    // all): integer operations, which neither chain on an addition's latency
    // nor depend on the compiler's floating-point options, in two loops that
    // the compiler vectorises (one loop was 20 instructions a particle).
    unsigned bad_index = 0;
    for (int i = 0; i < n; ++i) bad_index |= static_cast<unsigned>(shape_of[i]) >= static_cast<unsigned>(nshapes);
    std::uint64_t bad_pose = 0;
    for (int i = 0; i < n; ++i) bad_pose |= not_finite(poses[i].x) | not_finite(poses[i].y) | not_finite(poses[i].theta);
    if (bad_index | (bad_pose >> 63)) return false;
    *sc = egg::Scene{shapes, shape_of, poses, n};
    return true;
}

}  // namespace

extern "C" {

int egg_shape_init(egg_shape *s, double a, double b, double K) {
    if (s == nullptr) return EGG_EINVAL;
    return egg::fill_shape(s, a, b, K);
}

int egg_shape_metrics(const egg_shape *s, egg_metrics *m) {
    if (m == nullptr || !egg::shape_valid(s)) return EGG_EINVAL;
    return egg::fill_metrics(*s, m);
}

void egg_options_default(egg_options *o) {
    if (o == nullptr) return;
    *o = egg_options{};
    o->solver = kDefaults.solver;
    o->max_iter = kDefaults.max_iter;
    o->tol = kDefaults.tol;
    o->check_tol = kDefaults.check_tol;
}

int egg_precheck(const egg_shape *s1, const egg_pose *q1, const egg_shape *s2, const egg_pose *q2) {
    if (!s1 || !s2 || !q1 || !q2) return 1;
    const double dx = q1->x - q2->x, dy = q1->y - q2->y, r = s1->rcheck + s2->rcheck;
    // Kept to a few instructions: the full query checks the fingerprint; here
    // a shape that egg_shape_init never filled (kind not 1..3) answers 1.
    const bool made = static_cast<unsigned>(s1->kind) - 1u < 3u && static_cast<unsigned>(s2->kind) - 1u < 3u;
    // The comparisons answer 1 for NaN and Inf too.
    const double d2 = dx * dx + dy * dy;
    return !(made && d2 > r * r && d2 <= DBL_MAX);
}

int egg_touching(const egg_shape *s1, const egg_pose *q1, const egg_shape *s2, const egg_pose *q2,
                 const egg_options *opt, int *touching) {
    if (touching) *touching = 0;
    egg::Settings set;
    if (!touching || !read_pair(s1, q1, s2, q2, opt, &set)) return EGG_EINVAL;
    egg_contact c;
    const int st = egg::pair_query(*s1, *q1, *s2, *q2, set, egg::Level::kTouching, &c);
    *touching = c.touching;
    return st;
}

int egg_contact_query(const egg_shape *s1, const egg_pose *q1, const egg_shape *s2, const egg_pose *q2,
                      const egg_options *opt, egg_contact *out) {
    egg::Settings set;
    if (!out || !read_pair(s1, q1, s2, q2, opt, &set)) return fail(out, EGG_EINVAL);
    return egg::pair_query(*s1, *q1, *s2, *q2, set, egg::Level::kContact, out);
}

int egg_penetration_query(const egg_shape *s1, const egg_pose *q1, const egg_shape *s2, const egg_pose *q2,
                          const egg_options *opt, egg_contact *out) {
    egg::Settings set;
    if (!out || !read_pair(s1, q1, s2, q2, opt, &set)) return fail(out, EGG_EINVAL);
    return egg::penetration_query(*s1, *q1, *s2, *q2, set, out);
}

int egg_wall_query(const egg_shape *s, const egg_pose *q, const double origin[2], const double normal[2],
                   const egg_options *opt, egg_contact *out) {
    egg::Settings set;
    if (!out || !egg::shape_valid(s) || !finite_pose(q) || !finite2(origin) || !finite2(normal) ||
        (normal[0] == 0.0 && normal[1] == 0.0) || !read_options(opt, &set))
        return fail(out, EGG_EINVAL);
    return egg::wall_query(*s, *q, origin, normal, set, out);
}

int egg_point_query(const egg_shape *s, const egg_pose *q, const double point[2], const egg_options *opt,
                    egg_contact *out) {
    egg::Settings set;
    if (!out || !egg::shape_valid(s) || !finite_pose(q) || !finite2(point) || !read_options(opt, &set))
        return fail(out, EGG_EINVAL);
    return egg::point_query(*s, *q, point, set, out);
}

int egg_segment_query(const egg_shape *s, const egg_pose *q, const double end0[2], const double end1[2],
                      const egg_options *opt, egg_contact *out) {
    egg::Settings set;
    if (!out || !egg::shape_valid(s) || !finite_pose(q) || !finite2(end0) || !finite2(end1) ||
        (end0[0] == end1[0] && end0[1] == end1[1]) || !read_options(opt, &set))
        return fail(out, EGG_EINVAL);
    return egg::segment_query(*s, *q, end0, end1, set, out);
}

int egg_broad_phase(int n, const egg_shape *shapes, int nshapes, const int *shape_of, const egg_pose *poses,
                    double margin, egg_pair *pairs, int capacity, int *count) {
    if (count) *count = 0;
    egg::Scene sc;
    if (!count || capacity < 0 || (capacity > 0 && !pairs) || !(margin >= 0.0) || !(margin <= 1e50) ||
        !read_scene(n, shapes, nshapes, shape_of, poses, &sc))
        return EGG_EINVAL;
    return egg::broad_phase(sc, margin, pairs, capacity, count);
}

int egg_batch_contacts_hinted(int n, const egg_shape *shapes, int nshapes, const int *shape_of,
                              const egg_pose *poses, const egg_pair *pairs, int npairs, int level,
                              const egg_options *opt, int threads, int *which, egg_contact *contacts, int capacity,
                              int *count, egg_batch_stats *stats, double *gaps, double *hints, int warm) {
    if (count) *count = 0;
    if (stats) *stats = egg_batch_stats{};
    egg::Scene sc;
    egg::Settings set;
    if (!count || capacity < 0 || npairs < 0 || (npairs > 0 && !pairs) || threads < 0 ||
        (level != EGG_LEVEL_TOUCHING && level != EGG_LEVEL_CONTACT && level != EGG_LEVEL_DEPTH) || (warm != 0 && warm != 1) ||
        !read_options(opt, &set) ||
        !read_scene(n, shapes, nshapes, shape_of, poses, &sc))
        return EGG_EINVAL;
    unsigned bad_pair = 0;  // (as the poses: no branch per pair)
    for (int k = 0; k < npairs; ++k) {
        const egg_pair &p = pairs[k];
        bad_pair |= (static_cast<unsigned>(p.i) >= static_cast<unsigned>(n)) |
                    (static_cast<unsigned>(p.j) >= static_cast<unsigned>(n)) | (p.i == p.j);
    }
    if (bad_pair) return EGG_EINVAL;
    const egg::BatchOut out{which, contacts, capacity, count, stats, gaps, hints, warm == 1};
    const egg::Level lv = level == EGG_LEVEL_TOUCHING ? egg::Level::kTouching
                        : level == EGG_LEVEL_DEPTH  ? egg::Level::kDepth
                                                    : egg::Level::kContact;
    return egg::batch_contacts(sc, pairs, npairs, set, lv, threads, out);
}

int egg_batch_contacts_gaps(int n, const egg_shape *shapes, int nshapes, const int *shape_of, const egg_pose *poses,
                            const egg_pair *pairs, int npairs, int level, const egg_options *opt, int threads,
                            int *which, egg_contact *contacts, int capacity, int *count, egg_batch_stats *stats,
                            double *gaps) {
    return egg_batch_contacts_hinted(n, shapes, nshapes, shape_of, poses, pairs, npairs, level, opt, threads, which,
                                     contacts, capacity, count, stats, gaps, nullptr, 0);
}

int egg_batch_contacts(int n, const egg_shape *shapes, int nshapes, const int *shape_of, const egg_pose *poses,
                       const egg_pair *pairs, int npairs, int level, const egg_options *opt, int threads,
                       int *which, egg_contact *contacts, int capacity, int *count, egg_batch_stats *stats) {
    return egg_batch_contacts_hinted(n, shapes, nshapes, shape_of, poses, pairs, npairs, level, opt, threads, which,
                                     contacts, capacity, count, stats, nullptr, nullptr, 0);
}

const char *egg_strerror(int status) {
    switch (status) {
    case EGG_OK: return "success";
    case EGG_EINVAL:
        return "invalid argument: NULL pointer, NaN or Inf, a or b not in [1e-50, 1e50], a/b or b/a above "
               "1e4 (EGG_MAX_ASPECT), K not in [0, 1 - 1e-9] (EGG_MAX_K), a shape not made by egg_shape_init, or bad options (solver unknown, max_iter not in "
               "[1, 100000], tol not > 0, check_tol < 0), or a bad scene (index out of range, a pair i == j, "
               "negative count or capacity, unknown level), a segment whose two ends are the same point, or a wall so far from the egg that their "
               "coordinates' differences (or the contact's points) overflow";
    case EGG_ENOCONV: return "solver did not converge within max_iter; the result is its best estimate";
    case EGG_EMISMATCH: return "EGG_SOLVER_CHECKED: the Newton and GSL solvers disagree beyond check_tol";
    case EGG_ERANGE: return "output buffer too small; the count needed is reported";
    case EGG_ENOMEM: return "out of memory: the broad phase could not allocate its grid";
    default: return "unknown status code";
    }
}

#define EGG_STR2(x) #x
#define EGG_STR(x) EGG_STR2(x)

const char *egg_version_string(void) {
    return EGG_STR(EGG_VERSION_MAJOR) "." EGG_STR(EGG_VERSION_MINOR) "." EGG_STR(EGG_VERSION_PATCH);
}

}  // extern "C"
