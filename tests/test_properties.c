/* Robustness at the extremes: the extreme-parameter grid against the
 * reference and the GSL path, continuity sweeps through a contact, and the
 * symmetries (mirror, scaling). */
#include "common.h"

/* K near 0 and near 1, a/b and b/a up to 20, sizes 1e-6 and 1e3, 1e6 sizes
   from the origin, overlaps from 1e-12 to 0.5 of b and near misses: every
   answer agrees with the brute-force reference and with EGG_SOLVER_CHECKED. */
static void test_extreme_grid(void **state) {
    const double Ks[] = {1e-12, 1e-9, 1e-6, 0.99, 0.999, 0.9999};
    const double shapes[] = {1.0, 5.0, 20.0, 1.0 / 5.0, 1.0 / 20.0}; /* a/b */
    const double scales[] = {1e-6, 1e3};
    const double offsets[] = {0.0, 1e6};
    const double depths[] = {1e-12, 1e-8, 1e-4, 0.1, 0.5, -1e-6, -1e-2}; /* of b; < 0: apart */
    const egg_options checked = options_with(EGG_SOLVER_CHECKED);
    test_rng r = {41};
    accuracy acc;
    size_t i, j, k, l;
    int mismatches = 0;
    (void)state;
    memset(&acc, 0, sizeof acc);
    for (i = 0; i < sizeof Ks / sizeof Ks[0]; ++i)
        for (j = 0; j < sizeof shapes / sizeof shapes[0]; ++j)
            for (k = 0; k < 2; ++k)
                for (l = 0; l < 6; ++l) { /* 2 offsets x 3 depths */
                    const double d = depths[(i + 3 * j + 5 * k + l) % 7];
                    test_pair p;
                    egg_shape s1, s2;
                    egg_contact c;
                    double phi = rng_range(&r, 0, 6.283185307179586), dist, bmin;
                    p.K1 = Ks[i];
                    p.K2 = Ks[(i + 1 + j) % 6];
                    p.a1 = scales[k] * sqrt(shapes[j]);
                    p.b1 = scales[k] / sqrt(shapes[j]);
                    p.a2 = scales[k] * rng_range(&r, 0.5, 2.0) * sqrt(shapes[(j + 2) % 5]);
                    p.b2 = p.a2 / shapes[(j + 2) % 5];
                    make_shapes(&p, &s1, &s2);
                    p.q1.x = offsets[l % 2] * scales[k];
                    p.q1.y = -0.5 * offsets[l % 2] * scales[k];
                    p.q1.theta = rng_range(&r, -3.2, 3.2);
                    p.q2.theta = rng_range(&r, -3.2, 3.2);
                    dist = contact_distance(&s1, &p.q1, &s2, p.q2, cos(phi), sin(phi));
                    bmin = fmin(p.b1, p.b2);
                    p.delta = -d * bmin;
                    p.q2.x = p.q1.x + (dist + p.delta) * cos(phi);
                    p.q2.y = p.q1.y + (dist + p.delta) * sin(phi);
                    check_against_reference(&p, NULL, &acc);
                    if (egg_contact_query(&s1, &p.q1, &s2, &p.q2, &checked, &c) != EGG_OK) mismatches++;
                }
    print_message("extreme grid: %d mismatches between Newton and GSL\n", mismatches);
    assert_accuracy(&acc, "extreme grid");
    assert_int_equal(mismatches, 0);
}

/* The batch's boxes for an egg far longer than wide (a/b = 1e3 to the
   range's limit, 1e4): a unit egg lying 0.6 deep across its flank is
   touching in the pair query and in the batch, at every level.  (The
   fuzzer's a/b = 4.3e9, where box heights recovered from the box corner's
   distance cancelled to 0, is beyond the range now.) */
