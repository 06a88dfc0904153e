/*
 * eggcontact.h - contact detection between 2-D egg-shaped particles.
 *
 * The egg is the cubic curve  x^2/a^2 + (y^2/b^2)(1 + K x/a) = 1, 0 <= K < 1
 * (K = 0: an ellipse).  Contacts follow the geometric potential (GP) method
 * of Zhou, Huang, Ng and Ma (2017).  Every definition used below (pose,
 * particular points, overlap, normal) is that of the public contract
 * (docs/definitions.md); the README summarises it.
 *
 * Plain C89.  Every function is reentrant and thread-safe, never prints,
 * never aborts the host, and returns a status code (EGG_OK on success).
 */
#ifndef EGGCONTACT_H
#define EGGCONTACT_H

/* The one source of the version: both build systems read these lines. */
#define EGG_VERSION_MAJOR 1
#define EGG_VERSION_MINOR 0
#define EGG_VERSION_PATCH 0

#if defined(_WIN32) && defined(EGG_BUILD_SHARED)
#define EGG_API __declspec(dllexport)
#elif defined(__GNUC__) && __GNUC__ >= 4
#define EGG_API __attribute__((visibility("default")))
#else
#define EGG_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* Status codes, returned by every int function. */
#define EGG_OK        0 /* success */
#define EGG_EINVAL    1 /* bad argument: NULL, NaN/Inf, a<=0, b<=0, K<0, K>=1,
                           a shape not made by egg_shape_init, bad options */
#define EGG_ENOCONV   2 /* solver stopped at max_iter; out holds its best estimate */
#define EGG_EMISMATCH 3 /* EGG_SOLVER_CHECKED: the two solvers disagree beyond check_tol */
#define EGG_ERANGE    4 /* an output buffer is too small; the count needed is reported */
#define EGG_ENOMEM    5 /* egg_broad_phase could not allocate its grid */

/* Solvers (egg_options.solver). */
#define EGG_SOLVER_NEWTON  0 /* the default: the paper's modified Newton method */
#define EGG_SOLVER_GSL     1 /* GSL root-finding on d(potential)/dt: the cross-check */
#define EGG_SOLVER_CHECKED 2 /* both; EGG_EMISMATCH where they differ */

/* Query levels of egg_batch_contacts. */
#define EGG_LEVEL_TOUCHING 1 /* yes/no only, as egg_touching */
#define EGG_LEVEL_CONTACT  2 /* the full contact, as egg_contact_query */
#define EGG_LEVEL_DEPTH    3 /* the true depth, as egg_penetration_query (1.0.0) */

/* Shape kinds (egg_shape.kind), chosen by egg_shape_init: each takes a
   cheaper contact path than the general egg. */
#define EGG_KIND_CIRCLE  1 /* K = 0 and a = b */
#define EGG_KIND_ELLIPSE 2 /* K = 0 */
#define EGG_KIND_EGG     3 /* 0 < K < 1 */

/* A particle shape.  Set it only with egg_shape_init: the derived fields are
   checked by every query, and a shape edited by hand is refused. */
typedef struct egg_shape {
    double a, b, K;      /* radii along local x and y; off-centre parameter */
    /* derived by egg_shape_init (read-only for callers) */
    double K_over_a;     /* k = K / a (named so that Fortran, blind to case, tells it from K) */
    double inv_a2;       /* 1 / a^2 */
    double inv_b2;       /* 1 / b^2 */
    double xc;           /* local abscissa of the mass centre (<= 0) */
    double rbound;       /* smallest radius about the mass centre holding the egg */
    double rmax;         /* the paper's r_max = sqrt(a^2 + bmax^2), about the mass centre */
    double rcheck;       /* rbound widened by 5e-13 (the rounding of distances) */
    double aspect;       /* max(a/b, b/a) */
    int kind;            /* EGG_KIND_CIRCLE, EGG_KIND_ELLIPSE or EGG_KIND_EGG */
    unsigned int check;  /* fingerprint of the fields above and of rcurv_min */
    double rcurv_min;    /* smallest radius of curvature, 1% under (docs/definitions.md, "Curvature floor") */
    double reserved[3];  /* room to grow without breaking the ABI; zero */
} egg_shape;

/* Pose of a particle: global position of its MASS CENTRE and the angle (rad,
   counter-clockwise) of its local +x axis (the pointed end). */
typedef struct egg_pose {
    double x, y, theta;
} egg_pose;

/* The largest egg_options.max_iter accepted (no setting can make a query run away). */
#define EGG_MAX_ITER_LIMIT 100000

