/* Egg against a wall: the reference, exact cases, bad input. */
#include "common.h"

/* The i-th egg of a sweep: sizes 1e-6, 1 and 1e3 in turn, every other one
   far from the origin, a/b to 20 and K to 0.9999; its reference twin. */
static void placed_egg(test_rng *r, int i, egg_shape *s, egg_pose *q, ref_egg *e) {
    pair_space sp = {0.0, 0.9999, 20.0, 1.0, 0.0};
    double a, b, K;
    sp.scale = i % 3 == 0 ? 1e-6 : (i % 3 == 1 ? 1.0 : 1e3);
    sp.offset = i % 2 ? 1e6 : 0.0;
    random_shape(r, &sp, &a, &b, &K);
    assert_int_equal(egg_shape_init(s, a, b, K), EGG_OK);
    q->x = sp.offset * sp.scale + rng_range(r, -1, 1) * sp.scale;
    q->y = rng_range(r, -1, 1) * sp.scale;
    q->theta = rng_range(r, -3.2, 3.2);
    ref_make(e, a, b, K, q->x, q->y, q->theta);
}

static void test_against_reference(void **state) {
    test_rng r = {21};
    int i, touching = 0;
    double worst_ov = 0, worst_pt = 0;
    const egg_options gsl = options_with(EGG_SOLVER_GSL), checked = options_with(EGG_SOLVER_CHECKED);
    (void)state;
    for (i = 0; i < 1500; ++i) {
        double a, b, o[2], n[2], phi, h, ov;
        egg_shape s;
        egg_pose q;
        egg_contact c, cg, cc;
        ref_egg e;
        long double p1[2], dref;
        placed_egg(&r, i, &s, &q, &e);
        a = s.a;
        b = s.b;
        phi = rng_range(&r, -3.2, 3.2);
        n[0] = cos(phi);
        n[1] = sin(phi);
        /* the wall line placed at a chosen depth below the egg's lowest point */
        o[0] = q.x;
        o[1] = q.y;
        dref = ref_wall(&e, o, n, p1); /* height of the lowest point over a line through the centre */
        h = (i % 4 == 3 ? 1.0 : -1.0) * b * pow(10.0, rng_range(&r, -9.0, -0.7));
        o[0] = q.x + ((double)dref - h) * n[0];
        o[1] = q.y + ((double)dref - h) * n[1];
        dref = ref_wall(&e, o, n, p1);
        assert_int_equal(egg_wall_query(&s, &q, o, n, NULL, &c), EGG_OK);
        assert_int_equal(egg_wall_query(&s, &q, o, n, &gsl, &cg), EGG_OK);
        assert_int_equal(egg_wall_query(&s, &q, o, n, &checked, &cc), EGG_OK);
        assert_true(all_finite(&c));
        assert_int_equal(c.touching, dref < 0);
        assert_int_equal(cg.touching, c.touching);
        if (!c.touching) {
            assert_true(c.overlap == 0.0);
            continue;
        }
        touching++;
        ov = fabs(c.overlap - (double)-dref) / (1e-9 * b + 1e-6 * c.overlap);
        worst_ov = fmax(worst_ov, ov);
        worst_pt = fmax(worst_pt, hypot(c.p1[0] - (double)p1[0], c.p1[1] - (double)p1[1]) / (1e-9 * a));
        assert_true(ov <= 1.0);
        assert_true(fabs(cg.overlap - c.overlap) <= 1e-9 * b + 1e-6 * c.overlap);
        /* P2 on the line, normal = -n, point halfway */
        assert_true(fabs(n[0] * (c.p2[0] - o[0]) + n[1] * (c.p2[1] - o[1])) <= 1e-9 * b + 1e-15 * fabs(o[0]));
        assert_true(fabs(c.normal[0] + n[0]) < 1e-15 && fabs(c.normal[1] + n[1]) < 1e-15);
        assert_true(fabs(c.point[0] - 0.5 * (c.p1[0] + c.p2[0])) <= 1e-12 * (fabs(c.point[0]) + a));
    }
    print_message("wall: %d touching; worst overlap error %.3g, worst point error %.3g (of the allowed)\n", touching,
                  worst_ov, worst_pt);
    assert_true(worst_pt <= 1.0);
    assert_true(touching > 800);
}

