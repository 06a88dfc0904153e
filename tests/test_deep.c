/* Deep overlaps: eggs pushed 0.35 to 1.5 min(b) past first touch, sharing a
 * mass centre, or one inside the other, where the potential along a boundary
 * holds several valleys.  The default solver must give the touching verdict
 * of the brute-force reference (tests/reference.c) in both orders, and
 * particular points at the global minima (docs/definitions.md); where the
 * minimum is unique, EGG_SOLVER_CHECKED agrees and the overlap is the same
 * with the eggs swapped; the batch path gives the pair query's bits. */
#include "common.h"

#include <stdlib.h>

/* Egg B's potential (clamped, docs/definitions.md) at a global point, in long double. */
static long double potential_at(const egg_shape *s, const egg_pose *q, const double p[2]) {
    const long double c = cosl(q->theta), sn = sinl(q->theta);
    const long double dx = p[0] - (long double)q->x, dy = p[1] - (long double)q->y;
    const long double x = c * dx + sn * dy + s->xc, y = -sn * dx + c * dy;
    long double L = 1.0L + (long double)s->K / s->a * x;
    if (L < 0) L = 0;
    return x * x / ((long double)s->a * s->a) + y * y / ((long double)s->b * s->b) * L - 1.0L;
}

typedef struct deep_pair {
    double a1, b1, K1, a2, b2, K2;
    egg_pose q1, q2;
} deep_pair;

static deep_pair swapped(const deep_pair *p) {
    deep_pair s = {p->a2, p->b2, p->K2, p->a1, p->b1, p->K1, p->q2, p->q1};
    return s;
}

/* A minimum is not unique where the pair is point-symmetric (two ellipses
   sharing a centre) or where it lies on a ghost line (the value 1/K^2 - 1 of
   the clamped potential, reached where the boundary crosses the line: at two
   points). */
static int ghost_minimum(long double f, double K) {
    return K > 0.0 && fabsl(f - (1.0L / ((long double)K * K) - 1.0L)) < 1e-6L;
}

typedef struct deep_tally {
    int queries, unique, wrong_touching, not_global, mismatch, bad_status, nonfinite, asymmetric;
} deep_tally;

/* One order: returns the overlap (0 when not touching), or -1 if not unique. */
static double check_order(const deep_pair *p, deep_tally *t) {
    egg_shape s1, s2;
    egg_contact c, k;
    ref_egg e1, e2;
    ref_contact r;
    egg_options checked = options_with(EGG_SOLVER_CHECKED);
    int st, unique = 1;
    assert_int_equal(egg_shape_init(&s1, p->a1, p->b1, p->K1), EGG_OK);
    assert_int_equal(egg_shape_init(&s2, p->a2, p->b2, p->K2), EGG_OK);
    ref_make(&e1, p->a1, p->b1, p->K1, p->q1.x, p->q1.y, p->q1.theta);
    ref_make(&e2, p->a2, p->b2, p->K2, p->q2.x, p->q2.y, p->q2.theta);
    ref_gp(&e1, &e2, &r);
    st = egg_contact_query(&s1, &p->q1, &s2, &p->q2, NULL, &c);
    t->queries++;
    if (st != EGG_OK) t->bad_status++;
    if (!all_finite(&c)) t->nonfinite++;
    if (c.touching != r.touching) {
        t->wrong_touching++;
        print_message("wrong touching: lib %d ref %d (%Lg %Lg)\n", c.touching, r.touching, r.f1, r.f2);
        return -1.0;
    }
    if (ghost_minimum(r.f1, p->K2) || ghost_minimum(r.f2, p->K1)) unique = 0;
    if (p->K1 == 0.0 && p->K2 == 0.0 && p->q1.x == p->q2.x && p->q1.y == p->q2.y) unique = 0;
    if (c.touching) {
        /* the global minima: the same valley as the reference's (values to
           the convergence of a flat valley), ghost-line minima included */
        const long double f1 = potential_at(&s2, &p->q2, c.p1), f2 = potential_at(&s1, &p->q1, c.p2);
        if (f1 > r.f1 + 1e-6L * (1 + fabsl(r.f1)) || f2 > r.f2 + 1e-6L * (1 + fabsl(r.f2))) {
            t->not_global++;
            print_message("not global: f2(P1) %Lg (ref %Lg), f1(P2) %Lg (ref %Lg)\n", f1, r.f1, f2, r.f2);
        }
    }
    if (!unique) return -1.0;
    t->unique++;
    st = egg_contact_query(&s1, &p->q1, &s2, &p->q2, &checked, &k);
    if (st == EGG_EMISMATCH) {
        t->mismatch++;
        print_message("mismatch: overlap %.17g, touching %d\n", c.overlap, c.touching);
    }
    return c.touching ? c.overlap : 0.0;
}

