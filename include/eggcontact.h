/*
 * eggcontact.h - contact detection between 2-D egg-shaped particles.
 *
 * The egg is the cubic curve  x^2/a^2 + (y^2/b^2)(1 + K x/a) = 1, 0 <= K < 1
 * (K = 0: an ellipse).  Contacts follow the geometric potential (GP) method
 * of Zhou, Huang, Ng and Ma (2017).  Every definition used below (pose,
 * particular points, overlap, normal) is that of the public contract
 * (CONTRACT.md); the README summarises it.
 *
 * Plain C89.  Every function is reentrant and thread-safe, never prints,
 * never aborts the host, and returns a status code (EGG_OK on success).
 */
#ifndef EGGCONTACT_H
#define EGGCONTACT_H

/* The one source of the version: both build systems read these lines. */
#define EGG_VERSION_MAJOR 0
#define EGG_VERSION_MINOR 1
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

/* Solvers (egg_options.solver). */
#define EGG_SOLVER_NEWTON  0 /* the default: the paper's modified Newton method */
#define EGG_SOLVER_GSL     1 /* GSL root-finding on d(potential)/dt: the cross-check */
#define EGG_SOLVER_CHECKED 2 /* both; EGG_EMISMATCH where they differ */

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
    unsigned int check;  /* fingerprint of the fields above */
    double reserved[4];  /* room to grow without breaking the ABI; zero */
} egg_shape;

/* Pose of a particle: global position of its MASS CENTRE and the angle (rad,
   counter-clockwise) of its local +x axis (the pointed end). */
typedef struct egg_pose {
    double x, y, theta;
} egg_pose;

/* Solver options.  Start from egg_options_default. */
typedef struct egg_options {
    int solver;          /* EGG_SOLVER_NEWTON, EGG_SOLVER_GSL or EGG_SOLVER_CHECKED */
    int max_iter;        /* iterations allowed to one particular-point search (1 to 100000) */
    double tol;          /* convergence tolerance on the boundary parameter t (rad, > 0) */
    double check_tol;    /* EGG_SOLVER_CHECKED: largest overlap difference accepted,
                            relative to min(b1, b2) (>= 0) */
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

/* Validate a, b, K and fill the derived fields.  EGG_EINVAL for a <= 0,
   b <= 0, K < 0, K >= 1, NaN/Inf, or a, b outside [1e-50, 1e50] (the
   range in which no square of a length can overflow). */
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

/* Egg against the half-plane through origin with outward unit normal
   `normal` (pointing out of the solid into free space). */
EGG_API int egg_wall_query(const egg_shape *s, const egg_pose *q,
                           const double origin[2], const double normal[2],
                           const egg_options *opt, egg_contact *out);

/* Static text for a status code (never NULL). */
EGG_API const char *egg_strerror(int status);

/* "MAJOR.MINOR.PATCH" */
EGG_API const char *egg_version_string(void);

#ifdef __cplusplus
}
#endif

#endif /* EGGCONTACT_H */
