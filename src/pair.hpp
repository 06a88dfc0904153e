// Relative geometry of two eggs: the map from one egg's local frame into the
// other's, and the other egg's potential along the first egg's boundary.
#pragma once

#include "geometry.hpp"

#include <cmath>
#include <type_traits>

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

// Unit vector along (x, y); (1, 0) for the zero vector.  Inputs are bounded
// (sizes in [1e-50, 1e50], pairs within their bounding circles): no overflow.
inline void unit(double x, double y, double *c, double *s) {
    const double r2 = x * x + y * y;
    if (!(r2 > 0.0)) {
        *c = 1.0;
        *s = 0.0;
        return;
    }
    const double r = 1.0 / std::sqrt(r2);
    *c = x * r;
    *s = y * r;
}

// unit() for a difference of two centres, which may be as short as 1e-160
// (nearly coincident circles): scaled first, so that its square does not
// go subnormal and the result stays a unit vector.  Kept apart from unit(),
// whose hot-path callers never see such vectors (and would pay for the branch).
inline void unit_scaled(double x, double y, double *c, double *s) {
    const double m = max2(std::fabs(x), std::fabs(y));
    if (m > 1e-145) return unit(x, y, c, s);  // (the square keeps its digits)
    if (!(m > 0.0)) return unit(0.0, 0.0, c, s);  // (zero or NaN: (1, 0))
    unit(x / m, y / m, c, s);
}

// Frame of shape sa at pose qa into the local frame of shape sb at pose qb.
// Only differences of poses enter, so far-from-origin pairs lose nothing.
// cb, sn_b: cos and sin of qb.theta (the caller needs them for output too).
inline Frame frame_between(const egg_shape &sa, const egg_pose &qa, double ca, double sna,
                           const egg_shape &sb, const egg_pose &qb, double cb, double snb) {
    // (both lanes written as additions: GCC's SLP vectorizer fuses an
    // add/subtract pair into vfmaddsub, tests/consumers/no_fma.sh)
    const double cr = ca * cb + sna * snb;     // cos(theta_a - theta_b)
    const double sr = sna * cb + ca * -snb;    // sin(theta_a - theta_b)
    const double dx = qa.x - qb.x, dy = qa.y - qb.y;
    const double lx = cb * dx + snb * dy, ly = -snb * dx + cb * dy;  // R(-theta_b) d
    // local point p of A -> R (p - (xc_a, 0)) + R(-theta_b) d + (xc_b, 0)
    return Frame{cr, -sr, sr, cr, lx + sb.xc - cr * sa.xc, ly - sr * sa.xc};
}

// B's potential along A's boundary at (c, s), with its first two
// derivatives in A's boundary parameter t, and the point in B's frame scaled
// by B's radii (xi = X / a_B, eta = Y / b_B), where the potential is simply
// xi^2 + eta^2 (1 + K xi) - 1.
template <class T>
struct PotentialAlongT {
    T g, g1, g2;  // potential and d/dt, d2/dt2
    T X, Y;       // the boundary point of A, in B's scaled frame
    T X1, Y1;     // its derivative in t
};
using PotentialAlong = PotentialAlongT<double>;

// A's boundary mapped into B's scaled frame: (xi, eta) = M (cos t, y(t)/b_A)
// + o, M folding in the rotation and both eggs' radii, made once per search.
template <class V>
struct CurveMapT {
    V P, Q, R, S, oxi, oeta;  // xi = P c + Q u + oxi, eta = R c + S u + oeta, u = y / b_A
    V KA, qA, KB;             // K of A, 1 - K of A, K of B

    CurveMapT() = default;
    CurveMapT(const egg_shape &A, const egg_shape &B, const Frame &T) {
        const double ia = 1.0 / B.a, ib = 1.0 / B.b;
        P = T.r00 * A.a * ia;
        Q = T.r01 * A.b * ia;
        R = T.r10 * A.a * ib;
        S = T.r11 * A.b * ib;
        oxi = T.ox * ia;
        oeta = T.oy * ib;
        KA = A.K;
        qA = 1.0 - A.K;
        KB = B.K;
    }
};
using CurveMap = CurveMapT<double>;

