/* The true depth (egg_penetration_query): circles exactly; the shape grid
 * against the independent long-double reference (ref_mtd) at every size,
 * far from the origin; moving egg 2 by the depth separates the pair and by
 * less does not; the surface normals at the support points are opposite;
 * swap and rigid-motion invariance; dense polygons converge to it; near
 * misses; the GSL cross-check; bad input. */
#include "common.h"
#include "polygon.h"

#include <float.h>
#include <stdlib.h>

static double angle_between(double ax, double ay, double bx, double by) {
    return fabs(atan2(ax * by - ay * bx, ax * bx + ay * by));
}

/* Egg 2 placed against egg 1 along a random direction, `delta` in from first
   contact (negative: a near miss), at a random angle each. */
static void place(test_rng *r, const egg_shape *s1, const egg_shape *s2, double scale, double offset, double delta,
                  egg_pose *q1, egg_pose *q2) {
    const double phi = rng_range(r, 0.0, 6.283185307179586), ux = cos(phi), uy = sin(phi);
    double d;
    q1->x = offset * scale;
    q1->y = -0.5 * offset * scale;
    q1->theta = rng_range(r, -3.2, 3.2);
    q2->theta = rng_range(r, -3.2, 3.2);
    d = contact_distance(s1, q1, s2, *q2, ux, uy);
    q2->x = q1->x + (d - delta) * ux;
    q2->y = q1->y + (d - delta) * uy;
}

/* The outward normal of an egg at a global boundary point: grad f, local. */
static void surface_normal(const egg_shape *s, const egg_pose *q, const double p[2], double n[2]) {
    const double c = cos(q->theta), sn = sin(q->theta), dx = p[0] - q->x, dy = p[1] - q->y;
    const double x = c * dx + sn * dy + s->xc, y = -sn * dx + c * dy;
    const double k = s->K / s->a;
    const double gx = 2 * x / (s->a * s->a) + y * y * k / (s->b * s->b), gy = 2 * y * (1 + k * x) / (s->b * s->b);
    n[0] = c * gx - sn * gy;
    n[1] = sn * gx + c * gy;
}

static void test_circles(void **state) {
    egg_shape a, b;
    egg_pose q1 = {0.3, -0.2, 1.0}, q2 = {1.9, 0.4, -2.0};
    egg_contact c;
    const double d = hypot(1.6, 0.6);
    (void)state;
    egg_shape_init(&a, 1.0, 1.0, 0.0);
    egg_shape_init(&b, 0.75, 0.75, 0.0);
    assert_int_equal(egg_penetration_query(&a, &q1, &b, &q2, NULL, &c), EGG_OK);
    assert_int_equal(c.touching, 1);
    assert_true(fabs(c.overlap - (1.75 - d)) < 1e-15);
    assert_true(angle_between(c.normal[0], c.normal[1], 1.6, 0.6) < 1e-15);
    assert_true(fabs(c.p1[0] - (0.3 + 1.6 / d)) < 1e-15 && fabs(c.p2[0] - (1.9 - 0.75 * 1.6 / d)) < 1e-15);
    /* a circle and an egg of radius 1 at K = 0 and a = b: the same shape, the general path */
    q2.x = 10.0;
    assert_int_equal(egg_penetration_query(&a, &q1, &b, &q2, NULL, &c), EGG_OK);
    assert_int_equal(c.touching, 0);
    assert_true(c.overlap == 0.0 && c.normal[0] == 0.0);
}

typedef struct worst {
    double depth, normal, points, opposite;
    int n;
} worst;

