// Relative geometry of two eggs: the map from one egg's local frame into the
// other's, and the other egg's potential along the first egg's boundary.
#pragma once

#include "geometry.hpp"

namespace egg {

// Affine map between local frames: p_B = R p_A + o.
struct Frame {
    double r00, r01, r10, r11, ox, oy;

    void apply(double x, double y, double *X, double *Y) const {
        *X = r00 * x + r01 * y + ox;
        *Y = r10 * x + r11 * y + oy;
    }
    Frame inverse() const {
        // R is a rotation: R^-1 = R^T, o' = -R^T o
        return Frame{r00, r10, r01, r11, -(r00 * ox + r10 * oy), -(r01 * ox + r11 * oy)};
    }
};

// Frame of shape sa at pose qa into the local frame of shape sb at pose qb.
// Only differences of poses enter, so far-from-origin pairs lose nothing.
// cb, sn_b: cos and sin of qb.theta (the caller needs them for output too).
inline Frame frame_between(const egg_shape &sa, const egg_pose &qa, double ca, double sna,
                           const egg_shape &sb, const egg_pose &qb, double cb, double snb) {
    const double cr = ca * cb + sna * snb;  // cos(theta_a - theta_b)
    const double sr = sna * cb - ca * snb;  // sin(theta_a - theta_b)
    const double dx = qa.x - qb.x, dy = qa.y - qb.y;
    const double lx = cb * dx + snb * dy, ly = -snb * dx + cb * dy;  // R(-theta_b) d
    // local point p of A -> R (p - (xc_a, 0)) + R(-theta_b) d + (xc_b, 0)
    return Frame{cr, -sr, sr, cr, lx + sb.xc - cr * sa.xc, ly - sr * sa.xc};
}

// B's potential along A's boundary at (c, s), with its first two
// derivatives in A's boundary parameter t, and the point in B's frame.
struct PotentialAlong {
    double g, g1, g2;  // potential and d/dt, d2/dt2
    double X, Y;       // the boundary point of A in B's frame
    double X1, Y1;     // its derivative in t
};

#if defined(__GNUC__)
#define EGG_INLINE inline __attribute__((always_inline))
#else
#define EGG_INLINE inline
#endif

// The hot function of the library: inlined into the Newton loop.
template <bool EggA, bool EggB>
EGG_INLINE PotentialAlong potential_along(const egg_shape &A, const egg_shape &B, const Frame &T, double c,
                                      double s) {
    const CurvePoint p = curve_point<EggA>(A, c, s);
    PotentialAlong r;
    r.X = T.r00 * p.x + T.r01 * p.y + T.ox;
    r.Y = T.r10 * p.x + T.r11 * p.y + T.oy;
    r.X1 = T.r00 * p.dx + T.r01 * p.dy;
    r.Y1 = T.r10 * p.dx + T.r11 * p.dy;
    const double X2 = T.r00 * p.ddx + T.r01 * p.ddy;
    const double Y2 = T.r10 * p.ddx + T.r11 * p.ddy;
    const double ia = B.inv_a2, ib = B.inv_b2;
    const double gx = r.X * r.X * ia;
    const double gx1 = 2.0 * r.X * r.X1 * ia;
    const double gx2 = 2.0 * (r.X1 * r.X1 + r.X * X2) * ia;
    double L = 1.0;
    if (EggB) {
        L = 1.0 + B.k * r.X;
        if (L <= 0.0) {  // ghost zone: the clamped potential is x^2/a^2 - 1
            r.g = gx - 1.0;
            r.g1 = gx1;
            r.g2 = gx2;
            return r;
        }
    }
    const double yy = r.Y * r.Y * ib, yy1 = 2.0 * r.Y * r.Y1 * ib;
    const double yy2 = 2.0 * (r.Y1 * r.Y1 + r.Y * Y2) * ib;
    r.g = gx + yy * L - 1.0;
    r.g1 = gx1 + yy1 * L;
    r.g2 = gx2 + yy2 * L;
    if (EggB) {
        const double kX1 = B.k * r.X1;
        r.g1 += yy * kX1;
        r.g2 += 2.0 * yy1 * kX1 + yy * B.k * X2;
    }
    return r;
}

// Gradient of B's clamped potential at a point of B's frame.
inline void potential_gradient(const egg_shape &B, double X, double Y, double *gx, double *gy) {
    const double L = 1.0 + B.k * X;
    if (L <= 0.0) {
        *gx = 2.0 * X * B.inv_a2;
        *gy = 0.0;
        return;
    }
    *gx = 2.0 * X * B.inv_a2 + Y * Y * B.inv_b2 * B.k;
    *gy = 2.0 * Y * B.inv_b2 * L;
}

}  // namespace egg
