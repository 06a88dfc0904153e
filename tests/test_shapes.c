/* Shapes: validation, and every metric against closed forms (K = 0), the
 * hypergeometric closed forms (docs/definitions.md) and independent long-double
 * integration and sampling (K > 0). */
#include "common.h"

static double rel(double x, long double ref) { return fabs((double)((x - ref) / ref)); }

/* Ellipse perimeter by the arithmetic-geometric mean (Gauss). */
static double ellipse_perimeter(double a, double b) {
    long double x = a > b ? a : b, y = a > b ? b : a, sum, pw = 0.5L, c;
    sum = 0.5L * (x * x - y * y);
    while (fabsl(x - y) > 1e-19L * x) {
        long double nx = 0.5L * (x + y), ny = sqrtl(x * y);
        c = 0.5L * (x - y);
        pw *= 2.0L;
        sum += pw * c * c;
        x = nx;
        y = ny;
    }
    {
        long double big = a > b ? a : b;
        return (double)(4.0L * TEST_PI * (big * big - sum) / (x + y)); /* 2 pi / AGM */
    }
}

/* 2F1(p, q; r; z) by its series, in long double (|z| <= 0.81 here). */
static long double hyp2f1(long double p, long double q, long double r, long double z) {
    long double term = 1.0L, sum = 1.0L;
    int n;
    for (n = 0; n < 5000 && fabsl(term) > 1e-22L * fabsl(sum); ++n) {
        term *= (p + n) * (q + n) / ((r + n) * (n + 1)) * z;
        sum += term;
    }
    return sum;
}

static void test_bad_input(void **state) {
    egg_shape s;
    egg_metrics m;
    const double bad[][3] = {{0, 1, 0.5},  {-1, 1, 0.5},      {1, 0, 0.5},       {1, -2, 0.5},   {1, 1, -0.1},
                             {1, 1, 1.0},  {1, 1, 1.5},       {NAN, 1, 0.5},     {1, NAN, 0.5},  {1, 1, NAN},
                             {INFINITY, 1, 0.5}, {1, INFINITY, 0.5}, {1, 1, INFINITY}, {1e-60, 1, 0.5}, {1, 1e60, 0.5}};
    size_t i;
    (void)state;
    for (i = 0; i < sizeof bad / sizeof bad[0]; ++i)
        assert_int_equal(egg_shape_init(&s, bad[i][0], bad[i][1], bad[i][2]), EGG_EINVAL);
    assert_int_equal(egg_shape_init(NULL, 1, 1, 0.5), EGG_EINVAL);
    assert_int_equal(egg_shape_init(&s, 1, 1, 0.99999999), EGG_OK);
    assert_int_equal(egg_shape_init(&s, 1e-50, 1e-50, 0.5), EGG_OK);
    assert_int_equal(egg_shape_init(&s, 1e50, 1e50, EGG_MAX_K), EGG_OK);
    assert_int_equal(egg_shape_init(&s, 1e-50, 1e50, 0.5), EGG_EINVAL); /* (a/b beyond EGG_MAX_ASPECT) */
    {   /* a subnormal K (the fuzzer's): the metrics of the ellipse it nearly is */
        egg_metrics e;
        assert_int_equal(egg_shape_init(&s, 1.1999847412109375, 0.60012207031249998, 5.1755846730099782e-319), EGG_OK);
        assert_int_equal(egg_shape_metrics(&s, &m), EGG_OK);
        assert_int_equal(egg_shape_init(&s, 1.1999847412109375, 0.60012207031249998, 0.0), EGG_OK);
        assert_int_equal(egg_shape_metrics(&s, &e), EGG_OK);
        assert_true(fabs(m.perimeter - e.perimeter) <= 1e-15 * e.perimeter);
        assert_true(fabs(m.roundness - e.roundness) <= 1e-12 && fabs(m.sphericity - e.sphericity) <= 1e-15);
    }
    assert_int_equal(egg_shape_metrics(&s, NULL), EGG_EINVAL);
    assert_int_equal(egg_shape_metrics(NULL, &m), EGG_EINVAL);
    memset(&s, 0, sizeof s);
    assert_int_equal(egg_shape_metrics(&s, &m), EGG_EINVAL);
    assert_int_equal(egg_shape_init(&s, 1, 0.5, 0.3), EGG_OK);
    s.K = 0.4; /* edited by hand: no longer a shape egg_shape_init made */
    assert_int_equal(egg_shape_metrics(&s, &m), EGG_EINVAL);
}