static void check_pair(const deep_pair *p, deep_tally *t) {
    const deep_pair q = swapped(p);
    const double o12 = check_order(p, t), o21 = check_order(&q, t);
    if (o12 >= 0.0 && o21 >= 0.0) {
        const double bmin = fmin(fmin(p->a1, p->b1), fmin(p->a2, p->b2));
        if (fabs(o12 - o21) > 1e-9 * bmin + 1e-6 * o12) {
            t->asymmetric++;
            print_message("overlap %.17g swapped %.17g\n", o12, o21);
        }
    }
}

/* The pairs of the issue that found the local minima (shared mass centres)
   and the one-order verdicts (overlaps of 0.56 and 0.71 min(b)). */
static void test_known_pairs(void **state) {
    static const deep_pair known[] = {
        {3.3111484720886923, 1.4551376466566817, 0.8119718672732122, 3.3111484720886923, 1.4551376466566817,
         0.8119718672732122, {4.4460592169762965, 1.1012339745885775, -1.2683797946046482},
         {4.4460592169762965, 1.1012339745885775, -0.9862065287060255}},
        {0.9923379220070259, 0.6889064167449975, 0.8783251217659979, 0.9923379220070259, 0.6889064167449975,
         0.8783251217659979, {0.9767217844621339, -0.6183450777925348, -0.9136242146089764},
         {0.9767217844621339, -0.6183450777925348, 2.2230520469694888}},
        {0.026463350090941275, 0.016645854633715446, 0.66350050013796424, 0.023227246350361719,
         0.067386153612390615, 0.78345367958524847,
         {0.086914236776956422, -0.085716497857432253, 0.79837979770977174},
         {0.098145668311740444, -0.036265029068838564, 8.7108938505751006}},
        {0.00036608455825367037, 0.00075541045846727909, 0.73859436025655001, 0.00018702646963978661,
         0.00034324265849927822, 0.65089801700222127,
         {0.00021536087270233417, -0.00017436095784403841, -9.5766803529592721},
         {0.00064794009581219082, 0.00036134691673372698, 4.2824778991052037}},
    };
    deep_tally t = {0};
    size_t i;
    (void)state;
    for (i = 0; i < sizeof known / sizeof known[0]; ++i) {
        egg_shape s1, s2;
        egg_pose q1 = known[i].q1, q2 = known[i].q2;
        int touching = -1;
        check_pair(&known[i], &t);
        egg_shape_init(&s1, known[i].a1, known[i].b1, known[i].K1);
        egg_shape_init(&s2, known[i].a2, known[i].b2, known[i].K2);
        assert_int_equal(egg_touching(&s2, &q2, &s1, &q1, NULL, &touching), EGG_OK);
        assert_int_equal(touching, 1);
        assert_int_equal(egg_touching(&s1, &q1, &s2, &q2, NULL, &touching), EGG_OK);
        assert_int_equal(touching, 1);
    }
    assert_int_equal(t.wrong_touching, 0);
    assert_int_equal(t.not_global, 0);
    assert_int_equal(t.mismatch, 0);
    assert_int_equal(t.asymmetric, 0);
    assert_int_equal(t.bad_status, 0);
}

/* kind 0: pushed 0.35 to 1.5 min(b) past first touch; 1: a shared mass
   centre; 2: egg 2 a tenth to four tenths of egg 1's size, its centre inside. */
