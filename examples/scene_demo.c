/* scene_demo: the main job.  A few hundred polydisperse eggs of mixed K and
 * a/b fall into a box and settle under gravity (a short DEM run: linear
 * spring-dashpot contacts, Coulomb-limited sliding damping, rotation), every
 * step asking the library for all contacts at once: a Verlet neighbour list
 * from egg_broad_phase, the contacts from egg_batch_contacts, the walls from
 * egg_wall_query.  Prints a summary and writes an SVG picture: eggs outlined,
 * contact points marked, normals drawn, walls shown.
 *
 *   scene_demo [--n N] [--K KMAX] [--aspect AMAX] [--seed S] [--steps M]
 *              [--threads T] [--contact depth|gp] [--svg FILE]
 *
 * The contact is the common normal (EGG_LEVEL_DEPTH, egg_penetration_query)
 * unless --contact gp asks for the paper's GP contact (EGG_LEVEL_CONTACT): a
 * force along the common normal is the gradient of kn depth^2 / 2, so an
 * elastic collision keeps its energy; the GP force does work over a
 * collision (README, "Which contact to use").
 *
 * Copy from here: every call checks its status. */
#define _POSIX_C_SOURCE 199309L /* clock_gettime */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "eggcontact.h"

#define NSHAPES 8
#define PI 3.14159265358979323846

typedef struct settings {
    int n, steps, threads, level; /* level: EGG_LEVEL_DEPTH or EGG_LEVEL_CONTACT */
    double kmax, amax;
    unsigned long seed;
    const char *svg;
} settings;

typedef struct particle { /* what the DEM code keeps; the library sees only poses */
    double vx, vy, w;      /* velocity of the mass centre, angular velocity */
    double fx, fy, torque; /* accumulated this step */
    double mass, inertia;
} particle;

static void check(int status, const char *what) {
    if (status != EGG_OK) {
        fprintf(stderr, "scene_demo: %s: %s\n", what, egg_strerror(status));
        exit(1);
    }
}

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

static double uniform(unsigned long *s) { /* a small LCG: the same scene everywhere */
    *s = *s * 6364136223846793005UL + 1442695040888963407UL;
    return (double)(*s >> 11) / 9007199254740992.0;
}

static void *grow(void *p, size_t bytes) {
    void *q = realloc(p, bytes);
    if (!q && bytes) {
        fprintf(stderr, "scene_demo: out of memory\n");
        exit(1);
    }
    return q;
}

static int parse(int argc, char **argv, settings *s) {
    int i;
    for (i = 1; i < argc; ++i) {
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(argv[i], "--help") || !v) return 0;
        if (!strcmp(argv[i], "--n")) s->n = atoi(v);
        else if (!strcmp(argv[i], "--K")) s->kmax = atof(v);
        else if (!strcmp(argv[i], "--aspect")) s->amax = atof(v);
        else if (!strcmp(argv[i], "--seed")) s->seed = strtoul(v, NULL, 10);
        else if (!strcmp(argv[i], "--steps")) s->steps = atoi(v);
        else if (!strcmp(argv[i], "--threads")) s->threads = atoi(v);
        else if (!strcmp(argv[i], "--svg")) s->svg = v;
        else if (!strcmp(argv[i], "--contact") && !strcmp(v, "depth")) s->level = EGG_LEVEL_DEPTH;
        else if (!strcmp(argv[i], "--contact") && !strcmp(v, "gp")) s->level = EGG_LEVEL_CONTACT;
        else return 0;
        ++i;
    }
    return s->n >= 1 && s->n <= 1000000 && s->kmax >= 0.0 && s->kmax < 1.0 && s->amax >= 1.0 && s->amax <= 20.0 &&
           s->steps >= 1 && s->threads >= 0;
}

/* Force of one contact on particle j (and its opposite on i): normal
   spring-dashpot, sliding damping capped by friction.  i < 0: j against a
   wall (whose contact normal points from the egg into the wall). */
