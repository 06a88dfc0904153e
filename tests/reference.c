#include "reference.h"

#include <math.h>

#define REF_PI 3.141592653589793238462643383279502884L
#define REF_SAMPLES 8192

static long double sq(long double x) { return x * x; }

/* Local boundary point of an egg at parameter t (docs/definitions.md). */
static void ref_local_cs(const ref_egg *e, long double c, long double s, long double *x, long double *y) {
    *x = e->a * c;
    *y = e->b * s / sqrtl(1.0L + e->K * c);
}
static void ref_local_point(const ref_egg *e, long double t, long double *x, long double *y) {
    ref_local_cs(e, cosl(t), sinl(t), x, y);
}

/* cos and sin of the sample parameters, made once */
static long double sample_c[REF_SAMPLES], sample_s[REF_SAMPLES];
static void ref_samples(void) {
    int i;
    if (sample_c[0] == 1.0L) return;
    for (i = 0; i < REF_SAMPLES; ++i) {
        sample_c[i] = cosl(2.0L * REF_PI * i / REF_SAMPLES);
        sample_s[i] = sinl(2.0L * REF_PI * i / REF_SAMPLES);
    }
}

long double ref_xc(long double a, long double b, long double K) {
    /* x = a cos t over [0, pi]: half-width h = b sin t / sqrt(1 + K cos t),
       dx = a sin t dt; midpoint rule (spectral for this periodic integrand:
       2^14 cells reach 1e-19 up to K = 0.9999). */
    const int n = 1 << 14;
    long double A = 0, M = 0;
    int i;
    for (i = 0; i < n; ++i) {
        long double t = (i + 0.5L) * REF_PI / n, c = cosl(t), s = sinl(t);
        long double h = b * s / sqrtl(1.0L + K * c);
        A += h * a * s;
        M += a * c * h * a * s;
    }
    return M / A;
}

void ref_mass(long double a, long double b, long double K, long double *area, long double *J,
              long double *perimeter) {
    const int n = 1 << 16;
    long double A = 0, M = 0, Ix = 0, Iy = 0, P1 = 0, P2 = 0;
    long double x0, y0, xp, yp;
    int i, m;
    for (i = 0; i < n; ++i) {
        long double t = (i + 0.5L) * REF_PI / n, c = cosl(t), s = sinl(t);
        long double h = b * s / sqrtl(1.0L + K * c), dx = a * s, x = a * c;
        A += 2 * h * dx;
        M += 2 * x * h * dx;
        Ix += 2 * x * x * h * dx;
        Iy += 2 * h * h * h / 3.0L * dx;
    }
    A *= REF_PI / n;
    M *= REF_PI / n;
    Ix *= REF_PI / n;
    Iy *= REF_PI / n;
    *area = A;
    *J = Ix + Iy - A * sq(M / A);
    /* perimeter: polygon lengths with 2^17 and 2^18 sides, Richardson-extrapolated */
    for (m = 0; m < 2; ++m) {
        int N = (1 << 17) << m;
        long double len = 0;
        x0 = a;
        y0 = 0;
        for (i = 1; i <= N; ++i) {
            long double t = 2.0L * REF_PI * i / N, c = cosl(t);
            xp = a * c;
            yp = b * sinl(t) / sqrtl(1.0L + K * c);
            len += sqrtl(sq(xp - x0) + sq(yp - y0));
            x0 = xp;
            y0 = yp;
        }
        if (m == 0) P1 = len; else P2 = len;
    }
    *perimeter = (4.0L * P2 - P1) / 3.0L;
}

void ref_make(ref_egg *e, double a, double b, double K, double x, double y, double theta) {
    e->a = a;
    e->b = b;
    e->K = K;
    e->xc = K > 0 ? ref_xc(a, b, K) : 0.0L;
    e->x = x;
    e->y = y;
    e->theta = theta;
    e->cth = cosl(e->theta);
    e->sth = sinl(e->theta);
}

/* Boundary point of A at t, relative to B's pose position, and B's potential
   there in B's local frame (+inf where 1 + k x <= 0: outside the contract's
   candidate set). */
static long double ref_pot_cs(const ref_egg *A, const ref_egg *B, long double c, long double s,
                              long double g[2]) {
    long double x, y, gx, gy, lx, ly, cA = A->cth, sA = A->sth;
    long double cB = B->cth, sB = B->sth, L;
    ref_local_cs(A, c, s, &x, &y);
    x -= A->xc;
    gx = cA * x - sA * y + (A->x - B->x);
    gy = sA * x + cA * y + (A->y - B->y);
    g[0] = gx;
    g[1] = gy;
    lx = cB * gx + sB * gy + B->xc;
    ly = -sB * gx + cB * gy;
    L = 1.0L + B->K * lx / B->a;
    if (L <= 0) return INFINITY;
    return sq(lx / B->a) + sq(ly / B->b) * L - 1.0L;
}
static long double ref_pot_along(const ref_egg *A, const ref_egg *B, long double t, long double g[2]) {
    return ref_pot_cs(A, B, cosl(t), sinl(t), g);
}