static void test_kinds(void **state) {
    egg_shape s;
    (void)state;
    assert_int_equal(egg_shape_init(&s, 2, 2, 0), EGG_OK);
    assert_int_equal(s.kind, EGG_KIND_CIRCLE);
    assert_int_equal(egg_shape_init(&s, 2, 1, 0), EGG_OK);
    assert_int_equal(s.kind, EGG_KIND_ELLIPSE);
    assert_int_equal(egg_shape_init(&s, 2, 2, 1e-12), EGG_OK);
    assert_int_equal(s.kind, EGG_KIND_EGG);
}

/* K = 0: the ellipse's closed forms. */
static void test_ellipse_closed_forms(void **state) {
    const double ab[][2] = {{1, 1}, {2, 1}, {1, 2}, {3.5, 0.7}, {20, 1}, {1, 20}, {1e-6, 5e-7}, {1e3, 2e3}};
    size_t i;
    (void)state;
    for (i = 0; i < sizeof ab / sizeof ab[0]; ++i) {
        double a = ab[i][0], b = ab[i][1], P = ellipse_perimeter(a, b);
        egg_shape s;
        egg_metrics m;
        assert_int_equal(egg_shape_init(&s, a, b, 0.0), EGG_OK);
        assert_int_equal(egg_shape_metrics(&s, &m), EGG_OK);
        assert_true(rel(m.area, TEST_PI * a * b) < 1e-14);
        assert_true(rel(m.J, TEST_PI * a * b * (a * a + b * b) / 4) < 1e-14);
        assert_true(rel(m.perimeter, P) < 1e-12);
        assert_true(rel(m.sphericity, 4 * TEST_PI * TEST_PI * a * b / (P * P)) < 1e-12);
        assert_true(rel(m.roundness, fmin(a, b) / fmax(a, b)) < 1e-14);
        assert_true(m.xc == 0.0 && m.xm == 0.0);
        assert_true(rel(m.bmax, b) < 1e-15);
        assert_true(rel(m.rbound, fmax(a, b)) < 1e-15);
    }
}

/* K > 0: area, xc, J, perimeter against the reference's own long-double
   integration, and area and xc against the hypergeometric closed forms. */
static void test_mass_properties(void **state) {
    const double Ks[] = {1e-12, 1e-9, 1e-6, 0.1, 0.3, 0.6, 0.9, 0.99, 0.999, 0.9999};
    const double abs_[] = {1.0, 1.5, 3.0, 20.0, 0.05};
    size_t i, j;
    double worst = 0;
    (void)state;
    for (i = 0; i < sizeof Ks / sizeof Ks[0]; ++i) {
        for (j = 0; j < sizeof abs_ / sizeof abs_[0]; ++j) {
            double K = Ks[i], a = sqrt(abs_[j]), b = 1.0 / sqrt(abs_[j]);
            egg_shape s;
            egg_metrics m;
            long double A, J, P, xc;
            assert_int_equal(egg_shape_init(&s, a, b, K), EGG_OK);
            assert_int_equal(egg_shape_metrics(&s, &m), EGG_OK);
            ref_mass(a, b, K, &A, &J, &P);
            xc = ref_xc(a, b, K);
            worst = fmax(worst, fmax(fmax(rel(m.area, A), rel(m.J, J)), rel(m.perimeter, P)));
            assert_true(rel(m.area, A) < 1e-12);
            assert_true(rel(m.J, J) < 1e-12);
            assert_true(rel(m.perimeter, P) < 1e-12);
            assert_true(m.xc <= 0.0 && s.xc == m.xc);
            if (K >= 1e-3) assert_true(rel(m.xc, xc) < 1e-12); /* the reference's sum cancels below */
            if (K <= 0.9) {
                long double F1 = hyp2f1(0.25L, 0.75L, 2.0L, (long double)K * K);
                long double F2 = hyp2f1(0.75L, 1.25L, 3.0L, (long double)K * K);
                assert_true(rel(m.area, TEST_PI * a * b * F1) < 1e-13);
                assert_true(rel(m.xc, -(a * K / 8.0L) * F2 / F1) < 1e-13);
            }
            assert_true(rel(m.sphericity, 4 * TEST_PI * m.area / (m.perimeter * m.perimeter)) < 1e-15);
        }
    }
    print_message("mass properties: worst relative error %.3g against the long-double reference\n", worst);
}