static void test_box_of_needle(void **state) {
    const double as[] = {1.6e3, 8e3, 1.6e4 * (1 - 1e-15)};
    const double Ks[] = {0.0, 0.5};
    size_t i, j;
    (void)state;
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 2; ++j) {
            egg_shape s[2];
            egg_pose q[2];
            egg_pair pr = {0, 1};
            int shape_of[2] = {0, 1}, count = -1, level;
            egg_contact c, batch;
            assert_int_equal(egg_shape_init(&s[0], 1.0, 1.0, 3.315618423383238e-315), EGG_OK);
            assert_int_equal(egg_shape_init(&s[1], as[i], 1.6, Ks[j]), EGG_OK);
            q[0].x = 1.0002441406246589;
            q[0].y = 2.0 + (1.6 - s[1].b * sqrt(2.0 / (1.0 + sqrt((1.0 - Ks[j]) * (1.0 + Ks[j]))))); /* 0.6 deep */
            q[0].theta = -12.600000000002268;
            q[1].x = 2.5;
            q[1].y = 0.0;
            q[1].theta = 0.0;
            if (Ks[j] > 0) q[1].x = 2.5 + s[1].xc - (-Ks[j] * as[i] / (1.0 + sqrt((1.0 - Ks[j]) * (1.0 + Ks[j])))); /* widest point under egg 1 */
            egg_contact_query(&s[0], &q[0], &s[1], &q[1], NULL, &c);
            assert_int_equal(c.touching, 1);
            for (level = EGG_LEVEL_TOUCHING; level <= EGG_LEVEL_DEPTH; ++level) {
                assert_true(egg_batch_contacts(2, s, 2, shape_of, q, &pr, 1, level, NULL, 1, NULL, &batch, 1, &count,
                                               NULL) != EGG_EINVAL);
                assert_int_equal(count, 1);
            }
        }
}

/* Where the eggs touch on their boxes' faces (tip to tip along the axes,
   side by side at the widest points), a pair that overlaps by 1e-9 of b is
   touching and one 1e-9 of b apart is not, in the pair queries and in the
   batch, which agree to the bit: the batch's box test before the Newton
   search (src/query.hpp) never drops a touching pair, at any size, shape or
   distance from the origin (1e3 sizes: the 1e-9 stays above the rounding of
   the coordinates). */
static void test_box_faces(void **state) {
    const double Ks[] = {0.0, 0.5, 0.999};
    const double aspects[] = {1.0, 3.0, 20.0, 1.0 / 20.0};
    const double scales[] = {1e-6, 1.0, 1e3};
    const double offsets[] = {0.0, 1e3}; /* of the size: 1e-9 of b stays far above the coordinates' rounding */
    size_t i, j, k, l;
    int checked = 0;
    (void)state;
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 4; ++j)
            for (k = 0; k < 3; ++k)
                for (l = 0; l < 2; ++l) {
                    int side, sign;
                    egg_shape s[2];
                    egg_metrics m[2];
                    const double a1 = scales[k] * sqrt(aspects[j]), b1 = scales[k] / sqrt(aspects[j]);
                    assert_int_equal(egg_shape_init(&s[0], a1, b1, Ks[i]), EGG_OK);
                    assert_int_equal(egg_shape_init(&s[1], 0.7 * a1, 0.7 * b1, Ks[(i + 1) % 3]), EGG_OK);
                    egg_shape_metrics(&s[0], &m[0]);
                    egg_shape_metrics(&s[1], &m[1]);
                    for (side = 0; side < 2; ++side)
                        for (sign = -1; sign <= 1; sign += 2) {
                            /* egg 1's geometric centre at (o, o); sign +1: overlap 1e-9 of b */
                            const double o = offsets[l] * scales[k], eps = 1e-9 * 0.7 * fmin(b1, a1);
                            egg_pose q[2];
                            egg_pair pr = {0, 1};
                            int shape_of[2] = {0, 1}, touching, count;
                            egg_contact c, batch;
                            q[0].x = o + s[0].xc;
                            q[0].y = o;
                            q[0].theta = 0.0;
                            if (side == 0) { /* tip to tip: egg 2 turned round, beyond egg 1's tip */
                                const double gx = o + s[0].a + s[1].a - sign * eps;
                                q[1].x = gx - s[1].xc;
                                q[1].y = o;
                                q[1].theta = 3.141592653589793;
                            } else { /* side by side, widest points facing */
                                q[1].x = o + m[0].xm - m[1].xm + s[1].xc;
                                q[1].y = o + m[0].bmax + m[1].bmax - sign * eps;
                                q[1].theta = 0.0;
                            }
                            assert_int_equal(egg_touching(&s[0], &q[0], &s[1], &q[1], NULL, &touching), EGG_OK);
                            assert_int_equal(touching, sign > 0);
                            assert_int_equal(egg_contact_query(&s[0], &q[0], &s[1], &q[1], NULL, &c), EGG_OK);
                            assert_int_equal(c.touching, sign > 0);
                            assert_int_equal(egg_batch_contacts(2, s, 2, shape_of, q, &pr, 1, EGG_LEVEL_CONTACT,
                                                                NULL, 1, NULL, &batch, 1, &count, NULL),
                                             EGG_OK);
                            assert_int_equal(count, sign > 0);
                            if (count) assert_memory_equal(&batch, &c, sizeof c);
                            checked++;
                        }
                }
    print_message("box faces: %d placements\n", checked);
}

