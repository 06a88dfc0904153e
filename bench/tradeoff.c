/* egg_tradeoff: the speed-accuracy trade, side by side in one run.
 *
 *   egg_tradeoff [--quick] [--csv FILE] [--svg FILE]
 *
 * Fixed-seed pairs of each shape set (circle, ellipse a/b = 2, eggs K = 0.3,
 * 0.6, 0.9 at a/b = 1.5 and 3, a polydisperse mix) in four regimes (far
 * apart, near miss, light overlap 1e-6..1e-2 b, moderate 1e-2..0.2 b).
 * Every method runs over the same pairs; time is the median of 5 runs (ns
 * per query); errors are against references computed here:
 *   - the GP contact (overlap |P1 - P2|, point, normal): the independent
 *     long-double brute force of tests/reference.c;
 *   - the true depth (minimum translation distance): egg_penetration_query
 *     (itself checked against a long-double reference in test_penetration).
 * Methods: egg_precheck (the exact bounding radius) and the paper's r_max
 * test; egg_touching; egg_contact_query with Newton at several tolerances,
 * GSL and CHECKED; and, on the same pairs, comparators: (a) the ellipse path
 * (the same a and b with K = 0), (b) the poly-ellipse matched to each egg
 * (two semi-ellipses joined at the widest point, the paper's four ellipse
 * solves and selection), (c) inscribed polygons of 32, 128 and 512
 * vertices (their minimum translation distance, by rotating calipers),
 * (d) libccd's MPR and GJK+EPA penetration on the egg extruded along z.
 * (a) and (b) answer for another shape; (c) and (d) measure another
 * overlap (the depth, not the GP overlap): their errors are against the
 * reference of their own definition, and their distance from the GP overlap
 * is listed apart.  Output: a table, a CSV (--csv) and an SVG plot of error
 * against time (--svg).
 */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench_flags.h"
#include "collide.h"
#include "eggcontact.h"
#include "pairs.h"
#include "polygon.h"
#include "reference.h"
#include "timing.h"

#ifdef EGG_HAVE_CCD
#include <ccd/ccd.h>
#endif

#define REPS 5
#define PI 3.14159265358979323846

/* ---- the workload ---- */

enum { FAR, NEAR_MISS, LIGHT, MODERATE, NREGIMES };
static const char *regime_names[NREGIMES] = {"far", "near miss", "light", "moderate"};

typedef struct pair {
    egg_shape s1, s2;
    egg_pose q1, q2;
    /* references */
    int touching;
    double gp_overlap, gp_point[2], gp_normal[2];
    double depth, depth_normal[2]; /* the minimum translation distance */
} pair;

typedef struct shape_set {
    const char *name;
    double ab, K; /* ab = 0: the polydisperse mix */
} shape_set;

static const shape_set sets[] = {
    {"circle", 1.0, 0.0},         {"ellipse a/b=2", 2.0, 0.0}, {"egg 1.5 K=0.3", 1.5, 0.3},
    {"egg 1.5 K=0.6", 1.5, 0.6},  {"egg 1.5 K=0.9", 1.5, 0.9}, {"egg 3 K=0.3", 3.0, 0.3},
    {"egg 3 K=0.6", 3.0, 0.6},    {"egg 3 K=0.9", 3.0, 0.9},   {"mix", 0.0, 0.0},
};
#define NSETS ((int)(sizeof sets / sizeof sets[0]))

static void make_pairs(pair *p, int n, const shape_set *set, int regime, unsigned long long seed) {
    test_rng r = {seed};
    int i;
    for (i = 0; i < n; ++i) {
        double ab = set->ab, K = set->K, ab2 = ab, K2 = K, size = 1.0, size2 = 1.0, phi, d, bmin, delta;
        if (ab == 0.0) { /* the mix */
            ab = rng_range(&r, 1.0, 3.0);
            ab2 = rng_range(&r, 1.0, 3.0);
            K = rng_range(&r, 0.0, 0.9);
            K2 = rng_range(&r, 0.0, 0.9);
            size = rng_range(&r, 0.5, 2.0);
            size2 = rng_range(&r, 0.5, 2.0);
        }
        egg_shape_init(&p[i].s1, size * sqrt(ab), size / sqrt(ab), K);
        egg_shape_init(&p[i].s2, size2 * sqrt(ab2), size2 / sqrt(ab2), K2);
        p[i].q1.x = p[i].q1.y = 0.0;
        p[i].q1.theta = rng_range(&r, -3.2, 3.2);
        p[i].q2.theta = rng_range(&r, -3.2, 3.2);
        phi = rng_range(&r, 0.0, 2.0 * PI);
        d = contact_distance(&p[i].s1, &p[i].q1, &p[i].s2, p[i].q2, cos(phi), sin(phi));
        bmin = fmin(p[i].s1.b, p[i].s2.b);
        if (regime == FAR) delta = 0.2 * (p[i].s1.rbound + p[i].s2.rbound) + d;
        else if (regime == NEAR_MISS) delta = bmin * pow(10.0, rng_range(&r, -6.0, -1.0));
        else if (regime == LIGHT) delta = -bmin * pow(10.0, rng_range(&r, -6.0, -2.0));
        else delta = -bmin * pow(10.0, rng_range(&r, -2.0, log10(0.2)));
        p[i].q2.x = (d + delta) * cos(phi);
        p[i].q2.y = (d + delta) * sin(phi);
    }
}

