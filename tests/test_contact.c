/* The GP pair contact against the independent brute-force reference, its
 * symmetries, the ghost zones, the pre-check, known answers, bad input. */
#include "common.h"

#include <stdlib.h>

static void run_space(const pair_space *sp, int n, unsigned long long seed, const char *what) {
    test_rng r;
    accuracy acc;
    int i;
    r.s = seed;
    memset(&acc, 0, sizeof acc);
    for (i = 0; i < n; ++i) {
        test_pair p;
        random_pair(&r, i % 3, sp, &p);
        check_against_reference(&p, NULL, &acc);
    }
    assert_accuracy(&acc, what);
}

/* 2100 pairs: K in [0, 0.99], a/b in [1, 6], light, moderate, near miss. */
static void test_random_pairs(void **state) {
    (void)state;
    run_space(&PAIRS_DEFAULT, 2100, 1, "random pairs");
}

static void test_elongated(void **state) {
    pair_space sp = {0.0, 0.99, 20.0, 1.0, 0.0};
    (void)state;
    run_space(&sp, 240, 2, "a/b up to 20");
}

static void test_extreme_k(void **state) {
    pair_space hi = {0.99, 0.9999, 4.0, 1.0, 0.0}, lo = {1e-12, 1e-6, 4.0, 1.0, 0.0};
    (void)state;
    run_space(&hi, 240, 3, "K in [0.99, 0.9999]");
    run_space(&lo, 120, 4, "K in [1e-12, 1e-6]");
}

static void test_sizes_and_far_from_origin(void **state) {
    pair_space tiny = {0.0, 0.95, 6.0, 1e-6, 0.0}, big = {0.0, 0.95, 6.0, 1e3, 0.0};
    pair_space far = {0.0, 0.95, 6.0, 1.0, 1e6}, far_tiny = {0.0, 0.95, 4.0, 1e-6, 1e6};
    (void)state;
    run_space(&tiny, 150, 5, "sizes ~1e-6");
    run_space(&big, 150, 6, "sizes ~1e3");
    run_space(&far, 150, 7, "1e6 sizes from the origin");
    run_space(&far_tiny, 90, 8, "sizes ~1e-6, 1e6 sizes from the origin");
}

/* Swapping the eggs gives the same overlap, P1 and P2 exchanged, the normal reversed. */
static void test_swap_symmetry(void **state) {
    test_rng r = {11};
    int i, touching = 0;
    (void)state;
    for (i = 0; i < 600; ++i) {
        test_pair p;
        egg_shape s1, s2;
        egg_contact c12, c21;
        double amax, bmin;
        random_pair(&r, i % 3, &PAIRS_DEFAULT, &p);
        make_shapes(&p, &s1, &s2);
        assert_int_equal(egg_contact_query(&s1, &p.q1, &s2, &p.q2, NULL, &c12), EGG_OK);
        assert_int_equal(egg_contact_query(&s2, &p.q2, &s1, &p.q1, NULL, &c21), EGG_OK);
        assert_int_equal(c12.touching, c21.touching);
        if (!c12.touching) continue;
        touching++;
        amax = fmax(p.a1, p.a2);
        bmin = fmin(p.b1, p.b2);
        assert_true(fabs(c12.overlap - c21.overlap) <= 1e-11 * bmin);
        assert_true(hypot(c12.p1[0] - c21.p2[0], c12.p1[1] - c21.p2[1]) <= 1e-10 * amax);
        assert_true(hypot(c12.p2[0] - c21.p1[0], c12.p2[1] - c21.p1[1]) <= 1e-10 * amax);
        assert_true(hypot(c12.normal[0] + c21.normal[0], c12.normal[1] + c21.normal[1]) <= 1e-6);
    }
    assert_true(touching > 300);
}

/* Moving and turning the whole pair moves and turns the answer with it. */
static void test_rigid_motion_invariance(void **state) {
    test_rng r = {12};
    int i;
    (void)state;
    for (i = 0; i < 600; ++i) {
        test_pair p, m;
        egg_shape s1, s2;
        egg_contact c, cm;
        double al = rng_range(&r, -3.0, 3.0), ca = cos(al), sa = sin(al);
        double tx = rng_range(&r, -50.0, 50.0), ty = rng_range(&r, -50.0, 50.0), px, py, nx, ny, amax;
        random_pair(&r, i % 3, &PAIRS_DEFAULT, &p);
        make_shapes(&p, &s1, &s2);
        m = p;
        m.q1.x = ca * p.q1.x - sa * p.q1.y + tx;
        m.q1.y = sa * p.q1.x + ca * p.q1.y + ty;
        m.q2.x = ca * p.q2.x - sa * p.q2.y + tx;
        m.q2.y = sa * p.q2.x + ca * p.q2.y + ty;
        m.q1.theta += al;
        m.q2.theta += al;
        assert_int_equal(egg_contact_query(&s1, &p.q1, &s2, &p.q2, NULL, &c), EGG_OK);
        assert_int_equal(egg_contact_query(&s1, &m.q1, &s2, &m.q2, NULL, &cm), EGG_OK);
        if (c.touching != cm.touching) {
            /* only a pair that grazes within rounding may flip */
            assert_true(fabs(p.delta) < 1e-5 * fmin(p.b1, p.b2));
            continue;
        }
        if (!c.touching) continue;
        amax = fmax(p.a1, p.a2);
        px = ca * c.point[0] - sa * c.point[1] + tx;
        py = sa * c.point[0] + ca * c.point[1] + ty;
        nx = ca * c.normal[0] - sa * c.normal[1];
        ny = sa * c.normal[0] + ca * c.normal[1];
        assert_true(fabs(c.overlap - cm.overlap) <= 1e-10 * fmin(p.b1, p.b2) + 1e-9 * c.overlap);
        assert_true(hypot(px - cm.point[0], py - cm.point[1]) <= 1e-9 * amax);
        assert_true(hypot(nx - cm.normal[0], ny - cm.normal[1]) <= 1e-5);
    }
}