static void test_exact_cases(void **state) {
    egg_shape circle, egg;
    egg_pose q = {3.0, 4.0, 1.0};
    double o[2] = {0.0, 3.5}, up[2] = {0.0, 1.0}, up_long[2] = {0.0, 7.0};
    egg_contact c, c2;
    (void)state;
    assert_int_equal(egg_shape_init(&circle, 0.75, 0.75, 0.0), EGG_OK);
    assert_int_equal(egg_wall_query(&circle, &q, o, up, NULL, &c), EGG_OK);
    assert_int_equal(c.touching, 1);
    assert_true(fabs(c.overlap - 0.25) < 1e-15);
    assert_true(fabs(c.p1[0] - 3.0) < 1e-15 && fabs(c.p1[1] - 3.25) < 1e-15);
    assert_true(fabs(c.p2[1] - 3.5) < 1e-15 && fabs(c.point[1] - 3.375) < 1e-15);
    assert_true(c.normal[0] == 0.0 && c.normal[1] == -1.0);
    /* a normal that is not of unit length is taken as its direction, however
       small or large (its square would underflow or overflow) */
    assert_int_equal(egg_wall_query(&circle, &q, o, up_long, NULL, &c2), EGG_OK);
    assert_true(c2.touching && fabs(c2.overlap - 0.25) < 1e-15);
    {
        const double tiny[2] = {0.0, 1e-300}, huge[2] = {0.0, 1e300}, skew[2] = {1.1e-161, -9.5e-322};
        const double o_side[2] = {2.5, 0.0}; /* a wall along x = 2.5, normal ~ +x */
        assert_int_equal(egg_wall_query(&circle, &q, o, tiny, NULL, &c2), EGG_OK);
        assert_true(c2.touching && fabs(c2.overlap - 0.25) < 1e-15 && c2.normal[1] == -1.0);
        assert_int_equal(egg_wall_query(&circle, &q, o, huge, NULL, &c2), EGG_OK);
        assert_true(c2.touching && fabs(c2.overlap - 0.25) < 1e-15 && c2.normal[1] == -1.0);
        assert_int_equal(egg_wall_query(&circle, &q, o_side, skew, NULL, &c2), EGG_OK);
        assert_true(c2.touching && fabs(c2.overlap - 0.25) < 1e-12);
        assert_true(fabs(hypot(c2.normal[0], c2.normal[1]) - 1.0) < 1e-15);
    }
    /* the egg standing on its pointed tip: the lowest point is the tip */
    assert_int_equal(egg_shape_init(&egg, 1.3, 0.6, 0.8), EGG_OK);
    q.theta = -TEST_PI / 2;
    o[1] = q.y - (1.3 - egg.xc) + 0.01;
    assert_int_equal(egg_wall_query(&egg, &q, o, up, NULL, &c), EGG_OK);
    assert_int_equal(c.touching, 1);
    assert_true(fabs(c.overlap - 0.01) < 1e-13 && fabs(c.p1[0] - q.x) < 1e-12);
    /* lying on its side: the widest point bmax at x = xm touches */
    {
        egg_metrics m;
        assert_int_equal(egg_shape_metrics(&egg, &m), EGG_OK);
        q.theta = 0.0;
        o[1] = q.y - m.bmax + 1e-3;
        assert_int_equal(egg_wall_query(&egg, &q, o, up, NULL, &c), EGG_OK);
        assert_true(c.touching && fabs(c.overlap - 1e-3) < 1e-13);
        assert_true(fabs(c.p1[0] - (q.x + m.xm - m.xc)) < 1e-6); /* a flat maximum: x is ill-posed */
        o[1] = q.y - m.bmax - 1e-12;
        assert_int_equal(egg_wall_query(&egg, &q, o, up, NULL, &c), EGG_OK);
        assert_int_equal(c.touching, 0);
    }
}

