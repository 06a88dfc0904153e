/* Fixed-seed polydisperse scenes for the batch tests and the benchmark:
 * n eggs of `nshapes` shared shape records (K in [0, kmax], a/b in
 * [1, abmax], sizes 0.6 to 1.4), centres on a jittered square lattice whose
 * spacing is `spacing` times the mean bounding diameter (below 1: many
 * neighbours overlap), at random angles, the lattice `offset` from the
 * origin. */
#ifndef EGG_TEST_SCENE_H
#define EGG_TEST_SCENE_H

#include "pairs.h"

#include <math.h>
#include <stdlib.h>

enum { SCENE_MAX_SHAPES = 16 };

typedef struct test_scene {
    int n, nshapes;
    egg_shape shapes[SCENE_MAX_SHAPES];
    int *shape_of;
    egg_pose *poses;
} test_scene;

static inline int scene_make(test_scene *sc, int n, int nshapes, unsigned long long seed, double kmax,
                             double abmax, double spacing, double offset) {
    test_rng r = {seed};
    double mean_d = 0.0, h;
    int i, side = (int)ceil(sqrt((double)n));
    sc->n = n;
    sc->nshapes = nshapes;
    sc->shape_of = (int *)malloc((size_t)(n > 0 ? n : 1) * sizeof(int));
    sc->poses = (egg_pose *)malloc((size_t)(n > 0 ? n : 1) * sizeof(egg_pose));
    if (!sc->shape_of || !sc->poses) return 0;
    for (i = 0; i < nshapes; ++i) {
        double size = rng_range(&r, 0.6, 1.4), ab = rng_range(&r, 1.0, abmax);
        double K = i == 0 ? 0.0 : rng_range(&r, 0.0, kmax);
        egg_shape_init(&sc->shapes[i], size * sqrt(ab), size / sqrt(ab), K);
        mean_d += 2.0 * sc->shapes[i].rbound / nshapes;
    }
    h = spacing * mean_d;
    for (i = 0; i < n; ++i) {
        sc->shape_of[i] = (int)(rng_uniform(&r) * nshapes);
        sc->poses[i].x = offset + h * (i % side + rng_range(&r, -0.25, 0.25));
        sc->poses[i].y = offset + h * (i / side + rng_range(&r, -0.25, 0.25));
        sc->poses[i].theta = rng_range(&r, -3.2, 3.2);
    }
    return 1;
}

static inline void scene_free(test_scene *sc) {
    free(sc->shape_of);
    free(sc->poses);
}

#endif