static void random_deep(test_rng *r, int kind, double kmax, double abmax, deep_pair *p) {
    const pair_space sp = {0.0, kmax, abmax, 1.0, 0.0};
    random_shape(r, &sp, &p->a1, &p->b1, &p->K1);
    random_shape(r, &sp, &p->a2, &p->b2, &p->K2);
    p->q1.x = p->q1.y = 0.0;
    p->q1.theta = rng_range(r, -3.2, 3.2);
    p->q2.theta = rng_range(r, -3.2, 3.2);
    p->q2.x = p->q2.y = 0.0;
    if (kind == 0) {
        egg_shape s1, s2;
        const double phi = rng_range(r, 0.0, 6.283185307179586);
        double d;
        egg_shape_init(&s1, p->a1, p->b1, p->K1);
        egg_shape_init(&s2, p->a2, p->b2, p->K2);
        d = contact_distance(&s1, &p->q1, &s2, p->q2, cos(phi), sin(phi));
        d -= fmin(p->b1, p->b2) * rng_range(r, 0.35, 1.5);
        if (d < 0.0) d = 0.0;
        p->q2.x = d * cos(phi);
        p->q2.y = d * sin(phi);
    } else if (kind == 2) {
        const double f = rng_range(r, 0.1, 0.4), rr = rng_range(r, 0.0, 0.8) * fmin(p->a1, p->b1);
        const double phi = rng_range(r, 0.0, 6.283185307179586);
        p->a2 *= f;
        p->b2 *= f;
        p->q2.x = rr * cos(phi);
        p->q2.y = rr * sin(phi);
    }
}

static void run_suite(const char *what, unsigned long long seed, int n, double kmax, double abmax) {
    deep_tally t = {0};
    test_rng r = {seed};
    int i;
    for (i = 0; i < n; ++i) {
        deep_pair p;
        random_deep(&r, i % 3, kmax, abmax, &p);
        check_pair(&p, &t);
    }
    print_message("%s: %d queries (%d with a unique minimum): wrong touching %d, not global %d, checked "
                  "mismatch %d, swap asymmetric %d, bad status %d, non-finite %d\n",
                  what, t.queries, t.unique, t.wrong_touching, t.not_global, t.mismatch, t.asymmetric, t.bad_status,
                  t.nonfinite);
    assert_int_equal(t.wrong_touching, 0);
    assert_int_equal(t.not_global, 0);
    assert_int_equal(t.mismatch, 0);
    assert_int_equal(t.asymmetric, 0);
    assert_int_equal(t.bad_status, 0);
    assert_int_equal(t.nonfinite, 0);
}

/* The common path's shapes (a/b <= 3, K <= 0.9), where the lock-step batch
   would otherwise run, and the whole range (K to 0.999, a/b to 10). */
static void test_deep_common_shapes(void **state) {
    (void)state;
    run_suite("deep, a/b <= 3, K <= 0.9", 777, 240, 0.9, 3.0);
}

static void test_deep_all_shapes(void **state) {
    (void)state;
    run_suite("deep, a/b <= 10, K <= 0.999", 12345, 360, 0.999, 10.0);
}

/* Every verdict of one order of a pair, at every level: egg_touching, the
   contact query (Newton and CHECKED), the batch at the three levels.
   Returns how many said otherwise than `touching`. */
static int verdicts_against(const egg_shape *s1, const egg_pose *q1, const egg_shape *s2, const egg_pose *q2,
                            int touching) {
    egg_shape shapes[2];
    egg_pose poses[2];
    const int shape_of[2] = {0, 1};
    const egg_pair pair = {0, 1};
    egg_options checked = options_with(EGG_SOLVER_CHECKED);
    egg_contact c;
    int t = -1, wrong = 0, level, count = -1, st;
    shapes[0] = *s1;
    shapes[1] = *s2;
    poses[0] = *q1;
    poses[1] = *q2;
    assert_int_equal(egg_touching(s1, q1, s2, q2, NULL, &t), EGG_OK);
    wrong += t != touching;
    assert_int_equal(egg_contact_query(s1, q1, s2, q2, NULL, &c), EGG_OK);
    wrong += c.touching != touching;
    st = egg_contact_query(s1, q1, s2, q2, &checked, &c);
    wrong += c.touching != touching || st == EGG_EMISMATCH;
    for (level = EGG_LEVEL_TOUCHING; level <= EGG_LEVEL_DEPTH; ++level) {
        egg_batch_contacts(2, shapes, 2, shape_of, poses, &pair, 1, level, NULL, 1, NULL, NULL, 0, &count, NULL);
        wrong += count != touching;
    }
    return wrong;
}

/* Where the first search may miss (classify.hpp, kMissAspect): along a
   larger egg of a/b between 1.25 and 3, a smaller egg overlapping its flank
   or its blunt end covers a narrow range of the boundary parameter, and the
   cheap starts can both miss it.  The three pairs the issue found (their
   overlaps 0.56, 0.58 and 0.30 of the smaller b), then pairs of their class
   against the reference's verdict, in both orders. */
