/* Shape metrics by brute force in long double, for the metric sweep: only
 * the definitions of docs/definitions.md ("The egg", "Metrics"), no code or
 * method shared with the library (which uses closed forms, a change of
 * variable and Newton searches).
 *
 * The boundary is split at t = pi/2; the pointed half is parametrised by t,
 * the blunt half by tau = pi - t, so that 1 + cos t = 2 sin^2(tau/2) keeps its
 * digits at the flat face.  Each half is cut into panels halved 64 times
 * towards its ends and towards the widest point (where every integrand and
 * the boundary's curvature change on the smallest scales: the tips when a/b
 * is large, the sides when it is small, the flat face's corners as K -> 1),
 * and each panel gets 20-point Gauss-Legendre.  Integrals are sums over
 * these nodes; extrema are the best node refined by ternary search. */
#include "reference.h"

#include <math.h>
#include <stddef.h>
#include <stdlib.h>

#define MR_PI 3.141592653589793238462643383279502884L
#define GL_N 20
#define LEVELS 64
#define MAX_NODES (6 * (LEVELS + 1) * GL_N)

static long double sq(long double x) { return x * x; }

/* 20-point Gauss-Legendre on [-1, 1], by Newton on the Legendre polynomial. */
static long double gl_x[GL_N], gl_w[GL_N];
static void gauss_legendre(void) {
    int i, k, it;
    if (gl_w[0] > 0) return;
    for (i = 0; i < GL_N; ++i) {
        long double x = cosl(MR_PI * (i + 0.75L) / (GL_N + 0.5L)), p0 = 1, p1 = x, dp = 1;
        for (it = 0; it < 100; ++it) {
            long double dx;
            p0 = 1;
            p1 = x;
            for (k = 2; k <= GL_N; ++k) {
                long double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            dp = GL_N * (x * p1 - p0) / (x * x - 1);
            dx = p1 / dp;
            x -= dx;
            if (fabsl(dx) < 1e-19L) break;
        }
        gl_x[i] = x;
        gl_w[i] = 2 / ((1 - x * x) * dp * dp);
    }
}

/* The boundary at v on one half (blunt: v = tau = pi - t), with its
   derivatives in t; y = b sin t D^-1/2, D = 1 + K cos t, differentiated
   term by term. */
typedef struct mr_point {
    long double x, y, dx, dy, ddx, ddy, c, s;
} mr_point;

static mr_point boundary(long double a, long double b, long double K, int blunt, long double v) {
    mr_point p;
    long double c = blunt ? -cosl(v) : cosl(v), s = sinl(v);
    long double e = blunt ? 2 * sq(sinl(v / 2)) : 2 * sq(cosl(v / 2)); /* 1 + cos t */
    long double D = (1 - K) + K * e, rD = sqrtl(D);
    p.c = c;
    p.s = s;
    p.x = a * c;
    p.y = b * s / rD;
    p.dx = -a * s;
    p.dy = b * (c * D + 0.5L * K * s * s) / (D * rD);
    p.ddx = -a * c;
    p.ddy = b * (-s / rD + 1.5L * K * s * c / (D * rD) + 0.75L * K * K * s * s * s / (D * D * rD));
    return p;
}

static long double curvature_radius(const mr_point *p) {
    long double v2 = sq(p->dx) + sq(p->dy);
    return v2 * sqrtl(v2) / fabsl(p->dx * p->ddy - p->dy * p->ddx);
}

/* The nodes: half, parameter, weight, point; and each node's panel. */
typedef struct mr_node {
    int blunt;
    long double v, w;
    mr_point p;
} mr_node;

static mr_node nodes[MAX_NODES];
static int nnodes;

static void add_panel(long double a, long double b, long double K, int blunt, long double lo, long double hi) {
    int i;
    for (i = 0; i < GL_N; ++i) {
        mr_node *n = &nodes[nnodes++];
        n->blunt = blunt;
        n->v = 0.5L * (lo + hi) + 0.5L * (hi - lo) * gl_x[i];
        n->w = 0.5L * (hi - lo) * gl_w[i];
        n->p = boundary(a, b, K, blunt, n->v);
    }
}

/* Panels on [u, m] halved towards u (toward = 0) or towards m (toward = 1). */
static void add_graded(long double a, long double b, long double K, int blunt, long double u, long double m,
                       int toward) {
    long double h = m - u;
    int k;
    for (k = 0; k < LEVELS; ++k, h /= 2) {
        if (toward == 0) add_panel(a, b, K, blunt, u + h / 2, u + h);
        else add_panel(a, b, K, blunt, m - h, m - h / 2);
    }
    if (toward == 0) add_panel(a, b, K, blunt, u, u + h);
    else add_panel(a, b, K, blunt, m - h, m);
}

static void add_between(long double a, long double b, long double K, int blunt, long double u, long double v) {
    long double m = 0.5L * (u + v);
    add_graded(a, b, K, blunt, u, m, 0);
    add_graded(a, b, K, blunt, m, v, 1);
}

static int by_place(const void *x, const void *y) {
    const mr_node *a = (const mr_node *)x, *b = (const mr_node *)y;
    if (a->blunt != b->blunt) return a->blunt - b->blunt;
    return a->v < b->v ? -1 : a->v > b->v;
}

static void make_nodes(long double a, long double b, long double K) {
    /* the widest point: cos t = -K / (1 + sqrt(1 - K^2)), tau = pi - t */
    long double r = sqrtl((1 - K) * (1 + K)), one_plus_c = (1 + r - K) / (1 + r);
    long double tau_m = 2 * asinl(sqrtl(one_plus_c / 2));
    gauss_legendre();
    nnodes = 0;
    add_between(a, b, K, 0, 0, MR_PI / 2);
    if (tau_m < MR_PI / 2 * (1 - 1e-12L)) {
        add_between(a, b, K, 1, 0, tau_m);
        add_between(a, b, K, 1, tau_m, MR_PI / 2);
    } else {
        add_between(a, b, K, 1, 0, MR_PI / 2);
    }
    qsort(nodes, (size_t)nnodes, sizeof nodes[0], by_place);
}

/* The least g over the boundary: the nodes in order along each half, every
   local minimum among them (the ends too) refined by ternary search between
   its neighbours: the eight lowest, counting minima within 1e-16 of each
   other once (a flat stretch's rounding noise makes many). */
typedef long double (*mr_fn)(const mr_point *p, const long double *arg);

static long double refine_min(long double a, long double b, long double K, int blunt, long double lo,
                              long double hi, mr_fn g, const long double *arg) {
    int k;
    mr_point p;
    for (k = 0; k < 80; ++k) {
        long double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
        mr_point p1 = boundary(a, b, K, blunt, m1), p2 = boundary(a, b, K, blunt, m2);
        if (g(&p1, arg) < g(&p2, arg)) hi = m2; else lo = m1;
    }
    p = boundary(a, b, K, blunt, 0.5L * (lo + hi));
    return g(&p, arg);
}

static const long double *sort_values;
static int by_value(const void *x, const void *y) {
    long double u = sort_values[*(const int *)x], v = sort_values[*(const int *)y];
    return u < v ? -1 : u > v;
}

static long double best_node(long double a, long double b, long double K, mr_fn g, const long double *arg) {
    static long double value[MAX_NODES];
    static int minima[MAX_NODES];
    int i, k, pick[8], npick = 0, nmin = 0;
    long double best;
    for (i = 0; i < nnodes; ++i) value[i] = g(&nodes[i].p, arg);
    for (i = 0; i < nnodes; ++i) {
        int first = i == 0 || nodes[i - 1].blunt != nodes[i].blunt;
        int last = i == nnodes - 1 || nodes[i + 1].blunt != nodes[i].blunt;
        if ((first || value[i - 1] >= value[i]) && (last || value[i + 1] >= value[i])) minima[nmin++] = i;
    }
    sort_values = value;
    qsort(minima, (size_t)nmin, sizeof minima[0], by_value);
    for (i = 0; i < nmin && npick < 8; ++i) {
        int same = 0;
        for (k = 0; k < npick; ++k) same |= fabsl(value[minima[i]] - value[pick[k]]) <= 1e-16L * fabsl(value[pick[k]]);
        if (!same) pick[npick++] = minima[i];
    }
    best = value[pick[0]];
    for (k = 0; k < npick; ++k) {
        const int n = pick[k];
        const int first = n == 0 || nodes[n - 1].blunt != nodes[n].blunt;
        const int last = n == nnodes - 1 || nodes[n + 1].blunt != nodes[n].blunt;
        long double lo = first ? 0 : nodes[n - 1].v, hi = last ? MR_PI / 2 : nodes[n + 1].v;
        long double r = refine_min(a, b, K, nodes[n].blunt, lo, hi, g, arg);
        if (r < best) best = r;
    }
    return best;
}

static long double neg_dist2(const mr_point *p, const long double *x0) { return -(sq(p->x - *x0) + sq(p->y)); }
static long double dist2(const mr_point *p, const long double *x0) { return sq(p->x - *x0) + sq(p->y); }
static long double neg_y(const mr_point *p, const long double *unused) { (void)unused; return -p->y; }
static long double rho(const mr_point *p, const long double *unused) { (void)unused; return curvature_radius(p); }
static long double neg_rho(const mr_point *p, const long double *unused) { (void)unused; return -curvature_radius(p); }

void ref_shape_metrics(double a_, double b_, double K_, int with_roundness, ref_metrics *out) {
    const long double a = a_, b = b_, K = K_;
    long double A = 0, M = 0, Ix = 0, Iy = 0, P = 0, xc;
    int i;
    make_nodes(a, b, K);
    for (i = 0; i < nnodes; ++i) {
        const mr_node *n = &nodes[i];
        const mr_point *p = &n->p;
        long double dA = 2 * p->y * a * p->s * n->w; /* strips of width |dx| = a sin t dt */
        A += dA;
        Ix += sq(p->x) * dA;
        Iy += sq(p->y) / 3 * dA;
        P += 2 * sqrtl(sq(p->dx) + sq(p->dy)) * n->w;
        if (!n->blunt) {
            /* first moment, the strips at +x and -x together (no cancellation
               at small K): c s^2 (D+^-1/2 - D-^-1/2), D-+ = 1 -+ K c */
            long double c = p->c, s = p->s, Dp = 1 + K * c, Dm = (1 - K) + 2 * K * sq(sinl(n->v / 2));
            M += 2 * a * a * b * (-2 * K * c * c * s * s / (sqrtl(Dp * Dm) * (sqrtl(Dp) + sqrtl(Dm)))) * n->w;
        }
    }
    xc = M / A;
    out->area = A;
    out->xc = xc;
    out->J = Ix + Iy - A * xc * xc;
    out->perimeter = P;
    out->rbound = sqrtl(-best_node(a, b, K, neg_dist2, &xc));
    out->bmax = -best_node(a, b, K, neg_y, NULL);
    out->rho_min = out->inscribed = 0;
    if (with_roundness) {
        /* the centre on the axis where the distance to the boundary (concave
           along the axis) is largest: golden section */
        const long double r = 0.6180339887498948482L;
        long double lo = -a, hi = a, x1 = hi - r * (hi - lo), x2 = lo + r * (hi - lo);
        long double f1 = best_node(a, b, K, dist2, &x1), f2 = best_node(a, b, K, dist2, &x2);
        int k;
        out->rho_min = best_node(a, b, K, rho, NULL);
        for (k = 0; k < 90; ++k) {
            if (f1 >= f2) {
                hi = x2; x2 = x1; f2 = f1;
                x1 = hi - r * (hi - lo); f1 = best_node(a, b, K, dist2, &x1);
            } else {
                lo = x1; x1 = x2; f1 = f2;
                x2 = lo + r * (hi - lo); f2 = best_node(a, b, K, dist2, &x2);
            }
        }
        out->inscribed = sqrtl(f1 > f2 ? f1 : f2);
    }
}

long double ref_rho_min(double a, double b, double K) {
    make_nodes(a, b, K);
    return best_node(a, b, K, rho, NULL);
}

long double ref_rho_max(double a, double b, double K) {
    make_nodes(a, b, K);
    return -best_node(a, b, K, neg_rho, NULL);
}