static void contact_force(particle *p, const egg_pose *q, int i, int j, const egg_contact *c, double kn) {
    const double *x = c->point, n[2] = {i < 0 ? -c->normal[0] : c->normal[0], i < 0 ? -c->normal[1] : c->normal[1]};
    const double rjx = x[0] - q[j].x, rjy = x[1] - q[j].y;
    double vx = p[j].vx - p[j].w * rjy, vy = p[j].vy + p[j].w * rjx; /* velocity of j at the point ... */
    double m = p[j].mass, vn, fn, tx, ty, vt, ft, fx, fy;
    if (i >= 0) { /* ... relative to i's */
        const double rix = x[0] - q[i].x, riy = x[1] - q[i].y;
        vx -= p[i].vx - p[i].w * riy;
        vy -= p[i].vy + p[i].w * rix;
        m = p[i].mass * p[j].mass / (p[i].mass + p[j].mass);
    }
    vn = vx * n[0] + vy * n[1];
    fn = kn * c->overlap - 2.0 * 0.3 * sqrt(kn * m) * vn; /* damping ratio 0.3 */
    if (fn < 0.0) fn = 0.0;                               /* no pull */
    tx = vx - vn * n[0];
    ty = vy - vn * n[1];
    vt = sqrt(tx * tx + ty * ty);
    ft = vt > 0.0 ? fmin(2.0 * sqrt(kn * m) * vt, 0.5 * fn) / vt : 0.0; /* friction coefficient 0.5 */
    fx = fn * n[0] - ft * tx;
    fy = fn * n[1] - ft * ty;
    p[j].fx += fx;
    p[j].fy += fy;
    p[j].torque += rjx * fy - rjy * fx;
    if (i >= 0) {
        p[i].fx -= fx;
        p[i].fy -= fy;
        p[i].torque -= (x[0] - q[i].x) * fy - (x[1] - q[i].y) * fx;
    }
}

/* The egg's outline as an SVG path (its boundary, sampled). */
static void svg_egg(FILE *f, const egg_shape *s, const egg_pose *q) {
    int k;
    const double c = cos(q->theta), sn = sin(q->theta);
    fprintf(f, "<path d=\"");
    for (k = 0; k < 48; ++k) {
        const double t = 2.0 * PI * k / 48, x = s->a * cos(t) - s->xc;
        const double y = s->b * sin(t) / sqrt(1.0 + s->K * cos(t));
        fprintf(f, "%c%.4f %.4f", k ? 'L' : 'M', q->x + c * x - sn * y, q->y + sn * x + c * y);
    }
    fprintf(f, "Z\" fill=\"%s\" stroke=\"#333\" stroke-width=\"0.03\"/>\n", s->K > 0 ? "#f3e2b3" : "#cfe0f0");
}

static void write_svg(const char *name, const egg_shape *shapes, const int *shape_of, const egg_pose *q, int n,
                      double width, double height, const egg_contact *c, int nc, const egg_contact *wc, int nw,
                      double scale) {
    int k;
    FILE *f = fopen(name, "w");
    if (!f) {
        fprintf(stderr, "scene_demo: cannot write %s\n", name);
        exit(1);
    }
    /* y up: the picture is flipped by the group's transform */
    fprintf(f, "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"%.3f %.3f %.3f %.3f\" width=\"900\">\n",
            -1.0, -height - 1.0, width + 2.0, height + 2.0);
    fprintf(f, "<rect x=\"-1\" y=\"%.3f\" width=\"%.3f\" height=\"%.3f\" fill=\"white\"/>\n", -height - 1.0,
            width + 2.0, height + 2.0);
    fprintf(f, "<g transform=\"scale(1,-1)\">\n");
    fprintf(f, "<path d=\"M0 %.3f L0 0 L%.3f 0 L%.3f %.3f\" fill=\"none\" stroke=\"black\" stroke-width=\"0.15\"/>\n",
            height, width, width, height);
    for (k = 0; k < n; ++k) svg_egg(f, &shapes[shape_of[k]], &q[k]);
    for (k = 0; k < nc + nw; ++k) {
        const egg_contact *e = k < nc ? &c[k] : &wc[k - nc];
        fprintf(f, "<line x1=\"%.4f\" y1=\"%.4f\" x2=\"%.4f\" y2=\"%.4f\" stroke=\"#1060c0\" stroke-width=\"0.04\"/>\n",
                e->point[0], e->point[1], e->point[0] + scale * e->normal[0], e->point[1] + scale * e->normal[1]);
        fprintf(f, "<circle cx=\"%.4f\" cy=\"%.4f\" r=\"0.09\" fill=\"#d02020\"/>\n", e->point[0], e->point[1]);
    }
    fprintf(f, "</g>\n</svg>\n");
    fclose(f);
}