/* Widest point and bounding radius against dense long-double sampling. */
static void test_extents(void **state) {
    const double Ks[] = {1e-9, 0.2, 0.5, 0.8, 0.95, 0.999};
    const double abs_[] = {1.0, 2.0, 6.0, 0.3};
    size_t i, j;
    (void)state;
    for (i = 0; i < sizeof Ks / sizeof Ks[0]; ++i) {
        for (j = 0; j < sizeof abs_ / sizeof abs_[0]; ++j) {
            double K = Ks[i], a = sqrt(abs_[j]), b = 1.0 / sqrt(abs_[j]);
            egg_shape s;
            egg_metrics m;
            long double ymax = 0, tmax = 0, rmax = 0, lo, hi, xc = ref_xc(a, b, K);
            int n, k;
            assert_int_equal(egg_shape_init(&s, a, b, K), EGG_OK);
            assert_int_equal(egg_shape_metrics(&s, &m), EGG_OK);
            for (n = 0; n <= 200000; ++n) {
                long double t = TEST_PI * n / 200000.0L, x = a * cosl(t), y = b * sinl(t) / sqrtl(1 + K * cosl(t));
                long double r = sqrtl((x - xc) * (x - xc) + y * y);
                if (y > ymax) { ymax = y; tmax = t; }
                if (r > rmax) rmax = r;
            }
            /* refine the widest point: y(t) is smooth and has one maximum */
            lo = tmax - TEST_PI / 200000.0L;
            hi = tmax + TEST_PI / 200000.0L;
            for (k = 0; k < 200; ++k) {
                long double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
                long double y1 = sinl(m1) / sqrtl(1 + K * cosl(m1)), y2 = sinl(m2) / sqrtl(1 + K * cosl(m2));
                if (y1 < y2) lo = m1; else hi = m2;
            }
            tmax = 0.5L * (lo + hi);
            ymax = b * sinl(tmax) / sqrtl(1 + K * cosl(tmax));
            assert_true(rel(m.bmax, ymax) < 1e-13);
            assert_true(fabs((double)(m.xm - a * cosl(tmax))) < 1e-6 * a); /* a flat maximum: x is ill-posed */
            assert_true(m.rbound >= (double)rmax * (1 - 1e-15));
            assert_true(rel(m.rbound, rmax) < 1e-9); /* sampling resolution of the reference */
            assert_true(s.rmax >= m.rbound);
        }
    }
}

/* Smallest radius of curvature by central differences in long double;
   largest inscribed circle by a direct search; their ratio is the roundness. */
static long double ref_curvature_radius(double a, double b, double K, long double t) {
    const long double h = 1e-5L;
    long double x[3], y[3], dx, dy, ddx, ddy;
    int i;
    for (i = 0; i < 3; ++i) {
        long double u = t + (i - 1) * h;
        x[i] = a * cosl(u);
        y[i] = b * sinl(u) / sqrtl(1 + K * cosl(u));
    }
    dx = (x[2] - x[0]) / (2 * h);
    dy = (y[2] - y[0]) / (2 * h);
    ddx = (x[2] - 2 * x[1] + x[0]) / (h * h);
    ddy = (y[2] - 2 * y[1] + y[0]) / (h * h);
    return powl(dx * dx + dy * dy, 1.5L) / fabsl(dx * ddy - dy * ddx);
}

static long double dist2_at(double a, double b, double K, long double x0, long double t) {
    long double x = a * cosl(t), y = b * sinl(t) / sqrtl(1 + K * cosl(t));
    return (x - x0) * (x - x0) + y * y;
}

/* Least squared distance from (x0, 0) to the boundary: 4000 samples, each
   sampled local minimum (the ends too) refined by ternary search. */
