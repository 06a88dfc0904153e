/* egg_bench: cost per query of every public call, side by side in one run.
 *
 *   egg_bench [--quick] [--out DIR]   (DIR: where the CSV and SVG files go)
 *   egg_bench --count CALL SHAPE REGIME   (one pass of one call, for callgrind;
 *        CALL: precheck touching contact penetration wall, SHAPE: 0-3, REGIME: 0-3 as below;
 *        or CALL shape_init / shape_metrics, SHAPE 0 (K = 0.6) or 1 (K = 0.99999);
 *        bench/count-instructions runs it under valgrind)
 *
 * Fixed-seed pairs of one shape each (circle, ellipse a/b = 2, eggs) in the
 * regimes far apart, near miss, light and moderate overlap; each call timed
 * over all pairs, the median of 7 repetitions reported in ns per query, and
 * as a ratio to the egg full query (Newton, default options) of the same
 * shape and regime.  For repeatable figures, count instructions instead:
 *   valgrind --tool=callgrind --toggle-collect=egg_contact_query egg_bench --quick
 *
 * Scenes: polydisperse packed scenes of N = 1e3, 1e4, 1e5 eggs (K <= 0.9,
 * a/b <= 3): the broad phase, then the contacts of its pairs one at a time
 * and by egg_batch_contacts (one thread, all cores), and the whole step.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "eggcontact.h"
#include "pairs.h"
#include "reference.h"
#include "scene.h"
#include "timing.h"

#include <unistd.h>

#define MAX_PAIRS 2000
#define REPS 7

typedef struct workload {
    egg_shape s;
    egg_pose q1[MAX_PAIRS], q2[MAX_PAIRS];
    int n;
} workload;

/* regime: 0 light, 1 moderate, 2 near miss, 3 far apart */
static void make_workload(workload *w, double a, double b, double K, int regime, int n, unsigned long long seed) {
    test_rng r;
    int i;
    r.s = seed;
    egg_shape_init(&w->s, a, b, K);
    w->n = n;
    for (i = 0; i < n; ++i) {
        double phi = rng_range(&r, 0.0, 6.283185307179586), d, delta, bmin = b < a ? b : a;
        egg_pose p = {0.0, 0.0, 0.0}, q = {0.0, 0.0, 0.0};
        p.theta = rng_range(&r, -3.2, 3.2);
        q.theta = rng_range(&r, -3.2, 3.2);
        d = contact_distance(&w->s, &p, &w->s, q, cos(phi), sin(phi));
        if (regime == 0) delta = -bmin * pow(10.0, rng_range(&r, -6.0, -2.0));
        else if (regime == 1) delta = -bmin * pow(10.0, rng_range(&r, -2.0, log10(0.2)));
        else if (regime == 2) delta = bmin * pow(10.0, rng_range(&r, -6.0, -1.0));
        else delta = 2.0 * w->s.rbound;
        q.x = (d + delta) * cos(phi);
        q.y = (d + delta) * sin(phi);
        w->q1[i] = p;
        w->q2[i] = q;
    }
}

enum { CALL_PRECHECK, CALL_TOUCHING, CALL_CONTACT, CALL_WALL, CALL_PENETRATION };

static volatile double sink; /* results are consumed: the work cannot be dropped */

static double time_call(const workload *w, int call, const egg_options *opt, double *iters) {
    double t[REPS], acc = 0;
    long it = 0;
    int rep, i;
    const double origin[2] = {0.0, -0.5}, normal[2] = {0.0, 1.0};
    for (rep = 0; rep < REPS; ++rep) {
        double t0 = now_ns();
        it = 0;
        for (i = 0; i < w->n; ++i) {
            egg_contact c;
            int touching = 0;
            switch (call) {
            case CALL_PRECHECK: acc += egg_precheck(&w->s, &w->q1[i], &w->s, &w->q2[i]); break;
            case CALL_TOUCHING: egg_touching(&w->s, &w->q1[i], &w->s, &w->q2[i], opt, &touching); acc += touching; break;
            case CALL_CONTACT:
                egg_contact_query(&w->s, &w->q1[i], &w->s, &w->q2[i], opt, &c);
                acc += c.overlap;
                it += c.iterations;
                break;
            case CALL_PENETRATION:
                egg_penetration_query(&w->s, &w->q1[i], &w->s, &w->q2[i], opt, &c);
                acc += c.overlap;
                it += c.iterations;
                break;
            default:
                egg_wall_query(&w->s, &w->q1[i], origin, normal, opt, &c);
                acc += c.overlap;
                it += c.iterations;
                break;
            }
        }
        t[rep] = (now_ns() - t0) / w->n;
    }
    sink = acc;
    if (iters) *iters = (double)it / w->n;
    return median(t, REPS);
}