static void test_bad_input(void **state) {
    egg_shape s, zero;
    egg_pose q = {0, 0, 0}, qnan = {0, NAN, 0};
    double o[2] = {0, -0.1}, n[2] = {0, 1}, nzero[2] = {0, 0}, nnan[2] = {NAN, 1}, oinf[2] = {INFINITY, 0};
    egg_options bad;
    egg_contact c;
    (void)state;
    assert_int_equal(egg_shape_init(&s, 1, 0.5, 0.5), EGG_OK);
    memset(&zero, 0, sizeof zero);
    egg_options_default(&bad);
    bad.max_iter = -3;
    assert_int_equal(egg_wall_query(NULL, &q, o, n, NULL, &c), EGG_EINVAL);
    assert_int_equal(c.status, EGG_EINVAL);
    assert_int_equal(egg_wall_query(&zero, &q, o, n, NULL, &c), EGG_EINVAL);
    assert_int_equal(egg_wall_query(&s, NULL, o, n, NULL, &c), EGG_EINVAL);
    assert_int_equal(egg_wall_query(&s, &qnan, o, n, NULL, &c), EGG_EINVAL);
    assert_int_equal(egg_wall_query(&s, &q, NULL, n, NULL, &c), EGG_EINVAL);
    assert_int_equal(egg_wall_query(&s, &q, o, NULL, NULL, &c), EGG_EINVAL);
    assert_int_equal(egg_wall_query(&s, &q, o, nzero, NULL, &c), EGG_EINVAL);
    assert_int_equal(egg_wall_query(&s, &q, o, nnan, NULL, &c), EGG_EINVAL);
    assert_int_equal(egg_wall_query(&s, &q, oinf, n, NULL, &c), EGG_EINVAL);
    assert_int_equal(egg_wall_query(&s, &q, o, n, &bad, &c), EGG_EINVAL);
    assert_int_equal(egg_wall_query(&s, &q, o, n, NULL, NULL), EGG_EINVAL);
    assert_int_equal(egg_wall_query(&s, &q, o, n, NULL, &c), EGG_OK);
    assert_int_equal(c.touching, 1);
}

/* Finite inputs whose differences overflow (found by a hostile stress): a
   clear status, never EGG_OK with an Inf field; and a sweep of poses and
   walls near the largest doubles: every EGG_OK answer finite. */
static void test_overflowing_coordinates(void **state) {
    egg_shape s;
    egg_contact c;
    const egg_pose q1 = {2.28e-05, -1e308, 1e-308}, q2 = {1e308, -1e308, 4.4e-09};
    const double o1[2] = {3.07e-05, 1e308}, n1[2] = {-1e308, 1}, o2[2] = {-13761, 1e308}, n2[2] = {3393, 1};
    const double big[] = {-1.7e308, -1e308, -1e300, -1.0, 0.0, 1.0, 1e300, 1e308, 1.7e308};
    size_t i, j, k, l, ok = 0, refused = 0;
    (void)state;
    assert_int_equal(egg_shape_init(&s, 1, 1, 0), EGG_OK);
    assert_int_equal(egg_wall_query(&s, &q1, o1, n1, NULL, &c), EGG_EINVAL);
    assert_int_equal(c.status, EGG_EINVAL);
    assert_int_equal(c.touching, 0);
    assert_int_equal(egg_wall_query(&s, &q2, o2, n2, NULL, &c), EGG_EINVAL);
    assert_non_null(strstr(egg_strerror(EGG_EINVAL), "overflow"));
    for (i = 0; i < sizeof big / sizeof big[0]; ++i)
        for (j = 0; j < sizeof big / sizeof big[0]; ++j)
            for (k = 0; k < sizeof big / sizeof big[0]; ++k)
                for (l = 0; l < 4; ++l) {
                    const egg_pose q = {big[i], big[j], 0.3 * (double)l};
                    const double o[2] = {big[k], big[(k + l) % 9]}, n[2] = {l == 0 ? 1.0 : big[j], 1.0};
                    const int st = egg_wall_query(&s, &q, o, n, NULL, &c);
                    if (st == EGG_OK) {
                        ++ok;
                        assert_true(all_finite(&c));
                    } else {
                        ++refused;
                        assert_int_equal(st, EGG_EINVAL);
                    }
                }
    print_message("walls near the largest doubles: %zu answered (all finite), %zu refused\n", ok, refused);
}