static void make_references(pair *p, int n, int regime) {
    int i;
    for (i = 0; i < n; ++i) {
        egg_contact c;
        p[i].touching = regime >= LIGHT;
        p[i].gp_overlap = p[i].depth = 0.0;
        if (regime == FAR) continue; /* (far apart beyond both bounding circles: certain) */
        {
            ref_egg e1, e2;
            ref_contact rc;
            ref_make(&e1, p[i].s1.a, p[i].s1.b, p[i].s1.K, p[i].q1.x, p[i].q1.y, p[i].q1.theta);
            ref_make(&e2, p[i].s2.a, p[i].s2.b, p[i].s2.K, p[i].q2.x, p[i].q2.y, p[i].q2.theta);
            ref_gp(&e1, &e2, &rc);
            p[i].touching = rc.touching;
            if (rc.touching) {
                p[i].gp_overlap = (double)rc.overlap;
                p[i].gp_point[0] = (double)(0.5L * (rc.p1[0] + rc.p2[0]));
                p[i].gp_point[1] = (double)(0.5L * (rc.p1[1] + rc.p2[1]));
                p[i].gp_normal[0] = (double)rc.normal[0];
                p[i].gp_normal[1] = (double)rc.normal[1];
            }
        }
        egg_penetration_query(&p[i].s1, &p[i].q1, &p[i].s2, &p[i].q2, NULL, &c);
        p[i].depth = c.overlap;
        p[i].depth_normal[0] = c.normal[0];
        p[i].depth_normal[1] = c.normal[1];
    }
}

/* ---- the methods: each answers touching, overlap, point, normal ---- */

typedef struct answer {
    int touching, iterations;
    double overlap, point[2], normal[2];
} answer;

enum { DEF_GP, DEF_DEPTH, DEF_NONE }; /* what a method's overlap means */

typedef struct method {
    const char *name;
    int definition;
    int (*run)(const struct method *m, const pair *p, answer *a);
    egg_options opt;
    int n; /* polygon vertices */
} method;

static void from_contact(const egg_contact *c, answer *a) {
    a->touching = c->touching;
    a->iterations = c->iterations;
    a->overlap = c->overlap;
    a->point[0] = c->point[0];
    a->point[1] = c->point[1];
    a->normal[0] = c->normal[0];
    a->normal[1] = c->normal[1];
}

static int run_precheck(const method *m, const pair *p, answer *a) {
    (void)m;
    a->touching = egg_precheck(&p->s1, &p->q1, &p->s2, &p->q2);
    return 0;
}

/* the paper's pre-check: circles of radius r_max = sqrt(a^2 + bmax^2) */
static int run_precheck_rmax(const method *m, const pair *p, answer *a) {
    const double dx = p->q1.x - p->q2.x, dy = p->q1.y - p->q2.y, r = p->s1.rmax + p->s2.rmax;
    (void)m;
    a->touching = dx * dx + dy * dy <= r * r;
    return 0;
}

static int run_touching(const method *m, const pair *p, answer *a) {
    return egg_touching(&p->s1, &p->q1, &p->s2, &p->q2, &m->opt, &a->touching);
}

static int run_contact(const method *m, const pair *p, answer *a) {
    egg_contact c;
    const int st = egg_contact_query(&p->s1, &p->q1, &p->s2, &p->q2, &m->opt, &c);
    from_contact(&c, a);
    return st;
}

static int run_depth(const method *m, const pair *p, answer *a) {
    egg_contact c;
    const int st = egg_penetration_query(&p->s1, &p->q1, &p->s2, &p->q2, &m->opt, &c);
    from_contact(&c, a);
    return st;
}

/* (a) the ellipse path: the same radii, K = 0 (shapes made once, outside the timing) */
static egg_shape *ellipse1, *ellipse2;
static const pair *pair_base;
static int run_ellipse(const method *m, const pair *p, answer *a) {
    egg_contact c;
    const int i = (int)(p - pair_base);
    const int st = egg_contact_query(&ellipse1[i], &p->q1, &ellipse2[i], &p->q2, &m->opt, &c);
    from_contact(&c, a);
    return st;
}

/* (b) the poly-ellipse matched to an egg: semi-ellipses of semi-axes
   a - xm (front) and a + xm (back), half-width bmax, joined at the egg's
   widest point x = xm.  Contact: the four front/back combinations solved as
   full ellipses; a solution counts when P1 and P2 lie on the halves that
   made them; the deepest one is the contact. */
typedef struct poly {
    egg_shape half[2]; /* front, back */
    double xj;         /* the junction, from the mass centre, along the axis */
} poly;
static poly *poly1, *poly2;

static void make_poly(const egg_shape *s, poly *pe) {
    egg_metrics m;
    egg_shape_metrics(s, &m);
    egg_shape_init(&pe->half[0], s->a - m.xm, m.bmax, 0.0);
    egg_shape_init(&pe->half[1], s->a + m.xm, m.bmax, 0.0);
    pe->xj = m.xm - s->xc;
}