/* The line of the centres as a separating axis (src/classify.hpp's
   support_bound, before any search in the depth query and the batch): a
   small circle, whose bound is exact, placed along 16 directions from an
   egg's geometric centre where the two first touch (bisection on
   egg_touching, which does without the test), then 1e-9 of the egg's
   smaller radius nearer or farther.  Nearer is touching in the depth query
   and in the batch at every level, farther is not: the egg's bound never
   lies below its support, at K from 0 to 0.99999, a/b from 1/20 to 20,
   sizes 1e-6 to 1e3, far from the origin. */
static void test_centre_line_axis(void **state) {
    const double Ks[] = {0.0, 0.6, 0.99, 0.99999};
    const double aspects[] = {1.0, 3.0, 20.0, 1.0 / 20.0};
    const double scales[] = {1e-6, 1.0, 1e3};
    size_t i, j, k;
    int checked = 0;
    (void)state;
    for (i = 0; i < 4; ++i)
        for (j = 0; j < 4; ++j)
            for (k = 0; k < 3; ++k) {
                const double a = scales[k] * sqrt(aspects[j]), b = scales[k] / sqrt(aspects[j]), o = 1e3 * scales[k];
                const double theta = 0.3 + i + j, eps = 1e-9 * fmin(a, b);
                egg_shape s[2];
                int dir, sign;
                assert_int_equal(egg_shape_init(&s[0], a, b, Ks[i]), EGG_OK);
                assert_int_equal(egg_shape_init(&s[1], 1e-3 * fmin(a, b), 1e-3 * fmin(a, b), 0.0), EGG_OK);
                for (dir = 0; dir < 16; ++dir) {
                    const double phi = 6.283185307179586 * (dir + 0.37) / 16, ux = cos(phi), uy = sin(phi);
                    /* egg 1's geometric centre at (o, o): its mass centre is (xc, 0) of it, turned */
                    egg_pose q[2];
                    double lo = 0.0, hi = 2.0 * (s[0].rbound + s[1].rbound) + fabs(s[0].xc);
                    int it, touching;
                    q[0].x = o + cos(theta) * s[0].xc;
                    q[0].y = o + sin(theta) * s[0].xc;
                    q[0].theta = theta;
                    q[1].theta = 0.0;
                    for (it = 0; it < 80; ++it) {
                        const double mid = 0.5 * (lo + hi);
                        q[1].x = o + mid * ux;
                        q[1].y = o + mid * uy;
                        egg_touching(&s[0], &q[0], &s[1], &q[1], NULL, &touching);
                        if (touching) lo = mid; else hi = mid;
                    }
                    for (sign = -1; sign <= 1; sign += 2) {
                        const double dist = (sign > 0 ? lo : hi) - sign * eps; /* sign +1: nearer, overlapping */
                        egg_pair pr = {0, 1};
                        int shape_of[2] = {0, 1}, count, level;
                        egg_contact c, batch;
                        q[1].x = o + dist * ux;
                        q[1].y = o + dist * uy;
                        assert_int_equal(egg_penetration_query(&s[0], &q[0], &s[1], &q[1], NULL, &c), EGG_OK);
                        assert_int_equal(c.touching, sign > 0);
                        for (level = EGG_LEVEL_TOUCHING; level <= EGG_LEVEL_DEPTH; ++level) {
                            assert_int_equal(egg_batch_contacts(2, s, 2, shape_of, q, &pr, 1, level, NULL, 1, NULL,
                                                                &batch, 1, &count, NULL),
                                             EGG_OK);
                            assert_int_equal(count, sign > 0);
                        }
                        checked++;
                    }
                }
            }
    print_message("centre line: %d placements\n", checked);
}