/* Egg 2 reaches into egg 1's ghost zone (behind the blunt end, where the
   cubic potential is negative far from the egg) without touching egg 1. */
static void test_ghost_zone(void **state) {
    test_rng r = {13};
    int tried = 0, kept = 0, past_precheck = 0;
    const egg_options gsl = options_with(EGG_SOLVER_GSL), checked = options_with(EGG_SOLVER_CHECKED);
    (void)state;
    while (past_precheck < 120) {
        double a1 = 1.0, b1 = rng_range(&r, 0.4, 1.0), K1 = rng_range(&r, 0.5, 0.99);
        double a2 = rng_range(&r, 0.5, 3.0), b2 = a2 / rng_range(&r, 1.0, 4.0), K2 = rng_range(&r, 0.0, 0.99);
        double xg = -a1 / K1 - rng_range(&r, 0.02, 0.4), L = 1.0 + K1 * xg / a1, yg, f;
        egg_shape s1, s2;
        egg_pose q1 = {0.0, 0.0, 0.0}, q2;
        egg_contact c;
        ref_egg e1, e2;
        ref_contact rc;
        int t, i, ghost_hit = 0;
        tried++;
        assert_true(tried < 100000);
        /* a point of the ghost zone: f1 < 0 with 1 + k x < 0 */
        yg = b1 * sqrt((xg * xg / (a1 * a1) - 1.0) / -L) * rng_range(&r, 1.02, 1.5) * (rng_uniform(&r) < 0.5 ? -1 : 1);
        f = xg * xg / (a1 * a1) + yg * yg / (b1 * b1) * L - 1.0;
        assert_true(f < 0.0);
        assert_int_equal(egg_shape_init(&s1, a1, b1, K1), EGG_OK);
        assert_int_equal(egg_shape_init(&s2, a2, b2, K2), EGG_OK);
        /* egg 2 placed so that its boundary passes through that point */
        q2.theta = rng_range(&r, -3.2, 3.2);
        {
            double t2 = rng_range(&r, 0.0, 6.283185307179586), lx, ly;
            lx = a2 * cos(t2) - s2.xc;
            ly = b2 * sin(t2) / sqrt(1.0 + K2 * cos(t2));
            q2.x = (xg - s1.xc) - (cos(q2.theta) * lx - sin(q2.theta) * ly);
            q2.y = yg - (sin(q2.theta) * lx + cos(q2.theta) * ly);
        }
        ref_make(&e1, a1, b1, K1, q1.x, q1.y, q1.theta);
        ref_make(&e2, a2, b2, K2, q2.x, q2.y, q2.theta);
        ref_gp(&e1, &e2, &rc);
        if (rc.touching) continue; /* it reached the egg itself: not a ghost case */
        /* confirm that egg 2's boundary really has unclamped f1 < 0 points */
        for (i = 0; i < 2000 && !ghost_hit; ++i) {
            double t2 = i * 6.283185307179586 / 2000, lx = a2 * cos(t2) - s2.xc;
            double ly = b2 * sin(t2) / sqrt(1.0 + K2 * cos(t2));
            double gx = cos(q2.theta) * lx - sin(q2.theta) * ly + q2.x + s1.xc;
            double gy = sin(q2.theta) * lx + cos(q2.theta) * ly + q2.y;
            double LL = 1.0 + K1 * gx / a1;
            ghost_hit = LL < 0 && gx * gx / (a1 * a1) + gy * gy / (b1 * b1) * LL - 1.0 < 0;
        }
        if (!ghost_hit) continue;
        kept++;
        past_precheck += egg_precheck(&s1, &q1, &s2, &q2); /* these exercise the solver */
        assert_int_equal(egg_contact_query(&s1, &q1, &s2, &q2, NULL, &c), EGG_OK);
        assert_int_equal(c.touching, 0);
        assert_int_equal(egg_contact_query(&s2, &q2, &s1, &q1, NULL, &c), EGG_OK);
        assert_int_equal(c.touching, 0);
        assert_int_equal(egg_touching(&s1, &q1, &s2, &q2, NULL, &t), EGG_OK);
        assert_int_equal(t, 0);
        assert_int_equal(egg_contact_query(&s1, &q1, &s2, &q2, &gsl, &c), EGG_OK);
        assert_int_equal(c.touching, 0);
        assert_int_equal(egg_contact_query(&s1, &q1, &s2, &q2, &checked, &c), EGG_OK);
        assert_int_equal(c.touching, 0);
    }
    print_message("ghost zone: %d pairs (of %d tried), %d past the pre-check, none touching\n", kept, tried,
                  past_precheck);
}

