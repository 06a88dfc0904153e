/* Mixed high-K pairs: an egg of K in [0.92, 0.999] against one of K <= 0.9
 * (a/b 1 to 3 each, sizes within a factor 2, overlaps 1e-5 to 0.2 of the
 * smaller b, either order), the pairs of a scene of several shapes where
 * one is near full asymmetry.  With --check, each GP contact against the
 * long-double reference (verdict and overlap, the bound 1e-9 b + 1e-6
 * overlap); under callgrind (bench/count-instructions), the instructions
 * of egg_contact_query per pair.
 *   egg_mixed_high_k [PAIRS [--check]] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "eggcontact.h"
#include "pairs.h"
#include "reference.h"
int measured_mixed(const egg_shape *s1, const egg_pose *q1, const egg_shape *s2, const egg_pose *q2, egg_contact *c);
__attribute__((noinline)) int measured_mixed(const egg_shape *s1, const egg_pose *q1, const egg_shape *s2, const egg_pose *q2, egg_contact *c) {
    return egg_contact_query(s1, q1, s2, q2, NULL, c);
}
int main(int argc, char **argv) {
    test_rng r = {99};
    int i, n = argc > 1 ? atoi(argv[1]) : 1000, touching = 0, verdict_bad = 0, check = argc > 2;
    double worst = 0;
    for (i = 0; i < n; ++i) {
        egg_shape s1, s2;
        egg_pose q1 = {0, 0, 0}, q2 = {0, 0, 0};
        egg_contact c;
        double ab1 = rng_range(&r, 1, 3), ab2 = rng_range(&r, 1, 3), K1 = rng_range(&r, 0.92, 0.999), K2 = rng_range(&r, 0, 0.9);
        double sz2 = rng_range(&r, 0.5, 2.0), phi = rng_range(&r, 0, 6.283185307), d, bmin, delta;
        egg_shape_init(&s1, sqrt(ab1), 1 / sqrt(ab1), K1);
        egg_shape_init(&s2, sz2 * sqrt(ab2), sz2 / sqrt(ab2), K2);
        q1.theta = rng_range(&r, -3.2, 3.2);
        q2.theta = rng_range(&r, -3.2, 3.2);
        d = contact_distance(&s1, &q1, &s2, q2, cos(phi), sin(phi));
        bmin = fmin(s1.b, s2.b);
        delta = bmin * pow(10.0, rng_range(&r, -5.0, log10(0.2)));
        q2.x = (d - delta) * cos(phi);
        q2.y = (d - delta) * sin(phi);
        if (i % 2) { egg_shape t = s1; egg_pose u = q1; s1 = s2; s2 = t; q1 = q2; q2 = u; }
        measured_mixed(&s1, &q1, &s2, &q2, &c);
        touching += c.touching;
        if (check) {
            ref_egg e1, e2;
            ref_contact rc;
            ref_make(&e1, s1.a, s1.b, s1.K, q1.x, q1.y, q1.theta);
            ref_make(&e2, s2.a, s2.b, s2.K, q2.x, q2.y, q2.theta);
            ref_gp(&e1, &e2, &rc);
            if (rc.touching != c.touching) verdict_bad++;
            else if (c.touching) worst = fmax(worst, fabs(c.overlap - (double)rc.overlap) / (1e-9 * bmin + 1e-6 * c.overlap));
        }
    }
    printf("%d\n", n);
    if (check) fprintf(stderr, "%d pairs, %d touching, %d verdicts differ from the reference, worst overlap error %.3g of 1e-9 b + 1e-6 overlap\n", n, touching, verdict_bad, worst);
    return 0;
}