static void test_first_search_misses(void **state) {
    static const double known[3][12] = {
        {251.01237332797288, 701.7845361942766, 0.88088398032351234, 442.790737166854, -164.73781400119054,
         -1.0623203123813552, 251.4361744354166, 372.1766897748505, 0.15569098270652193, 663.06442125517071,
         289.58061669934983, -7.9773545255976313},
        {0.65600356776982505, 1.4634050903988145, 0.85066326278265814, 1.3907529640368208, -1.7541819070066149,
         3.1513174044039527, 0.41150001768404815, 0.5433716250837366, 0.52628707279208875, 2.1140346729850767,
         -0.33902730704102763, 4.9407355005030018},
        {0.01236693146526947, 0.012707916215518813, 0.83085197685179835, 0.045227072209905864,
         0.0089153489241731096, 9.9100158627711981, 0.035430812509602845, 0.057086023761692369,
         0.89445979068350667, -0.0037145748311720934, -0.016498961856467546, 4.4384806760098172}};
    test_rng r = {2026};
    int i, wrong = 0, touching = 0, n = 0;
    (void)state;
    for (i = 0; i < 3; ++i) {
        egg_shape s1, s2;
        const egg_pose q1 = {known[i][3], known[i][4], known[i][5]}, q2 = {known[i][9], known[i][10], known[i][11]};
        assert_int_equal(egg_shape_init(&s1, known[i][0], known[i][1], known[i][2]), EGG_OK);
        assert_int_equal(egg_shape_init(&s2, known[i][6], known[i][7], known[i][8]), EGG_OK);
        assert_int_equal(verdicts_against(&s1, &q1, &s2, &q2, 1), 0);
        assert_int_equal(verdicts_against(&s2, &q2, &s1, &q1, 1), 0);
    }
    for (i = 0; i < 1500; ++i) {
        /* egg 1 of unit size, a/b 1.3 to 3 (half of them wider than long);
           egg 2 0.15 to 0.8 of its size, its centre anywhere near egg 1 */
        const double ab = rng_range(&r, 1.3, 3.0), f = rng_range(&r, 0.15, 0.8), ab2 = rng_range(&r, 1.0, 3.0);
        const double K1 = rng_range(&r, 0.0, 0.9), K2 = rng_range(&r, 0.0, 0.95), wide = rng_uniform(&r) < 0.5;
        egg_shape s1, s2;
        egg_pose q1 = {0.0, 0.0, 0.0}, q2;
        ref_egg e1, e2;
        ref_contact ref;
        double lx, ly;
        assert_int_equal(egg_shape_init(&s1, wide ? 1.0 / sqrt(ab) : sqrt(ab), wide ? sqrt(ab) : 1.0 / sqrt(ab), K1),
                         EGG_OK);
        assert_int_equal(egg_shape_init(&s2, f * sqrt(ab2), f / sqrt(ab2), K2), EGG_OK);
        q1.theta = rng_range(&r, -3.2, 3.2);
        lx = rng_range(&r, -1.6, 1.6) * s1.a - s1.xc;
        ly = rng_range(&r, -1.6, 1.6) * s1.b;
        q2.x = cos(q1.theta) * lx - sin(q1.theta) * ly;
        q2.y = sin(q1.theta) * lx + cos(q1.theta) * ly;
        q2.theta = rng_range(&r, -3.2, 3.2);
        ref_make(&e1, s1.a, s1.b, s1.K, q1.x, q1.y, q1.theta);
        ref_make(&e2, s2.a, s2.b, s2.K, q2.x, q2.y, q2.theta);
        ref_gp(&e1, &e2, &ref);
        ++n;
        touching += ref.touching;
        wrong += verdicts_against(&s1, &q1, &s2, &q2, ref.touching) + verdicts_against(&s2, &q2, &s1, &q1, ref.touching);
    }
    print_message("first search misses: %d pairs of the class (%d touching), %d verdicts of 14 each wrong\n", n,
                  touching, wrong);
    assert_int_equal(wrong, 0);
}