static void check_pair(const egg_shape *s1, const egg_pose *q1, const egg_shape *s2, const egg_pose *q2,
                       worst *w) {
    egg_contact c;
    ref_egg e1, e2;
    long double n[2], p1[2], p2[2], d;
    double bound, pt_bound, m1[2], m2[2];
    const double bmin = fmin(s1->b, s2->b), amax = fmax(fmax(s1->a, s1->b), fmax(s2->a, s2->b));
    assert_int_equal(egg_penetration_query(s1, q1, s2, q2, NULL, &c), EGG_OK);
    assert_true(all_finite(&c));
    ref_make(&e1, s1->a, s1->b, s1->K, q1->x, q1->y, q1->theta);
    ref_make(&e2, s2->a, s2->b, s2->K, q2->x, q2->y, q2->theta);
    d = ref_mtd(&e1, &e2, n, p1, p2);
    assert_true(d > 0);
    assert_int_equal(c.touching, 1);
    bound = 1e-9 * bmin + 1e-6 * (double)d;
    w->depth = fmax(w->depth, fabs(c.overlap - (double)d) / bound);
    w->normal = fmax(w->normal, angle_between(c.normal[0], c.normal[1], (double)n[0], (double)n[1]) / 1e-6);
    /* the points: to 1e-8 of the size (the reference's golden sections place
       them to ~1e-9 of it, and a support point moves by the curvature radius
       times the normal's error), and the doubles' spacing far out */
    pt_bound = 1e-8 * amax + 4.0 * DBL_EPSILON * fmax(fabs(q1->x), fabs(q1->y));
    /* (not on the nearly flat blunt face of K > 0.999, where a support point
       slides by the curvature radius, b^2/(a(1 - K)) > 1e3 sizes, times
       the normal's error: the point is ill-posed there, depth and normal
       are not) */
    if (s1->K <= 0.999 && s2->K <= 0.999)
        w->points = fmax(w->points, fmax(hypotl(c.p1[0] - p1[0], c.p1[1] - p1[1]),
                                         hypotl(c.p2[0] - p2[0], c.p2[1] - p2[1])) / pt_bound);
    /* at the answer the surface normals are opposite, along n */
    surface_normal(s1, q1, c.p1, m1);
    surface_normal(s2, q2, c.p2, m2);
    w->opposite = fmax(w->opposite, fmax(angle_between(m1[0], m1[1], c.normal[0], c.normal[1]),
                                         angle_between(m2[0], m2[1], -c.normal[0], -c.normal[1])) / 1e-6);
    ++w->n;
}

static void test_shape_grid(void **state) {
    static const double ab[] = {1.0, 1.5, 2.0, 3.0, 4.0, 10.0, 20.0};
    static const double Ks[] = {0.0, 0.3, 0.6, 0.9, 0.99, 0.999, 0.9999, 0.99999, 0.999999};
    static const double scales[] = {1.0, 1e-6, 1e3};
    test_rng r = {2024};
    worst w = {0, 0, 0, 0, 0};
    size_t i, j;
    int k, regime;
    (void)state;
    for (i = 0; i < sizeof ab / sizeof ab[0]; ++i)
        for (j = 0; j < sizeof Ks / sizeof Ks[0]; ++j)
            for (regime = 0; regime < 2; ++regime)
                for (k = 0; k < 3; ++k) {
                    const double scale = scales[k], offset = (k + regime + (int)j) % 2 ? 1e6 : 0.0;
                    egg_shape s1, s2;
                    egg_pose q1, q2;
                    double delta;
                    assert_int_equal(egg_shape_init(&s1, scale * sqrt(ab[i]), scale / sqrt(ab[i]), Ks[j]), EGG_OK);
                    if (k == 1) s2 = s1; /* the same shape, or a milder random one */
                    else {
                        const double abr = rng_range(&r, 1.0, 3.0), size = scale * rng_range(&r, 0.5, 2.0);
                        assert_int_equal(egg_shape_init(&s2, size * sqrt(abr), size / sqrt(abr), rng_range(&r, 0.0, 0.9)),
                                         EGG_OK);
                    }
                    delta = fmin(s1.b, s2.b) *
                            (regime == 0 ? pow(10.0, rng_range(&r, -6.0, -2.0)) : pow(10.0, rng_range(&r, -2.0, -0.7)));
                    place(&r, &s1, &s2, scale, offset, delta, &q1, &q2);
                    check_pair(&s1, &q1, &s2, &q2, &w);
                }
    print_message("%d pairs: depth error %.3g of 1e-9 min(b) + 1e-6 depth, normal %.3g of 1e-6 rad, points %.3g "
                  "of 1e-8 size, surface normals %.3g of 1e-6 rad from +-n\n",
                  w.n, w.depth, w.normal, w.points, w.opposite);
    assert_true(w.depth <= 1.0);
    assert_true(w.normal <= 1.0);
    assert_true(w.points <= 1.0);
    assert_true(w.opposite <= 1.0);
}

/* Flat faces: one egg at K from 0.9 to 1 - 1e-6 (a/b 0.15 to 2.6), the
   other random (K to 0.97), pushed 0.01 to 1.9 of the smaller b past first
   touch: every query converges (EGG_OK), within the stated accuracy of the
   reference.  (Before: 7.5% EGG_ENOCONV at K >= 0.9999, where Newton on the
   direction cannot converge in the face's V-shaped valley, and about 1% in
   a wrong valley, silently, at K > 0.9.) */
