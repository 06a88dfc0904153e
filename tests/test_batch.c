/* Scenes: the broad phase finds exactly the pairs of the all-pairs
 * pre-check; the batch contacts are exactly the pair-by-pair ones, with any
 * number of threads; a buffer too small loses nothing; bad input. */
#include "common.h"
#include "polygon.h"
#include "reference.h"
#include "scene.h"

#include <float.h>
#include <string.h>

static int pair_less(const void *x, const void *y) {
    const egg_pair *p = (const egg_pair *)x, *q = (const egg_pair *)y;
    return p->i != q->i ? (p->i < q->i ? -1 : 1) : (p->j < q->j ? -1 : p->j > q->j);
}

/* All pairs i < j with egg_precheck == 1, in (i, j) order. */
static egg_pair *all_pairs(const test_scene *sc, int *count) {
    int i, j, n = 0, cap = 1024;
    egg_pair *p = (egg_pair *)malloc(cap * sizeof(egg_pair));
    for (i = 0; i < sc->n; ++i)
        for (j = i + 1; j < sc->n; ++j) {
            if (!egg_precheck(&sc->shapes[sc->shape_of[i]], &sc->poses[i], &sc->shapes[sc->shape_of[j]],
                              &sc->poses[j]))
                continue;
            if (n == cap) p = (egg_pair *)realloc(p, (cap *= 2) * sizeof(egg_pair));
            p[n].i = i;
            p[n++].j = j;
        }
    *count = n;
    return p;
}

static egg_pair *broad(const test_scene *sc, int *count) {
    egg_pair *p;
    int need = 0, got = 0;
    /* first the count alone, then the pairs */
    int st = egg_broad_phase(sc->n, sc->shapes, sc->nshapes, sc->shape_of, sc->poses, 0.0, NULL, 0, &need);
    assert_int_equal(st, need > 0 ? EGG_ERANGE : EGG_OK);
    p = (egg_pair *)malloc((size_t)(need > 0 ? need : 1) * sizeof(egg_pair));
    assert_int_equal(egg_broad_phase(sc->n, sc->shapes, sc->nshapes, sc->shape_of, sc->poses, 0.0, p, need, &got),
                     EGG_OK);
    assert_int_equal(got, need);
    *count = got;
    return p;
}

static void check_broad_phase(int n, double spacing, double offset, unsigned long long seed) {
    test_scene sc;
    int nb, na, k;
    egg_pair *b, *a;
    assert_true(scene_make(&sc, n, 6, seed, 0.9, 3.0, spacing, offset));
    b = broad(&sc, &nb);
    a = all_pairs(&sc, &na);
    assert_int_equal(nb, na);
    for (k = 0; k < nb; ++k) { /* same pairs, same (sorted) order */
        assert_int_equal(b[k].i, a[k].i);
        assert_int_equal(b[k].j, a[k].j);
    }
    print_message("broad phase n=%d spacing=%.2f offset=%g: %d pairs, as all-pairs\n", n, spacing, offset, nb);
    free(a);
    free(b);
    scene_free(&sc);
}

static void test_broad_phase_exact(void **state) {
    (void)state;
    check_broad_phase(100, 0.8, 0.0, 1);
    check_broad_phase(1000, 0.7, 0.0, 2);
    check_broad_phase(10000, 0.75, 0.0, 3);
    check_broad_phase(2000, 0.7, 1e6, 4);    /* far from the origin */
    check_broad_phase(500, 5.0, -3e3, 5);    /* sparse: few pairs */
    check_broad_phase(300, 0.2, 0.0, 6);     /* crowded: many particles per cell */
    check_broad_phase(1, 0.7, 0.0, 7);
    check_broad_phase(0, 0.7, 0.0, 8);
}

/* A margin (a Verlet list): exactly the pairs within r1 + r2 + margin, a
   superset of the margin-0 pairs. */
static void test_broad_phase_margin(void **state) {
    test_scene sc;
    int need = 0, got = 0, i, j, k = 0;
    const double margin = 0.15;
    egg_pair *p;
    (void)state;
    assert_true(scene_make(&sc, 3000, 6, 12, 0.9, 3.0, 0.8, 50.0));
    egg_broad_phase(sc.n, sc.shapes, sc.nshapes, sc.shape_of, sc.poses, margin, NULL, 0, &need);
    p = (egg_pair *)malloc((size_t)need * sizeof(egg_pair));
    assert_int_equal(egg_broad_phase(sc.n, sc.shapes, sc.nshapes, sc.shape_of, sc.poses, margin, p, need, &got),
                     EGG_OK);
    for (i = 0; i < sc.n; ++i)
        for (j = i + 1; j < sc.n; ++j) {
            const double dx = sc.poses[i].x - sc.poses[j].x, dy = sc.poses[i].y - sc.poses[j].y;
            const double r = sc.shapes[sc.shape_of[i]].rcheck + sc.shapes[sc.shape_of[j]].rcheck + margin;
            if (dx * dx + dy * dy > r * r) continue;
            assert_true(k < got);
            assert_int_equal(p[k].i, i);
            assert_int_equal(p[k].j, j);
            ++k;
        }
    assert_int_equal(k, got);
    egg_broad_phase(sc.n, sc.shapes, sc.nshapes, sc.shape_of, sc.poses, 0.0, NULL, 0, &need);
    assert_true(need < got);
    print_message("margin %.2f: %d pairs (margin 0: %d)\n", margin, got, need);
    free(p);
    scene_free(&sc);
}

/* One large particle among many small ones: the cells are sized from the
   large one, the small ones all share few cells. */
static void test_broad_phase_polydisperse(void **state) {
    test_scene sc;
    int nb, na, k;
    egg_pair *b, *a;
    (void)state;
    assert_true(scene_make(&sc, 800, 3, 9, 0.6, 2.0, 0.7, 0.0));
    egg_shape_init(&sc.shapes[2], 20.0, 12.0, 0.5);
    for (k = 0; k < sc.n; ++k) sc.shape_of[k] = k == 400 ? 2 : k % 2;
    b = broad(&sc, &nb);
    a = all_pairs(&sc, &na);
    assert_int_equal(nb, na);
    for (k = 0; k < nb; ++k) assert_int_equal(pair_less(&a[k], &b[k]), 0);
    free(a);
    free(b);
    scene_free(&sc);
}

/* Each touching pair's contact equals the one-at-a-time query's, field by
   field; the others are absent. */