/* egg_touching and egg_precheck agree with the full query; no pre-check false negative. */
static void test_touching_and_precheck(void **state) {
    test_rng r = {14};
    int i, touching = 0;
    (void)state;
    for (i = 0; i < 3000; ++i) {
        test_pair p;
        egg_shape s1, s2;
        egg_contact c;
        int t = -1;
        random_pair(&r, i % 3, &PAIRS_DEFAULT, &p);
        make_shapes(&p, &s1, &s2);
        assert_int_equal(egg_contact_query(&s1, &p.q1, &s2, &p.q2, NULL, &c), EGG_OK);
        assert_int_equal(egg_touching(&s1, &p.q1, &s2, &p.q2, NULL, &t), EGG_OK);
        assert_int_equal(t, c.touching);
        if (c.touching) {
            touching++;
            assert_int_equal(egg_precheck(&s1, &p.q1, &s2, &p.q2), 1);
        }
    }
    assert_true(touching > 1500);
    /* eggs just beyond the sum of their bounding radii: certainly apart */
    {
        egg_shape s1, s2;
        egg_pose q1 = {3.0, -2.0, 0.4}, q2;
        egg_contact c;
        assert_int_equal(egg_shape_init(&s1, 1.5, 0.6, 0.8), EGG_OK);
        assert_int_equal(egg_shape_init(&s2, 0.7, 0.9, 0.4), EGG_OK);
        q2.x = q1.x + (s1.rbound + s2.rbound) * 1.000001;
        q2.y = q1.y;
        q2.theta = 2.0;
        assert_int_equal(egg_precheck(&s1, &q1, &s2, &q2), 0);
        assert_int_equal(egg_contact_query(&s1, &q1, &s2, &q2, NULL, &c), EGG_OK);
        assert_int_equal(c.touching, 0);
        q2.x = q1.x + (s1.rbound + s2.rbound) * 0.999999;
        assert_int_equal(egg_precheck(&s1, &q1, &s2, &q2), 1);
    }
}

/* Exactly known answers. */
static void test_known_answers(void **state) {
    egg_shape c1, c2, e, el;
    egg_pose q1 = {1.0, 2.0, 0.3}, q2 = {1.0 + 2.5 * 0.6, 2.0 + 2.5 * 0.8, -1.0}, qa, qb;
    egg_contact c;
    (void)state;
    /* circles: overlap r1 + r2 - d on the line of centres */
    assert_int_equal(egg_shape_init(&c1, 1.0, 1.0, 0.0), EGG_OK);
    assert_int_equal(egg_shape_init(&c2, 1.6, 1.6, 0.0), EGG_OK);
    assert_int_equal(egg_contact_query(&c1, &q1, &c2, &q2, NULL, &c), EGG_OK);
    assert_int_equal(c.touching, 1);
    assert_true(fabs(c.overlap - 0.1) < 1e-14);
    assert_true(fabs(c.normal[0] - 0.6) < 1e-14 && fabs(c.normal[1] - 0.8) < 1e-14);
    assert_true(fabs(c.point[0] - (1.0 + 0.95 * 0.6)) < 1e-14 && fabs(c.point[1] - (2.0 + 0.95 * 0.8)) < 1e-14);
    /* tip to tip along the x axis: two equal eggs, pointed ends facing */
    assert_int_equal(egg_shape_init(&e, 1.2, 0.5, 0.7), EGG_OK);
    qa.x = 0.0; qa.y = 0.0; qa.theta = 0.0;
    qb.x = 2.0 * (1.2 - e.xc) - 0.01; qb.y = 0.0; qb.theta = TEST_PI;
    assert_int_equal(egg_contact_query(&e, &qa, &e, &qb, NULL, &c), EGG_OK);
    assert_int_equal(c.touching, 1);
    assert_true(fabs(c.overlap - 0.01) < 1e-13);
    assert_true(fabs(c.normal[0] - 1.0) < 1e-12 && fabs(c.normal[1]) < 1e-12);
    assert_true(fabs(c.point[0] - 0.5 * qb.x) < 1e-13 && fabs(c.point[1]) < 1e-13);
    assert_true(fabs(c.p1[0] - (1.2 - e.xc)) < 1e-13);
    /* blunt to blunt, apart by 1e-9 */
    qa.theta = TEST_PI;
    qb.theta = 0.0;
    qb.x = 2.0 * (1.2 + e.xc) + 1e-9;
    assert_int_equal(egg_contact_query(&e, &qa, &e, &qb, NULL, &c), EGG_OK);
    assert_int_equal(c.touching, 0);
    assert_true(c.overlap == 0.0 && c.normal[0] == 0.0 && c.p1[0] == 0.0);
    /* ellipses side by side along y: overlap 2b - d */
    assert_int_equal(egg_shape_init(&el, 2.0, 0.5, 0.0), EGG_OK);
    qa.x = 5.0; qa.y = 5.0; qa.theta = 0.0;
    qb.x = 5.0; qb.y = 5.0 + 0.999; qb.theta = TEST_PI;
    assert_int_equal(egg_contact_query(&el, &qa, &el, &qb, NULL, &c), EGG_OK);
    assert_int_equal(c.touching, 1);
    assert_true(fabs(c.overlap - 0.001) < 1e-13);
    assert_true(fabs(c.normal[1] - 1.0) < 1e-12);
    /* the same set: touching, overlap 0 */
    assert_int_equal(egg_contact_query(&e, &q1, &e, &q1, NULL, &c), EGG_OK);
    assert_int_equal(c.touching, 1);
    assert_true(c.overlap == 0.0 && all_finite(&c));
    assert_true(fabs(hypot(c.normal[0], c.normal[1]) - 1.0) < 1e-15);
    /* one egg inside the other, both ways round */
    {
        egg_shape small, big;
        egg_pose qs = {0.1, 0.05, 1.0}, qbig = {0.0, 0.0, 0.2};
        int t;
        assert_int_equal(egg_shape_init(&small, 0.2, 0.1, 0.5), EGG_OK);
        assert_int_equal(egg_shape_init(&big, 2.0, 1.5, 0.6), EGG_OK);
        assert_int_equal(egg_contact_query(&small, &qs, &big, &qbig, NULL, &c), EGG_OK);
        assert_int_equal(c.touching, 1);
        assert_true(all_finite(&c) && c.overlap > 0.0);
        assert_int_equal(egg_contact_query(&big, &qbig, &small, &qs, NULL, &c), EGG_OK);
        assert_int_equal(c.touching, 1);
        assert_int_equal(egg_touching(&big, &qbig, &small, &qs, NULL, &t), EGG_OK);
        assert_int_equal(t, 1);
        assert_int_equal(egg_touching(&small, &qs, &big, &qbig, NULL, &t), EGG_OK);
        assert_int_equal(t, 1);
    }
}