/* Solver options.  Start from egg_options_default. */
typedef struct egg_options {
    int solver;          /* EGG_SOLVER_NEWTON, EGG_SOLVER_GSL or EGG_SOLVER_CHECKED */
    int max_iter;        /* iterations allowed to one particular-point search
                            (1 to EGG_MAX_ITER_LIMIT) */
    double tol;          /* convergence tolerance on the boundary parameter t (rad, > 0;
                            above 0.1 taken as 0.1) */
    double check_tol;    /* EGG_SOLVER_CHECKED: largest overlap difference accepted,
                            relative to min(b1, b2) (>= 0); at a tie (the same
                            minimum values at other points) any difference is
                            accepted (README, "At ties") */
    double reserved[4];  /* room to grow; egg_options_default sets it to zero */
} egg_options;

/* Shape descriptors and mass properties, in the egg's local units. */
typedef struct egg_metrics {
    double area;         /* A */
    double xc;           /* local abscissa of the mass centre */
    double J;            /* polar second moment of area about the mass centre */
    double perimeter;    /* P */
    double sphericity;   /* 4 pi A / P^2 */
    double roundness;    /* smallest curvature radius / largest inscribed radius */
    double bmax;         /* largest half-width ... */
    double xm;           /* ... reached at local x = xm */
    double rbound;       /* smallest circle about the mass centre holding the egg */
    double reserved[3];  /* room to grow; zero */
} egg_metrics;

/* Result of a query.  When touching == 0 every double field is zero. */
typedef struct egg_contact {
    int touching;        /* 1: the interiors intersect */
    int status;          /* the status the query returned */
    int iterations;      /* solver iterations spent on this query, in total */
    double overlap;      /* |P1 - P2| (GP), or the true depth (penetration query) */
    double point[2];     /* contact point (P1 + P2) / 2, global */
    double normal[2];    /* unit normal from egg 1 towards egg 2 */
    double p1[2];        /* particular point P1 on egg 1's boundary, global */
    double p2[2];        /* particular point P2 on egg 2's boundary (or the wall) */
    double reserved[4];  /* room to grow; zero */
} egg_contact;

/* The shapes a scene can need (README, "The range"): an aspect ratio
   max(a/b, b/a) up to EGG_MAX_ASPECT and K up to EGG_MAX_K; egg_shape_init
   refuses the rest. */
#define EGG_MAX_ASPECT 1e4
#define EGG_MAX_K (1.0 - 1e-9)

/* Validate a, b, K and fill the derived fields.  EGG_EINVAL for a <= 0,
   b <= 0, K < 0, NaN/Inf, a, b outside [1e-50, 1e50] (the range in which
   no square of a length can overflow), max(a/b, b/a) > EGG_MAX_ASPECT or
   K > EGG_MAX_K. */
EGG_API int egg_shape_init(egg_shape *s, double a, double b, double K);

/* Area, mass centre, polar moment, perimeter, sphericity, roundness, widest
   point and bounding radius (each to about 1e-12 relative). */
EGG_API int egg_shape_metrics(const egg_shape *s, egg_metrics *m);

/* Default options: Newton, the accuracy stated in the README. */
EGG_API void egg_options_default(egg_options *o);

/* Bounding-circle test about the mass centres: 0 = certainly apart,
   1 = may touch.  Never 0 for touching eggs; 1 on bad input. */
EGG_API int egg_precheck(const egg_shape *s1, const egg_pose *q1,
                         const egg_shape *s2, const egg_pose *q2);

/* Exact yes/no (*touching = 0 or 1), cheaper than a full query.
   opt may be NULL (defaults). */
EGG_API int egg_touching(const egg_shape *s1, const egg_pose *q1,
                         const egg_shape *s2, const egg_pose *q2,
                         const egg_options *opt, int *touching);

/* Geometric-potential contact: particular points, overlap |P1 - P2|,
   midpoint and normal.  opt may be NULL (defaults). */
EGG_API int egg_contact_query(const egg_shape *s1, const egg_pose *q1,
                              const egg_shape *s2, const egg_pose *q2,
                              const egg_options *opt, egg_contact *out);

/* The true contact geometry (beyond the paper): for touching eggs, the
   minimum translation distance -- the shortest distance egg 2 must move,
   without rotating, to stop overlapping egg 1 -- as overlap; its direction
   (the common normal, from egg 1 towards egg 2) as normal; p1, p2 the
   support points of egg 1 along normal and of egg 2 against it, where the
   two surface normals are opposite; point their midpoint.  opt may be NULL
   (defaults); opt->tol is then the tolerance on the normal's angle (rad). */