static const struct { const char *name; double a, b, K; } shapes[] = {
    {"circle", 1.0, 1.0, 0.0},
    {"ellipse a/b=2", 1.41421356, 0.70710678, 0.0},
    {"egg a/b=2 K=0.6", 1.41421356, 0.70710678, 0.6},
    {"egg a/b=3 K=0.9", 1.73205081, 0.57735027, 0.9},
    /* the shapes of issue 24's goals: near full asymmetry, and elongated */
    {"egg a/b=2 K=0.95", 1.41421356, 0.70710678, 0.95},
    {"egg a/b=2 K=0.99", 1.41421356, 0.70710678, 0.99},
    {"egg a/b=4 K=0.6", 2.0, 0.5, 0.6},
    {"ellipse a/b=4", 2.0, 0.5, 0.0},
    {"egg a/b=10 K=0.6", 3.16227766, 0.31622777, 0.6},
};

/* The calls that --count makes, each behind a function of its own (external,
   so that its name stays), so that callgrind counts them and not the set-up
   (which calls egg_touching too). */
int measured_precheck(const workload *w, int i);
int measured_touching(const workload *w, int i, int *t);
int measured_contact(const workload *w, int i, egg_contact *c);
int measured_wall(const workload *w, int i, const double o[2], const double n[2], egg_contact *c);
int measured_penetration(const workload *w, int i, egg_contact *c);
int measured_shape_init(egg_shape *s, double a, double b, double K);
int measured_shape_metrics(const egg_shape *s, egg_metrics *m);
/* (not tail calls: callgrind would not count a jump as the function's own) */
static volatile int shape_status;
__attribute__((noinline)) int measured_shape_init(egg_shape *s, double a, double b, double K) {
    shape_status = egg_shape_init(s, a, b, K);
    return shape_status;
}
__attribute__((noinline)) int measured_shape_metrics(const egg_shape *s, egg_metrics *m) {
    shape_status = egg_shape_metrics(s, m);
    return shape_status;
}
__attribute__((noinline)) int measured_penetration(const workload *w, int i, egg_contact *c) {
    return egg_penetration_query(&w->s, &w->q1[i], &w->s, &w->q2[i], NULL, c);
}
__attribute__((noinline)) int measured_precheck(const workload *w, int i) {
    return egg_precheck(&w->s, &w->q1[i], &w->s, &w->q2[i]);
}
__attribute__((noinline)) int measured_touching(const workload *w, int i, int *t) {
    return egg_touching(&w->s, &w->q1[i], &w->s, &w->q2[i], NULL, t);
}
__attribute__((noinline)) int measured_contact(const workload *w, int i, egg_contact *c) {
    return egg_contact_query(&w->s, &w->q1[i], &w->s, &w->q2[i], NULL, c);
}
__attribute__((noinline)) int measured_wall(const workload *w, int i, const double o[2], const double n[2],
                                                   egg_contact *c) {
    return egg_wall_query(&w->s, &w->q1[i], o, n, NULL, c);
}

/* A packed scene and its candidate pairs (the broad phase's). */
static egg_pair *scene_pairs(test_scene *sc, int n, int *np) {
    egg_pair *p;
    scene_make(sc, n, 8, 4242 + n, 0.9, 3.0, 0.7, 0.0);
    egg_broad_phase(sc->n, sc->shapes, sc->nshapes, sc->shape_of, sc->poses, 0.0, NULL, 0, np);
    p = (egg_pair *)malloc((size_t)*np * sizeof *p);
    egg_broad_phase(sc->n, sc->shapes, sc->nshapes, sc->shape_of, sc->poses, 0.0, p, *np, np);
    return p;
}

int measured_batch(const test_scene *sc, const egg_pair *p, int np, egg_contact *c, int *count);
__attribute__((noinline)) int measured_batch(const test_scene *sc, const egg_pair *p, int np, egg_contact *c,
                                             int *count) {
    return egg_batch_contacts(sc->n, sc->shapes, sc->nshapes, sc->shape_of, sc->poses, p, np, EGG_LEVEL_CONTACT,
                              NULL, 1, NULL, c, np, count, NULL);
}