/* As the overlap goes to zero the normal has a limit (a constant of the
   configuration, not the common normal) and stays a unit vector. */
static void test_normal_as_overlap_vanishes(void **state) {
    egg_shape s1, s2;
    egg_pose q1 = {0.0, 0.0, 0.3}, q2 = {0.0, 0.0, 2.1};
    egg_contact c, prev;
    double ux = cos(0.9), uy = sin(0.9), d, h;
    int k;
    (void)state;
    assert_int_equal(egg_shape_init(&s1, 1.5, 0.6, 0.7), EGG_OK);
    assert_int_equal(egg_shape_init(&s2, 1.0, 0.8, 0.4), EGG_OK);
    d = contact_distance(&s1, &q1, &s2, q2, ux, uy);
    memset(&prev, 0, sizeof prev);
    for (k = 2; k <= 13; ++k) {
        h = pow(10.0, -k);
        q2.x = (d - h) * ux;
        q2.y = (d - h) * uy;
        assert_int_equal(egg_contact_query(&s1, &q1, &s2, &q2, NULL, &c), EGG_OK);
        assert_int_equal(c.touching, 1);
        assert_true(all_finite(&c));
        assert_true(fabs(hypot(c.normal[0], c.normal[1]) - 1.0) < 1e-14);
        if (k > 2) { /* settles: the change shrinks with the overlap */
            double turn = hypot(c.normal[0] - prev.normal[0], c.normal[1] - prev.normal[1]);
            assert_true(turn < 20.0 * pow(10.0, -k + 1) + 2e-6);
        }
        prev = c;
    }
}

/* Circles: the normal is the line of centres to 1e-15 at every overlap from
   1e-12 to 0.5 of the smaller radius, against each other (whatever the pose
   angles, near the origin and 1e3 radii from it) and against a wall (the
   wall's normal), though P1 - P2 cancels at small overlaps. */
static void test_circle_normals(void **state) {
    const double offsets[] = {0.0, 1e3};
    egg_shape big, small;
    test_rng r = {97};
    double worst = 0.0, worst_wall = 0.0;
    int k, l, m, n = 0;
    (void)state;
    assert_int_equal(egg_shape_init(&big, 1.0, 1.0, 0.0), EGG_OK);
    assert_int_equal(egg_shape_init(&small, 0.6, 0.6, 0.0), EGG_OK);
    for (k = 0; k <= 11; ++k) /* overlap 0.5 * 10^-k of the smaller radius */
        for (l = 0; l < 2; ++l)
            for (m = 0; m < 8; ++m) {
                const double h = 0.6 * 0.5 * pow(10.0, -k), phi = rng_range(&r, 0.0, 6.283185307179586);
                egg_pose q1, q2;
                egg_contact c, w;
                long double dx, dy, len;
                double wall_n[2], origin[2];
                q1.x = offsets[l] + rng_range(&r, -1.0, 1.0);
                q1.y = -offsets[l];
                q1.theta = rng_range(&r, -3.2, 3.2);
                q2.x = q1.x + (1.6 - h) * cos(phi);
                q2.y = q1.y + (1.6 - h) * sin(phi);
                q2.theta = rng_range(&r, -3.2, 3.2);
                assert_int_equal(egg_contact_query(&big, &q1, &small, &q2, NULL, &c), EGG_OK);
                assert_int_equal(c.touching, 1);
                /* the line of centres of the poses as stored, in long double */
                dx = (long double)q2.x - q1.x;
                dy = (long double)q2.y - q1.y;
                len = sqrtl(dx * dx + dy * dy);
                worst = fmax(worst, (double)fmaxl(fabsl(c.normal[0] - dx / len), fabsl(c.normal[1] - dy / len)));
                /* a wall through the point at distance 1 - h from q1, facing it */
                wall_n[0] = -cos(phi);
                wall_n[1] = -sin(phi);
                origin[0] = q1.x + (1.0 - h) * cos(phi);
                origin[1] = q1.y + (1.0 - h) * sin(phi);
                assert_int_equal(egg_wall_query(&big, &q1, origin, wall_n, NULL, &w), EGG_OK);
                assert_int_equal(w.touching, 1);
                worst_wall = fmax(worst_wall, fmax(fabs(w.normal[0] + wall_n[0]), fabs(w.normal[1] + wall_n[1])));
                n++;
            }
    print_message("circle normals: %d pairs, worst deviation from the line of centres %.2e, from the wall's %.2e\n",
                  n, worst, worst_wall);
    assert_true(worst <= 1e-15);
    assert_true(worst_wall <= 1e-15);
}

