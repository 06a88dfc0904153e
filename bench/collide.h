/* One binary collision of two eggs with the LIGGGHTS host's force law
 * (liggghts/force_law.hpp: normal spring kn delta and dashpot, no friction)
 * and fix nve/egg's velocity Verlet, for any contact: the query is a
 * callback, so that the library's contacts (bench/collisions.cpp) and the
 * speed-accuracy trade's alternatives (bench/tradeoff.c) are measured the
 * same way.
 *
 * Egg 2 comes in along -x towards egg 1 at relative speed 1, offset across
 * by a random fraction of the sum of the bounding radii, both at random
 * angles and without spin; the mass centre is at rest.  kn puts a head-on
 * overlap at 2% of the smaller half-axis; dt is the head-on contact time
 * pi sqrt(m / kn) over `steps_per_contact`; the dashpot gives two circles
 * meeting head-on the restitution coefficient asked for.  The collision ends
 * when the bounding circles are apart again. */
#ifndef EGG_BENCH_COLLIDE_H
#define EGG_BENCH_COLLIDE_H

#include "eggcontact.h"

#ifdef __cplusplus
extern "C" {
#endif

/* the contact of the two eggs at these poses, egg_contact's meaning:
   touching, overlap, point, normal from egg 1 to egg 2; returns an egg_status */
typedef int (*collide_query)(void *ctx, const egg_shape *s1, const egg_pose *q1, const egg_shape *s2,
                             const egg_pose *q2, egg_contact *out);

typedef struct collide_setup {
    double a1, b1, K1, a2, b2, K2;
    double restitution;       /* 1: elastic */
    double steps_per_contact; /* of the head-on contact time */
    double offset;            /* across the approach, in R1 + R2; < 0: random in (-1, 1) */
} collide_setup;

typedef struct collide_outcome {
    int touched, finished; /* finished: apart again within the time allowed */
    int contact_steps;     /* steps in contact */
    int status;            /* the first status other than EGG_OK, or EGG_OK */
    double ratio;          /* kinetic energy (translation and rotation) after / before */
    double momentum;       /* |L after - L before| / (m v (R1 + R2)), L about the origin */
} collide_outcome;

/* A uniform draw in [0, 1) (splitmix64), the one collide uses. */
double collide_uniform(unsigned long long *seed);

/* One collision; *seed draws the angles and the offset. */
collide_outcome collide(const collide_setup *setup, collide_query query, void *ctx, unsigned long long *seed);

#ifdef __cplusplus
}
#endif

#endif