/* Named configurations against the reference and the GSL path: coincident
   poses, one egg inside the other, tip to tip, blunt to blunt, a tip into
   the flank by the blunt end, and a graze past the ghost zone at K near 1
   (placed at first contact, then pushed in or held off by a little). */
static void test_named_configurations(void **state) {
    const double pi = TEST_PI;
    const egg_options checked = options_with(EGG_SOLVER_CHECKED);
    /* a1 b1 K1 th1, a2 b2 K2 th2, approach direction, how far in (of b) */
    const double cfg[][10] = {
        {1.2, 0.6, 0.7, 0.0, 1.2, 0.6, 0.7, pi, 0.0, 1e-3},         /* tip to tip */
        {1.2, 0.6, 0.7, pi, 1.2, 0.6, 0.7, 0.0, 0.0, 1e-3},         /* blunt to blunt */
        {1.2, 0.6, 0.95, pi, 1.2, 0.6, 0.95, 0.0, 0.0, 1e-6},       /* flat faces, light */
        {1.5, 0.7, 0.8, 0.0, 0.9, 0.3, 0.5, -pi / 2, 2.7, 1e-2},    /* tip into the flank by the blunt end */
        {1.0, 0.8, 0.999, 0.0, 1.5, 0.4, 0.3, 1.2, 2.6, -1e-4},     /* graze past the ghost zone, apart */
        {1.0, 0.8, 0.999, 0.0, 1.5, 0.4, 0.3, 1.2, 2.6, 1e-4},      /* ... touching */
        {1.0, 0.8, 0.9999, 0.0, 0.3, 0.1, 0.9, 0.4, 3.0, 1e-5},     /* small egg at the flat face */
    };
    size_t i;
    accuracy acc;
    (void)state;
    memset(&acc, 0, sizeof acc);
    for (i = 0; i < sizeof cfg / sizeof cfg[0]; ++i) {
        test_pair p;
        egg_shape s1, s2;
        egg_contact c;
        double d;
        p.a1 = cfg[i][0]; p.b1 = cfg[i][1]; p.K1 = cfg[i][2];
        p.a2 = cfg[i][4]; p.b2 = cfg[i][5]; p.K2 = cfg[i][6];
        make_shapes(&p, &s1, &s2);
        p.q1.x = p.q1.y = 0.0;
        p.q1.theta = cfg[i][3];
        p.q2.theta = cfg[i][7];
        d = contact_distance(&s1, &p.q1, &s2, p.q2, cos(cfg[i][8]), sin(cfg[i][8]));
        p.delta = -cfg[i][9] * fmin(p.b1, p.b2);
        p.q2.x = (d + p.delta) * cos(cfg[i][8]);
        p.q2.y = (d + p.delta) * sin(cfg[i][8]);
        check_against_reference(&p, NULL, &acc);
        assert_int_equal(egg_contact_query(&s1, &p.q1, &s2, &p.q2, &checked, &c), EGG_OK);
        assert_int_equal(c.touching, cfg[i][9] > 0);
    }
    assert_accuracy(&acc, "named configurations");
    /* coincident poses: the same set, and two different eggs at one pose */
    {
        egg_shape a, b;
        egg_pose q = {3.0, -1.0, 0.7};
        egg_contact c;
        assert_int_equal(egg_shape_init(&a, 1.0, 0.5, 0.6), EGG_OK);
        assert_int_equal(egg_shape_init(&b, 0.7, 0.6, 0.2), EGG_OK);
        assert_int_equal(egg_contact_query(&a, &q, &a, &q, &checked, &c), EGG_OK);
        assert_true(c.touching == 1 && c.overlap == 0.0 && all_finite(&c));
        assert_int_equal(egg_contact_query(&a, &q, &b, &q, NULL, &c), EGG_OK);
        assert_true(c.touching == 1 && all_finite(&c));
        assert_int_equal(egg_contact_query(&b, &q, &a, &q, NULL, &c), EGG_OK);
        assert_true(c.touching == 1 && all_finite(&c));
    }
}