/* Needles at the range's limit (a/b = 1e4 and 1e3, README "The range")
   against a thin ellipse: the needle lies on egg 1's axis line with its
   blunt tip 0.05 past egg 1's extent along that line (apart), or 0.01
   inside it (touching); every solver (apart) or Newton (inside), both
   orders, and the batch give the geometric verdict. */
static void test_needle_at_the_limit(void **state) {
    const double bs[] = {2.0 / EGG_MAX_ASPECT, 2e-3, 2e-2};
    const double Ks[] = {0.0, 0.3};
    const double thetas[] = {-3.1050362077357402e+231, 0.98, 2.5, -0.3};
    size_t i, j, k;
    int solver, cases = 0;
    (void)state;
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 2; ++j)
            for (k = 0; k < 4; ++k) {
                egg_shape s1, s2, shapes[2];
                egg_pose q1 = {0.0, 0.0, 0.0}, q2, poses[2];
                const double c = cos(thetas[k]), sn = sin(thetas[k]), a1 = 1.0, b1 = 0.0107421875;
                /* egg 1's extent along the global x axis (its K is tiny: an ellipse to 1e-236) */
                const double reach = 1.0 / sqrt(c * c / (a1 * a1) + sn * sn / (b1 * b1));
                int place;
                q1.theta = thetas[k];
                assert_int_equal(egg_shape_init(&s1, a1, b1, 9.3369923875690862e-237), EGG_OK);
                assert_int_equal(egg_shape_init(&s2, 2.0, bs[i], Ks[j]), EGG_OK);
                for (place = 0; place < 2; ++place) {
                    /* the needle's blunt tip 0.05 outside or 0.01 inside */
                    const int inside = place == 1;
                    int o;
                    q2.x = reach + (inside ? -0.01 : 0.05) + 2.0 + s2.xc;
                    q2.y = 2.2250738585072325e-308;
                    q2.theta = 1.0423456020200532e-309;
                    for (solver = 0; solver < 3; ++solver)
                        for (o = 0; o < 2; ++o) {
                            egg_options opt;
                            egg_contact ct;
                            int t = -1, st;
                            egg_options_default(&opt);
                            opt.solver = solver;
                            st = o ? egg_contact_query(&s2, &q2, &s1, &q1, &opt, &ct)
                                   : egg_contact_query(&s1, &q1, &s2, &q2, &opt, &ct);
                            assert_true(st == EGG_OK || st == EGG_EMISMATCH);
                            st = o ? egg_touching(&s2, &q2, &s1, &q1, &opt, &t)
                                   : egg_touching(&s1, &q1, &s2, &q2, &opt, &t);
                            assert_true(st == EGG_OK || st == EGG_EMISMATCH);
                            /* (GSL's sampled search cannot see the needle's tip
                               inside: docs/validity.md) */
                            if (inside && solver != EGG_SOLVER_NEWTON) continue;
                            if (ct.touching != inside || t != inside)
                                print_message("b %g K %g theta %g inside %d solver %d order %d: touching %d %d\n",
                                              bs[i], Ks[j], thetas[k], inside, solver, o, ct.touching, t);
                            assert_int_equal(ct.touching, inside);
                            assert_int_equal(t, inside);
                        }
                    {
                        const int shape_of[2] = {0, 1};
                        egg_pair pr = {0, 1};
                        egg_contact bc[1];
                        int which[1], nc = -1;
                        shapes[0] = s1;
                        shapes[1] = s2;
                        poses[0] = q1;
                        poses[1] = q2;
                        assert_int_equal(egg_batch_contacts(2, shapes, 2, shape_of, poses, &pr, 1, EGG_LEVEL_CONTACT,
                                                            NULL, 1, which, bc, 1, &nc, NULL), EGG_OK);
                        assert_int_equal(nc, inside);
                    }
                    ++cases;
                }
            }
    print_message("needles: %d placements, every verdict geometric\n", cases);
}

/* The pair is apart in the GP query, in egg_touching (in the order given,
   or swapped) and in the batch at every level. */
static void assert_apart_everywhere(const egg_shape s[2], const egg_pose q[2], const egg_options *o,
                                    int touching_swapped) {
    const int shape_of[2] = {0, 1};
    const egg_pair pr = {0, 1};
    egg_contact c, bc[1];
    int t = -1, nc = -1, level;
    assert_int_equal(egg_contact_query(&s[0], &q[0], &s[1], &q[1], o, &c), EGG_OK);
    assert_int_equal(c.touching, 0);
    if (touching_swapped)
        assert_int_equal(egg_touching(&s[1], &q[1], &s[0], &q[0], o, &t), EGG_OK);
    else
        assert_int_equal(egg_touching(&s[0], &q[0], &s[1], &q[1], o, &t), EGG_OK);
    assert_int_equal(t, 0);
    for (level = EGG_LEVEL_TOUCHING; level <= EGG_LEVEL_DEPTH; ++level) {
        assert_int_equal(egg_batch_contacts(2, s, 2, shape_of, q, &pr, 1, level, o, 1, NULL, bc, 1, &nc, NULL),
                         EGG_OK);
        assert_int_equal(nc, 0);
    }
}

