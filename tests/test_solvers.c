/* The solvers: GSL against the reference, EGG_SOLVER_CHECKED agreement and
 * mismatch, ENOCONV, GSL's error handler left alone, and threads. */
#include "common.h"

#include <gsl/gsl_errno.h>
#include <pthread.h>

static void test_gsl_against_reference(void **state) {
    test_rng r = {31};
    accuracy acc;
    egg_options o;
    int i;
    (void)state;
    memset(&acc, 0, sizeof acc);
    egg_options_default(&o);
    o.solver = EGG_SOLVER_GSL;
    for (i = 0; i < 450; ++i) {
        test_pair p;
        random_pair(&r, i % 3, &PAIRS_DEFAULT, &p);
        check_against_reference(&p, &o, &acc);
    }
    assert_accuracy(&acc, "GSL solver");
}

/* On the random set the two solvers agree within check_tol (1e-6 min(b)). */
static void test_checked_agrees(void **state) {
    test_rng r = {32};
    egg_options o;
    int i, n_touch = 0;
    double worst = 0;
    (void)state;
    egg_options_default(&o);
    o.solver = EGG_SOLVER_CHECKED;
    for (i = 0; i < 2100; ++i) {
        test_pair p;
        egg_shape s1, s2;
        egg_contact c, cn;
        random_pair(&r, i % 3, &PAIRS_DEFAULT, &p);
        make_shapes(&p, &s1, &s2);
        assert_int_equal(egg_contact_query(&s1, &p.q1, &s2, &p.q2, &o, &c), EGG_OK);
        assert_int_equal(c.status, EGG_OK);
        assert_int_equal(egg_contact_query(&s1, &p.q1, &s2, &p.q2, NULL, &cn), EGG_OK);
        /* the checked result is the Newton result */
        assert_int_equal(c.touching, cn.touching);
        assert_true(c.overlap == cn.overlap && c.point[0] == cn.point[0] && c.normal[1] == cn.normal[1]);
        assert_true(c.iterations > cn.iterations);
        n_touch += c.touching;
        if (c.touching) {
            egg_options g = o;
            egg_contact cg;
            g.solver = EGG_SOLVER_GSL;
            assert_int_equal(egg_contact_query(&s1, &p.q1, &s2, &p.q2, &g, &cg), EGG_OK);
            worst = fmax(worst, fabs(cg.overlap - c.overlap) / fmin(p.b1, p.b2));
        }
    }
    print_message("checked: %d touching pairs, largest Newton-GSL overlap difference %.3g min(b)\n", n_touch, worst);
    assert_true(n_touch > 1000);
}

/* check_tol = 0 demands bitwise-equal overlaps: the rounding of two
   different solvers must then show up as EGG_EMISMATCH somewhere. */
static void test_checked_mismatch(void **state) {
    test_rng r = {33};
    egg_options o;
    int i, mismatches = 0;
    (void)state;
    egg_options_default(&o);
    o.solver = EGG_SOLVER_CHECKED;
    o.check_tol = 0.0;
    for (i = 0; i < 60; ++i) {
        test_pair p;
        egg_shape s1, s2;
        egg_contact c;
        int st;
        random_pair(&r, i % 2, &PAIRS_DEFAULT, &p);
        make_shapes(&p, &s1, &s2);
        st = egg_contact_query(&s1, &p.q1, &s2, &p.q2, &o, &c);
        assert_true(st == EGG_OK || st == EGG_EMISMATCH);
        assert_int_equal(c.status, st);
        assert_true(all_finite(&c) && c.touching);
        mismatches += st == EGG_EMISMATCH;
    }
    assert_true(mismatches > 0);
    assert_non_null(strstr(egg_strerror(EGG_EMISMATCH), "disagree"));
}

/* max_iter = 1 stops the search early: EGG_ENOCONV with a finite estimate. */
static void test_no_convergence(void **state) {
    egg_shape s1, s2;
    egg_pose q1 = {0, 0, 0.3}, q2 = {1.7, 0.4, 2.0};
    egg_options o;
    egg_contact c;
    (void)state;
    assert_int_equal(egg_shape_init(&s1, 1.2, 0.7, 0.6), EGG_OK);
    assert_int_equal(egg_shape_init(&s2, 1.0, 0.5, 0.3), EGG_OK);
    egg_options_default(&o);
    o.max_iter = 1;
    o.tol = 1e-15;
    assert_int_equal(egg_contact_query(&s1, &q1, &s2, &q2, &o, &c), EGG_ENOCONV);
    assert_int_equal(c.status, EGG_ENOCONV);
    assert_true(all_finite(&c));
    egg_options_default(&o);
    assert_int_equal(egg_contact_query(&s1, &q1, &s2, &q2, &o, &c), EGG_OK);
    assert_int_equal(c.touching, 1);
}