static egg_pose junction(const poly *pe, const egg_pose *q) {
    egg_pose j = *q;
    j.x += pe->xj * cos(q->theta);
    j.y += pe->xj * sin(q->theta);
    return j;
}

static int on_half(const egg_pose *j, int h, const double pt[2]) {
    const double along = (pt[0] - j->x) * cos(j->theta) + (pt[1] - j->y) * sin(j->theta);
    return h == 0 ? along >= 0.0 : along <= 0.0;
}

static int run_poly(const method *m, const pair *p, answer *a) {
    const int i = (int)(p - pair_base);
    const egg_pose j1 = junction(&poly1[i], &p->q1), j2 = junction(&poly2[i], &p->q2);
    int h1, h2, st = EGG_OK, found = 0;
    memset(a, 0, sizeof *a);
    for (h1 = 0; h1 < 2; ++h1)
        for (h2 = 0; h2 < 2; ++h2) {
            egg_contact c;
            const int s = egg_contact_query(&poly1[i].half[h1], &j1, &poly2[i].half[h2], &j2, &m->opt, &c);
            if (s != EGG_OK) st = s;
            a->iterations += c.iterations;
            if (!c.touching || !on_half(&j1, h1, c.p1) || !on_half(&j2, h2, c.p2)) continue;
            if (!found || c.overlap > a->overlap) {
                const int it = a->iterations;
                from_contact(&c, a);
                a->iterations = it;
                found = 1;
            }
        }
    return st;
}

/* (c) inscribed polygons (tests/polygon.h): each query places the vertices
   and finds the minimum translation distance by rotating calipers. */
#define MAX_POLY 512
static double local_vertices[2][2 * MAX_POLY];

static int run_polygon(const method *m, const pair *p, answer *a) {
    /* (the vertices are placed per query: the polygon's own cost of a move) */
    double best;
    polygon_place(&p->s1, &p->q1, m->n, local_vertices[0]);
    polygon_place(&p->s2, &p->q2, m->n, local_vertices[1]);
    memset(a, 0, sizeof *a);
    best = polygon_mtd(local_vertices[0], local_vertices[1], m->n, a->normal, a->point);
    a->touching = best > 0.0;
    a->overlap = a->touching ? best : 0.0;
    return 0;
}

#ifdef EGG_HAVE_CCD
/* (d) libccd: the egg as a convex support function, extruded along z far
   enough (10 bounding radii) that the penetration stays in the plane. */
typedef struct ccd_egg {
    const egg_shape *s;
    const egg_pose *q;
} ccd_egg;

/* the boundary point farthest along the local direction (ux, uy): Newton on
   t from the ellipse's, with the boundary's closed forms (docs/definitions.md) */
static void egg_support_local(const egg_shape *s, double ux, double uy, double *x, double *y) {
    double t = atan2(s->b * uy, s->a * ux);
    int it;
    for (it = 0; it < 8; ++it) {
        const double c = cos(t), sn = sin(t), D = 1.0 + s->K * c, rD = 1.0 / sqrt(D);
        const double N = c + 0.5 * s->K * (1.0 + c * c);
        const double dx = -s->a * sn, dy = s->b * N * rD / D;
        const double ddx = -s->a * c, ddy = s->b * (-sn * rD + 1.5 * s->K * sn * N * rD / (D * D));
        const double f1 = ux * dx + uy * dy, f2 = ux * ddx + uy * ddy;
        const double step = f2 < 0.0 ? -f1 / f2 : (f1 > 0 ? 0.1 : -0.1);
        t += fabs(step) > 0.5 ? copysign(0.5, step) : step;
        if (fabs(step) < 1e-12) break;
    }
    *x = s->a * cos(t) - s->xc;
    *y = s->b * sin(t) / sqrt(1.0 + s->K * cos(t));
}

static void ccd_support(const void *obj, const ccd_vec3_t *dir, ccd_vec3_t *v) {
    const ccd_egg *e = (const ccd_egg *)obj;
    const double c = cos(e->q->theta), sn = sin(e->q->theta);
    const double dx = ccdVec3X(dir), dy = ccdVec3Y(dir), dz = ccdVec3Z(dir);
    double x, y;
    egg_support_local(e->s, c * dx + sn * dy, -sn * dx + c * dy, &x, &y);
    ccdVec3Set(v, e->q->x + c * x - sn * y, e->q->y + sn * x + c * y, dz >= 0 ? 10.0 * e->s->rbound : -10.0 * e->s->rbound);
}

static void ccd_center(const void *obj, ccd_vec3_t *v) {
    const ccd_egg *e = (const ccd_egg *)obj;
    ccdVec3Set(v, e->q->x, e->q->y, 0.0);
}