int measured_scene_one(const test_scene *sc, const egg_pair *p, egg_contact *c);
__attribute__((noinline)) int measured_scene_one(const test_scene *sc, const egg_pair *p, egg_contact *c) {
    return egg_contact_query(&sc->shapes[sc->shape_of[p->i]], &sc->poses[p->i], &sc->shapes[sc->shape_of[p->j]],
                             &sc->poses[p->j], NULL, c);
}

/* The same scene pairs one at a time (CALL "scene_one") or in one batch
   call ("scene_batch"): instructions per pair. */
static int count_scene(const char *call) {
    test_scene sc;
    int np, i, count;
    egg_pair *p = scene_pairs(&sc, 2000, &np);
    egg_contact *c = (egg_contact *)malloc((size_t)np * sizeof *c);
    double acc = 0;
    if (strcmp(call, "scene_batch") == 0) {
        measured_batch(&sc, p, np, c, &count);
        for (i = 0; i < count; ++i) acc += c[i].overlap;
    } else {
        for (i = 0; i < np; ++i) {
            measured_scene_one(&sc, &p[i], &c[0]);
            acc += c[0].overlap;
        }
    }
    sink = acc;
    printf("%d\n", np);
    free(c);
    free(p);
    scene_free(&sc);
    return 0;
}

/* The scene rows: broad phase, one at a time, batch, whole step. */
static void scene_rows(int quick) {
    static const int sizes[] = {1000, 10000, 100000};
    const int nsizes = quick ? 1 : 3;
    const long cores = sysconf(_SC_NPROCESSORS_ONLN);
    int k;
    printf("\nscenes (packed, polydisperse, K <= 0.9, a/b <= 3; median of %d runs):\n", REPS);
    printf("%8s %8s %9s | %10s %10s %10s %7s | %12s %12s\n", "eggs", "pairs", "broad ns", "one ns/pr",
           "batch ns/pr", "all-core", "b/one", "step pr/s x1", "pr/s all");
    for (k = 0; k < nsizes; ++k) {
        test_scene sc;
        int np, count, rep, i;
        egg_pair *p = scene_pairs(&sc, sizes[k], &np);
        egg_contact *c = (egg_contact *)malloc((size_t)np * sizeof *c);
        double tb[REPS], t1[REPS], tbat[REPS], tall[REPS], acc = 0;
        for (rep = 0; rep < REPS; ++rep) {
            double t0 = now_ns();
            egg_broad_phase(sc.n, sc.shapes, sc.nshapes, sc.shape_of, sc.poses, 0.0, p, np, &count);
            tb[rep] = now_ns() - t0;
            t0 = now_ns();
            for (i = 0; i < np; ++i) {
                egg_contact one;
                egg_contact_query(&sc.shapes[sc.shape_of[p[i].i]], &sc.poses[p[i].i], &sc.shapes[sc.shape_of[p[i].j]],
                                  &sc.poses[p[i].j], NULL, &one);
                acc += one.overlap;
            }
            t1[rep] = now_ns() - t0;
            t0 = now_ns();
            egg_batch_contacts(sc.n, sc.shapes, sc.nshapes, sc.shape_of, sc.poses, p, np, EGG_LEVEL_CONTACT, NULL, 1,
                               NULL, c, np, &count, NULL);
            tbat[rep] = now_ns() - t0;
            t0 = now_ns();
            egg_batch_contacts(sc.n, sc.shapes, sc.nshapes, sc.shape_of, sc.poses, p, np, EGG_LEVEL_CONTACT, NULL, 0,
                               NULL, c, np, &count, NULL);
            tall[rep] = now_ns() - t0;
            acc += count;
        }
        sink = acc;
        {
            const double b = median(tb, REPS), one = median(t1, REPS), bat = median(tbat, REPS);
            const double all = median(tall, REPS);
            printf("%8d %8d %9.1f | %10.1f %10.1f %10.1f %7.2f | %12.3g %12.3g\n", sc.n, np, b / sc.n, one / np,
                   bat / np, all / np, bat / one, np / ((b + bat) * 1e-9), np / ((b + all) * 1e-9));
        }
        free(c);
        free(p);
        scene_free(&sc);
    }
    printf("(broad ns: per egg; ns/pr: per candidate pair; all-core: %ld threads; b/one: batch / one at a time;\n"
           " step: broad phase + batch contacts, candidate pairs per second)\n", cores);
}