static long double min_dist2(double a, double b, double K, long double x0) {
    const int n = 4000;
    long double f[4001], best = 1e300L;
    int i, k;
    for (i = 0; i <= n; ++i) f[i] = dist2_at(a, b, K, x0, TEST_PI * i / n);
    for (i = 0; i <= n; ++i) {
        long double lo, hi;
        if ((i > 0 && f[i] > f[i - 1]) || (i < n && f[i] > f[i + 1])) continue;
        lo = TEST_PI * (i > 0 ? i - 1 : 0) / n;
        hi = TEST_PI * (i < n ? i + 1 : n) / n;
        for (k = 0; k < 100; ++k) {
            long double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
            if (dist2_at(a, b, K, x0, m1) < dist2_at(a, b, K, x0, m2)) hi = m2; else lo = m1;
        }
        if (dist2_at(a, b, K, x0, 0.5L * (lo + hi)) < best) best = dist2_at(a, b, K, x0, 0.5L * (lo + hi));
        if (f[i] < best) best = f[i];
    }
    return best;
}

/* Largest inscribed circle: its centre is on the axis; the distance to the
   boundary is concave along it, so a ternary search finds the best centre. */
static long double ref_inscribed(double a, double b, double K) {
    long double lo = -a, hi = a;
    int k;
    for (k = 0; k < 110; ++k) {
        long double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
        if (min_dist2(a, b, K, m1) < min_dist2(a, b, K, m2)) lo = m1; else hi = m2;
    }
    return sqrtl(min_dist2(a, b, K, 0.5L * (lo + hi)));
}

static void test_roundness(void **state) {
    const double Ks[] = {0.05, 0.3, 0.6, 0.9, 0.99};
    const double abs_[] = {1.0, 1.5, 3.0, 0.5};
    size_t i, j;
    double worst = 0;
    (void)state;
    for (i = 0; i < sizeof Ks / sizeof Ks[0]; ++i) {
        for (j = 0; j < sizeof abs_ / sizeof abs_[0]; ++j) {
            double K = Ks[i], a = sqrt(abs_[j]), b = 1.0 / sqrt(abs_[j]);
            egg_shape s;
            egg_metrics m;
            long double rmin = 1e300L, rin, tb = 0;
            int n;
            assert_int_equal(egg_shape_init(&s, a, b, K), EGG_OK);
            assert_int_equal(egg_shape_metrics(&s, &m), EGG_OK);
            for (n = 0; n <= 20000; ++n) {
                long double t = TEST_PI * n / 20000, r = ref_curvature_radius(a, b, K, t);
                if (r < rmin) { rmin = r; tb = t; }
            }
            {
                long double lo = tb - TEST_PI / 20000, hi = tb + TEST_PI / 20000;
                int k;
                if (lo < 0) lo = 0;
                for (k = 0; k < 80; ++k) {
                    long double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
                    if (ref_curvature_radius(a, b, K, m1) < ref_curvature_radius(a, b, K, m2)) hi = m2; else lo = m1;
                }
                rmin = ref_curvature_radius(a, b, K, 0.5L * (lo + hi));
            }
            rin = ref_inscribed(a, b, K);
            if (rel(m.roundness, rmin / rin) >= 1e-8)
                print_message("K %g a/b %g: roundness %.15g, reference %.15Lg\n", K, a / b, m.roundness, rmin / rin);
            worst = fmax(worst, rel(m.roundness, rmin / rin));
            assert_true(rel(m.roundness, rmin / rin) < 1e-8); /* the finite differences' accuracy */
            /* docs/definitions.md: the pointed tip has curvature radius b^2/(a(1+K)) */
            assert_true(rel(ref_curvature_radius(a, b, K, 0.0L), b * b / (a * (1 + K))) < 1e-8);
            assert_true(m.roundness <= b * b / (a * (1 + K)) / (double)rin * (1 + 1e-9)); /* the tip bounds it */
        }
    }
    print_message("roundness: worst relative difference %.3g from the reference\n", worst);
}

/* Every metric over a dense grid, K from 0 to 1 - 1e-9 (EGG_MAX_K) and a/b from 1/20
   to 20 at sizes 1e-6 to 1e3, against the graded long-double quadrature of
   metrics_reference.c; prints the worst relative difference per metric. */