/* d/dt of B's potential along A's boundary, by the chain rule. */
static long double ref_slope(const ref_egg *A, const ref_egg *B, long double t) {
    long double c = cosl(t), s = sinl(t), D = 1.0L + A->K * c;
    long double x = A->a * c - A->xc, y = A->b * s / sqrtl(D);
    long double dx = -A->a * s, dy = A->b * (c / sqrtl(D) + 0.5L * A->K * s * s / (D * sqrtl(D)));
    long double gx = A->cth * x - A->sth * y + (A->x - B->x), gy = A->sth * x + A->cth * y + (A->y - B->y);
    long double gdx = A->cth * dx - A->sth * dy, gdy = A->sth * dx + A->cth * dy;
    long double lx = B->cth * gx + B->sth * gy + B->xc, ly = -B->sth * gx + B->cth * gy;
    long double ldx = B->cth * gdx + B->sth * gdy, ldy = -B->sth * gdx + B->cth * gdy;
    long double k = B->K / B->a, L = 1.0L + k * lx;
    return (2 * lx / sq(B->a) + sq(ly / B->b) * k) * ldx + 2 * ly * L / sq(B->b) * ldy;
}

/* Golden section finds the minimiser only to ~sqrt(eps); the root of the
   slope then pins it to ~eps (where the slope changes sign there). */
static long double polish(const ref_egg *A, const ref_egg *B, long double t) {
    long double lo = t - 1e-7L, hi = t + 1e-7L;
    int i;
    if (!(ref_slope(A, B, lo) < 0 && ref_slope(A, B, hi) > 0)) return t;
    for (i = 0; i < 80; ++i) {
        long double mid = 0.5L * (lo + hi);
        if (ref_slope(A, B, mid) < 0) lo = mid; else hi = mid;
    }
    return 0.5L * (lo + hi);
}

static long double golden(const ref_egg *A, const ref_egg *B, long double lo, long double hi,
                          long double *tbest) {
    const long double r = 0.6180339887498948482045868343656L;
    long double g[2], x1 = hi - r * (hi - lo), x2 = lo + r * (hi - lo);
    long double f1 = ref_pot_along(A, B, x1, g), f2 = ref_pot_along(A, B, x2, g);
    int i;
    for (i = 0; i < 90; ++i) {
        if (f1 <= f2) {
            hi = x2; x2 = x1; f2 = f1; x1 = hi - r * (hi - lo); f1 = ref_pot_along(A, B, x1, g);
        } else {
            lo = x1; x1 = x2; f1 = f2; x2 = lo + r * (hi - lo); f2 = ref_pot_along(A, B, x2, g);
        }
    }
    *tbest = f1 <= f2 ? x1 : x2;
    return f1 <= f2 ? f1 : f2;
}

/* Global minimum of B's potential over A's boundary; P in global coordinates
   relative to B's position. */
static long double ref_min(const ref_egg *A, const ref_egg *B, long double p[2]) {
    static long double f[REF_SAMPLES];
    long double g[2], best = INFINITY, tbest = 0, h = 2.0L * REF_PI / REF_SAMPLES;
    int i;
    ref_samples();
    for (i = 0; i < REF_SAMPLES; ++i) f[i] = ref_pot_cs(A, B, sample_c[i], sample_s[i], g);
    for (i = 0; i < REF_SAMPLES; ++i) {
        long double fl = f[(i + REF_SAMPLES - 1) % REF_SAMPLES], fr = f[(i + 1) % REF_SAMPLES], t, v;
        if (!(f[i] <= fl && f[i] <= fr) || f[i] == INFINITY) continue;
        v = golden(A, B, (i - 1) * h, (i + 1) * h, &t);
        if (f[i] < v) { v = f[i]; t = i * h; }
        t = polish(A, B, t);
        v = ref_pot_along(A, B, t, g);
        if (v < best) { best = v; tbest = t; }
    }
    ref_pot_along(A, B, tbest, p);
    return best;
}