static int run_ccd(const method *m, const pair *p, answer *a) {
    ccd_t ccd;
    ccd_egg e1 = {&p->s1, &p->q1}, e2 = {&p->s2, &p->q2};
    ccd_real_t depth;
    ccd_vec3_t dir, pos;
    int r;
    CCD_INIT(&ccd);
    ccd.support1 = ccd.support2 = ccd_support;
    ccd.center1 = ccd.center2 = ccd_center;
    ccd.max_iterations = 200;
    ccd.mpr_tolerance = ccd.epa_tolerance = 1e-8;
    memset(a, 0, sizeof *a);
    r = m->n == 0 ? ccdMPRPenetration(&e1, &e2, &ccd, &depth, &dir, &pos)
                  : ccdGJKPenetration(&e1, &e2, &ccd, &depth, &dir, &pos);
    if (r != 0) return 0;
    a->touching = 1;
    a->overlap = depth;
    a->normal[0] = ccdVec3X(&dir);
    a->normal[1] = ccdVec3Y(&dir);
    a->point[0] = ccdVec3X(&pos);
    a->point[1] = ccdVec3Y(&pos);
    return 0;
}
#endif

/* ---- measuring ---- */

static double angle_between(const double u[2], const double v[2]) {
    return fabs(atan2(u[0] * v[1] - u[1] * v[0], u[0] * v[0] + u[1] * v[1]));
}

typedef struct result {
    double ns, iters_mean, iters_max;
    double ov_med, ov_max, pt_med, pt_max, ang_med, ang_max; /* relative to min b / max a; rad */
    double gp_gap_med;                                       /* |overlap - GP overlap| / GP overlap */
    double gp_angle_med;                                     /* normal against the GP normal (rad) */
    int wrong, tested, false_pos, negatives;
} result;

static volatile double sink;

static result measure(const method *m, const pair *p, int n, answer *ans, double *scratch) {
    result r;
    double t[REPS], acc = 0.0, it = 0.0;
    double *ov = scratch, *pt = scratch + n, *an = scratch + 2 * n, *gg = scratch + 3 * n, *ga = scratch + 4 * n;
    int rep, i, nt = 0;
    memset(&r, 0, sizeof r);
    for (rep = 0; rep < REPS; ++rep) {
        const double t0 = now_ns();
        for (i = 0; i < n; ++i) {
            m->run(m, &p[i], &ans[i]);
            acc += ans[i].overlap + ans[i].touching;
        }
        t[rep] = (now_ns() - t0) / n;
    }
    sink = acc;
    r.ns = median(t, REPS);
    for (i = 0; i < n; ++i) {
        const double bmin = fmin(p[i].s1.b, p[i].s2.b), amax = fmax(p[i].s1.a, p[i].s2.a);
        it += ans[i].iterations;
        r.iters_max = fmax(r.iters_max, ans[i].iterations);
        ++r.tested;
        if (ans[i].touching != p[i].touching) {
            ++r.wrong;
            if (!p[i].touching) ++r.false_pos;
        }
        if (!p[i].touching) ++r.negatives;
        if (!p[i].touching || !ans[i].touching || m->definition == DEF_NONE) continue;
        if (m->definition == DEF_GP) {
            ov[nt] = fabs(ans[i].overlap - p[i].gp_overlap) / bmin;
            pt[nt] = hypot(ans[i].point[0] - p[i].gp_point[0], ans[i].point[1] - p[i].gp_point[1]) / amax;
            an[nt] = angle_between(ans[i].normal, p[i].gp_normal);
        } else {
            ov[nt] = fabs(ans[i].overlap - p[i].depth) / bmin;
            pt[nt] = 0.0; /* (no common contact point: the methods place it differently) */
            an[nt] = angle_between(ans[i].normal, p[i].depth_normal);
        }
        gg[nt] = p[i].gp_overlap > 0.0 ? fabs(ans[i].overlap - p[i].gp_overlap) / p[i].gp_overlap : 0.0;
        ga[nt] = angle_between(ans[i].normal, p[i].gp_normal);
        ++nt;
    }
    r.iters_mean = it / n;
    if (nt > 0) {
        r.ov_med = median(ov, nt);
        r.ov_max = ov[nt - 1];
        r.pt_med = median(pt, nt);
        r.pt_max = pt[nt - 1];
        r.ang_med = median(an, nt);
        r.ang_max = an[nt - 1];
        r.gp_gap_med = median(gg, nt);
        r.gp_angle_med = median(ga, nt);
    }
    return r;
}

/* ---- energy: elastic binary collisions with each method's contact ---- */

/* collide.h's collision (the host's force law, fix nve/egg's integrator)
   with a method's answer as the contact: the pair slot holds the shapes (and
   the ellipse and poly-ellipse made from them), the callback the poses */
typedef struct energy_ctx {
    const method *m;
    pair *slot;
} energy_ctx;

static int method_query(void *ctx, const egg_shape *s1, const egg_pose *q1, const egg_shape *s2, const egg_pose *q2,
                        egg_contact *out) {
    energy_ctx *e = (energy_ctx *)ctx;
    answer a;
    int st;
    (void)s1;
    (void)s2;
    e->slot->q1 = *q1;
    e->slot->q2 = *q2;
    memset(&a, 0, sizeof a);
    st = e->m->run(e->m, e->slot, &a);
    memset(out, 0, sizeof *out);
    out->touching = a.touching;
    out->overlap = a.overlap;
    out->point[0] = a.point[0];
    out->point[1] = a.point[1];
    out->normal[0] = a.normal[0];
    out->normal[1] = a.normal[1];
    return st;
}

