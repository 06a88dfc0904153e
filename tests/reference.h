/* An independent reference for the tests: the contract's definitions
 * evaluated by brute force in long double (dense sampling of the boundary
 * parameter, every sampled local minimum refined by golden section).  It
 * shares no code with the library: only the formulas of docs/definitions.md. */
#ifndef EGG_TEST_REFERENCE_H
#define EGG_TEST_REFERENCE_H

typedef struct ref_egg {
    long double a, b, K, xc;          /* xc from the reference's own quadrature */
    long double x, y, theta;          /* pose of the mass centre */
    long double cth, sth;             /* cos and sin of theta */
} ref_egg;

typedef struct ref_contact {
    int touching;
    long double f1, f2;               /* f2(P1) and f1(P2), the two minima */
    long double p1[2], p2[2];         /* global */
    long double overlap;              /* |P1 - P2| when touching */
    long double normal[2];            /* (P1 - P2)/|P1 - P2| */
} ref_contact;

/* Mass-centre abscissa by the midpoint rule on 2^16 cells in x. */
long double ref_xc(long double a, long double b, long double K);
/* Area, polar moment about the mass centre, perimeter by long double quadrature. */
void ref_mass(long double a, long double b, long double K, long double *area, long double *J,
              long double *perimeter);

/* Every metric by composite Gauss-Legendre on geometrically graded panels
   (metrics_reference.c): valid at every K < 1 and any a/b; the roundness
   pair (rho_min, inscribed) only with with_roundness (the slow part). */
typedef struct ref_metrics {
    long double area, xc, J, perimeter, rbound, bmax;
    long double rho_min, inscribed; /* smallest curvature radius, largest inscribed radius */
} ref_metrics;
void ref_shape_metrics(double a, double b, double K, int with_roundness, ref_metrics *out);
/* The smallest curvature radius alone (the roundness pair's rho_min, faster). */
long double ref_rho_min(double a, double b, double K);
/* The largest curvature radius. */
long double ref_rho_max(double a, double b, double K);

void ref_make(ref_egg *e, double a, double b, double K, double x, double y, double theta);
void ref_gp(const ref_egg *e1, const ref_egg *e2, ref_contact *out);
/* Egg against the half-plane {n . (p - o) < 0}: least n . (p - o) over the boundary. */
long double ref_wall(const ref_egg *e, const double o[2], const double n[2], long double p1[2]);

/* Distance from the global point p to the boundary (the nearest point p1);
   *inside: p lies inside the egg. */
long double ref_point(const ref_egg *e, const double p[2], int *inside, long double p1[2]);

/* Minimum translation distance (docs/definitions.md, "The true depth"): the least
   s(n) = h1(n) + h2(-n) - n . (c2 - c1) over 512 directions, refined by
   golden section; n, and the support points (global). Positive iff touching. */
long double ref_mtd(const ref_egg *e1, const ref_egg *e2, long double n[2], long double p1[2], long double p2[2]);

#endif