/* A point of the egg's boundary at parameter t, global. */
static void boundary_point(const egg_shape *s, const egg_pose *q, double t, double p[2], double n[2]) {
    const double x = s->a * cos(t) - s->xc, y = s->b * sin(t) / sqrt(1.0 + s->K * cos(t));
    const double dx = -s->a * sin(t), h = 1e-7, y2 = s->b * sin(t + h) / sqrt(1.0 + s->K * cos(t + h)),
                 y1 = s->b * sin(t - h) / sqrt(1.0 + s->K * cos(t - h)), dy = (y2 - y1) / (2 * h);
    const double len = hypot(dx, dy), c = cos(q->theta), sn = sin(q->theta);
    p[0] = q->x + c * x - sn * y;
    p[1] = q->y + sn * x + c * y;
    n[0] = (c * dy + sn * dx) / len; /* outward: (dy, -dx) rotated */
    n[1] = (sn * dy - c * dx) / len;
}

/* Points near the boundary (inside and out, 1e-9 to 0.5 of b from it) and
   anywhere inside: egg_point_query against the reference's distance. */
static void test_point_against_reference(void **state) {
    test_rng r = {23};
    int i, touching = 0;
    double worst_ov = 0, worst_angle = 0;
    const egg_options gsl = options_with(EGG_SOLVER_GSL), checked = options_with(EGG_SOLVER_CHECKED);
    (void)state;
    for (i = 0; i < 1200; ++i) {
        double a, b, p[2], n[2], ov;
        egg_shape s;
        egg_pose q;
        egg_contact c, cg, cc;
        ref_egg e;
        long double p1[2], dref;
        int inside;
        placed_egg(&r, i, &s, &q, &e);
        a = s.a;
        b = s.b;
        boundary_point(&s, &q, rng_range(&r, -3.2, 3.2), p, n);
        if (i % 5 == 4) { /* anywhere in the egg's box */
            p[0] = q.x + rng_range(&r, -1, 1) * s.rbound;
            p[1] = q.y + rng_range(&r, -1, 1) * s.rbound;
        } else {
            const double h = (i % 5 == 3 ? -1.0 : 1.0) * b * pow(10.0, rng_range(&r, -9.0, -0.3));
            p[0] -= h * n[0];
            p[1] -= h * n[1];
        }
        dref = ref_point(&e, p, &inside, p1);
        assert_int_equal(egg_point_query(&s, &q, p, NULL, &c), EGG_OK);
        assert_int_equal(egg_point_query(&s, &q, p, &gsl, &cg), EGG_OK);
        assert_int_equal(egg_point_query(&s, &q, p, &checked, &cc), EGG_OK);
        assert_true(all_finite(&c));
        assert_int_equal(c.touching, inside);
        assert_int_equal(cg.touching, inside);
        assert_int_equal(cc.touching, inside);
        if (!c.touching) {
            assert_true(c.overlap == 0.0 && c.iterations == 0);
            continue;
        }
        touching++;
        ov = fabs(c.overlap - (double)dref) / (1e-9 * b + 1e-6 * c.overlap);
        worst_ov = fmax(worst_ov, ov);
        assert_true(ov <= 1.0);
        assert_true(fabs(cg.overlap - c.overlap) <= 1e-9 * b + 1e-6 * c.overlap);
        /* P2 is the point; P1 on the boundary at the overlap's distance; the
           normal along P1 - P2, of unit length; the contact point halfway */
        assert_true(c.p2[0] == p[0] && c.p2[1] == p[1]);
        assert_true(fabs(hypot(c.p1[0] - p[0], c.p1[1] - p[1]) - c.overlap) <= 1e-9 * b);
        assert_true(fabs(hypot(c.normal[0], c.normal[1]) - 1.0) < 1e-15);
        /* the normal along P1 - P2: to 1e-5 rad (the nearest point's t is
           found to tol = 1e-7 rad, and the normal turns up to about a/b times
           as fast), within P1's own accuracy (1e-9 b, as the depth's) */
        if (c.overlap > 1e-6 * b) {
            const double cross = (c.p1[0] - p[0]) * c.normal[1] - (c.p1[1] - p[1]) * c.normal[0];
            worst_angle = fmax(worst_angle, fabs(cross) / (1e-5 * c.overlap + 1e-9 * b));
            assert_true(fabs(cross) <= 1e-5 * c.overlap + 1e-9 * b);
            assert_true((c.p1[0] - p[0]) * c.normal[0] + (c.p1[1] - p[1]) * c.normal[1] > 0);
        }
        assert_true(fabs(c.point[0] - 0.5 * (c.p1[0] + c.p2[0])) <= 1e-12 * (fabs(c.point[0]) + a));
    }
    print_message("point: %d inside; worst depth error %.3g (of the allowed), worst normal error %.3g (of the allowed)\n", touching,
                  worst_ov, worst_angle);
    assert_true(touching > 700);
}

