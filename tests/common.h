/* Shared helpers of the CMocka tests. */
#ifndef EGG_TEST_COMMON_H
#define EGG_TEST_COMMON_H

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "eggcontact.h"
#include "pairs.h"
#include "reference.h"

#define TEST_PI 3.14159265358979323846

static inline int all_finite(const egg_contact *c) {
    const double v[] = {c->overlap, c->point[0], c->point[1], c->normal[0], c->normal[1],
                        c->p1[0],   c->p1[1],    c->p2[0],    c->p2[1]};
    size_t i;
    for (i = 0; i < sizeof v / sizeof v[0]; ++i)
        if (!isfinite(v[i])) return 0;
    return 1;
}

/* The default options with another solver. */
static inline egg_options options_with(int solver) {
    egg_options o;
    egg_options_default(&o);
    o.solver = solver;
    return o;
}

static inline void make_shapes(const test_pair *p, egg_shape *s1, egg_shape *s2) {
    assert_int_equal(egg_shape_init(s1, p->a1, p->b1, p->K1), EGG_OK);
    assert_int_equal(egg_shape_init(s2, p->a2, p->b2, p->K2), EGG_OK);
}

static inline void make_refs(const test_pair *p, ref_egg *e1, ref_egg *e2) {
    ref_make(e1, p->a1, p->b1, p->K1, p->q1.x, p->q1.y, p->q1.theta);
    ref_make(e2, p->a2, p->b2, p->K2, p->q2.x, p->q2.y, p->q2.theta);
}

/* Worst errors, relative to the accuracy the README states for the defaults:
   overlap within 1e-9 min(b1,b2) + 1e-6 overlap, points within 1e-9 max(a1,a2). */
typedef struct accuracy {
    int pairs, touching, wrong_touching, bad_status, nonfinite;
    double worst_overlap, worst_point; /* error / allowed; <= 1 passes */
} accuracy;

static inline void check_against_reference(const test_pair *p, const egg_options *opt, accuracy *acc) {
    egg_shape s1, s2;
    egg_contact c;
    ref_egg e1, e2;
    ref_contact r;
    int st;
    make_shapes(p, &s1, &s2);
    make_refs(p, &e1, &e2);
    st = egg_contact_query(&s1, &p->q1, &s2, &p->q2, opt, &c);
    ref_gp(&e1, &e2, &r);
    acc->pairs++;
    if (st != EGG_OK) acc->bad_status++;
    if (!all_finite(&c)) acc->nonfinite++;
    if (c.touching != r.touching) {
        acc->wrong_touching++;
        print_message("wrong touching: lib %d ref %d (f2(P1) %Lg, f1(P2) %Lg) K %g %g a/b %g %g delta %g\n",
                      c.touching, r.touching, r.f1, r.f2, p->K1, p->K2, p->a1 / p->b1, p->a2 / p->b2, p->delta);
        return;
    }
    if (c.touching) {
        double bmin = fmin(p->b1, p->b2), amax = fmax(p->a1, p->a2);
        double eo = fabs(c.overlap - (double)r.overlap) / (1e-9 * bmin + 1e-6 * (double)r.overlap);
        double ep = fmax(hypot(c.p1[0] - (double)r.p1[0], c.p1[1] - (double)r.p1[1]),
                         hypot(c.p2[0] - (double)r.p2[0], c.p2[1] - (double)r.p2[1])) /
                    (1e-9 * amax);
        acc->touching++;
        if (eo > acc->worst_overlap) acc->worst_overlap = eo;
        if (ep > acc->worst_point) acc->worst_point = ep;
    }
}

static inline void assert_accuracy(const accuracy *acc, const char *what) {
    print_message("%s: %d pairs, %d touching; worst overlap error %.3g, worst point error %.3g "
                  "(of the allowed); wrong touching %d, bad status %d, non-finite %d\n",
                  what, acc->pairs, acc->touching, acc->worst_overlap, acc->worst_point, acc->wrong_touching,
                  acc->bad_status, acc->nonfinite);
    assert_int_equal(acc->wrong_touching, 0);
    assert_int_equal(acc->bad_status, 0);
    assert_int_equal(acc->nonfinite, 0);
    assert_true(acc->worst_overlap <= 1.0);
    assert_true(acc->worst_point <= 1.0);
}

#endif