/* Shapes beyond the range (README, "The range") are refused, with the
   limits in the text: the fuzzer's needles of a/b = 1e34 and 1.9e30 and
   its sliver b = 1e-44 (false contacts and a non-unit normal before
   1.0.0), the face flat to 1 - K = 4e-15 (a false contact), a/b = 1.2e5
   and 6.5e4; the limits themselves are accepted, the next doubles beyond
   them refused, in both axes. */
static void test_range_refused(void **state) {
    const double refused[][3] = {{6.2307562302417929e+33, 0.6, 9.1549009135328562e-06},
                                 {0.59999999999857245, 6.2307562298187272e+33, 0.6},
                                 {1.9017084674468638e+30, 1.0001220703125213, 0.0},
                                 {2.0, 3.5871123857064926e-44, 0.3},
                                 {2.0, 0.5, 0.99999999999999645},
                                 {33177.599999999999, 0.27629878025428356, 0.005},
                                 {9.5367431640625e-07, 0.062506103515976713, 0.7},
                                 {1e-50, 1e50, 0.5},
                                 {1.0, 1.0, 0.9999999991}};
    egg_shape s;
    size_t i;
    (void)state;
    for (i = 0; i < sizeof refused / sizeof refused[0]; ++i)
        assert_int_equal(egg_shape_init(&s, refused[i][0], refused[i][1], refused[i][2]), EGG_EINVAL);
    assert_int_equal(egg_shape_init(&s, EGG_MAX_ASPECT, 1.0, EGG_MAX_K), EGG_OK);
    assert_int_equal(egg_shape_init(&s, 1.0, EGG_MAX_ASPECT, 0.5), EGG_OK);
    assert_int_equal(egg_shape_init(&s, nextafter(EGG_MAX_ASPECT, 1e300), 1.0, 0.5), EGG_EINVAL);
    assert_int_equal(egg_shape_init(&s, 1.0, nextafter(EGG_MAX_ASPECT, 1e300), 0.5), EGG_EINVAL);
    assert_int_equal(egg_shape_init(&s, 1.0, 0.5, nextafter(EGG_MAX_K, 1.0)), EGG_EINVAL);
    assert_non_null(strstr(egg_strerror(EGG_EINVAL), "1e4"));
    assert_non_null(strstr(egg_strerror(EGG_EINVAL), "1 - 1e-9"));
}

/* A face flat to the range's limit, K = EGG_MAX_K, in the fuzzer's pair of
   a face flat to 4e-15 (beyond the range now; a false contact then): apart
   in every query and the batch, with no guard of its own.  And the same
   egg pushed 0.01 into a small one across its face: touching everywhere. */
static void test_flat_face_at_the_limit(void **state) {
    egg_shape s[2];
    egg_pose q[2] = {{2.0, 6.0957819383892999e-320, 0.5625},
                     {0.29999999999999999, 5.5626846462680035e-309, 1.6996415770136562e+184}};
    egg_contact c, d;
    int t = -1;
    (void)state;
    assert_int_equal(egg_shape_init(&s[0], 2.0, 0.5, EGG_MAX_K), EGG_OK);
    assert_int_equal(egg_shape_init(&s[1], 0.0625, 0.062506103515624994, 0.69999999999999996), EGG_OK);
    assert_apart_everywhere(s, q, NULL, 0);
    assert_apart_everywhere(s, q, NULL, 1);
    /* the small egg's centre 0.01 inside the face's middle (x = -a in egg 0's frame) */
    q[0].x = 0.0;
    q[0].y = 0.0;
    q[0].theta = 0.0;
    q[1].x = -2.0 - s[0].xc - s[1].rbound + 0.01;
    q[1].y = 0.0;
    q[1].theta = 0.3;
    assert_int_equal(egg_contact_query(&s[0], &q[0], &s[1], &q[1], NULL, &c), EGG_OK);
    assert_int_equal(egg_touching(&s[1], &q[1], &s[0], &q[0], NULL, &t), EGG_OK);
    assert_int_equal(egg_penetration_query(&s[0], &q[0], &s[1], &q[1], NULL, &d), EGG_OK);
    assert_true(c.touching && t && d.touching);
    assert_true(all_finite(&c) && all_finite(&d));
}

/* After the fuzzer's pair (an egg of a/b = 1.2e5, now beyond the range;
   here 9.8e3) by a small one, apart, at tol 1.6 (taken as 0.1).  The last
   Newton step, 0.1 rad along the needle, was taken with the Taylor value,
   which predicted an overlap (a false contact); a last step beyond the
   quadratic model's range gets its value evaluated, and the batch's lanes
   repeat such a search one at a time. */