/* Tighter tolerances cost more iterations, and all of them are accurate. */
static void test_tolerances(void **state) {
    egg_shape s1, s2;
    egg_pose q1 = {0, 0, 0.3}, q2 = {1.6, 0.4, 2.0};
    egg_options o;
    egg_contact loose, tight;
    (void)state;
    assert_int_equal(egg_shape_init(&s1, 1.2, 0.7, 0.6), EGG_OK);
    assert_int_equal(egg_shape_init(&s2, 1.0, 0.5, 0.3), EGG_OK);
    egg_options_default(&o);
    o.tol = 1e-3;
    assert_int_equal(egg_contact_query(&s1, &q1, &s2, &q2, &o, &loose), EGG_OK);
    o.tol = 1e-13;
    assert_int_equal(egg_contact_query(&s1, &q1, &s2, &q2, &o, &tight), EGG_OK);
    assert_true(loose.touching && tight.touching);
    assert_true(tight.iterations > loose.iterations);
    assert_true(fabs(loose.overlap - tight.overlap) < 1e-4);
}

static int handler_calls;
static void counting_handler(const char *reason, const char *file, int line, int gsl_errno) {
    (void)reason;
    (void)file;
    (void)line;
    (void)gsl_errno;
    handler_calls++;
}

/* GSL's error handler is process global: the library never calls it and
   never changes it, also on extreme and bad input. */
static void test_gsl_error_handler_untouched(void **state) {
    gsl_error_handler_t *previous = gsl_set_error_handler(&counting_handler);
    egg_options o;
    test_rng r = {34};
    int i;
    (void)state;
    handler_calls = 0;
    egg_options_default(&o);
    o.solver = EGG_SOLVER_CHECKED;
    for (i = 0; i < 300; ++i) {
        pair_space sp = {0.0, 0.9999, 20.0, 1.0, 0.0};
        test_pair p;
        egg_shape s1, s2;
        egg_contact c;
        double org[2] = {0, 0}, n[2] = {0, 1};
        sp.scale = i % 2 ? 1e-6 : 1e3;
        random_pair(&r, i % 3, &sp, &p);
        make_shapes(&p, &s1, &s2);
        egg_contact_query(&s1, &p.q1, &s2, &p.q2, &o, &c);
        egg_wall_query(&s1, &p.q1, org, n, &o, &c);
        egg_contact_query(&s1, NULL, &s2, &p.q2, &o, &c);
    }
    assert_int_equal(handler_calls, 0);
    assert_ptr_equal(gsl_set_error_handler(previous), &counting_handler);
}

/* Many threads at once, with every solver: the same answers as one thread. */
#define N_THREADS 4
#define N_PER_THREAD 200
typedef struct thread_job {
    const test_pair *pairs;
    egg_contact *out;
    int solver;
} thread_job;

static void *run_job(void *arg) {
    thread_job *job = (thread_job *)arg;
    egg_options o;
    int i;
    egg_options_default(&o);
    o.solver = job->solver;
    for (i = 0; i < N_PER_THREAD; ++i) {
        egg_shape s1, s2;
        egg_shape_init(&s1, job->pairs[i].a1, job->pairs[i].b1, job->pairs[i].K1);
        egg_shape_init(&s2, job->pairs[i].a2, job->pairs[i].b2, job->pairs[i].K2);
        egg_contact_query(&s1, &job->pairs[i].q1, &s2, &job->pairs[i].q2, &o, &job->out[i]);
    }
    return NULL;
}

static void test_threads(void **state) {
    static test_pair pairs[N_PER_THREAD];
    static egg_contact serial[N_PER_THREAD], parallel[N_THREADS][N_PER_THREAD];
    test_rng r = {35};
    pthread_t th[N_THREADS];
    thread_job jobs[N_THREADS];
    int i, k, solver;
    (void)state;
    for (i = 0; i < N_PER_THREAD; ++i) random_pair(&r, i % 3, &PAIRS_DEFAULT, &pairs[i]);
    for (solver = EGG_SOLVER_NEWTON; solver <= EGG_SOLVER_CHECKED; ++solver) {
        thread_job one = {pairs, serial, solver};
        run_job(&one);
        for (k = 0; k < N_THREADS; ++k) {
            jobs[k].pairs = pairs;
            jobs[k].out = parallel[k];
            jobs[k].solver = solver;
            assert_int_equal(pthread_create(&th[k], NULL, run_job, &jobs[k]), 0);
        }
        for (k = 0; k < N_THREADS; ++k) assert_int_equal(pthread_join(th[k], NULL), 0);
        for (k = 0; k < N_THREADS; ++k)
            assert_int_equal(memcmp(serial, parallel[k], sizeof serial), 0);
    }
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_gsl_against_reference),
        cmocka_unit_test(test_checked_agrees),
        cmocka_unit_test(test_checked_mismatch),
        cmocka_unit_test(test_no_convergence),
        cmocka_unit_test(test_tolerances),
        cmocka_unit_test(test_gsl_error_handler_untouched),
        cmocka_unit_test(test_threads),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