/* |E1/E0 - 1| of n elastic collisions of one shape set (both eggs of its
   shape; the mix: a/b = 2, K = 0.6 against a/b = 1.3, K = 0.2 at 0.7 the
   size), 100 steps per head-on contact, into err[0 .. n) */
static void collision_energy(const method *m, const shape_set *set, pair *slot, int n, double *err) {
    collide_setup cs;
    energy_ctx ctx;
    unsigned long long seed = 4242;
    int i, tries;
    const double ab1 = set->ab == 0.0 ? 2.0 : set->ab, K1 = set->ab == 0.0 ? 0.6 : set->K;
    const double ab2 = set->ab == 0.0 ? 1.3 : set->ab, K2 = set->ab == 0.0 ? 0.2 : set->K;
    const double size2 = set->ab == 0.0 ? 0.7 : 1.0;
    cs.a1 = sqrt(ab1);
    cs.b1 = 1.0 / sqrt(ab1);
    cs.K1 = K1;
    cs.a2 = size2 * sqrt(ab2);
    cs.b2 = size2 / sqrt(ab2);
    cs.K2 = K2;
    cs.restitution = 1.0;
    cs.steps_per_contact = 100.0;
    cs.offset = -1.0;
    egg_shape_init(&slot->s1, cs.a1, cs.b1, cs.K1);
    egg_shape_init(&slot->s2, cs.a2, cs.b2, cs.K2);
    egg_shape_init(&ellipse1[0], cs.a1, cs.b1, 0.0);
    egg_shape_init(&ellipse2[0], cs.a2, cs.b2, 0.0);
    make_poly(&slot->s1, &poly1[0]);
    make_poly(&slot->s2, &poly2[0]);
    ctx.m = m;
    ctx.slot = slot;
    for (i = 0, tries = 0; i < n && tries < 20 * n; ++tries) {
        const collide_outcome o = collide(&cs, method_query, &ctx, &seed);
        if (!o.touched) continue; /* (a miss: drawn again) */
        err[i++] = o.finished ? fabs(o.ratio - 1.0) : INFINITY;
    }
    for (; i < n; ++i) err[i] = INFINITY; /* (a method that never touched) */
}

/* ---- the run ---- */

static method methods[32];
static int nmethods;

static void add_method(const char *name, int def, int (*run)(const method *, const pair *, answer *), int solver,
                       double tol, int n) {
    method *m = &methods[nmethods++];
    m->name = name;
    m->definition = def;
    m->run = run;
    egg_options_default(&m->opt);
    m->opt.solver = solver;
    if (tol > 0.0) m->opt.tol = tol;
    m->n = n;
}

