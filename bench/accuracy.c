/* Accuracy sweep: random pairs of a chosen shape space against the
 * long-double reference (tests/reference.c), for measuring a change of the
 * search beside its cost: the GP contact (verdict, overlap, points) or the
 * true depth (verdict, depth).  Egg 1 has K in [K1MIN, K1MAX], egg 2 in
 * [K2MIN, K2MAX], both a/b in [1, ABMAX], sizes within a factor 2; light,
 * moderate overlaps and near misses in turn, either order.
 *   egg_accuracy [--depth] PAIRS SEED K1MIN K1MAX K2MIN K2MAX ABMAX
 * Errors are given as fractions of the README's bounds: overlap or depth
 * 1e-9 min(b) + 1e-6 overlap, points 1e-9 max(a).  Exit status 1 when a
 * verdict differs or an error passes its bound. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "eggcontact.h"
#include "pairs.h"
#include "reference.h"

int main(int argc, char **argv) {
    int depth = argc > 1 && strcmp(argv[1], "--depth") == 0, i, n, touching = 0, wrong = 0, bad = 0;
    double worst_overlap = 0.0, worst_point = 0.0;
    test_rng r;
    pair_space sp1 = {0.0, 0.0, 1.0, 1.0, 0.0}, sp2;
    argv += depth;
    argc -= depth;
    if (argc != 8) {
        fprintf(stderr, "usage: egg_accuracy [--depth] PAIRS SEED K1MIN K1MAX K2MIN K2MAX ABMAX\n");
        return 2;
    }
    n = atoi(argv[1]);
    r.s = strtoull(argv[2], 0, 10) * 2654435761ULL + 3;
    sp1.kmin = atof(argv[3]);
    sp1.kmax = atof(argv[4]);
    sp1.abmax = atof(argv[7]);
    sp2 = sp1;
    sp2.kmin = atof(argv[5]);
    sp2.kmax = atof(argv[6]);
    for (i = 0; i < n; ++i) {
        test_pair p;
        egg_shape s1, s2;
        egg_contact c;
        ref_egg e1, e2;
        int st, ref_touching;
        double bmin, amax, ref_overlap, eo, ep = 0.0;
        long double rn[2], rp1[2], rp2[2];
        random_pair_of(&r, i % 3, &sp1, &sp2, &p);
        egg_shape_init(&s1, p.a1, p.b1, p.K1);
        egg_shape_init(&s2, p.a2, p.b2, p.K2);
        bmin = fmin(p.b1, p.b2);
        if (i % 2) {
            test_pair t = p;
            egg_shape u = s1;
            p.a1 = t.a2; p.b1 = t.b2; p.K1 = t.K2; p.q1 = t.q2;
            p.a2 = t.a1; p.b2 = t.b1; p.K2 = t.K1; p.q2 = t.q1;
            s1 = s2;
            s2 = u;
        }
        amax = fmax(p.a1, p.a2);
        ref_make(&e1, p.a1, p.b1, p.K1, p.q1.x, p.q1.y, p.q1.theta);
        ref_make(&e2, p.a2, p.b2, p.K2, p.q2.x, p.q2.y, p.q2.theta);
        if (depth) {
            long double mtd = ref_mtd(&e1, &e2, rn, rp1, rp2);
            st = egg_penetration_query(&s1, &p.q1, &s2, &p.q2, NULL, &c);
            ref_touching = mtd > 0.0L;
            ref_overlap = ref_touching ? (double)mtd : 0.0;
        } else {
            ref_contact rc;
            ref_gp(&e1, &e2, &rc);
            st = egg_contact_query(&s1, &p.q1, &s2, &p.q2, NULL, &c);
            ref_touching = rc.touching;
            ref_overlap = rc.touching ? (double)rc.overlap : 0.0;
            if (rc.touching && c.touching)
                ep = fmax(hypot(c.p1[0] - (double)rc.p1[0], c.p1[1] - (double)rc.p1[1]),
                          hypot(c.p2[0] - (double)rc.p2[0], c.p2[1] - (double)rc.p2[1])) / (1e-9 * amax);
        }
        if (st != EGG_OK) bad++;
        if (c.touching != ref_touching) {
            wrong++;
            printf("verdict differs: lib %d ref %d, delta %g; egg 1 a b K %.17g %.17g %.17g pose %.17g %.17g %.17g; "
                   "egg 2 %.17g %.17g %.17g pose %.17g %.17g %.17g\n",
                   c.touching, ref_touching, p.delta, p.a1, p.b1, p.K1, p.q1.x, p.q1.y, p.q1.theta, p.a2, p.b2, p.K2,
                   p.q2.x, p.q2.y, p.q2.theta);
            continue;
        }
        if (!c.touching) continue;
        touching++;
        eo = fabs(c.overlap - ref_overlap) / (1e-9 * bmin + 1e-6 * ref_overlap);
        worst_overlap = fmax(worst_overlap, eo);
        worst_point = fmax(worst_point, ep);
    }
    printf("%d pairs, %d touching, %d verdicts differ, %d bad status; worst %s error %.3g, worst point error %.3g "
           "(of the bounds)\n",
           n, touching, wrong, bad, depth ? "depth" : "overlap", worst_overlap, worst_point);
    return wrong || bad || worst_overlap > 1.0 || worst_point > 1.0;
}