/* The segment: its line's wall contact while the foot is on it, the end's
   point contact past it; the free side is the mass centre's; the contact
   changes continuously as an egg slides off an end. */
static void test_segment(void **state) {
    egg_shape egg, circle;
    egg_pose q = {0.3, 0.5, 0.4};
    const double e0[2] = {-2.0, 0.0}, e1[2] = {1.0, 0.0}, up[2] = {0.0, 1.0}, down[2] = {0.0, -1.0};
    egg_contact c, w;
    double last = 0.0, jump = 0.0;
    int k, ends = 0;
    (void)state;
    assert_int_equal(egg_shape_init(&egg, 0.6, 0.4, 0.7), EGG_OK);
    assert_int_equal(egg_shape_init(&circle, 0.5, 0.5, 0.0), EGG_OK);
    /* within the span: the wall's contact, to the bit */
    q.y = 0.35;
    assert_int_equal(egg_segment_query(&egg, &q, e0, e1, NULL, &c), EGG_OK);
    assert_int_equal(egg_wall_query(&egg, &q, e0, up, NULL, &w), EGG_OK);
    assert_true(c.touching && w.touching && memcmp(&c, &w, sizeof c) == 0);
    /* two-sided: from below, pushed down; the ends' order does not matter */
    q.y = -0.35;
    assert_int_equal(egg_segment_query(&egg, &q, e1, e0, NULL, &c), EGG_OK);
    assert_int_equal(egg_wall_query(&egg, &q, e0, down, NULL, &w), EGG_OK);
    assert_true(c.touching && fabs(c.overlap - w.overlap) < 1e-15 && c.normal[1] == 1.0);
    /* a circle over the end (1, 0): the point contact, exactly */
    {
        const egg_pose qc = {1.3, 0.3, 0.0};
        const double d = 0.5 - hypot(0.3, 0.3);
        assert_int_equal(egg_segment_query(&circle, &qc, e0, e1, NULL, &c), EGG_OK);
        assert_true(c.touching && fabs(c.overlap - d) < 1e-14);
        assert_true(fabs(c.normal[0] + sqrt(0.5)) < 1e-14 && fabs(c.normal[1] + sqrt(0.5)) < 1e-14);
        assert_true(c.p2[0] == 1.0 && c.p2[1] == 0.0);
    }
    /* clear of the end: no contact, though the line is crossed */
    {
        const egg_pose qc = {1.45, 0.3, 0.0};
        assert_int_equal(egg_segment_query(&circle, &qc, e0, e1, NULL, &c), EGG_OK);
        assert_int_equal(c.touching, 0);
        assert_int_equal(egg_wall_query(&circle, &qc, e0, up, NULL, &w), EGG_OK);
        assert_int_equal(w.touching, 1);
    }
    /* an egg sliding off the end at a light overlap: no jump in the overlap */
    q.theta = -1.2;
    q.x = 0.0;
    {
        egg_contact lowest;
        const double o[2] = {0.0, 0.0};
        q.y = 0.0;
        egg_wall_query(&egg, &q, o, up, NULL, &lowest); /* place the egg 1e-4 into the line */
        q.y = lowest.overlap - 1e-4;
        assert_int_equal(egg_wall_query(&egg, &q, o, up, NULL, &lowest), EGG_OK);
        assert_true(lowest.touching && fabs(lowest.overlap - 1e-4) < 1e-12);
    }
    for (k = 0; k <= 4000; ++k) {
        egg_pose qs = q;
        qs.x = 0.5 + 1e-3 * (k * 0.25);
        assert_int_equal(egg_segment_query(&egg, &qs, e0, e1, NULL, &c), EGG_OK);
        if (k > 0) jump = fmax(jump, fabs(c.overlap - last));
        if (c.touching) ends += c.p2[0] == 1.0;
        last = c.overlap;
    }
    print_message("segment: the largest change of the overlap per step of 2.5e-4 along it: %.3g\n", jump);
    assert_true(ends > 10);
    assert_true(jump < 2e-5); /* a jump at the end would be the whole 1e-4 */
}