static void test_flat_faces(void **state) {
    test_rng r = {77};
    worst w = {0, 0, 0, 0, 0};
    int i;
    (void)state;
    for (i = 0; i < 240; ++i) {
        const double b1 = rng_range(&r, 0.15, 2.6), K1 = 1.0 - pow(10.0, rng_range(&r, -6.0, -1.0));
        const double ab = pow(10.0, rng_range(&r, -0.5, 0.5)), a2 = sqrt(ab) * rng_range(&r, 0.3, 2.0), b2 = a2 / ab;
        const double phi = rng_range(&r, 0.0, 6.283185307179586);
        egg_shape s1, s2;
        egg_pose q1 = {0.0, 0.0, 0.0}, q2 = {0.0, 0.0, 0.0};
        double d;
        q1.theta = rng_range(&r, -3.2, 3.2);
        q2.theta = rng_range(&r, -3.2, 3.2);
        assert_int_equal(egg_shape_init(&s1, 1.0, b1, K1), EGG_OK);
        assert_int_equal(egg_shape_init(&s2, a2, b2, rng_range(&r, 0.0, 0.97)), EGG_OK);
        d = contact_distance(&s1, &q1, &s2, q2, cos(phi), sin(phi)) - fmin(b1, b2) * rng_range(&r, 0.01, 1.9);
        q2.x = d * cos(phi);
        q2.y = d * sin(phi);
        check_pair(&s1, &q1, &s2, &q2, &w);
    }
    print_message("flat faces, %d deep pairs: depth error %.3g of 1e-9 min(b) + 1e-6 depth, normal %.3g of 1e-6 rad\n",
                  w.n, w.depth, w.normal);
    assert_true(w.depth <= 1.0);
    assert_true(w.normal <= 1.0);
    assert_true(w.opposite <= 1.0);
}

/* Deep pairs, where s has several valleys of nearly one height: pushed 0.2
   to 1.5 of the smaller b past first touch, or anywhere from first touch to
   shared mass centres (one egg mostly inside the other), a/b to 10, K to
   0.99, against the reference's global grid.  (1.0.0 ended about 1 in 400
   such pairs silently in a higher valley, up to 1.4e4 times the bound; 1 of
   these 500, 5.7e3 times.) */
static void test_deep_pairs(void **state) {
    test_rng r = {13};
    const pair_space sp = {0.0, 0.99, 10.0, 1.0, 0.0};
    worst w = {0, 0, 0, 0, 0};
    int i;
    (void)state;
    for (i = 0; i < 500; ++i) {
        const double phi = rng_range(&r, 0.0, 6.283185307179586);
        double a1, b1, K1, a2, b2, K2, d, in;
        egg_shape s1, s2;
        egg_pose q1 = {0.0, 0.0, 0.0}, q2 = {0.0, 0.0, 0.0};
        random_shape(&r, &sp, &a1, &b1, &K1);
        random_shape(&r, &sp, &a2, &b2, &K2);
        assert_int_equal(egg_shape_init(&s1, a1, b1, K1), EGG_OK);
        assert_int_equal(egg_shape_init(&s2, a2, b2, K2), EGG_OK);
        q1.theta = rng_range(&r, -3.2, 3.2);
        q2.theta = rng_range(&r, -3.2, 3.2);
        d = contact_distance(&s1, &q1, &s2, q2, cos(phi), sin(phi));
        in = i % 2 ? fmin(b1, b2) * rng_range(&r, 0.2, 1.5) : d * rng_range(&r, 0.0, 1.0);
        q2.x = (d - in) * cos(phi);
        q2.y = (d - in) * sin(phi);
        check_pair(&s1, &q1, &s2, &q2, &w);
    }
    print_message("deep pairs, %d: depth error %.3g of 1e-9 min(b) + 1e-6 depth, normal %.3g of 1e-6 rad, points %.3g "
                  "of 1e-8 size\n", w.n, w.depth, w.normal, w.points);
    assert_true(w.depth <= 1.0);
    assert_true(w.normal <= 1.0);
    assert_true(w.points <= 1.0);
    assert_true(w.opposite <= 1.0);
}

/* Moving egg 2 along the normal by the depth (and a hair) separates the
   pair; by a little less it still touches.  Swapping the eggs gives the same
   depth and the opposite normal; a rigid motion of both, the same depth. */