/* Accuracy of the depth against the long-double reference (ref_mtd, as in
   test_penetration): worst errors over `per_row` pairs of each shape and
   overlap regime, as fractions of the stated bounds. */
static void depth_accuracy(int per_row) {
    size_t sh;
    int reg, i;
    printf("\negg_penetration_query against the long-double reference (%d pairs per row; worst error as a\n"
           "fraction of the stated bound: depth 1e-9 min(b) + 1e-6 depth, normal 1e-6 rad):\n", per_row);
    printf("%-17s %-10s %12s %12s\n", "shape", "regime", "depth err", "normal err");
    for (sh = 1; sh < sizeof shapes / sizeof shapes[0]; ++sh)
        for (reg = 0; reg < 2; ++reg) {
            static workload w;
            double wd = 0.0, wn = 0.0;
            make_workload(&w, shapes[sh].a, shapes[sh].b, shapes[sh].K, reg, per_row, 500 + 10 * sh + reg);
            for (i = 0; i < w.n; ++i) {
                egg_contact c;
                ref_egg e1, e2;
                long double n[2], p1[2], p2[2], d;
                egg_penetration_query(&w.s, &w.q1[i], &w.s, &w.q2[i], NULL, &c);
                ref_make(&e1, w.s.a, w.s.b, w.s.K, w.q1[i].x, w.q1[i].y, w.q1[i].theta);
                ref_make(&e2, w.s.a, w.s.b, w.s.K, w.q2[i].x, w.q2[i].y, w.q2[i].theta);
                d = ref_mtd(&e1, &e2, n, p1, p2);
                wd = fmax(wd, fabs(c.overlap - (double)d) / (1e-9 * w.s.b + 1e-6 * (double)d));
                wn = fmax(wn, fabs(atan2(c.normal[0] * (double)n[1] - c.normal[1] * (double)n[0],
                                         c.normal[0] * (double)n[0] + c.normal[1] * (double)n[1])) / 1e-6);
            }
            printf("%-17s %-10s %12.3g %12.3g\n", shapes[sh].name, reg ? "moderate" : "light", wd, wn);
        }
}

/* GP contact against the true depth over the shape grid: for each a/b and
   K (both eggs the same shape), light and moderate overlaps, the ratio GP
   overlap / depth and the angle between the GP normal and the common
   normal; median and worst; as a table, a CSV and an SVG plot. */
static const double grid_ab[] = {1.0, 1.5, 2.0, 3.0, 4.0, 10.0};
static const double grid_K[] = {0.0, 0.3, 0.6, 0.9, 0.99};
#define GRID_AB 6
#define GRID_K 5

typedef struct gp_cell {
    double ratio_med, ratio_min, ratio_max, angle_med, angle_max;
} gp_cell;

/* One panel: for each a/b, the median (solid) and the worst (dotted) over K. */
static void svg_panel(FILE *f, double x0, double y0, double w, double h, const char *title, double ymin, double ymax,
                      int logy, gp_cell cells[GRID_AB][GRID_K], int which) {
    static const char *colours[GRID_AB] = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#e6ab02"};
    int a, k, worst;
#define PX(i) (x0 + w * (i) / (GRID_K - 1.0))
#define PY(v) (y0 + h - h * ((logy ? log10(v) : (v)) - (logy ? log10(ymin) : ymin)) / \
               ((logy ? log10(ymax) : ymax) - (logy ? log10(ymin) : ymin)))
    fprintf(f, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"none\" stroke=\"#888\"/>\n", x0, y0, w, h);
    fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"13\">%s</text>\n", x0, y0 - 8, title);
    for (k = 0; k < GRID_K; ++k)
        fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"11\" text-anchor=\"middle\">K=%g</text>\n", PX(k),
                y0 + h + 14, grid_K[k]);
    for (k = 0; k < 5; ++k) {
        const double v = logy ? ymin * pow(ymax / ymin, k / 4.0) : ymin + (ymax - ymin) * k / 4.0;
        fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"10\" text-anchor=\"end\">%.3g</text>\n", x0 - 4, PY(v) + 3, v);
    }
    for (worst = 0; worst < 2; ++worst)
        for (a = 0; a < GRID_AB; ++a) {
            fprintf(f, "<polyline fill=\"none\" stroke=\"%s\" stroke-width=\"%s\"%s points=\"", colours[a],
                    worst ? "1" : "2", worst ? " stroke-dasharray=\"2 3\"" : "");
            for (k = 0; k < GRID_K; ++k) {
                const gp_cell *c = &cells[a][k];
                double v = which == 0 ? (worst ? c->ratio_max : c->ratio_med) : (worst ? c->angle_max : c->angle_med);
                v = v < ymin ? ymin : v > ymax ? ymax : v;
                fprintf(f, "%.1f,%.1f ", PX(k), PY(v));
            }
            fprintf(f, "\"/>\n");
        }
    for (a = 0; a < GRID_AB; ++a)
        fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"11\" fill=\"%s\">a/b=%g</text>\n", x0 + w + 8,
                y0 + 14 + 15 * a, colours[a], grid_ab[a]);
