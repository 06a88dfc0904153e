/* The verdict sweep (docs/validity.md): random pairs across the range (sizes
 * 1e-6 to 1e3, either axis the longer to a/b = 10, K to 0.9999, centres
 * from coincident to apart); every Newton verdict (egg_touching and
 * egg_contact_query, both orders) against the depth query; a disagreement
 * is judged by GSL and printed with the pair.
 *   egg_verdicts [PAIRS [SEED]]      (exit status 1 if any verdict differs) */
#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include "eggcontact.h"
#include "pairs.h"

static double nearness(const egg_shape *s, const egg_pose *q, const egg_pose *o) {
    double c = cos(q->theta), sn = sin(q->theta), dx = o->x - q->x, dy = o->y - q->y;
    double x = c * dx + sn * dy + s->xc, y = -sn * dx + c * dy;
    double L = 1.0 + s->K / s->a * x;
    if (L < 1.0 - s->K) L = 1.0 - s->K;
    return x * x / (s->a * s->a) + y * y / (s->b * s->b) * L - 1.0;
}

int main(int argc, char **argv) {
    long n = argc > 1 ? atol(argv[1]) : 100000, i, bad = 0, touching = 0;
    unsigned long long seed = argc > 2 ? strtoull(argv[2], 0, 10) : 1;
    test_rng r = {seed * 2654435761ULL + 7};
    egg_options gsl;
    egg_options_default(&gsl);
    gsl.solver = EGG_SOLVER_GSL;
    for (i = 0; i < n; ++i) {
        double p[12];
        egg_shape s1, s2;
        egg_pose q1, q2;
        egg_contact c12, c21, d, g;
        int t12, t21, k;
        for (k = 0; k < 2; ++k) {
            double size = pow(10.0, rng_range(&r, -6.0, 3.0)), ab = pow(10.0, rng_range(&r, 0.0, 1.0));
            double u = rng_uniform(&r), K = u < 0.1 ? 0.0 : u < 0.4 ? 1.0 - pow(10.0, rng_range(&r, -4.0, -0.5)) : rng_range(&r, 0.0, 0.9999);
            if (rng_uniform(&r) < 0.5) ab = 1.0 / ab;
            p[6 * k] = size * sqrt(ab); p[6 * k + 1] = size / sqrt(ab); p[6 * k + 2] = K;
        }
        /* sizes of the two within a factor 10 most of the time */
        if (rng_uniform(&r) < 0.8) {
            double f = pow(10.0, rng_range(&r, -1.0, 1.0)) * sqrt(p[0] * p[1] / (p[6] * p[7]));
            p[6] *= f; p[7] *= f;
        }
        egg_shape_init(&s1, p[0], p[1], p[2]);
        egg_shape_init(&s2, p[6], p[7], p[8]);
        q1.x = rng_range(&r, -2, 2) * s1.rbound; q1.y = rng_range(&r, -2, 2) * s1.rbound; q1.theta = rng_range(&r, -10, 10);
        {
            double phi = rng_range(&r, 0, 6.283185307179586), dd = rng_uniform(&r) * (s1.rbound + s2.rbound);
            q2.x = q1.x + dd * cos(phi); q2.y = q1.y + dd * sin(phi); q2.theta = rng_range(&r, -10, 10);
        }
        egg_touching(&s1, &q1, &s2, &q2, NULL, &t12);
        egg_touching(&s2, &q2, &s1, &q1, NULL, &t21);
        egg_contact_query(&s1, &q1, &s2, &q2, NULL, &c12);
        egg_contact_query(&s2, &q2, &s1, &q1, NULL, &c21);
        egg_penetration_query(&s1, &q1, &s2, &q2, NULL, &d);
        touching += d.touching;
        if (t12 == d.touching && t21 == d.touching && c12.touching == d.touching && c21.touching == d.touching) continue;
        egg_contact_query(&s1, &q1, &s2, &q2, &gsl, &g);
        ++bad;
        printf("verdicts (touching 12, 21, contact 12, 21) %d%d%d%d depth %d (%.3g) gsl %d (%.3g) | near21 %.3f near12 %.3f | %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n",
               t12, t21, c12.touching, c21.touching, d.touching, d.overlap / fmin(s1.b, s2.b), g.touching,
               g.overlap / fmin(s1.b, s2.b), nearness(&s1, &q1, &q2), nearness(&s2, &q2, &q1), s1.a, s1.b, s1.K, q1.x, q1.y,
               q1.theta, s2.a, s2.b, s2.K, q2.x, q2.y, q2.theta);
    }
    fprintf(stderr, "%ld pairs, %ld touching (depth), %ld disagreements\n", n, touching, bad);
    return bad != 0;
}