/* Slide egg 2 head on through the first contact: touching flips once, the
   overlap grows monotonically, point and normal move continuously. */
static void test_slide_through_contact(void **state) {
    test_rng r = {42};
    int trial;
    (void)state;
    for (trial = 0; trial < 40; ++trial) {
        test_pair p;
        egg_shape s1, s2;
        egg_contact prev, c;
        double phi = rng_range(&r, 0, 6.283185307179586), ux = cos(phi), uy = sin(phi), d0, bmin, step;
        int k, flips = 0;
        random_shape(&r, &PAIRS_DEFAULT, &p.a1, &p.b1, &p.K1);
        random_shape(&r, &PAIRS_DEFAULT, &p.a2, &p.b2, &p.K2);
        make_shapes(&p, &s1, &s2);
        p.q1.x = p.q1.y = 0.0;
        p.q1.theta = rng_range(&r, -3.2, 3.2);
        p.q2.theta = rng_range(&r, -3.2, 3.2);
        d0 = contact_distance(&s1, &p.q1, &s2, p.q2, ux, uy);
        bmin = fmin(p.b1, p.b2);
        step = 0.1 * bmin / 400;
        memset(&prev, 0, sizeof prev);
        for (k = 0; k <= 400; ++k) {
            double dist = d0 + 0.05 * bmin - k * step;
            p.q2.x = dist * ux;
            p.q2.y = dist * uy;
            assert_int_equal(egg_contact_query(&s1, &p.q1, &s2, &p.q2, NULL, &c), EGG_OK);
            assert_true(all_finite(&c));
            if (k > 0 && c.touching != prev.touching) flips++;
            if (k > 0 && c.touching && prev.touching) {
                assert_true(c.overlap >= prev.overlap - 1e-12 * bmin);
                assert_true(hypot(c.point[0] - prev.point[0], c.point[1] - prev.point[1]) < 20.0 * step + 1e-9 * bmin);
                assert_true(hypot(c.normal[0] - prev.normal[0], c.normal[1] - prev.normal[1]) < 200.0 * step / bmin + 1e-6);
            }
            prev = c;
        }
        assert_int_equal(flips, 1);
        assert_int_equal(prev.touching, 1);
    }
}

/* Turn egg 2 about its mass centre while touching: the overlap and the
   contact change continuously with the angle. */
static void test_rotate_through_contact(void **state) {
    test_rng r = {43};
    int trial;
    (void)state;
    for (trial = 0; trial < 40; ++trial) {
        test_pair p;
        egg_shape s1, s2;
        egg_contact prev, c;
        double dth = 0.002, size;
        int k;
        random_pair(&r, PAIR_MODERATE, &PAIRS_DEFAULT, &p);
        make_shapes(&p, &s1, &s2);
        size = fmax(p.a2, p.b2);
        memset(&prev, 0, sizeof prev);
        for (k = 0; k <= 200; ++k) {
            egg_pose q2 = p.q2;
            q2.theta += k * dth;
            assert_int_equal(egg_contact_query(&s1, &p.q1, &s2, &q2, NULL, &c), EGG_OK);
            assert_true(all_finite(&c));
            if (k > 0 && c.touching && prev.touching) {
                assert_true(fabs(c.overlap - prev.overlap) < 5.0 * dth * size);
                assert_true(hypot(c.point[0] - prev.point[0], c.point[1] - prev.point[1]) < 20.0 * dth * size);
            }
            prev = c;
        }
    }
}