EGG_API int egg_penetration_query(const egg_shape *s1, const egg_pose *q1,
                                  const egg_shape *s2, const egg_pose *q2,
                                  const egg_options *opt, egg_contact *out);

/* Egg against the half-plane through origin with outward unit normal
   `normal` (pointing out of the solid into free space). */
EGG_API int egg_wall_query(const egg_shape *s, const egg_pose *q,
                           const double origin[2], const double normal[2],
                           const egg_options *opt, egg_contact *out);

/* Egg against a point (the corner of a wall, 1.0.0): touching when the point
   is inside the egg; overlap is then its distance to the egg's boundary, p1
   the boundary point nearest to it, p2 the point itself, point their
   midpoint, and normal the boundary's outward unit normal at p1 (the way
   the point must move to leave the egg). */
EGG_API int egg_point_query(const egg_shape *s, const egg_pose *q, const double point[2],
                            const egg_options *opt, egg_contact *out);

/* Egg against the segment from end0 to end1 (1.0.0): a finite, two-sided
   wall, whose free side is the side of the egg's mass centre (for a centre
   on its line, the left of end0 -> end1).  The contact is egg_wall_query's
   against the segment's line when its p2 lies on the segment, else
   egg_point_query's against the end nearer to that p2 (README, "Walls,
   segments and points").  EGG_EINVAL when end0 == end1. */
EGG_API int egg_segment_query(const egg_shape *s, const egg_pose *q, const double end0[2],
                              const double end1[2], const egg_options *opt, egg_contact *out);

/* ---- Scenes: many particles at once ----
   A scene is n particles; particle i has the shape shapes[shape_of[i]]
   (many particles share a few shape records) and the pose poses[i].
   Indices are 0-based (also from Fortran). */

/* A pair of particles, by index. */
typedef struct egg_pair {
    int i, j;
} egg_pair;

/* What a batch call did. */
typedef struct egg_batch_stats {
    int pairs;           /* candidate pairs examined */
    int rejected;        /* of those, apart by the bounding circles (egg_precheck) */
    int touching;        /* touching pairs (= *count) */
    double iterations;   /* solver iterations, summed over all pairs */
    double reserved[4];  /* room to grow; zero */
} egg_batch_stats;

/* Broad phase: every pair i < j whose bounding circles come within `margin`
   (>= 0) of each other: |c_i - c_j| <= rcheck_i + rcheck_j + margin.  With
   margin 0 these are exactly the pairs for which egg_precheck answers 1; a
   margin > 0 gives a Verlet neighbour list, valid until some pair has
   closed in by `margin` (e.g. until twice the largest displacement since
   the call exceeds it).  Sorted by i, then j; O(n) expected time for a
   packed assembly (a hashed uniform grid; the call allocates O(n) memory).
   Writes at most `capacity` pairs; *count is the number of pairs.
   EGG_ERANGE when they did not all fit (call again with capacity >= *count:
   only the count is meaningful then), EGG_ENOMEM if the grid could not be
   allocated.  pairs may be NULL when capacity is 0.  (Coordinate
   differences must square without overflow, |dx| < 1e150.) */
EGG_API int egg_broad_phase(int n, const egg_shape *shapes, int nshapes, const int *shape_of,
                            const egg_pose *poses, double margin,
                            egg_pair *pairs, int capacity, int *count);

/* Contacts of the candidate pairs pairs[0 .. npairs) (from egg_broad_phase
   or the caller's own neighbour list, any order).  For each touching pair,
   in the order of the list: contacts[k] is exactly what egg_contact_query
   (level EGG_LEVEL_CONTACT), egg_penetration_query (EGG_LEVEL_DEPTH: touching
   as the true depth has it) or egg_touching (EGG_LEVEL_TOUCHING: touching,
   status and iterations set, the rest zero) gives for the pair
   (shapes[shape_of[i]], poses[i]) and (shapes[shape_of[j]], poses[j]), and
   which[k] is its index in `pairs`.  *count is the number of touching
   pairs; the first min(*count, capacity) are written, so that a buffer too
   small loses nothing but its tail: EGG_ERANGE, and a call with capacity >=
   *count gives them all.  contacts, which and stats may each be NULL.
   threads: 1 for the calling thread only, 0 for the OpenMP default, k for
   k threads; the result is the same for any number.  opt may be NULL.
   Returns EGG_EINVAL (nothing written, *count = 0) for bad input (an index
   out of range, i == j, ...), else EGG_ERANGE, else the first status other
   than EGG_OK of a pair (EGG_ENOCONV, EGG_EMISMATCH), else EGG_OK. */