/* Ties (README, "EGG_SOLVER_CHECKED at ties"): a small egg of high K inside
   a large one, where the minimum of its potential lies on its ghost line,
   which the large boundary crosses twice, so that Newton and GSL may pick
   different crossings with the same values.  CHECKED calls that no
   disagreement: EGG_OK and Newton's contact, to the bit.  Where the values
   differ, it must say EGG_EMISMATCH. */
static void test_checked_ties(void **state) {
    test_rng r = {99};
    const egg_options gsl = options_with(EGG_SOLVER_GSL), checked = options_with(EGG_SOLVER_CHECKED);
    int i, ties = 0, touching = 0;
    (void)state;
    for (i = 0; i < 600; ++i) {
        deep_pair p;
        egg_shape s1, s2;
        egg_contact n, g, k;
        int st;
        random_deep(&r, 2, 0.95, 3.0, &p);
        if (i % 2) p = swapped(&p);
        assert_int_equal(egg_shape_init(&s1, p.a1, p.b1, p.K1), EGG_OK);
        assert_int_equal(egg_shape_init(&s2, p.a2, p.b2, p.K2), EGG_OK);
        assert_int_equal(egg_contact_query(&s1, &p.q1, &s2, &p.q2, NULL, &n), EGG_OK);
        assert_int_equal(egg_contact_query(&s1, &p.q1, &s2, &p.q2, &gsl, &g), EGG_OK);
        st = egg_contact_query(&s1, &p.q1, &s2, &p.q2, &checked, &k);
        assert_true(n.touching && g.touching);
        ++touching;
        {
            const long double nf1 = potential_at(&s2, &p.q2, n.p1), nf2 = potential_at(&s1, &p.q1, n.p2);
            const long double gf1 = potential_at(&s2, &p.q2, g.p1), gf2 = potential_at(&s1, &p.q1, g.p2);
            const int same_values = fabsl(nf1 - gf1) <= 1e-9L * (1 + fabsl(nf1)) && fabsl(nf2 - gf2) <= 1e-9L * (1 + fabsl(nf2));
            const int overlaps_differ = fabs(n.overlap - g.overlap) > checked.check_tol * fmin(p.b1, p.b2);
            if (overlaps_differ && same_values) {
                ++ties;
                assert_int_equal(st, EGG_OK);
            }
            if (overlaps_differ && !same_values) assert_int_equal(st, EGG_EMISMATCH);
            if (st == EGG_OK) {
                k.iterations = n.iterations;  /* (CHECKED counts both solvers' evaluations) */
                assert_memory_equal(&k, &n, sizeof k);
            }
        }
    }
    print_message("checked ties: %d small eggs inside large ones, %d ties (equal minima, other points)\n", touching,
                  ties);
    assert_true(ties > 0);
}

/* The batch gives every deep pair the pair query's bits. */
static void test_deep_batch(void **state) {
    enum { N = 240 };
    egg_shape shapes[2 * N];
    egg_pose poses[2 * N];
    int shape_of[2 * N], which[N], count = 0, i;
    egg_pair pairs[N];
    egg_contact contacts[N];
    test_rng r = {4711};
    (void)state;
    for (i = 0; i < N; ++i) {
        deep_pair p;
        random_deep(&r, i % 3, 0.9, 3.0, &p);
        {
            const double shape1[3] = {p.a1, p.b1, p.K1}, shape2[3] = {p.a2, p.b2, p.K2};
            scene_pair(i, shape1, &p.q1, shape2, &p.q2, shapes, poses, shape_of, pairs);
        }
    }
    assert_int_equal(egg_batch_contacts(2 * N, shapes, 2 * N, shape_of, poses, pairs, N, EGG_LEVEL_CONTACT, NULL, 1,
                                        which, contacts, N, &count, NULL),
                     EGG_OK);
    for (i = 0; i < count; ++i) {
        egg_contact c;
        const egg_pair *p = &pairs[which[i]];
        egg_contact_query(&shapes[p->i], &poses[p->i], &shapes[p->j], &poses[p->j], NULL, &c);
        assert_memory_equal(&c, &contacts[i], sizeof c);
    }
    print_message("deep batch: %d of %d pairs touching, each as the pair query to the bit\n", count, N);
    assert_true(count > N / 2);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_known_pairs),
        cmocka_unit_test(test_deep_common_shapes),
        cmocka_unit_test(test_deep_all_shapes),
        cmocka_unit_test(test_deep_batch),
        cmocka_unit_test(test_first_search_misses),
        cmocka_unit_test(test_checked_ties),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
