/* contact_demo: a few eggs and the questions a DEM step asks about them.
 * Build: make examples (or CMake), run: make demo.
 * Copy from here: every call checks its status. */
#include <stdio.h>
#include <stdlib.h>

#include "eggcontact.h"

static void check(int status, const char *what) {
    if (status != EGG_OK) {
        fprintf(stderr, "%s: %s\n", what, egg_strerror(status));
        exit(1);
    }
}

static void print_contact(const char *name, const egg_contact *c) {
    if (!c->touching) {
        printf("  %-22s apart (%d iterations)\n", name, c->iterations);
        return;
    }
    printf("  %-22s overlap %.6e at (%.6f, %.6f), normal (%+.6f, %+.6f), %d iterations\n", name, c->overlap,
           c->point[0], c->point[1], c->normal[0], c->normal[1], c->iterations);
}

int main(void) {
    /* three shapes, as a DEM code would share them between many particles */
    egg_shape egg, ellipse, circle;
    egg_metrics m;
    egg_options opt;
    egg_contact c;
    int touching;
    const double floor_origin[2] = {0.0, 0.0}, floor_normal[2] = {0.0, 1.0};
    /* poses: the position of each mass centre, and the angle of the pointed end */
    const egg_pose p1 = {0.0, 1.0, 0.3}, p2 = {2.3, 1.25, 2.8}, p3 = {0.4, 2.4, -1.2}, p4 = {4.0, 1.0, 0.0};

    printf("eggcontact %s\n\n", egg_version_string());
    check(egg_shape_init(&egg, 1.2, 0.6, 0.6), "egg");
    check(egg_shape_init(&ellipse, 1.0, 0.5, 0.0), "ellipse");
    check(egg_shape_init(&circle, 0.5, 0.5, 0.0), "circle");

    check(egg_shape_metrics(&egg, &m), "metrics");
    printf("egg a = 1.2, b = 0.6, K = 0.6:\n");
    printf("  area %.12f  mass centre xc %.12f  polar moment J %.12f\n", m.area, m.xc, m.J);
    printf("  perimeter %.12f  sphericity %.12f  roundness %.12f\n", m.perimeter, m.sphericity, m.roundness);
    printf("  widest %.12f at x = %.12f  bounding radius %.12f\n\n", m.bmax, m.xm, m.rbound);

    egg_options_default(&opt);
    printf("pairs (default options: Newton, tol %g):\n", opt.tol);
    printf("  pre-check egg-egg:     %s\n", egg_precheck(&egg, &p1, &egg, &p2) ? "may touch" : "apart");
    check(egg_touching(&egg, &p1, &egg, &p2, &opt, &touching), "touching");
    printf("  touching egg-egg:      %s\n", touching ? "yes" : "no");
    check(egg_contact_query(&egg, &p1, &egg, &p2, &opt, &c), "contact");
    print_contact("contact egg-egg:", &c);
    check(egg_contact_query(&egg, &p1, &ellipse, &p3, NULL, &c), "contact");
    print_contact("contact egg-ellipse:", &c);
    check(egg_contact_query(&egg, &p2, &circle, &p4, NULL, &c), "contact");
    print_contact("contact egg-circle:", &c);
    printf("  pre-check egg-circle:  %s\n", egg_precheck(&egg, &p1, &circle, &p4) ? "may touch" : "apart");

    /* the same pair solved by GSL as a cross-check */
    opt.solver = EGG_SOLVER_CHECKED;
    check(egg_contact_query(&egg, &p1, &egg, &p2, &opt, &c), "checked contact");
    print_contact("checked (Newton+GSL):", &c);

    printf("\nwall y = 0 (normal up):\n");
    {
        egg_pose low = {0.0, 0.55, 0.1};
        check(egg_wall_query(&egg, &low, floor_origin, floor_normal, NULL, &c), "wall");
        print_contact("egg on the floor:", &c);
    }
    return 0;
}
