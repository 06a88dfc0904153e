/* egg_bench: cost per query of every public call, side by side in one run.
 *
 *   egg_bench [--quick]
 *   egg_bench --count CALL SHAPE REGIME   (one pass of one call, for callgrind;
 *        CALL: precheck touching contact wall, SHAPE: 0-3, REGIME: 0-3 as below;
 *        bench/count-instructions runs it under valgrind)
 *
 * Fixed-seed pairs of one shape each (circle, ellipse a/b = 2, eggs) in the
 * regimes far apart, near miss, light and moderate overlap; each call timed
 * over all pairs, the median of 7 repetitions reported in ns per query, and
 * as a ratio to the egg full query (Newton, default options) of the same
 * shape and regime.  For repeatable figures, count instructions instead:
 *   valgrind --tool=callgrind --toggle-collect=egg_contact_query egg_bench --quick
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "eggcontact.h"
#include "pairs.h"

#define MAX_PAIRS 2000
#define REPS 7

typedef struct workload {
    egg_shape s;
    egg_pose q1[MAX_PAIRS], q2[MAX_PAIRS];
    int n;
} workload;

static double now_ns(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e9 + ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* regime: 0 light, 1 moderate, 2 near miss, 3 far apart */
static void make_workload(workload *w, double a, double b, double K, int regime, int n, unsigned long long seed) {
    test_rng r;
    int i;
    r.s = seed;
    egg_shape_init(&w->s, a, b, K);
    w->n = n;
    for (i = 0; i < n; ++i) {
        double phi = rng_range(&r, 0.0, 6.283185307179586), d, delta, bmin = b < a ? b : a;
        egg_pose p = {0.0, 0.0, 0.0}, q = {0.0, 0.0, 0.0};
        p.theta = rng_range(&r, -3.2, 3.2);
        q.theta = rng_range(&r, -3.2, 3.2);
        d = contact_distance(&w->s, &p, &w->s, q, cos(phi), sin(phi));
        if (regime == 0) delta = -bmin * pow(10.0, rng_range(&r, -6.0, -2.0));
        else if (regime == 1) delta = -bmin * pow(10.0, rng_range(&r, -2.0, log10(0.2)));
        else if (regime == 2) delta = bmin * pow(10.0, rng_range(&r, -6.0, -1.0));
        else delta = 2.0 * w->s.rbound;
        q.x = (d + delta) * cos(phi);
        q.y = (d + delta) * sin(phi);
        w->q1[i] = p;
        w->q2[i] = q;
    }
}

enum { CALL_PRECHECK, CALL_TOUCHING, CALL_CONTACT, CALL_WALL };

static volatile double sink; /* results are consumed: the work cannot be dropped */

static double time_call(const workload *w, int call, const egg_options *opt, double *iters) {
    double t[REPS], acc = 0;
    long it = 0;
    int rep, i;
    const double origin[2] = {0.0, -0.5}, normal[2] = {0.0, 1.0};
    for (rep = 0; rep < REPS; ++rep) {
        double t0 = now_ns();
        it = 0;
        for (i = 0; i < w->n; ++i) {
            egg_contact c;
            int touching = 0;
            switch (call) {
            case CALL_PRECHECK: acc += egg_precheck(&w->s, &w->q1[i], &w->s, &w->q2[i]); break;
            case CALL_TOUCHING: egg_touching(&w->s, &w->q1[i], &w->s, &w->q2[i], opt, &touching); acc += touching; break;
            case CALL_CONTACT:
                egg_contact_query(&w->s, &w->q1[i], &w->s, &w->q2[i], opt, &c);
                acc += c.overlap;
                it += c.iterations;
                break;
            default:
                egg_wall_query(&w->s, &w->q1[i], origin, normal, opt, &c);
                acc += c.overlap;
                it += c.iterations;
                break;
            }
        }
        t[rep] = (now_ns() - t0) / w->n;
    }
    sink = acc;
    if (iters) *iters = (double)it / w->n;
    qsort(t, REPS, sizeof t[0], cmp_double);
    return t[REPS / 2];
}

static const struct { const char *name; double a, b, K; } shapes[] = {
    {"circle", 1.0, 1.0, 0.0},
    {"ellipse a/b=2", 1.41421356, 0.70710678, 0.0},
    {"egg a/b=2 K=0.6", 1.41421356, 0.70710678, 0.6},
    {"egg a/b=3 K=0.9", 1.73205081, 0.57735027, 0.9},
};

/* The calls that --count makes, each behind a function of its own (external,
   so that its name stays), so that callgrind counts them and not the set-up
   (which calls egg_touching too). */
