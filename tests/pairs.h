/* Fixed-seed random egg pairs in the regimes the tests (and the benchmark)
 * need: light and moderate overlaps, near misses.  A pair is placed by
 * bisecting along a random direction for the separation at which the two
 * just touch, then moving in or out by a chosen fraction of min(b1, b2). */
#ifndef EGG_TEST_PAIRS_H
#define EGG_TEST_PAIRS_H

#include "eggcontact.h"

#include <math.h>
#include <stddef.h>

typedef struct test_rng { unsigned long long s; } test_rng;

static inline double rng_uniform(test_rng *r) { /* xorshift64*, in [0, 1) */
    r->s ^= r->s >> 12;
    r->s ^= r->s << 25;
    r->s ^= r->s >> 27;
    return (double)((r->s * 2685821657736338717ULL) >> 11) * (1.0 / 9007199254740992.0);
}
static inline double rng_range(test_rng *r, double lo, double hi) { return lo + (hi - lo) * rng_uniform(r); }

enum { PAIR_LIGHT = 0, PAIR_MODERATE = 1, PAIR_NEAR_MISS = 2 };

typedef struct test_pair {
    double a1, b1, K1, a2, b2, K2;
    egg_pose q1, q2;
    int regime;
    double delta; /* how far in (or out, near miss) from first contact */
} test_pair;

/* Where random pairs are drawn from: K in [kmin, kmax] (a tenth exactly 0
   when kmin is 0), a/b in [1, abmax] (the pointed axis the long one), sizes
   in [0.5, 2] times scale, egg 1 within offset * scale of the origin. */
typedef struct pair_space {
    double kmin, kmax, abmax, scale, offset;
} pair_space;

static const pair_space PAIRS_DEFAULT = {0.0, 0.99, 6.0, 1.0, 0.0};

static inline void random_shape(test_rng *r, const pair_space *sp, double *a, double *b, double *K) {
    double size = sp->scale * rng_range(r, 0.5, 2.0), ab = rng_range(r, 1.0, sp->abmax);
    *K = sp->kmin == 0.0 && rng_uniform(r) < 0.1 ? 0.0 : rng_range(r, sp->kmin, sp->kmax);
    *a = size * sqrt(ab);
    *b = size / sqrt(ab);
}

/* Separation along (ux, uy) at which the pair first touches, by bisection
   on egg_touching. */
static inline double contact_distance(const egg_shape *s1, const egg_pose *q1, const egg_shape *s2,
                               egg_pose q2, double ux, double uy) {
    double lo = 0.0, hi = s1->rbound + s2->rbound;
    int i, t = 0;
    for (i = 0; i < 60; ++i) {
        double mid = 0.5 * (lo + hi);
        q2.x = q1->x + mid * ux;
        q2.y = q1->y + mid * uy;
        egg_touching(s1, q1, s2, &q2, NULL, &t);
        if (t) lo = mid; else hi = mid;
    }
    return 0.5 * (lo + hi);
}

/* Egg 1 from sp1, egg 2 from sp2 (the placement from sp1). */
static inline void random_pair_of(test_rng *r, int regime, const pair_space *sp1, const pair_space *sp2,
                                  test_pair *p) {
    const pair_space *sp = sp1;
    egg_shape s1, s2;
    double phi = rng_range(r, 0.0, 6.283185307179586), ux = cos(phi), uy = sin(phi), d, bmin;
    random_shape(r, sp1, &p->a1, &p->b1, &p->K1);
    random_shape(r, sp2, &p->a2, &p->b2, &p->K2);
    egg_shape_init(&s1, p->a1, p->b1, p->K1);
    egg_shape_init(&s2, p->a2, p->b2, p->K2);
    p->q1.x = sp->offset * sp->scale * rng_range(r, 0.5, 1.0);
    p->q1.y = -sp->offset * sp->scale * rng_range(r, 0.5, 1.0);
    p->q1.theta = rng_range(r, -3.2, 3.2);
    p->q2.theta = rng_range(r, -3.2, 3.2);
    d = contact_distance(&s1, &p->q1, &s2, p->q2, ux, uy);
    bmin = p->b1 < p->b2 ? p->b1 : p->b2;
    if (regime == PAIR_LIGHT) p->delta = -bmin * pow(10.0, rng_range(r, -6.0, -2.0));
    else if (regime == PAIR_MODERATE) p->delta = -bmin * pow(10.0, rng_range(r, -2.0, log10(0.2)));
    else p->delta = bmin * pow(10.0, rng_range(r, -6.0, -1.0));
    p->regime = regime;
    p->q2.x = p->q1.x + (d + p->delta) * ux;
    p->q2.y = p->q1.y + (d + p->delta) * uy;
}

static inline void random_pair(test_rng *r, int regime, const pair_space *sp, test_pair *p) {
    random_pair_of(r, regime, sp, sp, p);
}

/* Pair k of a scene made of separate pairs: particles 2k and 2k + 1, each
   with its own shape record, and the candidate pair (2k, 2k + 1). */
static inline void scene_pair(int k, const double shape1[3], const egg_pose *q1, const double shape2[3],
                              const egg_pose *q2, egg_shape *shapes, egg_pose *poses, int *shape_of,
                              egg_pair *pairs) {
    egg_shape_init(&shapes[2 * k], shape1[0], shape1[1], shape1[2]);
    egg_shape_init(&shapes[2 * k + 1], shape2[0], shape2[1], shape2[2]);
    poses[2 * k] = *q1;
    poses[2 * k + 1] = *q2;
    shape_of[2 * k] = 2 * k;
    shape_of[2 * k + 1] = 2 * k + 1;
    pairs[k].i = 2 * k;
    pairs[k].j = 2 * k + 1;
}

#endif