static void check_batch(const test_scene *sc, const egg_pair *pairs, int np, int level, const egg_options *opt,
                        int threads) {
    egg_contact *c = (egg_contact *)malloc((size_t)(np > 0 ? np : 1) * sizeof(egg_contact));
    int *which = (int *)malloc((size_t)(np > 0 ? np : 1) * sizeof(int));
    int count = -1, k, m = 0, st;
    egg_batch_stats stats;
    double iterations = 0.0;
    st = egg_batch_contacts(sc->n, sc->shapes, sc->nshapes, sc->shape_of, sc->poses, pairs, np, level, opt, threads,
                            which, c, np, &count, &stats);
    assert_int_equal(st, EGG_OK);
    for (k = 0; k < np; ++k) {
        const egg_shape *s1 = &sc->shapes[sc->shape_of[pairs[k].i]], *s2 = &sc->shapes[sc->shape_of[pairs[k].j]];
        const egg_pose *q1 = &sc->poses[pairs[k].i], *q2 = &sc->poses[pairs[k].j];
        egg_contact one;
        int t = 0;
        if (level == EGG_LEVEL_CONTACT) {
            assert_int_equal(egg_contact_query(s1, q1, s2, q2, opt, &one), EGG_OK);
            t = one.touching;
        } else if (level == EGG_LEVEL_DEPTH) {
            assert_int_equal(egg_penetration_query(s1, q1, s2, q2, opt, &one), EGG_OK);
            t = one.touching;
        } else {
            assert_int_equal(egg_touching(s1, q1, s2, q2, opt, &t), EGG_OK);
        }
        if (!t) continue;
        assert_true(m < count);
        assert_int_equal(which[m], k);
        assert_int_equal(c[m].touching, 1);
        assert_int_equal(c[m].status, EGG_OK);
        if (level == EGG_LEVEL_DEPTH) {
            assert_memory_equal(&c[m], &one, sizeof one);
        } else if (level == EGG_LEVEL_CONTACT) {
            int f;
            assert_int_equal(c[m].iterations, one.iterations);
            /* == on purpose: the same bits (up to the sign of a zero) */
            assert_true(c[m].overlap == one.overlap);
            for (f = 0; f < 2; ++f) {
                assert_true(c[m].point[f] == one.point[f]);
                assert_true(c[m].normal[f] == one.normal[f]);
                assert_true(c[m].p1[f] == one.p1[f]);
                assert_true(c[m].p2[f] == one.p2[f]);
            }
        } else {
            assert_true(c[m].overlap == 0.0 && c[m].point[0] == 0.0 && c[m].normal[0] == 0.0);
        }
        ++m;
    }
    assert_int_equal(m, count);
    assert_int_equal(stats.pairs, np);
    assert_int_equal(stats.touching, count);
    for (k = 0; k < count; ++k) iterations += c[k].iterations;
    assert_true(stats.iterations >= iterations);
    free(c);
    free(which);
}

static void test_batch_equals_pair_by_pair(void **state) {
    static const struct {
        double kmax, abmax, spacing, offset;
    } kinds[] = {
        {0.9, 3.0, 0.7, 0.0},     /* the common path: lock-step */
        {0.99, 6.0, 0.75, 0.0},   /* elongated and K > 0.9: one at a time */
        {0.0, 1.0, 0.7, 0.0},     /* circles and ellipses */
        {0.9, 2.0, 0.65, 1e6},    /* far from the origin */
        {0.9, 3.0, 0.3, 0.0},     /* crowded: deep overlaps, centres inside */
    };
    size_t i;
    (void)state;
    for (i = 0; i < sizeof kinds / sizeof kinds[0]; ++i) {
        test_scene sc;
        int np;
        egg_pair *p;
        assert_true(scene_make(&sc, 1500, 8, 100 + i, kinds[i].kmax, kinds[i].abmax, kinds[i].spacing,
                               kinds[i].offset));
        p = broad(&sc, &np);
        check_batch(&sc, p, np, EGG_LEVEL_CONTACT, NULL, 1);
        check_batch(&sc, p, np, EGG_LEVEL_TOUCHING, NULL, 1);
        check_batch(&sc, p, np, EGG_LEVEL_CONTACT, NULL, 3);
        check_batch(&sc, p, np, EGG_LEVEL_DEPTH, NULL, 1);
        print_message("batch = pair by pair: scene %d, %d candidate pairs\n", (int)i, np);
        free(p);
        scene_free(&sc);
    }
}

/* EGG_LEVEL_DEPTH: each touching pair's contact is egg_penetration_query's to
   the bit (and the pairs it finds touching are the batch's), on crowded
   polydisperse scenes, with 1 and 2 threads. */
static void test_batch_depth(void **state) {
    static const double spacings[] = {0.6, 0.4}; /* light; crowded, deep overlaps */
    size_t i;
    (void)state;
    for (i = 0; i < 2; ++i) {
        test_scene sc;
        int np;
        egg_pair *p;
        assert_true(scene_make(&sc, 800, 8, 300 + i, 0.97, 3.5, spacings[i], 0.0));
        p = broad(&sc, &np);
        check_batch(&sc, p, np, EGG_LEVEL_DEPTH, NULL, 1);
        check_batch(&sc, p, np, EGG_LEVEL_DEPTH, NULL, 2);
        print_message("batch depth = pair by pair: scene %d, %d candidate pairs\n", (int)i, np);
        free(p);
        scene_free(&sc);
    }
}

/* The largest turn between two edges of an n-gon. */
static double largest_turn(const double *v, int n) {
    double worst = 0.0;
    int k;
    for (k = 0; k < n; ++k) {
        const double *a = &v[2 * k], *b = &v[2 * ((k + 1) % n)], *c = &v[2 * ((k + 2) % n)];
        const double ux = b[0] - a[0], uy = b[1] - a[1], wx = c[0] - b[0], wy = c[1] - b[1];
        worst = fmax(worst, atan2(fabs(ux * wy - uy * wx), ux * wx + uy * wy));
    }
    return worst;
}

/* egg_batch_contacts_gaps: egg_batch_contacts' results to the bit, and
   gaps that hold.  0 for a touching pair; for an apart one at most the
   separation of two inscribed 2048-gons along their edges' normals (the
   polygons lie inside the eggs, and a separating direction is within the
   largest turn between two edges of an edge's normal: the separation is
   at least the distance times the cosine of that turn), and at the depth
   for every 32nd at most the true distance
   (minus ref_mtd's least s(n), the long-double reference, slow); and the
   pair still apart (egg_penetration_query) after moves that use 99% of the
   gap's allowance the worst way: egg j straight towards egg i, both turned.
   *share: the part of the apart pairs with a gap.  hints (or NULL): the
   call is egg_batch_contacts_hinted's with them, which gives the same but
   stats.iterations, at most egg_batch_contacts' (*spent: the ratio of the
   apart pairs' parts). */