void ref_gp(const ref_egg *e1, const ref_egg *e2, ref_contact *out) {
    long double d;
    out->f1 = ref_min(e1, e2, out->p1); /* relative to e2's position */
    out->f2 = ref_min(e2, e1, out->p2); /* relative to e1's position */
    out->p2[0] += e1->x - e2->x;        /* now both relative to e2 */
    out->p2[1] += e1->y - e2->y;
    out->touching = out->f1 < 0 || out->f2 < 0;
    d = sqrtl(sq(out->p1[0] - out->p2[0]) + sq(out->p1[1] - out->p2[1]));
    out->overlap = out->touching ? d : 0;
    out->normal[0] = d > 0 ? (out->p1[0] - out->p2[0]) / d : 0;
    out->normal[1] = d > 0 ? (out->p1[1] - out->p2[1]) / d : 0;
    out->p1[0] += e2->x;
    out->p1[1] += e2->y;
    out->p2[0] += e2->x;
    out->p2[1] += e2->y;
}

long double ref_wall(const ref_egg *e, const double o[2], const double n[2], long double p1[2]) {
    long double best = INFINITY, h = 2.0L * REF_PI / REF_SAMPLES, lo, hi;
    long double c = e->cth, s = e->sth;
    int i, ibest = 0, k;
    for (i = 0; i < REF_SAMPLES; ++i) {
        long double x, y, gx, gy, v;
        ref_local_point(e, i * h, &x, &y);
        x -= e->xc;
        gx = c * x - s * y + (e->x - o[0]);
        gy = s * x + c * y + (e->y - o[1]);
        v = n[0] * gx + n[1] * gy;
        if (v < best) { best = v; ibest = i; }
    }
    /* the height is unimodal on a convex curve: ternary search around the best sample */
    lo = (ibest - 1) * h;
    hi = (ibest + 1) * h;
    for (k = 0; k < 200; ++k) {
        long double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3, v1, v2, x, y;
        ref_local_point(e, m1, &x, &y);
        x -= e->xc;
        v1 = n[0] * (c * x - s * y + (e->x - o[0])) + n[1] * (s * x + c * y + (e->y - o[1]));
        ref_local_point(e, m2, &x, &y);
        x -= e->xc;
        v2 = n[0] * (c * x - s * y + (e->x - o[0])) + n[1] * (s * x + c * y + (e->y - o[1]));
        if (v1 < v2) hi = m2; else lo = m1;
    }
    {
        long double x, y;
        ref_local_point(e, 0.5L * (lo + hi), &x, &y);
        x -= e->xc;
        p1[0] = c * x - s * y + e->x;
        p1[1] = s * x + c * y + e->y;
        best = n[0] * (p1[0] - o[0]) + n[1] * (p1[1] - o[1]);
    }
    return best;
}

/* Distance from a global point to e's boundary: the nearest of the dense
   samples, refined by ternary search on each side of it (the squared
   distance is unimodal near its minimum); every sampled local minimum is
   refined, the least kept.  Inside by the implicit function, in long double. */
static long double ref_point_d2(const ref_egg *e, long double t, const double p[2], long double g[2]) {
    long double x, y;
    ref_local_point(e, t, &x, &y);
    x -= e->xc;
    g[0] = e->cth * x - e->sth * y + e->x;
    g[1] = e->sth * x + e->cth * y + e->y;
    return (g[0] - p[0]) * (g[0] - p[0]) + (g[1] - p[1]) * (g[1] - p[1]);
}

long double ref_point(const ref_egg *e, const double p[2], int *inside, long double p1[2]) {
    static long double d2[REF_SAMPLES];
    const long double h = 2.0L * REF_PI / REF_SAMPLES;
    long double best = INFINITY, g[2], lx, ly, xi, eta;
    int i, k;
    for (i = 0; i < REF_SAMPLES; ++i) d2[i] = ref_point_d2(e, i * h, p, g);
    for (i = 0; i < REF_SAMPLES; ++i) {
        long double lo, hi, v;
        if (!(d2[i] <= d2[(i + REF_SAMPLES - 1) % REF_SAMPLES] && d2[i] <= d2[(i + 1) % REF_SAMPLES])) continue;
        lo = (i - 1) * h;
        hi = (i + 1) * h;
        for (k = 0; k < 200; ++k) {
            const long double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
            if (ref_point_d2(e, m1, p, g) < ref_point_d2(e, m2, p, g)) hi = m2; else lo = m1;
        }
        v = ref_point_d2(e, 0.5L * (lo + hi), p, g);
        if (v < best) {
            best = v;
            p1[0] = g[0];
            p1[1] = g[1];
        }
    }
    lx = e->cth * (p[0] - e->x) + e->sth * (p[1] - e->y) + e->xc;
    ly = -e->sth * (p[0] - e->x) + e->cth * (p[1] - e->y);
    xi = lx / e->a;
    eta = ly / e->b;
    *inside = fabsl(xi) < 1 && xi * xi + eta * eta * (1 + e->K * xi) < 1;
    return sqrtl(best);
}