static void test_translation_and_symmetry(void **state) {
    test_rng r = {77};
    int i;
    (void)state;
    for (i = 0; i < 300; ++i) {
        const pair_space sp = {0.0, 0.999, 10.0, 1.0, 0.0};
        test_pair p;
        egg_shape s1, s2;
        egg_contact c, sw, mv;
        egg_pose q2, a1, a2;
        int t;
        const double eps = 1e-6, rot = rng_range(&r, -3.0, 3.0), cr = cos(rot), sr = sin(rot);
        double bmin;
        random_pair(&r, i % 2, &sp, &p);
        make_shapes(&p, &s1, &s2);
        bmin = fmin(p.b1, p.b2);
        assert_int_equal(egg_penetration_query(&s1, &p.q1, &s2, &p.q2, NULL, &c), EGG_OK);
        assert_int_equal(c.touching, 1);
        q2 = p.q2;
        q2.x += (c.overlap * (1 + eps) + 1e-12 * bmin) * c.normal[0];
        q2.y += (c.overlap * (1 + eps) + 1e-12 * bmin) * c.normal[1];
        assert_int_equal(egg_touching(&s1, &p.q1, &s2, &q2, NULL, &t), EGG_OK);
        assert_int_equal(t, 0);
        q2 = p.q2;
        q2.x += c.overlap * (1 - 1e-4) * c.normal[0];
        q2.y += c.overlap * (1 - 1e-4) * c.normal[1];
        assert_int_equal(egg_touching(&s1, &p.q1, &s2, &q2, NULL, &t), EGG_OK);
        assert_int_equal(t, 1);
        /* swap */
        assert_int_equal(egg_penetration_query(&s2, &p.q2, &s1, &p.q1, NULL, &sw), EGG_OK);
        assert_true(fabs(sw.overlap - c.overlap) <= 1e-10 * bmin + 1e-7 * c.overlap);
        assert_true(angle_between(sw.normal[0], sw.normal[1], -c.normal[0], -c.normal[1]) < 1e-6);
        /* rotate both about the origin and move them */
        a1.x = cr * p.q1.x - sr * p.q1.y + 3.0;
        a1.y = sr * p.q1.x + cr * p.q1.y - 7.0;
        a1.theta = p.q1.theta + rot;
        a2.x = cr * p.q2.x - sr * p.q2.y + 3.0;
        a2.y = sr * p.q2.x + cr * p.q2.y - 7.0;
        a2.theta = p.q2.theta + rot;
        assert_int_equal(egg_penetration_query(&s1, &a1, &s2, &a2, NULL, &mv), EGG_OK);
        assert_true(fabs(mv.overlap - c.overlap) <= 1e-10 * bmin + 1e-7 * c.overlap);
        assert_true(angle_between(mv.normal[0], mv.normal[1], cr * c.normal[0] - sr * c.normal[1],
                                  sr * c.normal[0] + cr * c.normal[1]) < 1e-6);
    }
}

/* The MTD of two inscribed polygons of n vertices. */
static double inscribed_mtd(const egg_shape *s1, const egg_pose *q1, const egg_shape *s2, const egg_pose *q2, int n,
                            double dir[2]) {
    double *v1 = (double *)malloc(2 * (size_t)n * sizeof(double)), *v2 = (double *)malloc(2 * (size_t)n * sizeof(double));
    double point[2], d;
    polygon_place(s1, q1, n, v1);
    polygon_place(s2, q2, n, v2);
    d = polygon_mtd(v1, v2, n, dir, point);
    free(v1);
    free(v2);
    return d;
}

static void test_dense_polygons(void **state) {
    test_rng r = {303};
    int i;
    (void)state;
    for (i = 0; i < 6; ++i) {
        const pair_space sp = {0.0, 0.9, 3.0, 1.0, 0.0};
        test_pair p;
        egg_shape s1, s2;
        egg_contact c;
        double d2k, d20k, dir[2];
        random_pair(&r, 1, &sp, &p);
        make_shapes(&p, &s1, &s2);
        assert_int_equal(egg_penetration_query(&s1, &p.q1, &s2, &p.q2, NULL, &c), EGG_OK);
        d2k = inscribed_mtd(&s1, &p.q1, &s2, &p.q2, 2000, dir);
        d20k = inscribed_mtd(&s1, &p.q1, &s2, &p.q2, 20000, dir);
        print_message("polygons: depth %.12f, 2000-gons %.12f, 20000-gons %.12f\n", c.overlap, d2k, d20k);
        /* inscribed polygons: below the depth, closer with more vertices (error ~ 1/n^2) */
        assert_true(d20k <= c.overlap + 1e-12 && d2k <= d20k + 1e-12);
        assert_true(c.overlap - d20k < 1e-6 * fmax(p.a1, p.a2));
        assert_true(c.overlap - d20k < 0.05 * (c.overlap - d2k) + 1e-13);
        assert_true(angle_between(c.normal[0], c.normal[1], dir[0], dir[1]) < 1e-3);
    }
}

