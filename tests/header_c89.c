/* Compiled with -std=c89 -pedantic -Werror: the public header must be plain C89. */
#include "eggcontact.h"

int egg_header_c89_uses_everything(void);
int egg_header_c89_uses_everything(void) {
    egg_shape s;
    egg_pose q;
    egg_options o;
    egg_metrics m;
    egg_contact c;
    double origin[2], normal[2];
    int t = 0, st;
    q.x = q.y = q.theta = 0.0;
    origin[0] = origin[1] = 0.0;
    normal[0] = 0.0;
    normal[1] = 1.0;
    egg_options_default(&o);
    st = egg_shape_init(&s, 1.0, 0.5, 0.3) + egg_shape_metrics(&s, &m) + egg_precheck(&s, &q, &s, &q) +
         egg_touching(&s, &q, &s, &q, &o, &t) + egg_contact_query(&s, &q, &s, &q, 0, &c) +
         egg_wall_query(&s, &q, origin, normal, &o, &c);
    return st + t + (egg_strerror(EGG_OK) != 0) + (egg_version_string() != 0) + EGG_EINVAL + EGG_ENOCONV +
           EGG_EMISMATCH + EGG_ERANGE + EGG_SOLVER_NEWTON + EGG_SOLVER_GSL + EGG_SOLVER_CHECKED;
}