static void test_loose_tolerance(void **state) {
    egg_shape s[2];
    const egg_pose q[2] = {{0.0, 0.0, 37355.519999999997}, {2.79, 4.6672644257041788e-62, 4.6672616431319304e-62}};
    egg_options o;
    (void)state;
    egg_options_default(&o);
    o.tol = 1.6;
    o.max_iter = 128;
    assert_int_equal(egg_shape_init(&s[0], 2700.0, 0.27629878025428356, 0.005), EGG_OK);
    assert_int_equal(egg_shape_init(&s[1], 2.5, 0.18, 0.54), EGG_OK);
    assert_apart_everywhere(s, q, &o, 0);
}

/* After the fuzzer's pair: an egg of a/b = 825 whose flank passes 0.036
   from a sliver (65 000 times taller than wide there, beyond the range;
   here 8 900).  Along the egg, the sliver's scaled frame moves by many of
   its radii per radian: a sampled search's last Newton step, from beyond the
   sliver's ghost line, had a Taylor value of -1 where the potential was 3.3
   (a false contact; GSL, the depth and the batch said apart).  A last step
   over which the model changes the value by 1e-9 or more gets its value
   evaluated. */
static void test_model_change(void **state) {
    egg_shape s[2];
    const egg_pose q[2] = {{8.5377174402118378e-315, 1.0625003842706064, -1.0},
                           {1.519800703439246e-47, 1.4180240149116629e-312, 0.0}};
    egg_options chk;
    egg_contact c;
    (void)state;
    assert_int_equal(egg_shape_init(&s[0], 416.000244140625, 0.5042724609375, 5.4323092248710971e-311), EGG_OK);
    assert_int_equal(egg_shape_init(&s[1], 7e-06, 0.062506103515976713, 0.69999999999999996), EGG_OK);
    assert_apart_everywhere(s, q, NULL, 0);
    assert_apart_everywhere(s, q, NULL, 1);
    egg_options_default(&chk);
    chk.solver = EGG_SOLVER_CHECKED;
    assert_int_equal(egg_contact_query(&s[0], &q[0], &s[1], &q[1], &chk, &c), EGG_OK);
    assert_int_equal(c.touching, 0);
}

/* A tolerance of 1 rad or more would end every search at its start, with
   the value extrapolated over a whole radian (the fuzzer's tol = 3.4e184
   made a false contact): tolerances above 0.1 rad act as 0.1, to the bit. */
static void test_huge_tolerance(void **state) {
    egg_shape s1, s2;
    const egg_pose q1 = {1000000, -500000, 1}, q2 = {999997.50000014901, -499999, 2};
    const double tols[] = {3.38335e+184, 10.0, 1.0};
    egg_options o;
    egg_contact c, ref;
    size_t i;
    (void)state;
    assert_int_equal(egg_shape_init(&s1, 2.0000000000000071, 0.046697998046875001, EGG_MAX_K), EGG_OK);
    assert_int_equal(egg_shape_init(&s2, 1.3999999999999999, 1.1995155558282826, 0.83374999999999999), EGG_OK);
    egg_options_default(&o);
    o.max_iter = 7;
    o.tol = 0.1;
    assert_int_equal(egg_contact_query(&s1, &q1, &s2, &q2, &o, &ref), EGG_OK);
    assert_int_equal(ref.touching, 0);
    for (i = 0; i < 3; ++i) {
        o.tol = tols[i];
        assert_int_equal(egg_contact_query(&s1, &q1, &s2, &q2, &o, &c), EGG_OK);
        assert_memory_equal(&c, &ref, sizeof c);
    }
}

/* Two circles whose centres are 1e-160 apart (the fuzzer's pair): the
   squared distance is subnormal, and the normals of the GP contact and the
   depth must still be unit vectors. */
static void test_coincident_circles(void **state) {
    egg_shape s1, s2;
    const egg_pose q1 = {7.5888483201215469e-321, 8.0868664911295234e-320, 4.6566128730943167e-10},
                   q2 = {7.4583407312002064e-161, 1.0609978954875768e-312, -1.0295115158561404e-86};
    egg_contact c;
    (void)state;
    assert_int_equal(egg_shape_init(&s1, 1.0, 1.0, 0.0), EGG_OK);
    assert_int_equal(egg_shape_init(&s2, 1.6, 1.6, 0.0), EGG_OK);
    assert_int_equal(egg_contact_query(&s1, &q1, &s2, &q2, NULL, &c), EGG_OK);
    assert_int_equal(c.touching, 1);
    assert_true(fabs(hypot(c.normal[0], c.normal[1]) - 1.0) < 1e-15);
    assert_int_equal(egg_penetration_query(&s1, &q1, &s2, &q2, NULL, &c), EGG_OK);
    assert_int_equal(c.touching, 1);
    assert_true(fabs(hypot(c.normal[0], c.normal[1]) - 1.0) < 1e-15);
}