int main(int argc, char **argv) {
    int quick = 0, i, s, reg, k;
    const char *csv_name = NULL, *svg_name = NULL;
    for (i = 1; i < argc; ++i) {
        if (!strcmp(argv[i], "--quick")) quick = 1;
        else if (!strcmp(argv[i], "--csv") && i + 1 < argc) csv_name = argv[++i];
        else if (!strcmp(argv[i], "--svg") && i + 1 < argc) svg_name = argv[++i];
        else {
            fprintf(stderr, "usage: egg_tradeoff [--quick] [--csv FILE] [--svg FILE]\n");
            return 2;
        }
    }
    const int n = quick ? 6 : 100;
    add_method("precheck (rbound)", DEF_NONE, run_precheck, 0, 0, 0);
    add_method("precheck (paper r_max)", DEF_NONE, run_precheck_rmax, 0, 0, 0);
    add_method("egg_touching", DEF_NONE, run_touching, EGG_SOLVER_NEWTON, 0, 0);
    add_method("Newton tol 1e-3", DEF_GP, run_contact, EGG_SOLVER_NEWTON, 1e-3, 0);
    add_method("Newton tol 1e-6", DEF_GP, run_contact, EGG_SOLVER_NEWTON, 1e-6, 0);
    add_method("Newton default (1e-7)", DEF_GP, run_contact, EGG_SOLVER_NEWTON, 0, 0);
    add_method("Newton tol 1e-9", DEF_GP, run_contact, EGG_SOLVER_NEWTON, 1e-9, 0);
    add_method("Newton tol 1e-12", DEF_GP, run_contact, EGG_SOLVER_NEWTON, 1e-12, 0);
    add_method("GSL", DEF_GP, run_contact, EGG_SOLVER_GSL, 0, 0);
    add_method("checked", DEF_GP, run_contact, EGG_SOLVER_CHECKED, 0, 0);
    add_method("(a) ellipse path", DEF_GP, run_ellipse, EGG_SOLVER_NEWTON, 0, 0);
    add_method("(b) poly-ellipse", DEF_GP, run_poly, EGG_SOLVER_NEWTON, 0, 0);
    add_method("true depth (penetration)", DEF_DEPTH, run_depth, EGG_SOLVER_NEWTON, 0, 0);
    add_method("(c) polygon 32", DEF_DEPTH, run_polygon, 0, 0, 32);
    add_method("(c) polygon 128", DEF_DEPTH, run_polygon, 0, 0, 128);
    add_method("(c) polygon 512", DEF_DEPTH, run_polygon, 0, 0, 512);
#ifdef EGG_HAVE_CCD
    add_method("(d) libccd MPR", DEF_DEPTH, run_ccd, 0, 0, 0);
    add_method("(d) libccd GJK+EPA", DEF_DEPTH, run_ccd, 0, 0, 1);
#endif
    {
        const int default_method = 5;
        pair *p = (pair *)malloc((size_t)n * sizeof *p);
        answer *ans = (answer *)malloc((size_t)n * sizeof *ans);
        double *scratch = (double *)malloc(5 * (size_t)n * sizeof(double));
        static result res[NSETS][NREGIMES][32];
        static double energy_med[NSETS][32], energy_max[NSETS][32]; /* |E1/E0 - 1| */
        const int n_energy = quick ? 2 : 20;
        FILE *csv = csv_name ? fopen(csv_name, "w") : NULL;
        ellipse1 = (egg_shape *)malloc((size_t)n * sizeof(egg_shape));
        ellipse2 = (egg_shape *)malloc((size_t)n * sizeof(egg_shape));
        poly1 = (poly *)malloc((size_t)n * sizeof(poly));
        poly2 = (poly *)malloc((size_t)n * sizeof(poly));
        pair_base = p;
        /* the energy of elastic collisions, each method's contact as the force's */
        for (k = 3; k < nmethods; ++k)
            for (s = 0; s < NSETS; ++s) {
                collision_energy(&methods[k], &sets[s], p, n_energy, scratch);
                energy_med[s][k] = median(scratch, n_energy);
                energy_max[s][k] = scratch[n_energy - 1];
            }
        printf("eggcontact %s speed-accuracy benchmark%s: %d pairs per shape and regime, median of %d runs\n",
               egg_version_string(), quick ? " (quick)" : "", n, REPS);
        printf("compiler: %s, built with %s\n", __VERSION__, EGG_BENCH_FLAGS);
        { /* the machine */
            FILE *ci = fopen("/proc/cpuinfo", "r");
            char line[256];
            while (ci && fgets(line, sizeof line, ci))
                if (!strncmp(line, "model name", 10)) {
                    printf("machine: %s", strchr(line, ':') ? strchr(line, ':') + 2 : line);
                    break;
                }
            if (ci) fclose(ci);
        }
        if (csv)
            fprintf(csv, "shape,regime,method,definition,ns,ratio_to_default,iters_mean,iters_max,overlap_err_median,"
                         "overlap_err_max,point_err_median,point_err_max,normal_err_median,normal_err_max,wrong_touching,"
                         "false_positive_rate,gp_gap_median,energy_err_median,energy_err_max\n");
        for (s = 0; s < NSETS; ++s)
            for (reg = 0; reg < NREGIMES; ++reg) {
                make_pairs(p, n, &sets[s], reg, 7000 + 10 * s + reg);
                make_references(p, n, reg);
                for (i = 0; i < n; ++i) {
                    egg_shape_init(&ellipse1[i], p[i].s1.a, p[i].s1.b, 0.0);
                    egg_shape_init(&ellipse2[i], p[i].s2.a, p[i].s2.b, 0.0);
                    make_poly(&p[i].s1, &poly1[i]);
                    make_poly(&p[i].s2, &poly2[i]);
                }
                for (k = 0; k < nmethods; ++k) res[s][reg][k] = measure(&methods[k], p, n, ans, scratch);
                if (csv)
                    for (k = 0; k < nmethods; ++k) {
                        const result *r = &res[s][reg][k];
                        char energy[64] = ",";
                        if (reg == LIGHT && k >= 3)
                            snprintf(energy, sizeof energy, "%.3g,%.3g", energy_med[s][k], energy_max[s][k]);
                        fprintf(csv, "%s,%s,%s,%s,%.2f,%.3f,%.2f,%.0f,%.3g,%.3g,%.3g,%.3g,%.3g,%.3g,%d,%.3f,%.3g,%s\n",
                                sets[s].name, regime_names[reg], methods[k].name,
                                methods[k].definition == DEF_GP ? "GP" : methods[k].definition == DEF_DEPTH ? "depth" : "-",
                                r->ns, r->ns / res[s][reg][default_method].ns, r->iters_mean, r->iters_max, r->ov_med,
                                r->ov_max, r->pt_med, r->pt_max, r->ang_med, r->ang_max, r->wrong,
                                r->negatives ? (double)r->false_pos / r->negatives : 0.0, r->gp_gap_med, energy);
                    }
            }
        if (csv) fclose(csv);

        /* the table: light and moderate overlaps together per shape (errors
           as the worse of the two regimes), times of the light regime */
        printf("\nper shape and method (light | moderate overlaps): ns per query, ratio to Newton default, iterations,\n"
               "overlap error / min(b), point error / max(a), normal error (rad): median and max of both regimes;\n"
               "wrong touching answers over all four regimes\n");
        for (s = 0; s < NSETS; ++s) {
            printf("\n%s\n", sets[s].name);
            printf("  %-26s %8s %8s %7s %6s | %9s %9s | %9s %9s | %9s %9s | %5s\n", "method", "ns", "ns mod", "ratio",
                   "iters", "ov med", "ov max", "pt med", "pt max", "n med", "n max", "wrong");
            for (k = 2; k < nmethods; ++k) {
                const result *l = &res[s][LIGHT][k], *m = &res[s][MODERATE][k];
                int wrong = 0;
                for (reg = 0; reg < NREGIMES; ++reg) wrong += res[s][reg][k].wrong;
                printf("  %-26s %8.1f %8.1f %7.2f %6.2f | %9.2g %9.2g | %9.2g %9.2g | %9.2g %9.2g | %5d\n",
                       methods[k].name, l->ns, m->ns, l->ns / res[s][LIGHT][default_method].ns, l->iters_mean,
                       fmax(l->ov_med, m->ov_med), fmax(l->ov_max, m->ov_max), fmax(l->pt_med, m->pt_med),
                       fmax(l->pt_max, m->pt_max), fmax(l->ang_med, m->ang_med), fmax(l->ang_max, m->ang_max), wrong);
            }
        }
        printf("\n(a), (b) answer for another shape (an ellipse, a poly-ellipse matched to the egg): their errors are\n"
               "against the egg's GP contact.  The true depth, (c) and (d) measure the minimum translation distance,\n"
               "not the GP overlap: their errors are against the true depth (egg_penetration_query); their distance\n"
               "from the GP overlap is in the summary.\n");

        /* the energy column: what a DEM user pays for a contact */
        printf("\nenergy of elastic binary collisions with each method's contact as the force's (bench/collide.h: the\n"
               "host's force law, 100 steps per head-on contact, %d per shape): |E1/E0 - 1|, median over the egg shapes of\n"
               "each shape's median, and the worst; ns per light query as a ratio to Newton default (median over them)\n",
               n_energy);
        printf("  %-26s %-5s %10s %10s %8s\n", "method", "def.", "median", "worst", "ratio");
        for (k = 3; k < nmethods; ++k) {
            double med[NSETS], ratio[NSETS], worst = 0.0;
            int c = 0;
            for (s = 2; s < NSETS; ++s) {
                med[c] = energy_med[s][k];
                ratio[c++] = res[s][LIGHT][k].ns / res[s][LIGHT][default_method].ns;
                worst = fmax(worst, energy_max[s][k]);
            }
            printf("  %-26s %-5s %10.2g %10.2g %8.2f\n", methods[k].name,
                   methods[k].definition == DEF_GP ? "GP" : "depth", median(med, c), worst, median(ratio, c));
        }

        /* the pre-checks: cost and false positives (pairs passed that do not touch) */
        printf("\npre-checks (all shapes, near misses and far apart):\n");
        for (k = 0; k < 2; ++k) {
            double ns = 0.0;
            int fp = 0, neg = 0;
            for (s = 0; s < NSETS; ++s)
                for (reg = FAR; reg <= NEAR_MISS; ++reg) {
                    ns += res[s][reg][k].ns / (2.0 * NSETS);
                    fp += res[s][reg][k].false_pos;
                    neg += res[s][reg][k].negatives;
                }
            printf("  %-26s %6.2f ns per pair, %5.1f%% of the pairs apart passed (%d of %d)\n", methods[k].name, ns,
                   100.0 * fp / (neg ? neg : 1), fp, neg);
        }

        /* the figures the issue asks for, and the GP overlap against the depth */
        printf("\nsummary (ratios of median times measured in this run):\n");
        for (s = 2; s < NSETS; ++s) {
            const double egg = res[s][LIGHT][default_method].ns;
#ifdef EGG_HAVE_CCD
            const double mpr = res[s][LIGHT][16].ns / egg, gjk = res[s][LIGHT][17].ns / egg;
#else
            const double mpr = NAN, gjk = NAN;
#endif
            printf("  %-14s egg/ellipse %.2f, poly-ellipse/egg %.2f, MPR/egg %.1f, GJK+EPA/egg %.1f, touching/full on near misses"
                   " %.2f; GP overlap vs true depth: median |diff| %.2g of the GP overlap, normals %.2g rad apart (median)\n",
                   sets[s].name, egg / res[s][LIGHT][10].ns, res[s][LIGHT][11].ns / egg, mpr, gjk,
                   res[s][NEAR_MISS][2].ns / res[s][NEAR_MISS][default_method].ns, res[s][LIGHT][12].gp_gap_med,
                   res[s][LIGHT][12].gp_angle_med);
        }

        /* the plot: overlap error against time, each method's median over the egg shapes (light overlaps) */
        if (svg_name) {
            FILE *f = fopen(svg_name, "w");
            if (f) {
                const double W = 760, H = 460, x0 = 80, y0 = 30, w = 520, h = 380;
                const double tmin = 1.0, tmax = 1e5, emin = 1e-17, emax = 1.0;
                fprintf(f, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
                           "font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n",
                        W, H);
                fprintf(f, "<rect x=\"%.0f\" y=\"%.0f\" width=\"%.0f\" height=\"%.0f\" fill=\"none\" stroke=\"#888\"/>\n", x0, y0, w, h);
                fprintf(f, "<text x=\"%.0f\" y=\"18\">overlap error / min(b) (median over the egg shapes, light overlaps) against ns per query</text>\n", x0);
                for (k = 0; k <= 5; ++k)
                    fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">1e%d</text>\n", x0 + w * k / 5.0, y0 + h + 14, k);
                for (k = 0; k <= 17; k += 2)
                    fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">1e-%d</text>\n", x0 - 4, y0 + h * k / 17.0 + 4, k);
                for (k = 3; k < nmethods; ++k) {
                    double ts[NSETS], es[NSETS], tm, em, X, Y;
                    int c = 0;
                    if (methods[k].run == run_depth) continue; /* (the depths' reference itself) */
                    for (s = 2; s < NSETS; ++s) {
                        ts[c] = res[s][LIGHT][k].ns;
                        es[c++] = fmax(res[s][LIGHT][k].ov_med, emin);
                    }
                    tm = median(ts, c);
                    em = median(es, c);
                    X = x0 + w * (log10(fmax(fmin(tm, tmax), tmin)) - log10(tmin)) / (log10(tmax) - log10(tmin));
                    Y = y0 + h * (log10(emax) - log10(fmax(fmin(em, emax), emin))) / (log10(emax) - log10(emin));
                    fprintf(f, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"4\" fill=\"%s\"/>\n<text x=\"%.1f\" y=\"%.1f\">%s</text>\n", X, Y,
                            methods[k].definition == DEF_DEPTH ? "#d95f02" : "#1b9e77", X + 6, Y + 4 + 11.0 * (k % 3 - 1),
                            methods[k].name);
                }
                fprintf(f, "<text x=\"%.0f\" y=\"%.0f\" fill=\"#1b9e77\">green: GP contact (against the egg's GP reference)</text>\n", x0, H - 12);
                fprintf(f, "<text x=\"%.0f\" y=\"%.0f\" fill=\"#d95f02\">orange: depth (against the true depth)</text>\n", x0 + 330, H - 12);
                fprintf(f, "</svg>\n");
                fclose(f);
                printf("\nplot: %s\n", svg_name);
            }
        }
        /* egg_wall_query: each egg set's first shape resting on the wall y = 0
           with light overlaps; error against the long-double reference */
        printf("\negg_wall_query (light overlaps on the wall y = 0): ns, overlap error / b median (max):\n");
        for (s = 1; s < NSETS - 1; ++s) {
            test_rng r = {900 + s};
            const double o[2] = {0.0, 0.0}, nrm[2] = {0.0, 1.0};
            egg_shape sh;
            egg_pose *q = (egg_pose *)malloc((size_t)n * sizeof(egg_pose));
            double t[REPS], acc = 0.0, *err = scratch;
            int rep;
            egg_shape_init(&sh, sqrt(sets[s].ab), 1.0 / sqrt(sets[s].ab), sets[s].K);
            for (i = 0; i < n; ++i) {
                ref_egg e;
                long double lowest[2];
                q[i].x = 0.0;
                q[i].y = 0.0;
                q[i].theta = rng_range(&r, -3.2, 3.2);
                ref_make(&e, sh.a, sh.b, sh.K, 0.0, 0.0, q[i].theta);
                q[i].y = -(double)ref_wall(&e, o, nrm, lowest) - sh.b * pow(10.0, rng_range(&r, -6.0, -2.0));
            }
            for (rep = 0; rep < REPS; ++rep) {
                const double t0 = now_ns();
                for (i = 0; i < n; ++i) {
                    egg_contact c;
                    egg_wall_query(&sh, &q[i], o, nrm, NULL, &c);
                    acc += c.overlap;
                }
                t[rep] = (now_ns() - t0) / n;
            }
            sink = acc;
            for (i = 0; i < n; ++i) {
                egg_contact c;
                ref_egg e;
                long double lowest[2];
                egg_wall_query(&sh, &q[i], o, nrm, NULL, &c);
                ref_make(&e, sh.a, sh.b, sh.K, q[i].x, q[i].y, q[i].theta);
                err[i] = fabs(c.overlap + (double)ref_wall(&e, o, nrm, lowest)) / sh.b;
            }
            {
                const double tm = median(t, REPS), em = median(err, n);
                printf("  %-14s %8.1f ns, %9.2g (%9.2g)\n", sets[s].name, tm, em, err[n - 1]);
                if (csv_name) {
                    FILE *c2 = fopen(csv_name, "a");
                    if (c2) {
                        fprintf(c2, "%s,light,egg_wall_query,wall,%.2f,,,,%.3g,%.3g,,,,,0,,,,\n", sets[s].name, tm, em, err[n - 1]);
                        fclose(c2);
                    }
                }
            }
            free(q);
        }
        if (csv_name) printf("table: %s\n", csv_name);
        free(p);
        free(ans);
        free(scratch);
        free(ellipse1);
        free(ellipse2);
        free(poly1);
        free(poly2);
    }
    return 0;
}