/* Warm-started contacts (c1, w1) against the cold ones (c0, w0): both
   within the depth's accuracy bars of the truth (README, "Accuracy of
   egg_penetration_query": depth 1e-9 b + 1e-6 depth, normal 1.2e-9 rad,
   points 1e-8 of the size), so within twice them of each other (the
   normal, 3e-9), and the same pairs touch but for overlaps below 1e-9 b
   (b the smaller).  Every 16th pair also against the long-double
   reference, ref_mtd: depth within its bar.  *spent: the iterations, warm
   over cold, of the touching pairs that the first descent answers cold
   (the others' full search does not start from a hint). */
static void warm_contacts_match(const test_scene *sc, const egg_pair *pairs, const egg_contact *c0, const int *w0,
                                int n0, const egg_contact *c1, const int *w1, int n1, double *spent) {
    int a = 0, b = 0, both = 0;
    double cold = 0.0, hot = 0.0, worst[3] = {0.0, 0.0, 0.0};
    while (a < n0 || b < n1) {
        const int k = a < n0 && (b >= n1 || w0[a] <= w1[b]) ? w0[a] : w1[b];
        const egg_shape *s1 = &sc->shapes[sc->shape_of[pairs[k].i]], *s2 = &sc->shapes[sc->shape_of[pairs[k].j]];
        const egg_pose *q1 = &sc->poses[pairs[k].i], *q2 = &sc->poses[pairs[k].j];
        const double bmin = fmin(s1->b, s2->b), size = fmax(s1->a, s2->a);
        const int in0 = a < n0 && w0[a] == k, in1 = b < n1 && w1[b] == k;
        if (in0 && in1) {
            const egg_contact *x = &c0[a], *y = &c1[b];
            const double dd = fabs(x->overlap - y->overlap) / (2e-9 * bmin + 2e-6 * x->overlap);
            const double dn = fmax(fabs(x->normal[0] - y->normal[0]), fabs(x->normal[1] - y->normal[1])) / 3e-9;
            const double dp = fmax(fabs(x->point[0] - y->point[0]), fabs(x->point[1] - y->point[1])) / (2e-8 * size);
            worst[0] = fmax(worst[0], dd);
            worst[1] = fmax(worst[1], dn);
            worst[2] = fmax(worst[2], dp);
            if (!(dd <= 1.0 && dn <= 1.0 && dp <= 1.0))
                fail_msg("pair %d: warm against cold, depth %.3g, normal %.3g, point %.3g of their bars", k, dd, dn, dp);
            if (both++ % 16 == 0) {
                ref_egg e1, e2;
                long double n[2], p1[2], p2[2], depth;
                ref_make(&e1, s1->a, s1->b, s1->K, q1->x, q1->y, q1->theta);
                ref_make(&e2, s2->a, s2->b, s2->K, q2->x, q2->y, q2->theta);
                depth = ref_mtd(&e1, &e2, n, p1, p2);
                if (!(fabsl(y->overlap - depth) <= 1e-9 * bmin + 1e-6 * depth))
                    fail_msg("pair %d: warm depth %.17g, the reference's %.17Lg", k, y->overlap, depth);
            }
            if (x->iterations <= 60) { /* (answered by the first descent: at most 30 steps) */
                cold += x->iterations;
                hot += y->iterations;
            }
        } else {
            const double overlap = in0 ? c0[a].overlap : c1[b].overlap;
            if (!(overlap <= 1e-9 * bmin)) fail_msg("pair %d touches only %s, by %.3g", k, in0 ? "cold" : "warm", overlap);
        }
        a += in0;
        b += in1;
    }
    print_message("warm: %d and %d touching pairs; warm against cold, of their bars: depth %.2g, normal %.2g, "
                  "point %.2g\n", n0, n1, worst[0], worst[1], worst[2]);
    *spent = cold > 0.0 ? hot / cold : 1.0;
}