/* Near misses: not touching, like egg_touching; a pre-check miss too. */
static void test_near_misses(void **state) {
    test_rng r = {404};
    int i;
    (void)state;
    for (i = 0; i < 300; ++i) {
        const pair_space sp = {0.0, 0.999, 20.0, 1.0, 0.0};
        test_pair p;
        egg_shape s1, s2;
        egg_contact c;
        int t;
        random_pair(&r, PAIR_NEAR_MISS, &sp, &p);
        make_shapes(&p, &s1, &s2);
        assert_int_equal(egg_penetration_query(&s1, &p.q1, &s2, &p.q2, NULL, &c), EGG_OK);
        assert_int_equal(egg_touching(&s1, &p.q1, &s2, &p.q2, NULL, &t), EGG_OK);
        assert_int_equal(c.touching, 0);
        assert_int_equal(t, 0);
        assert_true(c.overlap == 0.0 && c.normal[0] == 0.0 && c.p1[0] == 0.0);
    }
}

static void test_solvers_agree(void **state) {
    test_rng r = {505};
    const egg_options gsl = options_with(EGG_SOLVER_GSL), checked = options_with(EGG_SOLVER_CHECKED);
    int i;
    (void)state;
    for (i = 0; i < 40; ++i) {
        const pair_space sp = {0.0, 0.99, 6.0, 1.0, 0.0};
        test_pair p;
        egg_shape s1, s2;
        egg_contact c, g, k;
        random_pair(&r, i % 3, &sp, &p);
        make_shapes(&p, &s1, &s2);
        assert_int_equal(egg_penetration_query(&s1, &p.q1, &s2, &p.q2, NULL, &c), EGG_OK);
        assert_int_equal(egg_penetration_query(&s1, &p.q1, &s2, &p.q2, &gsl, &g), EGG_OK);
        assert_int_equal(egg_penetration_query(&s1, &p.q1, &s2, &p.q2, &checked, &k), EGG_OK);
        assert_int_equal(c.touching, g.touching);
        assert_true(fabs(c.overlap - g.overlap) < 1e-9 * fmin(p.b1, p.b2));
        assert_true(k.overlap == c.overlap);
    }
}

/* After the fuzzer's pair (an ellipse of a/b = 1.5e48, beyond the range
   now; here the range's 1e4) and a unit egg above it, 0.5 clear, with a
   tolerance (2e-317) no search can meet.  The search ends unconverged; the
   verdict must still be "apart", as the batch's, for every max_iter. */
static void test_unconverged_but_apart(void **state) {
    egg_shape s[2];
    const egg_pose q[2] = {{1.0000000000000036, 3.1, 4.764496072112437e-62},
                           {0.29957275390625071, 3.1126135687998532e-322, 5.2648900028896585e-317}};
    const int shape_of[2] = {0, 1};
    const egg_pair pr = {0, 1};
    int max_iter;
    (void)state;
    assert_int_equal(egg_shape_init(&s[0], 1.0000000000069349, 1.0, 9.8813129168249309e-324), EGG_OK);
    assert_int_equal(egg_shape_init(&s[1], 1.6e4 * (1 - 1e-15), 1.6000000000000001, 0.0), EGG_OK);
    for (max_iter = 5; max_iter <= 200; max_iter += 45) {
        egg_options o;
        egg_contact d, bc[1];
        int which[1], nc = -1, st;
        egg_options_default(&o);
        o.tol = 2.0714524920838224e-317;
        o.max_iter = max_iter;
        st = egg_penetration_query(&s[0], &q[0], &s[1], &q[1], &o, &d);
        assert_true(st == EGG_OK || st == EGG_ENOCONV);
        assert_int_equal(d.touching, 0);
        assert_int_equal(egg_batch_contacts(2, s, 2, shape_of, q, &pr, 1, EGG_LEVEL_DEPTH, &o, 1, which, bc, 1,
                                            &nc, NULL), EGG_OK);
        assert_int_equal(nc, 0);
    }
}