#if defined(__GNUC__)
#define EGG_INLINE inline __attribute__((always_inline))
#define EGG_LAMBDA_INLINE __attribute__((always_inline))  // (after a lambda's parameters)
#else
#define EGG_INLINE inline
#define EGG_LAMBDA_INLINE
#endif

// The point of A's boundary at (c, s) in B's scaled frame, alone (u as in
// egg_half_width, without the derivatives).
template <bool EggA, class T>
inline void point_along(const CurveMapT<T> &M, T c, T s, T *X, T *Y) {
    T u = s;
    if (EggA) u = s / sqrt_of(max2(M.qA + M.KA * (1.0 + c), M.qA));
    *X = M.P * c + M.Q * u + M.oxi;
    *Y = M.R * c + M.S * u + M.oeta;
}

// The hot function of the library: inlined into the Newton loop.  The
// clamped potential (docs/definitions.md): in the ghost zone 1 + K xi <= 0 it is xi^2 - 1.
template <bool EggA, bool EggB, class T>
EGG_INLINE PotentialAlongT<T> potential_along(const CurveMapT<T> &M, T c, T s) {
    T u, u1, u2;  // y / b_A and its derivatives
    if (EggA) {
        const HalfWidthT<T> h = egg_half_width(M.KA, M.qA, c, s, 1.0 + c, 1.0);
        u = h.u;
        u1 = h.u1;
        u2 = h.u2;
    } else {
        u = s;
        u1 = c;
        u2 = -s;
    }
    PotentialAlongT<T> r;
    r.X = M.P * c + M.Q * u + M.oxi;
    r.Y = M.R * c + M.S * u + M.oeta;
    r.X1 = M.Q * u1 - M.P * s;
    r.Y1 = M.S * u1 - M.R * s;
    const T X2 = M.Q * u2 - M.P * c;
    const T Y2 = M.S * u2 - M.R * c;
    const T gx = r.X * r.X, gx1 = 2.0 * r.X * r.X1, gx2 = 2.0 * (r.X1 * r.X1 + r.X * X2);
    T L = T{} + 1.0;  // (1 in every lane)
    if (EggB) {
        L = 1.0 + M.KB * r.X;
        if constexpr (std::is_same<T, double>::value) {
            if (L <= 0.0) {
                r.g = gx - 1.0;
                r.g1 = gx1;
                r.g2 = gx2;
                return r;
            }
        }
    }
    const T yy = r.Y * r.Y, yy1 = 2.0 * r.Y * r.Y1, yy2 = 2.0 * (r.Y1 * r.Y1 + r.Y * Y2);
    r.g = gx + yy * L - 1.0;
    r.g1 = gx1 + yy1 * L;
    r.g2 = gx2 + yy2 * L;
    if (EggB) {
        const T kX1 = M.KB * r.X1;
        r.g1 += yy * kX1;
        r.g2 += 2.0 * yy1 * kX1 + yy * M.KB * X2;
        if constexpr (!std::is_same<T, double>::value) {  // (lanes: the ghost zone by selection)
            const auto ghost = L <= 0.0;
            r.g = select(ghost, gx - 1.0, r.g);
            r.g1 = select(ghost, gx1, r.g1);
            r.g2 = select(ghost, gx2, r.g2);
        }
    }
    return r;
}

// A point of B's scaled frame on B's ghost line (1 + K xi -> 0, behind the
// blunt end) may be in the valley that the clamping leaves there, at
// 1/K^2 - 1, rather than near the egg's own minimum: a search stopping there
// deserves a second look.  (The region 1 + K xi < (1 - K)/2 lies beyond
// x = -a: no interior point.)  Never for an ellipse (KB = 0).
template <class T>
inline auto on_ghost_line(T KB, T xi) { return 1.0 + KB * xi < 0.5 * (1.0 - KB); }

// Gradient of B's clamped potential at a point of B's frame.
inline void potential_gradient(const egg_shape &B, double X, double Y, double *gx, double *gy) {
    const double L = 1.0 + B.K_over_a * X;
    if (L <= 0.0) {
        *gx = 2.0 * X * B.inv_a2;
        *gy = 0.0;
        return;
    }
    *gx = 2.0 * X * B.inv_a2 + Y * Y * B.inv_b2 * B.K_over_a;
    *gy = 2.0 * Y * B.inv_b2 * L;
}

}  // namespace egg