#undef PX
#undef PY
}

static void gp_versus_depth(int per_cell, const char *out_dir) {
    static gp_cell cells[2][GRID_AB][GRID_K];
    double *ratio = (double *)malloc((size_t)per_cell * sizeof(double));
    double *angle = (double *)malloc((size_t)per_cell * sizeof(double));
    char path[1024];
    FILE *csv, *svg;
    int a, k, reg, i;
    test_rng r = {99};
    printf("\nGP contact against the true depth (egg_penetration_query), both eggs the same shape, %d pairs per cell:\n",
           per_cell);
    printf("  ratio = GP overlap |P1 - P2| / depth, angle = between the GP normal and the common normal (rad)\n");
    printf("%8s %6s | %-36s | %-36s\n", "", "", "light overlap (1e-6..1e-2 b)", "moderate overlap (1e-2..0.2 b)");
    printf("%8s %6s | %8s %8s %8s %9s | %8s %8s %8s %9s\n", "a/b", "K", "ratio", "max", "angle", "max", "ratio", "max",
           "angle", "max");
    snprintf(path, sizeof path, "%s/gp_vs_depth.csv", out_dir);
    csv = fopen(path, "w");
    if (csv) fprintf(csv, "a_over_b,K,regime,ratio_median,ratio_min,ratio_max,angle_median,angle_max\n");
    for (a = 0; a < GRID_AB; ++a)
        for (k = 0; k < GRID_K; ++k) {
            for (reg = 0; reg < 2; ++reg) {
                egg_shape sh;
                gp_cell *cell = &cells[reg][a][k];
                egg_shape_init(&sh, sqrt(grid_ab[a]), 1.0 / sqrt(grid_ab[a]), grid_K[k]);
                for (i = 0; i < per_cell; ++i) {
                    egg_pose q1 = {0.0, 0.0, 0.0}, q2 = {0.0, 0.0, 0.0};
                    egg_contact gp, mtd;
                    const double phi = rng_range(&r, 0.0, 6.283185307179586), b = sh.b;
                    double d, delta;
                    q1.theta = rng_range(&r, -3.2, 3.2);
                    q2.theta = rng_range(&r, -3.2, 3.2);
                    d = contact_distance(&sh, &q1, &sh, q2, cos(phi), sin(phi));
                    delta = b * (reg == 0 ? pow(10.0, rng_range(&r, -6.0, -2.0)) : pow(10.0, rng_range(&r, -2.0, log10(0.2))));
                    q2.x = (d - delta) * cos(phi);
                    q2.y = (d - delta) * sin(phi);
                    egg_contact_query(&sh, &q1, &sh, &q2, NULL, &gp);
                    egg_penetration_query(&sh, &q1, &sh, &q2, NULL, &mtd);
                    ratio[i] = mtd.overlap > 0.0 ? gp.overlap / mtd.overlap : 1.0;
                    angle[i] = fabs(atan2(gp.normal[0] * mtd.normal[1] - gp.normal[1] * mtd.normal[0],
                                          gp.normal[0] * mtd.normal[0] + gp.normal[1] * mtd.normal[1]));
                }
                cell->ratio_med = median(ratio, per_cell); /* (sorts) */
                cell->ratio_min = ratio[0];
                cell->ratio_max = ratio[per_cell - 1];
                cell->angle_med = median(angle, per_cell);
                cell->angle_max = angle[per_cell - 1];
                if (csv)
                    fprintf(csv, "%g,%g,%s,%.6g,%.6g,%.6g,%.6g,%.6g\n", grid_ab[a], grid_K[k], reg ? "moderate" : "light",
                            cell->ratio_med, cell->ratio_min, cell->ratio_max, cell->angle_med, cell->angle_max);
            }
            printf("%8g %6g | %8.3f %8.3f %8.3f %9.3f | %8.3f %8.3f %8.3f %9.3f\n", grid_ab[a], grid_K[k],
                   cells[0][a][k].ratio_med, cells[0][a][k].ratio_max, cells[0][a][k].angle_med, cells[0][a][k].angle_max,
                   cells[1][a][k].ratio_med, cells[1][a][k].ratio_max, cells[1][a][k].angle_med, cells[1][a][k].angle_max);
        }
    if (csv) fclose(csv);
    snprintf(path, sizeof path, "%s/gp_vs_depth.svg", out_dir);
    svg = fopen(path, "w");
    if (svg) {
        fprintf(svg, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"980\" height=\"700\" font-family=\"sans-serif\">\n"
                     "<rect width=\"980\" height=\"700\" fill=\"white\"/>\n");
        svg_panel(svg, 60, 40, 330, 260, "GP overlap / true depth, light overlaps (median, worst dotted)", 0.9, 20.0, 1,
                  cells[0], 0);
        svg_panel(svg, 560, 40, 330, 260, "angle GP normal / common normal (rad), light", 0.0, 1.6, 0, cells[0], 1);
        svg_panel(svg, 60, 390, 330, 260, "GP overlap / true depth, moderate overlaps", 0.9, 20.0, 1, cells[1], 0);
        svg_panel(svg, 560, 390, 330, 260, "angle GP normal / common normal (rad), moderate", 0.0, 1.6, 0, cells[1], 1);
        fprintf(svg, "</svg>\n");
        fclose(svg);
    }
    printf("(written: %s/gp_vs_depth.csv and %s/gp_vs_depth.svg)\n", out_dir, out_dir);
    free(ratio);
    free(angle);
}

