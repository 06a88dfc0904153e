/* Convex polygons inscribed in eggs, and their minimum translation
 * distance: the test of the depth (dense polygons converge to it) and the
 * benchmark's polygon comparator share this one implementation. */
#ifndef EGG_TEST_POLYGON_H
#define EGG_TEST_POLYGON_H

#include "eggcontact.h"

#include <math.h>

/* n vertices of the egg's boundary at evenly spaced t, global (x, y
   interleaved), counter-clockwise. */
static inline void polygon_place(const egg_shape *s, const egg_pose *q, int n, double *v) {
    const double c = cos(q->theta), sn = sin(q->theta);
    int k;
    for (k = 0; k < n; ++k) {
        const double t = 6.283185307179586477 * k / n;
        const double x = s->a * cos(t) - s->xc, y = s->b * sin(t) / sqrt(1.0 + s->K * cos(t));
        v[2 * k] = q->x + c * x - sn * y;
        v[2 * k + 1] = q->y + sn * x + c * y;
    }
}

/* The minimum translation distance of polygons v1 and v2 (n vertices each):
   the least overlap of their projections over both polygons' edge normals,
   by rotating calipers (the other polygon's lowest vertex along an edge
   normal moves forward with the edges).  Negative when they are apart; dir
   (from 1 towards 2) and the midpoint of the two support points. */
static inline double polygon_mtd(const double *v1, const double *v2, int n, double dir[2], double point[2]) {
    double best = HUGE_VAL;
    int e, k;
    for (e = 0; e < 2; ++e) {
        const double *A = e == 0 ? v1 : v2, *B = e == 0 ? v2 : v1;
        int j = 0;
        double bv = HUGE_VAL;
        for (k = 0; k < n; ++k) { /* the start: a full scan */
            const double w = (A[3] - A[1]) * B[2 * k] - (A[2] - A[0]) * B[2 * k + 1];
            if (w < bv) {
                bv = w;
                j = k;
            }
        }
        for (k = 0; k < n; ++k) {
            const int k1 = (k + 1) % n;
            const double ex = A[2 * k1] - A[2 * k], ey = A[2 * k1 + 1] - A[2 * k + 1], len = sqrt(ex * ex + ey * ey);
            const double mx = ey / len, my = -ex / len; /* outward */
            double s;
            for (;;) {
                const int j1 = (j + 1) % n;
                if (mx * B[2 * j1] + my * B[2 * j1 + 1] <= mx * B[2 * j] + my * B[2 * j + 1]) j = j1;
                else break;
            }
            s = mx * A[2 * k] + my * A[2 * k + 1] - (mx * B[2 * j] + my * B[2 * j + 1]);
            if (s < best) {
                best = s;
                dir[0] = e == 0 ? mx : -mx;
                dir[1] = e == 0 ? my : -my;
                point[0] = 0.5 * (B[2 * j] + A[2 * k] - s * mx);
                point[1] = 0.5 * (B[2 * j + 1] + A[2 * k + 1] - s * my);
            }
        }
    }
    return best;
}

#endif