static void test_point_bad_input(void **state) {
    egg_shape s, zero;
    egg_pose q = {0, 0, 0}, qnan = {0, NAN, 0};
    const double p[2] = {0.1, 0.0}, pnan[2] = {NAN, 0.0}, e0[2] = {-1, 0}, e1[2] = {1, 0};
    const double near_max[2] = {1.7e308, -1.7e308}, q_far_end[2] = {-1.7e308, 0};
    const egg_pose qfar = {-1.7e308, 1.7e308, 0};
    egg_contact c;
    (void)state;
    assert_int_equal(egg_shape_init(&s, 1, 0.5, 0.5), EGG_OK);
    memset(&zero, 0, sizeof zero);
    assert_int_equal(egg_point_query(NULL, &q, p, NULL, &c), EGG_EINVAL);
    assert_int_equal(egg_point_query(&zero, &q, p, NULL, &c), EGG_EINVAL);
    assert_int_equal(egg_point_query(&s, &qnan, p, NULL, &c), EGG_EINVAL);
    assert_int_equal(egg_point_query(&s, &q, pnan, NULL, &c), EGG_EINVAL);
    assert_int_equal(egg_point_query(&s, &q, NULL, NULL, &c), EGG_EINVAL);
    assert_int_equal(egg_point_query(&s, &q, p, NULL, NULL), EGG_EINVAL);
    assert_int_equal(egg_point_query(&s, &qfar, near_max, NULL, &c), EGG_EINVAL); /* the offset overflows */
    assert_int_equal(c.touching, 0);
    assert_int_equal(egg_segment_query(&s, &q, e0, e0, NULL, &c), EGG_EINVAL); /* no direction */
    assert_int_equal(c.status, EGG_EINVAL);
    assert_int_equal(egg_segment_query(&s, &q, e0, pnan, NULL, &c), EGG_EINVAL);
    assert_int_equal(egg_segment_query(&s, &q, NULL, e1, NULL, &c), EGG_EINVAL);
    assert_int_equal(egg_segment_query(&s, &q, near_max, q_far_end, NULL, &c), EGG_EINVAL);
    assert_int_equal(egg_segment_query(&s, &q, e0, e1, NULL, &c), EGG_OK);
    assert_int_equal(c.touching, 1);
    assert_int_equal(egg_point_query(&s, &q, p, NULL, &c), EGG_OK);
    assert_int_equal(c.touching, 1);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bad_input),
        cmocka_unit_test(test_overflowing_coordinates),
        cmocka_unit_test(test_exact_cases),
        cmocka_unit_test(test_against_reference),
        cmocka_unit_test(test_point_bad_input),
        cmocka_unit_test(test_point_against_reference),
        cmocka_unit_test(test_segment),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