/* Shape set-up of a polydisperse draw: 100 shapes, a in [1, 1.01], b = 0.6,
   at K = 0.6 (kind 0) or K = 0.99999 (kind 1). */
static int count_shapes(const char *call, int kind) {
    static volatile double b = 0.6; /* (read at run time: no clone of the callee for constants) */
    const double K = kind ? 0.99999 : 0.6;
    double acc = 0;
    int i;
    for (i = 0; i < 100; ++i) {
        egg_shape s;
        egg_metrics m;
        const double a = 1.0 + 0.01 * i / 100.0;
        if (strcmp(call, "shape_init") == 0) {
            measured_shape_init(&s, a, b, K);
            acc += s.rbound;
        } else {
            egg_shape_init(&s, a, b, K);
            measured_shape_metrics(&s, &m);
            acc += m.perimeter;
        }
    }
    sink = acc;
    printf("%d\n", 100);
    return 0;
}

/* Shape set-up, as a polydisperse scene pays it once per particle: ns per
   egg_shape_init and per egg_shape_metrics over 100 shapes (a in [1, 1.01],
   b = 0.6), at K = 0.6 and K = 0.99999, median of REPS runs. */
static void shape_rows(void) {
    static const double Ks[] = {0.6, 0.99999};
    size_t k;
    printf("\nshape set-up (100 shapes a = 1..1.01, b = 0.6; ns per call; instructions: bench/count-instructions):\n");
    printf("%-10s %14s %14s %26s\n", "K", "shape_init", "shape_metrics", "1e6 shapes, init+metrics");
    for (k = 0; k < sizeof Ks / sizeof Ks[0]; ++k) {
        double ti[REPS], tm[REPS], acc = 0, init_ns, metrics_ns;
        int rep, i;
        for (rep = 0; rep < REPS; ++rep) {
            egg_shape s[100];
            egg_metrics m;
            double t0 = now_ns();
            for (i = 0; i < 100; ++i) egg_shape_init(&s[i], 1.0 + 0.01 * i / 100.0, 0.6, Ks[k]);
            ti[rep] = (now_ns() - t0) / 100;
            t0 = now_ns();
            for (i = 0; i < 100; ++i) {
                egg_shape_metrics(&s[i], &m);
                acc += m.J;
            }
            tm[rep] = (now_ns() - t0) / 100;
        }
        sink = acc;
        init_ns = median(ti, REPS);
        metrics_ns = median(tm, REPS);
        printf("%-10g %14.0f %14.0f %24.2f s\n", Ks[k], init_ns, metrics_ns, (init_ns + metrics_ns) * 1e6 * 1e-9);
    }
}