int measured_precheck(const workload *w, int i);
int measured_touching(const workload *w, int i, int *t);
int measured_contact(const workload *w, int i, egg_contact *c);
int measured_wall(const workload *w, int i, const double o[2], const double n[2], egg_contact *c);
__attribute__((noinline)) int measured_precheck(const workload *w, int i) {
    return egg_precheck(&w->s, &w->q1[i], &w->s, &w->q2[i]);
}
__attribute__((noinline)) int measured_touching(const workload *w, int i, int *t) {
    return egg_touching(&w->s, &w->q1[i], &w->s, &w->q2[i], NULL, t);
}
__attribute__((noinline)) int measured_contact(const workload *w, int i, egg_contact *c) {
    return egg_contact_query(&w->s, &w->q1[i], &w->s, &w->q2[i], NULL, c);
}
__attribute__((noinline)) int measured_wall(const workload *w, int i, const double o[2], const double n[2],
                                                   egg_contact *c) {
    return egg_wall_query(&w->s, &w->q1[i], o, n, NULL, c);
}

/* One pass of one call over the pairs: what callgrind counts. */
static int count_mode(const char *call, int shape, int regime) {
    static workload w;
    const double origin[2] = {0.0, -0.5}, normal[2] = {0.0, 1.0};
    double acc = 0;
    int i;
    make_workload(&w, shapes[shape].a, shapes[shape].b, shapes[shape].K, regime, 1000, 1000 + shape * 10 + regime);
    for (i = 0; i < w.n; ++i) {
        egg_contact c;
        int t = 0;
        if (strcmp(call, "precheck") == 0) acc += measured_precheck(&w, i);
        else if (strcmp(call, "touching") == 0) { measured_touching(&w, i, &t); acc += t; }
        else if (strcmp(call, "contact") == 0) { measured_contact(&w, i, &c); acc += c.overlap; }
        else { measured_wall(&w, i, origin, normal, &c); acc += c.overlap; }
    }
    sink = acc;
    printf("%d\n", w.n);
    return 0;
}

int main(int argc, char **argv) {
    static workload w;
    const int quick = argc > 1 && strcmp(argv[1], "--quick") == 0;
    if (argc == 5 && strcmp(argv[1], "--count") == 0) return count_mode(argv[2], atoi(argv[3]), atoi(argv[4]));
    const int n = quick ? 100 : MAX_PAIRS;
    const char *regimes[] = {"light", "moderate", "near miss", "far apart"};
    size_t s;
    int reg;
    egg_options newton, gsl, checked;
    egg_options_default(&newton);
    gsl = newton;
    gsl.solver = EGG_SOLVER_GSL;
    checked = newton;
    checked.solver = EGG_SOLVER_CHECKED;

    printf("eggcontact %s benchmark%s: %d pairs per row, median of %d runs, ns per query\n", egg_version_string(),
           quick ? " (quick)" : "", n, REPS);
    printf("(ratios: to the full Newton query of the same row; times on a shared machine are noisy,\n"
           " callgrind instruction counts are the repeatable measure)\n\n");
    printf("%-17s %-10s %9s %9s %9s %9s %9s %9s %8s %8s\n", "shape", "regime", "precheck", "touching", "contact",
           "iters", "GSL", "checked", "touch/c", "GSL/c");
    for (s = 0; s < sizeof shapes / sizeof shapes[0]; ++s) {
        for (reg = 0; reg < 4; ++reg) {
            double tp, tt, tc, tg, tk, it;
            make_workload(&w, shapes[s].a, shapes[s].b, shapes[s].K, reg, n, 1000 + s * 10 + reg);
            tp = time_call(&w, CALL_PRECHECK, NULL, NULL);
            tt = time_call(&w, CALL_TOUCHING, &newton, NULL);
            tc = time_call(&w, CALL_CONTACT, &newton, &it);
            tg = time_call(&w, CALL_CONTACT, &gsl, NULL);
            tk = time_call(&w, CALL_CONTACT, &checked, NULL);
            printf("%-17s %-10s %9.1f %9.1f %9.1f %9.2f %9.1f %9.1f %8.2f %8.1f\n", shapes[s].name, regimes[reg], tp,
                   tt, tc, it, tg, tk, tt / tc, tg / tc);
        }
    }
    printf("\nwall query (egg a/b=2 K=0.6 resting on y = -0.5):\n");
    {
        double tw, it;
        make_workload(&w, 1.41421356, 0.70710678, 0.6, 3, n, 77);
        tw = time_call(&w, CALL_WALL, &newton, &it);
        printf("  %.1f ns per query, %.2f iterations\n", tw, it);
    }
    return 0;
}