static void check_gaps_hinted(const test_scene *sc, const egg_pair *pairs, int np, int level, const egg_options *opt,
                              double *hints, int warm, double *share, double *spent) {
    const size_t m = (size_t)(np > 0 ? np : 1);
    egg_contact *c0 = (egg_contact *)malloc(m * sizeof(egg_contact)), *c1 = (egg_contact *)malloc(m * sizeof(egg_contact));
    int *w0 = (int *)malloc(m * sizeof(int)), *w1 = (int *)malloc(m * sizeof(int));
    char *touching = (char *)calloc(m, 1);
    double *gaps = (double *)malloc(m * sizeof(double));
    int n0 = -1, n1 = -1, k, apart = 0, with_gap = 0;
    egg_batch_stats st0, st1;
    enum { kSides = 2048 };
    double *v1 = (double *)malloc(2 * kSides * sizeof(double)), *v2 = (double *)malloc(2 * kSides * sizeof(double));
    assert_int_equal(egg_batch_contacts(sc->n, sc->shapes, sc->nshapes, sc->shape_of, sc->poses, pairs, np, level,
                                        opt, 1, w0, c0, np, &n0, &st0),
                     EGG_OK);
    if (hints)
        assert_int_equal(egg_batch_contacts_hinted(sc->n, sc->shapes, sc->nshapes, sc->shape_of, sc->poses, pairs, np,
                                                   level, opt, 2, w1, c1, np, &n1, &st1, gaps, hints, warm),
                         EGG_OK);
    else
        assert_int_equal(egg_batch_contacts_gaps(sc->n, sc->shapes, sc->nshapes, sc->shape_of, sc->poses, pairs, np,
                                                 level, opt, 2, w1, c1, np, &n1, &st1, gaps),
                         EGG_OK);
    if (warm) {
        /* the same touching pairs, each contact within WARM_DIGITS of the cold one's */
        warm_contacts_match(sc, pairs, c0, w0, n0, c1, w1, n1, spent);
        st1.iterations = st0.iterations;
        st1.touching = st0.touching;
    } else {
        assert_int_equal(n0, n1);
        assert_memory_equal(c0, c1, (size_t)n0 * sizeof(egg_contact));
        assert_memory_equal(w0, w1, (size_t)n0 * sizeof(int));
    }
    if (!warm) {   /* the apart pairs' iterations (the touching ones' are the same) */
        double touching_iterations = 0.0;
        for (k = 0; k < n0; ++k) touching_iterations += c0[k].iterations;
        *spent = st0.iterations > touching_iterations
                     ? (st1.iterations - touching_iterations) / (st0.iterations - touching_iterations) : 1.0;
    }
    if (hints) {
        assert_true(st1.iterations <= st0.iterations);
        st1.iterations = st0.iterations;
    }
    assert_memory_equal(&st0, &st1, sizeof st0);
    for (k = 0; k < n1; ++k) touching[w1[k]] = 1;
    for (k = 0; k < np; ++k) {
        const egg_shape *s1 = &sc->shapes[sc->shape_of[pairs[k].i]], *s2 = &sc->shapes[sc->shape_of[pairs[k].j]];
        const egg_pose *q1 = &sc->poses[pairs[k].i], *q2 = &sc->poses[pairs[k].j];
        const double g = gaps[k], size = s1->rbound + s2->rbound;
        double dir[2], mid[2], poly;
        assert_true(g >= 0.0 && isfinite(g));
        if (touching[k]) {
            assert_true(g == 0.0);
            continue;
        }
        ++apart;
        if (g == 0.0) continue;
        polygon_place(s1, q1, kSides, v1);
        polygon_place(s2, q2, kSides, v2);
        poly = -polygon_mtd(v1, v2, kSides, dir, mid) / cos(fmax(largest_turn(v1, kSides), largest_turn(v2, kSides)));
        if (!(g <= poly)) fail_msg("pair %d: gap %.17g above the polygons' distance %.17g", k, g, poly);
        if (level == EGG_LEVEL_DEPTH && with_gap % 32 == 0) {
            ref_egg e1, e2;
            long double n[2], p1[2], p2[2], dist;
            ref_make(&e1, s1->a, s1->b, s1->K, q1->x, q1->y, q1->theta);
            ref_make(&e2, s2->a, s2->b, s2->K, q2->x, q2->y, q2->theta);
            dist = -ref_mtd(&e1, &e2, n, p1, p2);
            if (!(g <= dist + 1e-13 * size)) fail_msg("pair %d: gap %.17g above the distance %.17Lg", k, g, dist);
        }
        ++with_gap;
        if (g > 1e-9 * size) {
            egg_pose m1 = *q1, m2 = *q2;
            egg_contact moved;
            m2.x -= 0.495 * g * dir[0];
            m2.y -= 0.495 * g * dir[1];
            m1.theta += 0.2475 * g / s1->rbound;
            m2.theta -= 0.2475 * g / s2->rbound;
            assert_int_equal(egg_penetration_query(s1, &m1, s2, &m2, NULL, &moved), EGG_OK);
            if (moved.touching) fail_msg("pair %d: touches after moves within its gap %.17g", k, g);
        }
    }
    *share = apart > 0 ? (double)with_gap / apart : 1.0;
    free(c0);
    free(c1);
    free(w0);
    free(w1);
    free(touching);
    free(gaps);
    free(v1);
    free(v2);
}

static void check_gaps(const test_scene *sc, const egg_pair *pairs, int np, int level, const egg_options *opt,
                       double *share) {
    double spent = 0.0;
    check_gaps_hinted(sc, pairs, np, level, opt, NULL, 0, share, &spent);
}

/* Gaps on a Verlet list (pairs beyond the bounding circles too) of a gas
   and of a crowded scene, circles and ellipses among the eggs, at each
   level: at the depth, nearly every apart pair gets one (the axes', the
   circles' or phase 0's separating direction), at the other levels those
   the bounds settle. */
static void test_batch_gaps(void **state) {
    static const double spacings[] = {0.75, 0.5};
    static const int levels[] = {EGG_LEVEL_DEPTH, EGG_LEVEL_CONTACT, EGG_LEVEL_TOUCHING};
    size_t i, l;
    (void)state;
    for (i = 0; i < 2; ++i) {
        test_scene sc;
        int need = 0, np = 0;
        egg_pair *p;
        assert_true(scene_make(&sc, 600, 8, 500 + i, 0.97, 3.5, spacings[i], 0.0));
        egg_broad_phase(sc.n, sc.shapes, sc.nshapes, sc.shape_of, sc.poses, 0.2, NULL, 0, &need);
        p = (egg_pair *)malloc((size_t)need * sizeof(egg_pair));
        assert_int_equal(egg_broad_phase(sc.n, sc.shapes, sc.nshapes, sc.shape_of, sc.poses, 0.2, p, need, &np),
                         EGG_OK);
        for (l = 0; l < 3; ++l) {
            double share = 0.0;
            check_gaps(&sc, p, np, levels[l], NULL, &share);
            print_message("gaps: scene %d, level %d, %d pairs: %.3f of the apart ones have a gap\n", (int)i,
                          levels[l], np, share);
            if (levels[l] == EGG_LEVEL_DEPTH) assert_true(share > 0.95);
            else assert_true(share > 0.3);
        }
        if (i == 0) {
            /* the GSL solver's depth: every pair one at a time, its gap from
               its answer's direction when no bound settles it */
            egg_options gsl = options_with(EGG_SOLVER_GSL);
            double share = 0.0;
            check_gaps(&sc, p, np, EGG_LEVEL_DEPTH, &gsl, &share);
            print_message("gaps: scene 0, the GSL depth: %.3f of the apart ones have a gap\n", share);
            assert_true(share > 0.95);
        }
        free(p);
        scene_free(&sc);
    }
}

/* A scene for the hinted calls: its Verlet list (margin 0.2), hints
   (none), and steps that move each egg by up to `reach` of its rbound and
   turn it by up to `reach` radians, checked after each call
   (check_gaps_hinted, warm or not: nearly every apart pair with a gap) and,
   after the first, *spent below `limit`. */
typedef struct hinted_scene {
    test_scene sc;
    egg_pair *p;
    int np;
    double *hints;
    test_rng r;
} hinted_scene;

static void hinted_make(hinted_scene *h, unsigned long long seed, double spacing) {
    int need = 0;
    assert_true(scene_make(&h->sc, 300, 8, seed, 0.97, 3.5, spacing, 0.0));
    egg_broad_phase(h->sc.n, h->sc.shapes, h->sc.nshapes, h->sc.shape_of, h->sc.poses, 0.2, NULL, 0, &need);
    h->p = (egg_pair *)malloc((size_t)need * sizeof(egg_pair));
    h->hints = (double *)calloc((size_t)need * EGG_HINT_DOUBLES, sizeof(double));
    assert_int_equal(egg_broad_phase(h->sc.n, h->sc.shapes, h->sc.nshapes, h->sc.shape_of, h->sc.poses, 0.2, h->p,
                                     need, &h->np),
                     EGG_OK);
    h->r.s = seed * 7 + 1;
}