EGG_API int egg_batch_contacts(int n, const egg_shape *shapes, int nshapes, const int *shape_of,
                               const egg_pose *poses, const egg_pair *pairs, int npairs,
                               int level, const egg_options *opt, int threads,
                               int *which, egg_contact *contacts, int capacity, int *count,
                               egg_batch_stats *stats);

/* egg_batch_contacts, and for each candidate pair k a proved gap, for a
   DEM code that steps the same pairs many times: gaps[k] > 0 is a distance
   that the two eggs of an apart pair are at least apart; 0 for a touching
   pair and where the call proved no gap (docs/definitions.md, "Gaps").
   The pair stays apart while
       |d(c_j - c_i)| + rbound_i |d theta_i| + rbound_j |d theta_j| < gaps[k]
   (d: the change since the call of the centres' offset and of each angle;
   rbound from egg_shape_init): no point of either egg moves further, so a
   caller may skip the pair until then.  Gaps already allow for their
   rounding and that of the sum.  Everything else is egg_batch_contacts',
   to the bit; gaps (npairs entries) may be NULL.  Written whenever the
   call returns other than EGG_EINVAL, EGG_ERANGE included. */
EGG_API int egg_batch_contacts_gaps(int n, const egg_shape *shapes, int nshapes, const int *shape_of,
                                    const egg_pose *poses, const egg_pair *pairs, int npairs,
                                    int level, const egg_options *opt, int threads,
                                    int *which, egg_contact *contacts, int capacity, int *count,
                                    egg_batch_stats *stats, double *gaps);

/* egg_batch_contacts_gaps, warm-started: hints holds EGG_HINT_DOUBLES
   doubles per candidate pair, that pair's state from an earlier call, read
   and then rewritten by the call.  A hint whose first two doubles are zero
   is none (a new pair, a new list); the call makes them zero where it
   leaves none.  A hint is only a guess (a direction and a point of each
   egg); the call settles a pair apart by it only where it proves, in
   today's poses, a gap of at least 1e-9 of the smaller b, far above the
   search's error.  For a DEM code that keeps, per neighbour, its gap and
   its hint: a near miss whose gap ran out costs one evaluation of the
   bound, not a search.
   warm 0: a hint only ever settles a pair apart, and the pairs it does not
   settle are searched as egg_batch_contacts searches them: the contacts,
   which, count and status are egg_batch_contacts' to the bit, only
   stats.iterations (a pair its hint settles spends none) and the gaps
   differ.  A hint is written for a pair proved apart.
   warm 1: also a touching pair's answer is written as its hint (its
   direction 1.5 long, so that the next call skips the bound for it), and
   a pair its hint does not settle starts its depth search there instead
   of at the line of the centres.  The depth is the same global minimum (where
   the first descent's answer counts, it is proved the only valley:
   docs/definitions.md), found to the same tolerance, but not to the bit: a
   touching pair's contact may differ from egg_batch_contacts' in its last
   digits, and a pair touching by less than that may be found either way.
   Its status may be EGG_OK where egg_batch_contacts' is EGG_ENOCONV (a
   part of the whole search that did not converge, the answer the same)
   or the reverse.
   In a settled pack, whose contacts change little from step to step, this
   is the cheaper search.
   Used at EGG_LEVEL_DEPTH with the Newton solver; otherwise every hint is
   made none.  gaps may be NULL; hints (npairs * EGG_HINT_DOUBLES) may be
   NULL, which is egg_batch_contacts_gaps.  EGG_EINVAL for warm other than
   0 or 1.  Written whenever the call returns other than EGG_EINVAL; any
   values are safe (NaN, Inf, garbage: no hint). */
#define EGG_HINT_DOUBLES 6
EGG_API int egg_batch_contacts_hinted(int n, const egg_shape *shapes, int nshapes, const int *shape_of,
                                      const egg_pose *poses, const egg_pair *pairs, int npairs,
                                      int level, const egg_options *opt, int threads,
                                      int *which, egg_contact *contacts, int capacity, int *count,
                                      egg_batch_stats *stats, double *gaps, double *hints, int warm);

/* Static text for a status code (never NULL). */
EGG_API const char *egg_strerror(int status);

/* "MAJOR.MINOR.PATCH" */
EGG_API const char *egg_version_string(void);

#ifdef __cplusplus
}
#endif

#endif /* EGGCONTACT_H */
