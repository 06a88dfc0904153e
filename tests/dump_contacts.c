/* Prints, bit for bit (%a), the results of 3000 fixed random pairs at every
 * level: egg_touching and egg_contact_query in both orders, the depth, the
 * wall query, EGG_SOLVER_CHECKED on every eighth pair, and the whole set
 * through egg_batch_contacts at the three levels.  Two builds of the
 * library must print the same (test clones_same_bits); a refactoring that
 * promises the same bits is checked by the same dump before and after. */
#include <math.h>
#include <stdio.h>

#include "eggcontact.h"
#include "pairs.h"

enum { N = 3000 };

static void print_contact(int st, const egg_contact *c) {
    printf("%d %d %d %d %a %a %a %a %a %a %a %a %a\n", st, c->status, c->touching, c->iterations, c->overlap,
           c->point[0], c->point[1], c->normal[0], c->normal[1], c->p1[0], c->p1[1], c->p2[0], c->p2[1]);
}

int main(void) {
    static egg_shape shapes[2 * N];
    static egg_pose poses[2 * N];
    static int shape_of[2 * N], which[N];
    static egg_pair pairs[N];
    static egg_contact contacts[N];
    test_rng r = {9};
    pair_space sp = PAIRS_DEFAULT;
    egg_options checked;
    int i, level;
    sp.abmax = 20.0;
    sp.kmax = 0.9999;
    egg_options_default(&checked);
    checked.solver = EGG_SOLVER_CHECKED;
    for (i = 0; i < N; ++i) {
        test_pair p;
        egg_contact c;
        int st, t;
        const egg_shape *s1 = &shapes[2 * i], *s2 = &shapes[2 * i + 1];
        double origin[2], normal[2];
        random_pair(&r, i % 3, &sp, &p);
        {
            const double shape1[3] = {p.a1, p.b1, p.K1}, shape2[3] = {p.a2, p.b2, p.K2};
            scene_pair(i, shape1, &p.q1, shape2, &p.q2, shapes, poses, shape_of, pairs);
        }
        st = egg_touching(s1, &p.q1, s2, &p.q2, NULL, &t);
        printf("touching %d %d", st, t);
        st = egg_touching(s2, &p.q2, s1, &p.q1, NULL, &t);
        printf(" %d %d\n", st, t);
        print_contact(egg_contact_query(s1, &p.q1, s2, &p.q2, NULL, &c), &c);
        print_contact(egg_contact_query(s2, &p.q2, s1, &p.q1, NULL, &c), &c);
        print_contact(egg_penetration_query(s1, &p.q1, s2, &p.q2, NULL, &c), &c);
        origin[0] = p.q2.x;
        origin[1] = p.q2.y;
        normal[0] = cos(p.q2.theta);
        normal[1] = sin(p.q2.theta);
        print_contact(egg_wall_query(s1, &p.q1, origin, normal, NULL, &c), &c);
        if (i % 8 == 0) print_contact(egg_contact_query(s1, &p.q1, s2, &p.q2, &checked, &c), &c);
    }
    for (level = EGG_LEVEL_TOUCHING; level <= EGG_LEVEL_DEPTH; ++level) {
        int count = 0, st = egg_batch_contacts(2 * N, shapes, 2 * N, shape_of, poses, pairs, N, level, NULL, 1, which,
                                               contacts, N, &count, NULL);
        printf("batch level %d: %d %d\n", level, st, count);
        for (i = 0; i < count; ++i) {
            printf("%d ", which[i]);
            print_contact(contacts[i].status, &contacts[i]);
        }
    }
    return 0;
}
