/* Prints, bit for bit (%a), the contacts of 3000 fixed random pairs: two
 * builds of the library must print the same (test clones_same_bits). */
#include <stdio.h>

#include "eggcontact.h"
#include "pairs.h"

int main(void) {
    test_rng r = {9};
    pair_space sp = PAIRS_DEFAULT;
    int i;
    sp.abmax = 20.0;
    sp.kmax = 0.9999;
    for (i = 0; i < 3000; ++i) {
        test_pair p;
        egg_shape s1, s2;
        egg_contact c;
        int st, t;
        random_pair(&r, i % 3, &sp, &p);
        egg_shape_init(&s1, p.a1, p.b1, p.K1);
        egg_shape_init(&s2, p.a2, p.b2, p.K2);
        st = egg_contact_query(&s1, &p.q1, &s2, &p.q2, NULL, &c);
        egg_touching(&s1, &p.q1, &s2, &p.q2, NULL, &t);
        printf("%d %d %d %d %a %a %a %a %a %a %a\n", st, c.touching, t, c.iterations, c.overlap, c.point[0],
               c.point[1], c.normal[0], c.normal[1], c.p1[0], c.p2[1]);
    }
    return 0;
}