/* After the fuzzer's pair: a circle of radius 1e-47 at the centre of a
   nearly round egg 1.7e24 across (K = 1.8e-307), the centres 2.6e-160
   apart, whose square is subnormal.  The first descent's line of the
   centres is scaled before it is made a unit vector: taken from the
   square, the normal was 1.3e-5 short of unit.  The batch gives the same. */
static void test_nearly_coincident_centres(void **state) {
    egg_shape s[2];
    const egg_pose q[2] = {{7.5888483201215469e-321, -2.5607743671313824e-160, 5.1359576438196352e-317},
                           {7.1203058807811228e-304, 4.2439915819305446e-313, 0.0}};
    const int shape_of[2] = {0, 1};
    const egg_pair pr = {0, 1};
    egg_contact d, bc[1];
    int which[1], nc = -1;
    (void)state;
    assert_int_equal(egg_shape_init(&s[0], 1e-47, 1e-47, 0.0), EGG_OK);
    assert_int_equal(egg_shape_init(&s[1], 1.7154378963428788e24, 1.7154378963428788e24, 1.7800590868057611e-307),
                     EGG_OK);
    assert_int_equal(egg_penetration_query(&s[0], &q[0], &s[1], &q[1], NULL, &d), EGG_OK);
    assert_int_equal(d.touching, 1);
    assert_true(fabs(hypot(d.normal[0], d.normal[1]) - 1.0) < 1e-15);
    assert_true(fabs(d.overlap - 1.7154378963428788e24) < 1e-12 * 1.7154378963428788e24);
    assert_int_equal(egg_batch_contacts(2, s, 2, shape_of, q, &pr, 1, EGG_LEVEL_DEPTH, NULL, 1, which, bc, 1, &nc,
                                        NULL), EGG_OK);
    assert_int_equal(nc, 1);
    assert_memory_equal(&bc[0], &d, sizeof d);
}

static void test_bad_input(void **state) {
    egg_shape s, unmade;
    egg_pose q = {0, 0, 0}, qnan = {NAN, 0, 0};
    egg_contact c;
    egg_options bad;
    (void)state;
    egg_shape_init(&s, 1.0, 0.5, 0.5);
    memset(&unmade, 0, sizeof unmade);
    egg_options_default(&bad);
    bad.max_iter = 0;
    assert_int_equal(egg_penetration_query(NULL, &q, &s, &q, NULL, &c), EGG_EINVAL);
    assert_int_equal(c.status, EGG_EINVAL);
    assert_int_equal(egg_penetration_query(&s, &q, &unmade, &q, NULL, &c), EGG_EINVAL);
    assert_int_equal(egg_penetration_query(&s, &qnan, &s, &q, NULL, &c), EGG_EINVAL);
    assert_int_equal(egg_penetration_query(&s, &q, &s, NULL, NULL, &c), EGG_EINVAL);
    assert_int_equal(egg_penetration_query(&s, &q, &s, &q, &bad, &c), EGG_EINVAL);
    assert_int_equal(egg_penetration_query(&s, &q, &s, &q, NULL, NULL), EGG_EINVAL);
    /* the same egg at the same pose: the depth is its smallest width, here
       across the axis, 2 bmax (a = 1 > bmax = 0.518) */
    {
        egg_metrics m;
        assert_int_equal(egg_shape_metrics(&s, &m), EGG_OK);
        assert_int_equal(egg_penetration_query(&s, &q, &s, &q, NULL, &c), EGG_OK);
        assert_int_equal(c.touching, 1);
        assert_true(fabs(c.overlap - 2.0 * m.bmax) < 1e-12);
        assert_true(fabs(c.normal[0]) < 1e-6);
    }
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bad_input),
        cmocka_unit_test(test_circles),
        cmocka_unit_test(test_near_misses),
        cmocka_unit_test(test_translation_and_symmetry),
        cmocka_unit_test(test_dense_polygons),
        cmocka_unit_test(test_solvers_agree),
        cmocka_unit_test(test_unconverged_but_apart),
        cmocka_unit_test(test_nearly_coincident_centres),
        cmocka_unit_test(test_shape_grid),
        cmocka_unit_test(test_flat_faces),
        cmocka_unit_test(test_deep_pairs),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