/* One pass of one call over the pairs: what callgrind counts. */
static int count_mode(const char *call, int shape, int regime) {
    if (strncmp(call, "scene", 5) == 0) return count_scene(call);
    if (strncmp(call, "shape_", 6) == 0) return count_shapes(call, shape);
    static workload w;
    const double origin[2] = {0.0, -0.5}, normal[2] = {0.0, 1.0};
    double acc = 0;
    int i;
    make_workload(&w, shapes[shape].a, shapes[shape].b, shapes[shape].K, regime, 1000, 1000 + shape * 10 + regime);
    for (i = 0; i < w.n; ++i) {
        egg_contact c;
        int t = 0;
        if (strcmp(call, "precheck") == 0) acc += measured_precheck(&w, i);
        else if (strcmp(call, "touching") == 0) { measured_touching(&w, i, &t); acc += t; }
        else if (strcmp(call, "contact") == 0) { measured_contact(&w, i, &c); acc += c.overlap; }
        else if (strcmp(call, "penetration") == 0) { measured_penetration(&w, i, &c); acc += c.overlap; }
        else { measured_wall(&w, i, origin, normal, &c); acc += c.overlap; }
    }
    sink = acc;
    printf("%d\n", w.n);
    return 0;
}

int main(int argc, char **argv) {
    static workload w;
    const int quick = argc > 1 && strcmp(argv[1], "--quick") == 0;
    const char *out_dir = argc > 2 && strcmp(argv[argc - 2], "--out") == 0 ? argv[argc - 1] : ".";
    if (argc == 5 && strcmp(argv[1], "--count") == 0) return count_mode(argv[2], atoi(argv[3]), atoi(argv[4]));
    const int n = quick ? 100 : MAX_PAIRS;
    const char *regimes[] = {"light", "moderate", "near miss", "far apart"};
    size_t s;
    int reg;
    egg_options newton, gsl, checked;
    egg_options_default(&newton);
    gsl = newton;
    gsl.solver = EGG_SOLVER_GSL;
    checked = newton;
    checked.solver = EGG_SOLVER_CHECKED;

    printf("eggcontact %s benchmark%s: %d pairs per row, median of %d runs, ns per query\n", egg_version_string(),
           quick ? " (quick)" : "", n, REPS);
    printf("(ratios: to the full Newton query of the same row; times on a shared machine are noisy,\n"
           " callgrind instruction counts are the repeatable measure)\n\n");
    printf("%-17s %-10s %9s %9s %9s %9s %9s %9s %9s %8s %8s %8s\n", "shape", "regime", "precheck", "touching",
           "contact", "iters", "GSL", "checked", "depth", "touch/c", "GSL/c", "depth/c");
    for (s = 0; s < sizeof shapes / sizeof shapes[0]; ++s) {
        for (reg = 0; reg < 4; ++reg) {
            double tp, tt, tc, tg, tk, tm, it;
            make_workload(&w, shapes[s].a, shapes[s].b, shapes[s].K, reg, n, 1000 + s * 10 + reg);
            tp = time_call(&w, CALL_PRECHECK, NULL, NULL);
            tt = time_call(&w, CALL_TOUCHING, &newton, NULL);
            tc = time_call(&w, CALL_CONTACT, &newton, &it);
            tg = time_call(&w, CALL_CONTACT, &gsl, NULL);
            tk = time_call(&w, CALL_CONTACT, &checked, NULL);
            tm = time_call(&w, CALL_PENETRATION, &newton, NULL);
            printf("%-17s %-10s %9.1f %9.1f %9.1f %9.2f %9.1f %9.1f %9.1f %8.2f %8.1f %8.2f\n", shapes[s].name,
                   regimes[reg], tp, tt, tc, it, tg, tk, tm, tt / tc, tg / tc, tm / tc);
        }
    }
    printf("\nwall query (egg a/b=2 K=0.6 resting on y = -0.5):\n");
    {
        double tw, it;
        make_workload(&w, 1.41421356, 0.70710678, 0.6, 3, n, 77);
        tw = time_call(&w, CALL_WALL, &newton, &it);
        printf("  %.1f ns per query, %.2f iterations\n", tw, it);
    }
    shape_rows();
    scene_rows(quick);
    depth_accuracy(quick ? 2 : 16);
    gp_versus_depth(quick ? 4 : 40, out_dir);
    return 0;
}