static void hinted_steps(hinted_scene *h, int steps, double reach, int warm, double limit, const char *what) {
    int step, k;
    for (step = 0; step < steps; ++step) {
        double share = 0.0, spent = 1.0;
        check_gaps_hinted(&h->sc, h->p, h->np, EGG_LEVEL_DEPTH, NULL, h->hints, warm, &share, &spent);
        print_message("%s: step %d, %d pairs: %.3f of the apart ones have a gap, iterations %.3f of the cold "
                      "call's\n", what, step, h->np, share, spent);
        assert_true(share > 0.95);
        if (step > 0) assert_true(spent < limit);
        for (k = 0; k < h->sc.n; ++k) {
            const double d = reach * h->sc.shapes[h->sc.shape_of[k]].rbound;
            h->sc.poses[k].x += rng_range(&h->r, -d, d);
            h->sc.poses[k].y += rng_range(&h->r, -d, d);
            h->sc.poses[k].theta += rng_range(&h->r, -reach, reach);
        }
    }
}

static void hinted_free(hinted_scene *h) {
    free(h->hints);
    free(h->p);
    scene_free(&h->sc);
}

/* egg_batch_contacts_hinted over a gas moving for some steps, each call
   with the hints the last one wrote: egg_batch_contacts' contacts to the
   bit, gaps that hold (check_gaps), and fewer iterations.  Then hints of
   any value, the last ones turned and stretched (lengths 0.6 to 1.6: many
   up to 1.25 still prove a gap, which must hold; longer ones are a
   touching pair's, searched), their points 1e-7 short of unit, and
   garbage (NaN, Inf, huge, tiny),
   give the same; the GP levels and the GSL solver make every hint none
   (its direction zero). */
static void test_batch_hints(void **state) {
    hinted_scene h;
    int k, l;
    double share = 0.0, spent = 1.0;
    egg_options gsl = options_with(EGG_SOLVER_GSL);
    (void)state;
    hinted_make(&h, 610, 0.75);
    hinted_steps(&h, 6, 0.02, 0, 0.5, "hints (apart pairs' iterations)");
    for (k = 0; k < h.np; ++k)
        for (l = 0; l < EGG_HINT_DOUBLES; l += 2) {
            /* the last call's hints turned by up to 0.3 and stretched, or (none) anywhere */
            double *v = &h.hints[EGG_HINT_DOUBLES * k + l];
            const double t = v[0] == 0.0 && v[1] == 0.0 ? rng_range(&h.r, -3.2, 3.2)
                                                        : atan2(v[1], v[0]) + rng_range(&h.r, -0.3, 0.3);
            const double length = rng_range(&h.r, 0.6, 1.6);
            v[0] = length * cos(t);
            v[1] = length * sin(t);
        }
    check_gaps_hinted(&h.sc, h.p, h.np, EGG_LEVEL_DEPTH, NULL, h.hints, 0, &share, &spent);
    print_message("hints turned and stretched: %.3f of the apart ones have a gap, iterations %.3f\n", share, spent);
    {
        /* the last call's hints with their points pulled 1e-7 inside their
           eggs (a hint within a few roundings of its lengths is taken as it
           is; these must be made unit): a gap proved at those points as
           they are would exceed the distance by about 1e-7 of the sizes.
           60 gaps against the long-double distance */
        const size_t m = (size_t)h.np;
        egg_contact *c = (egg_contact *)malloc(m * sizeof(egg_contact));
        int *w = (int *)malloc(m * sizeof(int));
        double *gaps = (double *)malloc(m * sizeof(double));
        int n = 0, checked = 0;
        for (k = 0; k < h.np * EGG_HINT_DOUBLES; ++k)
            if (k % EGG_HINT_DOUBLES >= 2) h.hints[k] *= 1.0 - 1e-7;
        assert_int_equal(egg_batch_contacts_hinted(h.sc.n, h.sc.shapes, h.sc.nshapes, h.sc.shape_of, h.sc.poses, h.p,
                                                   h.np, EGG_LEVEL_DEPTH, NULL, 1, w, c, h.np, &n, NULL, gaps, h.hints,
                                                   0),
                         EGG_OK);
        for (k = 0; k < h.np && checked < 60; ++k) {
            const egg_shape *s1 = &h.sc.shapes[h.sc.shape_of[h.p[k].i]], *s2 = &h.sc.shapes[h.sc.shape_of[h.p[k].j]];
            const egg_pose *q1 = &h.sc.poses[h.p[k].i], *q2 = &h.sc.poses[h.p[k].j];
            ref_egg e1, e2;
            long double dn[2], p1[2], p2[2], dist;
            if (!(gaps[k] > 0.0)) continue;
            ref_make(&e1, s1->a, s1->b, s1->K, q1->x, q1->y, q1->theta);
            ref_make(&e2, s2->a, s2->b, s2->K, q2->x, q2->y, q2->theta);
            dist = -ref_mtd(&e1, &e2, dn, p1, p2);
            if (!(gaps[k] <= dist + 1e-13 * (s1->rbound + s2->rbound)))
                fail_msg("pair %d, hint 1e-7 short: gap %.17g above the distance %.17Lg", k, gaps[k], dist);
            ++checked;
        }
        assert_int_equal(checked, 60);
        free(gaps);
        free(w);
        free(c);
    }
    for (k = 0; k < h.np * EGG_HINT_DOUBLES; ++k) {
        static const double odd[] = {0.0, 1e300, -1e-300, 0.9, 3.0};
        h.hints[k] = k % 7 == 0 ? NAN : k % 11 == 0 ? INFINITY : odd[k % 5];
    }
    check_gaps_hinted(&h.sc, h.p, h.np, EGG_LEVEL_DEPTH, NULL, h.hints, 0, &share, &spent);
    check_gaps_hinted(&h.sc, h.p, h.np, EGG_LEVEL_CONTACT, NULL, h.hints, 0, &share, &spent);
    for (k = 0; k < h.np; ++k) assert_true(h.hints[EGG_HINT_DOUBLES * k] == 0.0 && h.hints[EGG_HINT_DOUBLES * k + 1] == 0.0);
    h.hints[0] = 1.0;
    check_gaps_hinted(&h.sc, h.p, h.np, EGG_LEVEL_DEPTH, &gsl, h.hints, 0, &share, &spent);
    for (k = 0; k < h.np; ++k) assert_true(h.hints[EGG_HINT_DOUBLES * k] == 0.0 && h.hints[EGG_HINT_DOUBLES * k + 1] == 0.0);
    hinted_free(&h);
}