static void test_bad_input(void **state) {
    egg_shape s, zero, junk, edited;
    egg_pose q = {0.0, 0.0, 0.0}, q2 = {0.5, 0.0, 0.0}, qnan = {NAN, 0.0, 0.0}, qinf = {0.0, INFINITY, 0.0};
    egg_pose qtheta = {0.0, 0.0, NAN};
    egg_options o;
    egg_contact c;
    int t, k;
    (void)state;
    assert_int_equal(egg_shape_init(&s, 1.0, 0.5, 0.3), EGG_OK);
    memset(&zero, 0, sizeof zero);
    memset(&junk, 0xA5, sizeof junk);
    edited = s;
    edited.a = 2.0;
    {
        const egg_shape *bad[] = {NULL, &zero, &junk, &edited};
        for (k = 0; k < 4; ++k) {
            c.touching = 7;
            assert_int_equal(egg_contact_query(bad[k], &q, &s, &q2, NULL, &c), EGG_EINVAL);
            assert_int_equal(c.status, EGG_EINVAL);
            assert_int_equal(c.touching, 0);
            assert_int_equal(egg_contact_query(&s, &q, bad[k], &q2, NULL, &c), EGG_EINVAL);
            assert_int_equal(egg_touching(bad[k], &q, &s, &q2, NULL, &t), EGG_EINVAL);
            assert_int_equal(egg_touching(&s, &q, bad[k], &q2, NULL, &t), EGG_EINVAL);
            if (k < 3) { /* the pre-check answers 1 ("may touch") on shapes never made */
                egg_pose far = {100.0, 0.0, 0.0};
                assert_int_equal(egg_precheck(bad[k], &q, &s, &far), 1);
                assert_int_equal(egg_precheck(&s, &q, bad[k], &far), 1);
            }
        }
    }
    /* NULL and non-finite poses, NULL outputs */
    assert_int_equal(egg_contact_query(&s, NULL, &s, &q2, NULL, &c), EGG_EINVAL);
    assert_int_equal(egg_contact_query(&s, &q, &s, NULL, NULL, &c), EGG_EINVAL);
    assert_int_equal(egg_contact_query(&s, &q, &s, &q2, NULL, NULL), EGG_EINVAL);
    assert_int_equal(egg_contact_query(&s, &qnan, &s, &q2, NULL, &c), EGG_EINVAL);
    assert_int_equal(egg_contact_query(&s, &q, &s, &qinf, NULL, &c), EGG_EINVAL);
    assert_int_equal(egg_contact_query(&s, &q, &s, &qtheta, NULL, &c), EGG_EINVAL);
    assert_int_equal(egg_touching(&s, &q, &s, &q2, NULL, NULL), EGG_EINVAL);
    assert_int_equal(egg_touching(&s, &qnan, &s, &q2, NULL, &t), EGG_EINVAL);
    assert_int_equal(egg_precheck(NULL, &q, &s, &q2), 1);
    assert_int_equal(egg_precheck(&s, NULL, &s, &q2), 1);
    assert_int_equal(egg_precheck(&s, &qnan, &s, &q2), 1);
    assert_int_equal(egg_precheck(&s, &q, &s, &qinf), 1);
    /* bad options */
    for (k = 0; k < 8; ++k) {
        egg_options_default(&o);
        if (k == 0) o.solver = 3;
        if (k == 1) o.solver = -1;
        if (k == 2) o.max_iter = 0;
        if (k == 3) o.tol = 0.0;
        if (k == 4) o.tol = NAN;
        if (k == 5) o.check_tol = -1.0;
        if (k == 6) o.tol = INFINITY;
        if (k == 7) o.max_iter = EGG_MAX_ITER_LIMIT + 1;
        assert_int_equal(egg_contact_query(&s, &q, &s, &q2, &o, &c), EGG_EINVAL);
        assert_int_equal(egg_touching(&s, &q, &s, &q2, &o, &t), EGG_EINVAL);
    }
    /* the limit itself is accepted */
    egg_options_default(&o);
    o.max_iter = EGG_MAX_ITER_LIMIT;
    assert_int_equal(egg_contact_query(&s, &q, &s, &q2, &o, &c), EGG_OK);
    /* huge but finite coordinates: apart, not an error and not a NaN */
    {
        egg_pose h1 = {1e308, -1e308, 1e300}, h2 = {-1e308, 1e308, -1e300};
        assert_int_equal(egg_contact_query(&s, &h1, &s, &h2, NULL, &c), EGG_OK);
        assert_int_equal(c.touching, 0);
        /* (the pre-check may answer 1 there: the distance overflows) */
    }
    /* every status has a text */
    for (k = -1; k <= 5; ++k) assert_non_null(egg_strerror(k));
    assert_true(strstr(egg_strerror(EGG_EINVAL), "invalid") != NULL);
    assert_true(strcmp(egg_strerror(EGG_OK), egg_strerror(EGG_EINVAL)) != 0);
    assert_true(strlen(egg_version_string()) >= 5);
    egg_options_default(NULL); /* harmless */
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bad_input),
        cmocka_unit_test(test_known_answers),
        cmocka_unit_test(test_random_pairs),
        cmocka_unit_test(test_elongated),
        cmocka_unit_test(test_extreme_k),
        cmocka_unit_test(test_sizes_and_far_from_origin),
        cmocka_unit_test(test_swap_symmetry),
        cmocka_unit_test(test_rigid_motion_invariance),
        cmocka_unit_test(test_ghost_zone),
        cmocka_unit_test(test_touching_and_precheck),
        cmocka_unit_test(test_normal_as_overlap_vanishes),
        cmocka_unit_test(test_circle_normals),
        cmocka_unit_test(test_needle_at_the_limit),
        cmocka_unit_test(test_range_refused),
        cmocka_unit_test(test_flat_face_at_the_limit),
        cmocka_unit_test(test_loose_tolerance),
        cmocka_unit_test(test_model_change),
        cmocka_unit_test(test_huge_tolerance),
        cmocka_unit_test(test_coincident_circles),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