static void test_metrics_sweep(void **state) {
    const double Ks[] = {0, 1e-12, 1e-9, 1e-6, 1e-3, 0.02, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.75, 0.8, 0.85, 0.9,
                         0.95, 0.99, 0.999, 1 - 1e-4, 1 - 1e-5, 1 - 1e-6, 1 - 1e-7, 1 - 1e-8, EGG_MAX_K};
    const double abs_[] = {1.0 / 20, 1.0 / 10, 1.0 / 5, 1.0 / 2, 1.0 / 1.2, 1.0, 1.2, 2.0, 5.0, 10.0, 20.0};
    const double sizes[] = {1.0, 1e-6, 1e3};
    const char *names[] = {"area", "xc", "J", "perimeter", "bmax", "rbound", "roundness"};
    double worst[7] = {0}, limit[7] = {5e-15, 5e-15, 5e-15, 5e-15, 1e-14, 1e-14, 1e-11};
    size_t i, j, k;
    int shapes = 0;
    (void)state;
    for (i = 0; i < sizeof Ks / sizeof Ks[0]; ++i) {
        for (j = 0; j < sizeof abs_ / sizeof abs_[0]; ++j) {
            const double K = Ks[i], size = sizes[(i + j) % 3], a = sqrt(abs_[j]) * size, b = size / sqrt(abs_[j]);
            egg_shape s;
            egg_metrics m;
            ref_metrics r;
            double err[7];
            assert_int_equal(egg_shape_init(&s, a, b, K), EGG_OK);
            assert_int_equal(egg_shape_metrics(&s, &m), EGG_OK);
            ref_shape_metrics(a, b, K, 1, &r);
            err[0] = rel(m.area, r.area);
            err[1] = K > 0 ? rel(m.xc, r.xc) : fabs(m.xc);
            err[2] = rel(m.J, r.J);
            err[3] = rel(m.perimeter, r.perimeter);
            err[4] = rel(m.bmax, r.bmax);
            err[5] = rel(m.rbound, r.rbound);
            err[6] = rel(m.roundness, r.rho_min / r.inscribed);
            for (k = 0; k < 7; ++k) {
                if (err[k] >= limit[k])
                    print_message("K %.17g a/b %g: %s %.17g, reference %.17Lg (%.3g)\n", K, abs_[j], names[k],
                                  k == 0 ? m.area : k == 1 ? m.xc : k == 2 ? m.J : k == 3 ? m.perimeter
                                  : k == 4 ? m.bmax : k == 5 ? m.rbound : m.roundness,
                                  k == 0 ? r.area : k == 1 ? r.xc : k == 2 ? r.J : k == 3 ? r.perimeter
                                  : k == 4 ? r.bmax : k == 5 ? r.rbound : r.rho_min / r.inscribed, err[k]);
                assert_true(err[k] < limit[k]);
                worst[k] = fmax(worst[k], err[k]);
            }
            assert_true(m.rbound >= (double)r.rbound * (1 - 1e-15)); /* the pre-check rests on it */
            assert_true(s.rbound == m.rbound && s.xc == m.xc);
            ++shapes;
        }
    }
    print_message("metrics sweep over %d shapes, worst relative difference from the graded reference:\n", shapes);
    for (k = 0; k < 7; ++k) print_message("  %-10s %.3g\n", names[k], worst[k]);
}

/* The paper's observations on its Tables 1 and 2 (a/b = 1.5): sphericity and
   roundness both fall as K grows. */
static void test_paper_trends(void **state) {
    double prev_s = 2, prev_r = 2, K;
    (void)state;
    for (K = 0.0; K < 0.95; K += 0.1) {
        egg_shape s;
        egg_metrics m;
        assert_int_equal(egg_shape_init(&s, 1.5, 1.0, K), EGG_OK);
        assert_int_equal(egg_shape_metrics(&s, &m), EGG_OK);
        assert_true(m.sphericity < prev_s && m.roundness < prev_r);
        assert_true(m.sphericity > 0 && m.sphericity <= 1 && m.roundness > 0 && m.roundness <= 1);
        prev_s = m.sphericity;
        prev_r = m.roundness;
    }
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bad_input),       cmocka_unit_test(test_kinds),
        cmocka_unit_test(test_ellipse_closed_forms), cmocka_unit_test(test_mass_properties),
        cmocka_unit_test(test_extents),         cmocka_unit_test(test_roundness),
        cmocka_unit_test(test_metrics_sweep),   cmocka_unit_test(test_paper_trends),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