/* Warm: a crowded scene moving for some steps, each call with the hints
   the last wrote (touching pairs' among them): the same touching pairs as
   the cold batch, contacts within WARM_DIGITS, gaps that hold, and the
   touching pairs' searches cheaper.  Then one more call: each touching
   pair's hint has its direction 1.5 long (the next call sends it straight
   to its descent) or is none (a pair its first descent did not settle,
   searched one at a time), each other pair's is none or 1 long. */
static void test_batch_warm(void **state) {
    hinted_scene h;
    int k, count = 0, touching = 0, apart = 0;
    int *which;
    char *touches;
    egg_contact *c;
    double *gaps;
    (void)state;
    hinted_make(&h, 611, 0.75);
    /* each egg moves by up to 0.5% of its rbound a step */
    hinted_steps(&h, 6, 0.005, 1, 0.8, "warm (the first descent's touching pairs' iterations)");
    which = (int *)malloc((size_t)h.np * sizeof(int));
    touches = (char *)calloc((size_t)h.np, 1);
    c = (egg_contact *)malloc((size_t)h.np * sizeof(egg_contact));
    gaps = (double *)malloc((size_t)h.np * sizeof(double));
    assert_int_equal(egg_batch_contacts_hinted(h.sc.n, h.sc.shapes, h.sc.nshapes, h.sc.shape_of, h.sc.poses, h.p, h.np,
                                               EGG_LEVEL_DEPTH, NULL, 1, which, c, h.np, &count, NULL, gaps, h.hints, 1),
                     EGG_OK);
    for (k = 0; k < count; ++k) touches[which[k]] = 1;
    for (k = 0; k < h.np; ++k) {
        const double length = hypot(h.hints[EGG_HINT_DOUBLES * k], h.hints[EGG_HINT_DOUBLES * k + 1]);
        if (touches[k]) {
            assert_true(length == 0.0 || fabs(length - 1.5) < 1e-12);
            touching += length > 0.0;
        } else {
            assert_true(length == 0.0 || fabs(length - 1.0) < 1e-12);
            apart += length > 0.0;
        }
    }
    print_message("warm hints: %d of %d touching pairs' 1.5 long, %d apart pairs' 1 long\n", touching, count, apart);
    assert_true(touching > count / 2 && apart > 40);
    free(gaps);
    free(c);
    free(touches);
    free(which);
    hinted_free(&h);
}

/* Other solvers and tolerances go through the batch too. */
static void test_batch_options(void **state) {
    test_scene sc;
    int np;
    egg_pair *p;
    egg_options o = options_with(EGG_SOLVER_GSL);
    (void)state;
    assert_true(scene_make(&sc, 150, 5, 77, 0.9, 3.0, 0.7, 0.0));
    p = broad(&sc, &np);
    check_batch(&sc, p, np, EGG_LEVEL_CONTACT, &o, 1);
    o = options_with(EGG_SOLVER_CHECKED);
    check_batch(&sc, p, np, EGG_LEVEL_CONTACT, &o, 2);
    o = options_with(EGG_SOLVER_NEWTON);
    o.tol = 1e-12;
    check_batch(&sc, p, np, EGG_LEVEL_CONTACT, &o, 1);
    o.tol = 1e-3;
    check_batch(&sc, p, np, EGG_LEVEL_TOUCHING, &o, 1);
    free(p);
    scene_free(&sc);
}

/* The same contacts, bit for bit, from 1, 2, 4 and the default number of threads. */
static void test_batch_threads(void **state) {
    test_scene sc;
    int np, t, count[4];
    egg_pair *p;
    egg_contact *c[4];
    int *w[4];
    static const int threads[4] = {1, 2, 4, 0};
    (void)state;
    assert_true(scene_make(&sc, 6000, 8, 31, 0.95, 4.0, 0.7, 0.0));
    p = broad(&sc, &np);
    for (t = 0; t < 4; ++t) {
        c[t] = (egg_contact *)malloc((size_t)np * sizeof(egg_contact));
        w[t] = (int *)malloc((size_t)np * sizeof(int));
        assert_int_equal(egg_batch_contacts(sc.n, sc.shapes, sc.nshapes, sc.shape_of, sc.poses, p, np,
                                            EGG_LEVEL_CONTACT, NULL, threads[t], w[t], c[t], np, &count[t], NULL),
                         EGG_OK);
        assert_int_equal(count[t], count[0]);
        assert_memory_equal(c[t], c[0], (size_t)count[0] * sizeof(egg_contact));
        assert_memory_equal(w[t], w[0], (size_t)count[0] * sizeof(int));
    }
    print_message("threads 1, 2, 4, default: %d contacts, identical\n", count[0]);
    for (t = 0; t < 4; ++t) {
        free(c[t]);
        free(w[t]);
    }
    free(p);
    scene_free(&sc);
}

/* A buffer too small: EGG_ERANGE, the count needed, and the contacts that
   fit are the first ones of the full answer. */
