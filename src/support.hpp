// One egg's boundary against a direction: the height above a line,
// n . (p - o), along the boundary (the wall query), whose minimum is the
// egg's support point along -n (the penetration query).
#pragma once

#include "gsl_solver.hpp"
#include "newton.hpp"

namespace egg {

// w0 + v . p(t) along the egg's boundary, p its local boundary point, v a
// direction in its local frame (the wall's normal, or minus a support
// direction): linear in p, unimodal along the convex boundary.
template <bool IsEgg>
struct WallHeight {
    const egg_shape &S;
    double vx, vy, w0;
    PotentialAlong operator()(double c, double s) const {
        const CurvePoint p = curve_point<IsEgg>(S, c, s);
        return PotentialAlong{w0 + vx * p.x + vy * p.y, vx * p.dx + vy * p.dy, vx * p.ddx + vy * p.ddy,
                              p.x, p.y, p.dx, p.dy};
    }
    void point(double c, double s, double *X, double *Y) const {
        const CurvePoint p = curve_point<IsEgg>(S, c, s);
        *X = p.x;
        *Y = p.y;
    }
    double floor(double) const { return -HUGE_VAL; }  // (linear in p: no bound)
    template <class P>
    bool suspicious(const P &) const { return false; }
    double ghost_line_K() const { return 0.0; }  // (no ghost line: ghost_bottom never acts)
    double blunt_face_width() const { return 0.0; }
};

// The same objective for the GSL path (t-parametrised, any shape kind).
struct GslWallCtx {
    const egg_shape *S;
    double vx, vy, w0;
};

inline double gsl_wall_value(const void *p, double t, double *X, double *Y) {
    const GslWallCtx &q = *static_cast<const GslWallCtx *>(p);
    const CurvePoint cp = curve_point(*q.S, std::cos(t), std::sin(t));
    *X = cp.x;
    *Y = cp.y;
    return q.w0 + q.vx * cp.x + q.vy * cp.y;
}

inline double gsl_wall_slope(const void *p, double t) {
    const GslWallCtx &q = *static_cast<const GslWallCtx *>(p);
    const CurvePoint cp = curve_point(*q.S, std::cos(t), std::sin(t));
    return q.vx * cp.dx + q.vy * cp.dy;
}

// The support point along the unit direction (ux, uy) of the egg's local
// frame (the boundary point of largest u . p): Newton on -u . p from (c, s).
struct Support {
    double c, s;      // (cos t, sin t) of the point
    double x, y;      // the point, local
    int evaluations;
    bool converged;
};

template <bool IsEgg>
inline Support support_along(const egg_shape &S, double ux, double uy, double c, double s, double tol,
                             int max_iter) {
    const WallHeight<IsEgg> h{S, -ux, -uy, 0.0};
    const Minimum m = newton_minimize(h, h(c, s), c, s, tol, max_iter, Goal::kMinimum);
    return Support{m.c, m.s, m.X, m.Y, m.evaluations, m.converged};
}


}  // namespace egg