/* Support of e along the global unit direction (nx, ny): the largest
   n . (p - c) over the boundary, c the mass centre; the point p - c (global
   axes).  48 samples, then golden section around the best (unimodal on a
   convex curve). */
static long double ref_support(const ref_egg *e, long double nx, long double ny, long double p[2]) {
    const long double ux = e->cth * nx + e->sth * ny, uy = -e->sth * nx + e->cth * ny;
    const long double h = 2.0L * REF_PI / 48, g = 0.38196601125010515180L;
    long double best = -INFINITY, tb = 0, lo, hi, t1, t2, v1, v2, x, y;
    int i;
#define REF_V(t, v) do { ref_local_point(e, (t), &x, &y); (v) = ux * (x - e->xc) + uy * y; } while (0)
    for (i = 0; i < 48; ++i) {
        long double v;
        REF_V(i * h, v);
        if (v > best) { best = v; tb = i * h; }
    }
    lo = tb - h;
    hi = tb + h;
    t1 = lo + g * (hi - lo);
    t2 = hi - g * (hi - lo);
    REF_V(t1, v1);
    REF_V(t2, v2);
    for (i = 0; i < 90; ++i) {
        if (v1 > v2) { hi = t2; t2 = t1; v2 = v1; t1 = lo + g * (hi - lo); REF_V(t1, v1); }
        else { lo = t1; t1 = t2; v1 = v2; t2 = hi - g * (hi - lo); REF_V(t2, v2); }
    }
    REF_V(0.5L * (lo + hi), best);
#undef REF_V
    x -= e->xc;
    p[0] = e->cth * x - e->sth * y;
    p[1] = e->sth * x + e->cth * y;
    return best;
}

/* s(phi) = h1(n) + h2(-n) - n . (c2 - c1) */
static long double ref_sep(const ref_egg *e1, const ref_egg *e2, long double phi, long double p1[2],
                           long double p2[2]) {
    const long double nx = cosl(phi), ny = sinl(phi);
    return ref_support(e1, nx, ny, p1) + ref_support(e2, -nx, -ny, p2) - nx * (e2->x - e1->x) -
           ny * (e2->y - e1->y);
}

/* Golden section on s over [lo, hi]; the middle of the final bracket. */
static long double ref_sep_golden(const ref_egg *e1, const ref_egg *e2, long double lo, long double hi) {
    const long double g = 0.38196601125010515180L;
    long double a1 = lo + g * (hi - lo), a2 = hi - g * (hi - lo), q1[2], q2[2];
    long double v1 = ref_sep(e1, e2, a1, q1, q2), v2 = ref_sep(e1, e2, a2, q1, q2);
    int i;
    for (i = 0; i < 90; ++i) {
        if (v1 < v2) { hi = a2; a2 = a1; v2 = v1; a1 = lo + g * (hi - lo); v1 = ref_sep(e1, e2, a1, q1, q2); }
        else { lo = a1; a1 = a2; v1 = v2; a2 = hi - g * (hi - lo); v2 = ref_sep(e1, e2, a2, q1, q2); }
    }
    return 0.5L * (lo + hi);
}

/* The global minimum of s: a 512-point grid, then a golden section in the
   cells of its three lowest local minima (two valleys of nearly one height,
   as deep pairs have, can put the grid's best sample in the higher one). */
long double ref_mtd(const ref_egg *e1, const ref_egg *e2, long double n[2], long double p1[2], long double p2[2]) {
    enum { grid = 512, kept = 3 };
    const long double h = 2.0L * REF_PI / grid;
    long double v[grid], cand[kept], best = INFINITY, phi = 0, q1[2], q2[2], s;
    int i, k, m = 0, at[kept];
    for (i = 0; i < grid; ++i) v[i] = ref_sep(e1, e2, i * h, q1, q2);
    for (i = 0; i < grid; ++i) {
        const long double w = v[i];
        if (w > v[(i + grid - 1) % grid] || w > v[(i + 1) % grid]) continue;
        if (m < kept) k = m++;
        else if (w < v[at[kept - 1]]) k = kept - 1;
        else continue;
        for (; k > 0 && v[at[k - 1]] > w; --k) at[k] = at[k - 1];
        at[k] = i;
    }
    for (k = 0; k < m; ++k) {
        cand[k] = ref_sep_golden(e1, e2, at[k] * h - h, at[k] * h + h);
        s = ref_sep(e1, e2, cand[k], q1, q2);
        if (s < best) { best = s; phi = cand[k]; }
    }
    s = ref_sep(e1, e2, phi, q1, q2);
    n[0] = cosl(phi);
    n[1] = sinl(phi);
    p1[0] = e1->x + q1[0];
    p1[1] = e1->y + q1[1];
    p2[0] = e2->x + q2[0];
    p2[1] = e2->y + q2[1];
    return s;
}