static void test_batch_buffer_too_small(void **state) {
    test_scene sc;
    int np, full = 0, count = 0, caps[3], k;
    egg_pair *p;
    egg_contact *all, *part;
    int *wall, *wpart;
    egg_batch_stats stats;
    (void)state;
    assert_true(scene_make(&sc, 400, 6, 55, 0.9, 3.0, 0.7, 0.0));
    p = broad(&sc, &np);
    all = (egg_contact *)malloc((size_t)np * sizeof(egg_contact));
    part = (egg_contact *)malloc((size_t)np * sizeof(egg_contact));
    wall = (int *)malloc((size_t)np * sizeof(int));
    wpart = (int *)malloc((size_t)np * sizeof(int));
    assert_int_equal(egg_batch_contacts(sc.n, sc.shapes, sc.nshapes, sc.shape_of, sc.poses, p, np,
                                        EGG_LEVEL_CONTACT, NULL, 1, wall, all, np, &full, NULL),
                     EGG_OK);
    assert_true(full > 10);
    caps[0] = 0;
    caps[1] = full / 3;
    caps[2] = full - 1;
    for (k = 0; k < 3; ++k) {
        memset(part, 0xff, (size_t)np * sizeof(egg_contact));
        assert_int_equal(egg_batch_contacts(sc.n, sc.shapes, sc.nshapes, sc.shape_of, sc.poses, p, np,
                                            EGG_LEVEL_CONTACT, NULL, 2, wpart, part, caps[k], &count, &stats),
                         EGG_ERANGE);
        assert_int_equal(count, full);
        assert_int_equal(stats.touching, full);
        assert_memory_equal(part, all, (size_t)caps[k] * sizeof(egg_contact));
        assert_memory_equal(wpart, wall, (size_t)caps[k] * sizeof(int));
        /* nothing written past the capacity */
        assert_int_equal(((const unsigned char *)&part[caps[k]])[0], 0xff);
    }
    /* the count alone */
    assert_int_equal(egg_batch_contacts(sc.n, sc.shapes, sc.nshapes, sc.shape_of, sc.poses, p, np,
                                        EGG_LEVEL_TOUCHING, NULL, 1, NULL, NULL, 0, &count, NULL),
                     EGG_ERANGE);
    assert_int_equal(count, full);
    /* the broad phase too */
    {
        egg_pair *tmp = (egg_pair *)malloc((size_t)np * sizeof(egg_pair));
        assert_int_equal(egg_broad_phase(sc.n, sc.shapes, sc.nshapes, sc.shape_of, sc.poses, 0.0, tmp, np - 1, &count),
                         EGG_ERANGE);
        assert_int_equal(count, np);
        free(tmp);
    }
    free(all);
    free(part);
    free(wall);
    free(wpart);
    free(p);
    scene_free(&sc);
}

/* Every particle's index and coordinates are read, wherever it sits in the
   scene (the check runs in vectorised loops with a scalar tail): one bad
   value at each place is refused, and the largest finite values are not. */
static void test_bad_scene_anywhere(void **state) {
    enum { N = 11 };
    const double bad_values[3] = {NAN, INFINITY, -INFINITY};
    egg_shape sh[2];
    egg_pose q[N];
    int of[N], i, coord, v, count;
    egg_pair pr[1] = {{0, 1}};
    (void)state;
    egg_shape_init(&sh[0], 1.0, 0.6, 0.5);
    egg_shape_init(&sh[1], 0.8, 0.8, 0.0);
    for (i = 0; i < N; i++) {
        q[i].x = 3.0 * i;
        q[i].y = -DBL_MAX;
        q[i].theta = DBL_MAX;
        of[i] = i % 2;
    }
    assert_int_equal(egg_broad_phase(N, sh, 2, of, q, 0.0, pr, 1, &count), EGG_OK);
    for (i = 0; i < N; i++) {
        for (coord = 0; coord < 3; coord++)
            for (v = 0; v < 3; v++) {
                double *slot = coord == 0 ? &q[i].x : coord == 1 ? &q[i].y : &q[i].theta;
                const double kept = *slot;
                *slot = bad_values[v];
                assert_int_equal(egg_broad_phase(N, sh, 2, of, q, 0.0, pr, 1, &count), EGG_EINVAL);
                *slot = kept;
            }
        of[i] = 2;
        assert_int_equal(egg_broad_phase(N, sh, 2, of, q, 0.0, pr, 1, &count), EGG_EINVAL);
        of[i] = -1;
        assert_int_equal(egg_broad_phase(N, sh, 2, of, q, 0.0, pr, 1, &count), EGG_EINVAL);
        of[i] = i % 2;
    }
    assert_int_equal(egg_broad_phase(N, sh, 2, of, q, 0.0, pr, 1, &count), EGG_OK);
}