int main(int argc, char **argv) {
    settings set = {400, 4000, 1, EGG_LEVEL_DEPTH, 0.8, 2.5, 1, "scene.svg"};
    egg_shape shapes[NSHAPES];
    egg_metrics met;
    int *shape_of, k, step, npairs = 0, cap_pairs = 0, cap_contacts = 0, ncontacts = 0, nwall = 0, side, escaped = 0;
    egg_pose *q, *q_built;
    particle *p;
    egg_pair *pairs = NULL;
    egg_contact *contacts = NULL, *walls;
    int *which = NULL, *near;
    egg_batch_stats stats;
    double rmax = 0.0, dmean = 0.0, width, height, kn, dt, drag, mmin = 1e300, margin, t_batch = 0.0;
    double peak = 0.0, queried = 0.0, found = 0.0, kinetic = 0.0, ov_sum = 0.0, ov_max = 0.0, ov_rel_max = 0.0, iters = 0.0;
    long rebuilds = 0;
    unsigned long seed0;
    const double gravity = 10.0;
    /* floor, left and right walls: a point on each, the normal into the box */
    double wall_o[3][2] = {{0, 0}, {0, 0}, {0, 0}};
    const double wall_n[3][2] = {{0, 1}, {1, 0}, {-1, 0}};

    if (!parse(argc, argv, &set)) {
        fprintf(stderr, "usage: scene_demo [--n N] [--K KMAX<1] [--aspect AMAX] [--seed S] [--steps M] "
                        "[--threads T] [--contact depth|gp] [--svg FILE]\n");
        return 2;
    }
    seed0 = set.seed;
    /* a few shape records, shared by all particles: one circle, one ellipse, eggs */
    for (k = 0; k < NSHAPES; ++k) {
        const double size = 0.6 + 0.8 * uniform(&set.seed), ab = 1.0 + (set.amax - 1.0) * uniform(&set.seed);
        const double K = k == 0 || k == 1 ? 0.0 : set.kmax * uniform(&set.seed);
        check(egg_shape_init(&shapes[k], k == 0 ? size : size * sqrt(ab), k == 0 ? size : size / sqrt(ab), K),
              "egg_shape_init");
        if (shapes[k].rbound > rmax) rmax = shapes[k].rbound;
        dmean += 2.0 * shapes[k].rbound / NSHAPES;
    }
    shape_of = (int *)grow(NULL, set.n * sizeof(int));
    q = (egg_pose *)grow(NULL, set.n * sizeof(egg_pose));
    q_built = (egg_pose *)grow(NULL, set.n * sizeof(egg_pose));
    p = (particle *)grow(NULL, set.n * sizeof(particle));
    walls = (egg_contact *)grow(NULL, 3 * set.n * sizeof(egg_contact));
    /* the box: about sqrt(n) mean sizes wide.  The eggs are dropped one by
       one: each is lowered, at a few random places and angles, as far as it
       goes without touching an egg already there (egg_touching) or the floor,
       and kept where it went lowest; the DEM run then settles them. */
    width = ceil(sqrt((double)set.n)) * 1.1 * dmean;
    wall_o[2][0] = width;
    height = 0.0;
    near = (int *)grow(NULL, set.n * sizeof(int));
    for (k = 0; k < set.n; ++k) {
        const egg_shape *s;
        int j, trial, it, nnear;
        double r, best = 1e300;
        egg_pose best_pose = {0, 0, 0};
        shape_of[k] = (int)(uniform(&set.seed) * NSHAPES);
        s = &shapes[shape_of[k]];
        r = s->rbound;
        for (trial = 0; trial < 8; ++trial) {
            egg_pose at;
            double lo = 0.0, hi = r; /* hi: free (its bounding circle clear of all others) */
            at.x = r + (width - 2.0 * r) * uniform(&set.seed);
            at.theta = 2.0 * PI * uniform(&set.seed);
            for (j = 0, nnear = 0; j < k; ++j) {
                const double reach = r + shapes[shape_of[j]].rbound, dx = at.x - q[j].x;
                if (fabs(dx) >= reach) continue;
                near[nnear++] = j;
                if (q[j].y + sqrt(reach * reach - dx * dx) > hi) hi = q[j].y + sqrt(reach * reach - dx * dx);
            }
            for (it = 0; it < 24; ++it) { /* bisection: the lowest free height */
                int touching = 0, m;
                egg_contact floor_contact;
                at.y = 0.5 * (lo + hi);
                check(egg_wall_query(s, &at, wall_o[0], wall_n[0], NULL, &floor_contact), "egg_wall_query");
                touching = floor_contact.touching;
                for (m = 0; m < nnear && !touching; ++m) {
                    const egg_shape *sm = &shapes[shape_of[near[m]]];
                    if (egg_precheck(s, &at, sm, &q[near[m]])) /* (cheap: most are apart) */
                        check(egg_touching(s, &at, sm, &q[near[m]], NULL, &touching), "egg_touching");
                }
                if (touching) lo = at.y;
                else hi = at.y;
            }
            if (hi < best) {
                best = hi;
                best_pose = at;
            }
        }
        q[k] = best_pose;
        q[k].y = best + 1e-3 * dmean; /* a hair above: no overlap to start with */
        if (q[k].y + r > height) height = q[k].y + r;
        check(egg_shape_metrics(s, &met), "egg_shape_metrics");
        memset(&p[k], 0, sizeof p[k]);
        p[k].mass = met.area; /* density 1 */
        p[k].inertia = met.J;
        if (p[k].mass < mmin) mmin = p[k].mass;
    }
    free(near);
    side = (int)ceil(height / dmean); /* layers, about */
    /* stiff enough for overlaps of ~0.5% of a size under the pile's weight */
    kn = 1500.0 * gravity * side * mmin / dmean;
    dt = 0.2 * sqrt(mmin / kn);
    drag = gravity / sqrt(gravity * dmean); /* air drag: falls no faster than sqrt(g d) */
    margin = 0.1 * dmean;

    for (step = 0; step < set.steps; ++step) {
        double t0, disp2 = 0.0;
        int need;
        /* the Verlet list: rebuilt when a pair could have closed in by the margin */
        for (k = 0; k < set.n; ++k) {
            const double dx = q[k].x - q_built[k].x, dy = q[k].y - q_built[k].y;
            if (dx * dx + dy * dy > disp2) disp2 = dx * dx + dy * dy;
        }
        if (step == 0 || 2.0 * sqrt(disp2) > margin) {
            int st = egg_broad_phase(set.n, shapes, NSHAPES, shape_of, q, margin, pairs, cap_pairs, &need);
            if (st == EGG_ERANGE) { /* grow and ask again */
                cap_pairs = need + need / 4;
                pairs = (egg_pair *)grow(pairs, cap_pairs * sizeof(egg_pair));
                st = egg_broad_phase(set.n, shapes, NSHAPES, shape_of, q, margin, pairs, cap_pairs, &need);
            }
            check(st, "egg_broad_phase");
            npairs = need;
            memcpy(q_built, q, set.n * sizeof(egg_pose));
            ++rebuilds;
        }
        /* all pair contacts at once */
        t0 = now();
        {
            int st = egg_batch_contacts(set.n, shapes, NSHAPES, shape_of, q, pairs, npairs, set.level, NULL,
                                        set.threads, which, contacts, cap_contacts, &ncontacts, &stats);
            if (st == EGG_ERANGE) {
                cap_contacts = ncontacts + ncontacts / 4 + 16;
                contacts = (egg_contact *)grow(contacts, cap_contacts * sizeof(egg_contact));
                which = (int *)grow(which, cap_contacts * sizeof(int));
                st = egg_batch_contacts(set.n, shapes, NSHAPES, shape_of, q, pairs, npairs, set.level, NULL,
                                        set.threads, which, contacts, cap_contacts, &ncontacts, &stats);
            }
            check(st, "egg_batch_contacts");
        }
        t_batch += now() - t0;
        queried += npairs;
        found += ncontacts;
        /* forces: contacts (the pair indices come back in egg_pair order) */
        for (k = 0; k < set.n; ++k) {
            p[k].fx = 0.0;
            p[k].fy = -gravity * p[k].mass;
            p[k].torque = 0.0;
        }
        for (k = 0; k < ncontacts; ++k) { /* which[k]: the pair of contact k */
            const egg_pair *pr = &pairs[which[k]];
            contact_force(p, q, pr->i, pr->j, &contacts[k], kn);
        }
        nwall = 0;
        for (k = 0; k < set.n; ++k) {
            int w;
            for (w = 0; w < 3; ++w) {
                egg_contact *wc = &walls[nwall];
                const double height_above = wall_n[w][0] * (q[k].x - wall_o[w][0]) + wall_n[w][1] * (q[k].y - wall_o[w][1]);
                if (height_above > shapes[shape_of[k]].rbound) continue; /* clear of this wall */
                check(egg_wall_query(&shapes[shape_of[k]], &q[k], wall_o[w], wall_n[w], NULL, wc),
                      "egg_wall_query");
                if (!wc->touching) continue;
                contact_force(p, q, -1, k, wc, kn);
                ++nwall;
            }
        }
        if (step % 100 == 0) { /* the kinetic energy's peak, to tell how far the settling went */
            double e = 0.0;
            for (k = 0; k < set.n; ++k)
                e += 0.5 * p[k].mass * (p[k].vx * p[k].vx + p[k].vy * p[k].vy) + 0.5 * p[k].inertia * p[k].w * p[k].w;
            if (e > peak) peak = e;
        }
        /* semi-implicit Euler, with the drag (implicit); over the last half
           of the run the drag grows twentyfold, bringing the pile to rest */
        for (k = 0; k < set.n; ++k) {
            const double slow = 1.0 / (1.0 + (2 * step < set.steps ? drag : 20.0 * drag) * dt);
            p[k].vx = (p[k].vx + dt * p[k].fx / p[k].mass) * slow;
            p[k].vy = (p[k].vy + dt * p[k].fy / p[k].mass) * slow;
            p[k].w = (p[k].w + dt * p[k].torque / p[k].inertia) * slow;
            q[k].x += dt * p[k].vx;
            q[k].y += dt * p[k].vy;
            q[k].theta += dt * p[k].w;
        }
    }
    /* the settled scene */
    for (k = 0; k < set.n; ++k) {
        kinetic += 0.5 * p[k].mass * (p[k].vx * p[k].vx + p[k].vy * p[k].vy) + 0.5 * p[k].inertia * p[k].w * p[k].w;
        if (!(q[k].x > -rmax && q[k].x < width + rmax && q[k].y > -rmax)) ++escaped;
    }
    for (k = 0; k < ncontacts; ++k) {
        const double o = contacts[k].overlap, b = fmin(shapes[shape_of[pairs[which[k]].i]].b,
                                                       shapes[shape_of[pairs[which[k]].j]].b);
        ov_sum += o;
        if (o > ov_max) ov_max = o;
        if (o / b > ov_rel_max) ov_rel_max = o / b;
    }
    iters = stats.pairs > stats.rejected ? stats.iterations / (stats.pairs - stats.rejected) : 0.0;
    printf("eggcontact %s scene demo: %d eggs (K up to %.2f, a/b up to %.2f, seed %lu), %d DEM steps\n",
           egg_version_string(), set.n, set.kmax, set.amax, seed0, set.steps);
    printf("  contact                  %s\n", set.level == EGG_LEVEL_DEPTH
                                                 ? "depth (the common normal, egg_penetration_query; --contact gp: the paper's)"
                                                 : "gp (the paper's GP contact, egg_contact_query; its force does work)");
    printf("  box                      %.2f wide; kinetic energy %.3g, %.2g of its peak\n", width, kinetic,
           peak > 0.0 ? kinetic / peak : 0.0);
    printf("  neighbour list           %d candidate pairs (margin %.3f), rebuilt %ld times\n", npairs, margin,
           rebuilds);
    printf("  pre-check rejections     %d of %d (bounding circles apart at this step)\n", stats.rejected,
           stats.pairs);
    printf("  contacts                 %d between eggs, %d with walls\n", ncontacts, nwall);
    printf("  overlap                  mean %.3g, max %.3g (%.2f%% of the smaller b)\n",
           ncontacts ? ov_sum / ncontacts : 0.0, ov_max, 100.0 * ov_rel_max);
    printf("  solver iterations        %.2f per pair past the pre-check\n", iters);
    printf("  speed (%d thread%s)       %.3g candidate pairs/s through egg_batch_contacts, %.3g contacts/s\n",
           set.threads, set.threads == 1 ? "" : "s", queried / t_batch, found / t_batch);
    write_svg(set.svg, shapes, shape_of, q, set.n, width, height, contacts, ncontacts, walls, nwall, 0.35 * dmean);
    printf("  picture                  %s (eggs, contact points, normals, walls)\n", set.svg);
    free(shape_of);
    free(q);
    free(q_built);
    free(p);
    free(walls);
    free(pairs);
    free(contacts);
    free(which);
    if (escaped) {
        fprintf(stderr, "scene_demo: %d eggs left the box\n", escaped);
        return 1;
    }
    if (ov_rel_max > 0.05) {
        fprintf(stderr, "scene_demo: an overlap of %.1f%% of a size: the time step is too long\n", 100 * ov_rel_max);
        return 1;
    }
    return 0;
}