/* Mirror the pair in the x axis: (x, y, theta) -> (x, -y, -theta).  The egg
   is symmetric about its own axis, so the answer is the mirrored answer. */
static void test_mirror(void **state) {
    test_rng r = {44};
    int i;
    (void)state;
    for (i = 0; i < 600; ++i) {
        test_pair p, m;
        egg_shape s1, s2;
        egg_contact c, cm;
        double amax;
        random_pair(&r, i % 3, &PAIRS_DEFAULT, &p);
        make_shapes(&p, &s1, &s2);
        m = p;
        m.q1.y = -p.q1.y;
        m.q1.theta = -p.q1.theta;
        m.q2.y = -p.q2.y;
        m.q2.theta = -p.q2.theta;
        assert_int_equal(egg_contact_query(&s1, &p.q1, &s2, &p.q2, NULL, &c), EGG_OK);
        assert_int_equal(egg_contact_query(&s1, &m.q1, &s2, &m.q2, NULL, &cm), EGG_OK);
        if (c.touching != cm.touching) {
            assert_true(fabs(p.delta) < 1e-5 * fmin(p.b1, p.b2)); /* only a graze may flip */
            continue;
        }
        if (!c.touching) continue;
        amax = fmax(p.a1, p.a2);
        assert_true(fabs(c.overlap - cm.overlap) <= 2e-9 * fmin(p.b1, p.b2) + 2e-6 * c.overlap);
        assert_true(hypot(c.point[0] - cm.point[0], c.point[1] + cm.point[1]) <= 2e-9 * amax);
        assert_true(hypot(c.normal[0] - cm.normal[0], c.normal[1] + cm.normal[1]) <= 1e-6);
    }
}

/* Scale every length by lambda: the overlap and the points scale with it. */
static void test_scaling(void **state) {
    const double lambdas[] = {1e-6, 7.25, 1e3};
    test_rng r = {45};
    int i;
    (void)state;
    for (i = 0; i < 600; ++i) {
        const double L = lambdas[i % 3];
        test_pair p;
        egg_shape s1, s2, t1, t2;
        egg_pose u1, u2;
        egg_contact c, cs;
        double amax;
        random_pair(&r, i % 3, &PAIRS_DEFAULT, &p);
        make_shapes(&p, &s1, &s2);
        assert_int_equal(egg_shape_init(&t1, L * p.a1, L * p.b1, p.K1), EGG_OK);
        assert_int_equal(egg_shape_init(&t2, L * p.a2, L * p.b2, p.K2), EGG_OK);
        u1 = p.q1;
        u2 = p.q2;
        u1.x *= L;
        u1.y *= L;
        u2.x *= L;
        u2.y *= L;
        assert_int_equal(egg_contact_query(&s1, &p.q1, &s2, &p.q2, NULL, &c), EGG_OK);
        assert_int_equal(egg_contact_query(&t1, &u1, &t2, &u2, NULL, &cs), EGG_OK);
        if (c.touching != cs.touching) {
            assert_true(fabs(p.delta) < 1e-5 * fmin(p.b1, p.b2));
            continue;
        }
        if (!c.touching) continue;
        amax = fmax(p.a1, p.a2);
        assert_true(fabs(L * c.overlap - cs.overlap) <= L * (2e-9 * fmin(p.b1, p.b2) + 2e-6 * c.overlap));
        assert_true(hypot(L * c.point[0] - cs.point[0], L * c.point[1] - cs.point[1]) <= 2e-9 * L * amax);
        assert_true(hypot(c.normal[0] - cs.normal[0], c.normal[1] - cs.normal[1]) <= 1e-6);
    }
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_extreme_grid),
        cmocka_unit_test(test_box_faces),
        cmocka_unit_test(test_box_of_needle),
        cmocka_unit_test(test_centre_line_axis),
        cmocka_unit_test(test_named_configurations),
        cmocka_unit_test(test_slide_through_contact),
        cmocka_unit_test(test_rotate_through_contact),
        cmocka_unit_test(test_mirror),
        cmocka_unit_test(test_scaling),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