static void test_bad_input(void **state) {
    egg_shape sh[2], unmade;
    egg_pose q[3] = {{0, 0, 0}, {1.5, 0, 0}, {3, 0, 0}};
    int of[3] = {0, 1, 0}, bad_of[3] = {0, 2, 0}, count = 7;
    egg_pair pr[2] = {{0, 1}, {1, 2}}, self[1] = {{1, 1}}, out_of_range[1] = {{0, 3}}, neg[1] = {{-1, 0}};
    egg_contact c[4];
    egg_pair bp[4];
    egg_options bad;
    (void)state;
    egg_shape_init(&sh[0], 1.0, 0.6, 0.5);
    egg_shape_init(&sh[1], 0.8, 0.8, 0.0);
    memset(&unmade, 0, sizeof unmade);
    egg_options_default(&bad);
    bad.tol = -1.0;
#define BATCH(n_, sh_, ns_, of_, q_, p_, np_, lvl_, opt_, thr_, cap_, cnt_) \
    egg_batch_contacts(n_, sh_, ns_, of_, q_, p_, np_, lvl_, opt_, thr_, NULL, c, cap_, cnt_, NULL)
    assert_int_equal(BATCH(3, sh, 2, of, q, pr, 2, EGG_LEVEL_CONTACT, NULL, 1, 4, &count), EGG_OK);
    assert_int_equal(count, 2);
    assert_int_equal(BATCH(3, sh, 2, of, q, pr, 2, EGG_LEVEL_CONTACT, NULL, 1, 4, NULL), EGG_EINVAL);
    assert_int_equal(BATCH(-1, sh, 2, of, q, pr, 2, EGG_LEVEL_CONTACT, NULL, 1, 4, &count), EGG_EINVAL);
    assert_int_equal(count, 0);
    assert_int_equal(BATCH(3, NULL, 2, of, q, pr, 2, EGG_LEVEL_CONTACT, NULL, 1, 4, &count), EGG_EINVAL);
    assert_int_equal(BATCH(3, sh, 0, of, q, pr, 2, EGG_LEVEL_CONTACT, NULL, 1, 4, &count), EGG_EINVAL);
    assert_int_equal(BATCH(3, sh, 2, NULL, q, pr, 2, EGG_LEVEL_CONTACT, NULL, 1, 4, &count), EGG_EINVAL);
    assert_int_equal(BATCH(3, sh, 2, bad_of, q, pr, 2, EGG_LEVEL_CONTACT, NULL, 1, 4, &count), EGG_EINVAL);
    assert_int_equal(BATCH(3, sh, 2, of, NULL, pr, 2, EGG_LEVEL_CONTACT, NULL, 1, 4, &count), EGG_EINVAL);
    assert_int_equal(BATCH(3, sh, 2, of, q, NULL, 2, EGG_LEVEL_CONTACT, NULL, 1, 4, &count), EGG_EINVAL);
    assert_int_equal(BATCH(3, sh, 2, of, q, pr, -2, EGG_LEVEL_CONTACT, NULL, 1, 4, &count), EGG_EINVAL);
    assert_int_equal(BATCH(3, sh, 2, of, q, self, 1, EGG_LEVEL_CONTACT, NULL, 1, 4, &count), EGG_EINVAL);
    assert_int_equal(BATCH(3, sh, 2, of, q, out_of_range, 1, EGG_LEVEL_CONTACT, NULL, 1, 4, &count), EGG_EINVAL);
    assert_int_equal(BATCH(3, sh, 2, of, q, neg, 1, EGG_LEVEL_CONTACT, NULL, 1, 4, &count), EGG_EINVAL);
    assert_int_equal(BATCH(3, sh, 2, of, q, pr, 2, 0, NULL, 1, 4, &count), EGG_EINVAL);
    assert_int_equal(BATCH(3, sh, 2, of, q, pr, 2, 4, NULL, 1, 4, &count), EGG_EINVAL);
    assert_int_equal(BATCH(3, sh, 2, of, q, pr, 2, EGG_LEVEL_CONTACT, &bad, 1, 4, &count), EGG_EINVAL);
    assert_int_equal(BATCH(3, sh, 2, of, q, pr, 2, EGG_LEVEL_CONTACT, NULL, -1, 4, &count), EGG_EINVAL);
    assert_int_equal(BATCH(3, sh, 2, of, q, pr, 2, EGG_LEVEL_CONTACT, NULL, 1, -4, &count), EGG_EINVAL);
    q[1].theta = NAN;
    assert_int_equal(BATCH(3, sh, 2, of, q, pr, 2, EGG_LEVEL_CONTACT, NULL, 1, 4, &count), EGG_EINVAL);
    q[1].theta = 0.0;
    sh[1] = unmade;
    assert_int_equal(BATCH(3, sh, 2, of, q, pr, 2, EGG_LEVEL_CONTACT, NULL, 1, 4, &count), EGG_EINVAL);
    egg_shape_init(&sh[1], 0.8, 0.8, 0.0);
    /* empty scenes and lists are fine */
    assert_int_equal(BATCH(0, NULL, 0, NULL, NULL, NULL, 0, EGG_LEVEL_TOUCHING, NULL, 0, 0, &count), EGG_OK);
    assert_int_equal(BATCH(3, sh, 2, of, q, NULL, 0, EGG_LEVEL_TOUCHING, NULL, 0, 0, &count), EGG_OK);
    assert_int_equal(count, 0);
#undef BATCH
    assert_int_equal(egg_broad_phase(3, sh, 2, of, q, 0.0, bp, 4, &count), EGG_OK);
    assert_int_equal(count, 2);
    assert_int_equal(egg_broad_phase(3, sh, 2, of, q, 0.0, bp, 4, NULL), EGG_EINVAL);
    assert_int_equal(egg_broad_phase(3, sh, 2, of, q, 0.0, NULL, 4, &count), EGG_EINVAL);
    assert_int_equal(egg_broad_phase(3, sh, 2, of, q, -1e-9, bp, 4, &count), EGG_EINVAL);
    assert_int_equal(egg_broad_phase(3, sh, 2, of, q, NAN, bp, 4, &count), EGG_EINVAL);
    assert_int_equal(egg_broad_phase(3, sh, 2, of, q, INFINITY, bp, 4, &count), EGG_EINVAL);
    assert_int_equal(egg_broad_phase(3, sh, 2, of, q, 0.0, bp, -1, &count), EGG_EINVAL);
    assert_int_equal(egg_broad_phase(3, sh, 2, bad_of, q, 0.0, bp, 4, &count), EGG_EINVAL);
    assert_int_equal(egg_broad_phase(-3, sh, 2, of, q, 0.0, bp, 4, &count), EGG_EINVAL);
    q[2].x = INFINITY;
    assert_int_equal(egg_broad_phase(3, sh, 2, of, q, 0.0, bp, 4, &count), EGG_EINVAL);
    assert_int_equal(count, 0);
    assert_string_not_equal(egg_strerror(EGG_ENOMEM), egg_strerror(12345));
    /* the gaps' call refuses as the plain one does, and writes no gap */
    {
        double gaps[2] = {-1.0, -1.0};
        q[2].x = 3.5;
        assert_int_equal(egg_batch_contacts_gaps(3, sh, 2, of, q, pr, 2, 4, NULL, 1, NULL, c, 4, &count, NULL, gaps),
                         EGG_EINVAL);
        assert_true(gaps[0] == -1.0 && gaps[1] == -1.0);
        assert_int_equal(egg_batch_contacts_gaps(3, sh, 2, of, q, pr, 2, EGG_LEVEL_DEPTH, NULL, 1, NULL, c, 4, &count,
                                                 NULL, gaps),
                         EGG_OK);
        assert_true(gaps[0] == 0.0 && gaps[1] > 0.0); /* 0-1 touch; 1-2 are about 0.3 apart */
        /* centres whose distance squared overflows, and whose difference
           does: a finite gap (fuzz/corpus has the input that found it) */
        q[2].x = 1e200;
        assert_int_equal(egg_batch_contacts_gaps(3, sh, 2, of, q, pr, 2, EGG_LEVEL_CONTACT, NULL, 1, NULL, c, 4, &count,
                                                 NULL, gaps),
                         EGG_OK);
        assert_true(isfinite(gaps[1]) && gaps[1] > 9e199);
        q[1].x = -1.7e308;
        q[2].x = 1.7e308;
        assert_int_equal(egg_batch_contacts_gaps(3, sh, 2, of, q, pr, 2, EGG_LEVEL_DEPTH, NULL, 1, NULL, c, 4, &count,
                                                 NULL, gaps),
                         EGG_OK);
        assert_true(isfinite(gaps[1]) && gaps[1] > 1e308);
    }
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bad_input),
        cmocka_unit_test(test_bad_scene_anywhere),
        cmocka_unit_test(test_broad_phase_exact),
        cmocka_unit_test(test_broad_phase_polydisperse),
        cmocka_unit_test(test_broad_phase_margin),
        cmocka_unit_test(test_batch_equals_pair_by_pair),
        cmocka_unit_test(test_batch_depth),
        cmocka_unit_test(test_batch_gaps),
        cmocka_unit_test(test_batch_hints),
        cmocka_unit_test(test_batch_warm),
        cmocka_unit_test(test_batch_options),
        cmocka_unit_test(test_batch_threads),
        cmocka_unit_test(test_batch_buffer_too_small),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
