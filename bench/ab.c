/* A/B of two builds of the library on the same random pairs: the check
 * behind a speed change that may move bits.  Each build is loaded with
 * dlopen (RTLD_DEEPBIND: each resolves its own symbols) and makes its own
 * shapes; the pairs come from tests/pairs.h (light, moderate and near miss
 * in turn), the moderate ones moved up to DEEP times the smaller b further
 * in.  Verdicts and statuses must agree; an overlap (GP) or depth that
 * differs by more than THRESHOLD of the smaller b is measured against the
 * long-double reference, and counted as worse when B's error is above
 * twice A's (plus 1e-12).
 *   egg_ab [--depth] A.so B.so PAIRS SEED KMIN KMAX ABMAX [DEEP [THRESHOLD]]
 * Exit status 1 when a verdict or status differs or B is worse anywhere. */
#include <dlfcn.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "eggcontact.h"
#include "pairs.h"
#include "reference.h"

typedef int (*init_fn)(egg_shape *, double, double, double);
typedef int (*query_fn)(const egg_shape *, const egg_pose *, const egg_shape *, const egg_pose *,
                        const egg_options *, egg_contact *);

typedef struct build {
    init_fn init;
    query_fn query;
} build;

static int load(const char *path, int depth, build *b) {
    void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL | RTLD_DEEPBIND);
    if (!h) {
        fprintf(stderr, "egg_ab: %s\n", dlerror());
        return 0;
    }
    b->init = (init_fn)dlsym(h, "egg_shape_init");
    b->query = (query_fn)dlsym(h, depth ? "egg_penetration_query" : "egg_contact_query");
    return b->init && b->query;
}

/* The reference's overlap (GP) or depth of the pair. */
static double reference(const test_pair *p, int depth) {
    ref_egg e1, e2;
    ref_make(&e1, p->a1, p->b1, p->K1, p->q1.x, p->q1.y, p->q1.theta);
    ref_make(&e2, p->a2, p->b2, p->K2, p->q2.x, p->q2.y, p->q2.theta);
    if (depth) {
        long double n[2], p1[2], p2[2];
        return (double)ref_mtd(&e1, &e2, n, p1, p2);
    } else {
        ref_contact c;
        ref_gp(&e1, &e2, &c);
        return (double)c.overlap;
    }
}

int main(int argc, char **argv) {
    const int depth = argc > 1 && strcmp(argv[1], "--depth") == 0;
    build A, B;
    test_rng r;
    pair_space sp;
    long verdicts = 0, statuses = 0, differ = 0, worse = 0, touching = 0;
    double largest = 0.0, worst_a = 0.0, worst_b = 0.0, deep, threshold;
    int n, i;
    argv += depth;
    argc -= depth;
    if (argc < 8 || argc > 10) {
        fprintf(stderr, "usage: egg_ab [--depth] A.so B.so PAIRS SEED KMIN KMAX ABMAX [DEEP [THRESHOLD]]\n");
        return 2;
    }
    if (!load(argv[1], depth, &A) || !load(argv[2], depth, &B)) return 2;
    n = atoi(argv[3]);
    r.s = strtoull(argv[4], NULL, 10) * 2654435761ULL + 1;
    sp.kmin = atof(argv[5]);
    sp.kmax = atof(argv[6]);
    sp.abmax = atof(argv[7]);
    sp.scale = 1.0;
    sp.offset = 0.0;
    deep = argc > 8 ? atof(argv[8]) : 0.0;
    threshold = argc > 9 ? atof(argv[9]) : 1e-10;
    for (i = 0; i < n; ++i) {
        test_pair p;
        egg_shape a1, a2, b1, b2;
        egg_contact ca, cb;
        double size, d;
        int sa, sb;
        random_pair(&r, i % 3, &sp, &p);
        size = p.b1 < p.b2 ? p.b1 : p.b2;
        if (p.regime == PAIR_MODERATE && deep > 0.0) {
            const double dx = p.q2.x - p.q1.x, dy = p.q2.y - p.q1.y, L = sqrt(dx * dx + dy * dy);
            const double extra = size * deep * rng_uniform(&r);
            p.q2.x -= extra * dx / L;
            p.q2.y -= extra * dy / L;
        }
        A.init(&a1, p.a1, p.b1, p.K1);
        A.init(&a2, p.a2, p.b2, p.K2);
        B.init(&b1, p.a1, p.b1, p.K1);
        B.init(&b2, p.a2, p.b2, p.K2);
        sa = A.query(&a1, &p.q1, &a2, &p.q2, NULL, &ca);
        sb = B.query(&b1, &p.q1, &b2, &p.q2, NULL, &cb);
        statuses += sa != sb;
        touching += cb.touching;
        if (ca.touching != cb.touching) {
            ++verdicts;
            fprintf(stderr, "pair %d: touching %d / %d, overlap %.17g / %.17g\n", i, ca.touching, cb.touching,
                    ca.overlap, cb.overlap);
            continue;
        }
        if (!ca.touching) continue;
        d = fabs(ca.overlap - cb.overlap) / size;
        if (d > largest) largest = d;
        if (d > threshold) {
            const double ref = reference(&p, depth);
            const double ea = fabs(ca.overlap - ref) / size, eb = fabs(cb.overlap - ref) / size;
            ++differ;
            if (ea > worst_a) worst_a = ea;
            if (eb > worst_b) worst_b = eb;
            if (eb > 2.0 * ea + 1e-12) {
                ++worse;
                fprintf(stderr, "pair %d (K %g %g, a/b %g %g): A %.17g, B %.17g, reference %.17g\n", i, p.K1, p.K2,
                        p.a1 / p.b1, p.a2 / p.b2, ca.overlap, cb.overlap, ref);
            }
        }
    }
    printf("%d pairs, %ld touching: verdicts differ %ld, statuses %ld; %s differs by more than %g of b in %ld "
           "(B worse in %ld); largest difference %.3g; worst against the reference A %.3g, B %.3g\n",
           n, touching, verdicts, statuses, depth ? "depth" : "overlap", threshold, differ, worse, largest, worst_a,
           worst_b);
    return verdicts || statuses || worse;
}
