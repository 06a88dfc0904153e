// An egg against a point (the corner of a wall) and against a segment (a
// finite, two-sided wall): docs/definitions.md, "Points and segments".
// Computed in the egg's local frame, from the point's offset to the mass
// centre, so that far-from-origin coordinates lose nothing.
#include "gsl_solver.hpp"
#include "query.hpp"
#include "sincos.hpp"

#include <cmath>

namespace egg {

namespace {

// Half the squared distance from the boundary to the point (px, py) of the
// egg's local frame, along the boundary.
template <bool IsEgg>
struct DistanceTo {
    const egg_shape &S;
    double px, py;
    PotentialAlong operator()(double c, double s) const {
        const CurvePoint p = curve_point<IsEgg>(S, c, s);
        const double ex = p.x - px, ey = p.y - py;
        return PotentialAlong{0.5 * (ex * ex + ey * ey), ex * p.dx + ey * p.dy,
                              p.dx * p.dx + p.dy * p.dy + ex * p.ddx + ey * p.ddy, p.x, p.y, p.dx, p.dy};
    }
    void point(double c, double s, double *X, double *Y) const {
        const CurvePoint p = curve_point<IsEgg>(S, c, s);
        *X = p.x;
        *Y = p.y;
    }
    double floor(double) const { return 0.0; }
    template <class P>
    bool suspicious(const P &) const { return false; }
};

// The same objective for the GSL path.
struct GslDistanceCtx {
    const egg_shape *S;
    double px, py;
};

double gsl_distance_value(const void *p, double t, double *X, double *Y) {
    const GslDistanceCtx &q = *static_cast<const GslDistanceCtx *>(p);
    const CurvePoint cp = curve_point(*q.S, std::cos(t), std::sin(t));
    *X = cp.x;
    *Y = cp.y;
    const double ex = cp.x - q.px, ey = cp.y - q.py;
    return 0.5 * (ex * ex + ey * ey);
}

double gsl_distance_slope(const void *p, double t) {
    const GslDistanceCtx &q = *static_cast<const GslDistanceCtx *>(p);
    const CurvePoint cp = curve_point(*q.S, std::cos(t), std::sin(t));
    return (cp.x - q.px) * cp.dx + (cp.y - q.py) * cp.dy;
}

// Samples of the boundary for the nearest point: the distance from an inner
// point can have a valley on each side of the egg's axis, and more near the
// tips of an elongated egg; every sampled valley is polished.
constexpr int kNearestSamples = 32;
constexpr int kMostValleys = 4;

// The boundary point nearest to (px, py): Newton from each valley of the
// samples (the lowest kMostValleys of them), the best kept.
template <bool IsEgg>
Minimum nearest_newton(const egg_shape &s, double px, double py, const Settings &set) {
    const DistanceTo<IsEgg> d{s, px, py};
    double g[kNearestSamples], cs[kNearestSamples], sn[kNearestSamples];
    for (int k = 0; k < kNearestSamples; ++k) {
        sincos_angle(kTwoPi * k / kNearestSamples, &cs[k], &sn[k]);
        g[k] = d(cs[k], sn[k]).g;
    }
    int valleys[kMostValleys];
    int nv = 0;
    for (int k = 0; k < kNearestSamples; ++k) {
        const double before = g[(k + kNearestSamples - 1) % kNearestSamples], after = g[(k + 1) % kNearestSamples];
        if (!(g[k] <= before && g[k] <= after)) continue;  // (a plateau: the circle's centre)
        if (nv < kMostValleys) {
            valleys[nv++] = k;
            continue;
        }
        int worst = 0;  // full: replace the highest valley kept, if this one is lower
        for (int v = 1; v < kMostValleys; ++v)
            if (g[valleys[v]] > g[valleys[worst]]) worst = v;
        if (g[k] < g[valleys[worst]]) valleys[worst] = k;
    }
    Minimum best{1.0, 0.0, HUGE_VAL, 0.0, 0.0, kNearestSamples, false};
    int spent = kNearestSamples;
    for (int v = 0; v < nv; ++v) {
        const int k = valleys[v];
        const Minimum m = newton_minimize(d, d(cs[k], sn[k]), cs[k], sn[k], set.tol, set.max_iter, Goal::kMinimum);
        spent += m.evaluations + 1;
        if (m.g < best.g) best = m;
    }
    best.evaluations = spent;
    return best;
}

bool finite_points(const egg_contact &c) {
    return std::isfinite(c.p1[0]) && std::isfinite(c.p1[1]) && std::isfinite(c.point[0]) &&
           std::isfinite(c.point[1]);
}

}  // namespace

int point_query(const egg_shape &s, const egg_pose &q, const double point[2], const Settings &set,
                egg_contact *out) {
    *out = egg_contact{};
    const double dx = point[0] - q.x, dy = point[1] - q.y;
    if (!std::isfinite(dx) || !std::isfinite(dy)) return unformable(out);
    if (dx * dx + dy * dy > s.rcheck * s.rcheck) return EGG_OK;  // outside the bounding circle
    double c, sn;
    sincos_angle(q.theta, &c, &sn);
    // the point in the egg's local frame (origin at the curve's centre)
    const double px = c * dx + sn * dy + s.xc, py = -sn * dx + c * dy;
    // inside: |x| < a and x^2/a^2 + (y^2/b^2)(1 + K x/a) < 1 (no ghost zone
    // within |x| < a, where 1 + K x/a > 0)
    const double xi = px / s.a, eta = py / s.b;
    const bool inside = std::fabs(xi) < 1.0 && xi * xi + eta * eta * (1.0 + s.K * xi) < 1.0;
    if (!inside) return EGG_OK;
    Minimum m;
    int status = EGG_OK;
    const GslDistanceCtx ctx{&s, px, py};
    const Objective1D f{&gsl_distance_value, &gsl_distance_slope, &ctx};
    if (set.solver == EGG_SOLVER_GSL) m = gsl_minimize(f, 128, gsl_tolerance(set), set.tol, set.max_iter);
    else m = s.kind == EGG_KIND_EGG ? nearest_newton<true>(s, px, py, set) : nearest_newton<false>(s, px, py, set);
    int evaluations = m.evaluations;
    if (!m.converged) status = EGG_ENOCONV;
    const double depth = norm2(m.X - px, m.Y - py);
    if (set.solver == EGG_SOLVER_CHECKED) {
        const Minimum g = gsl_minimize(f, 128, gsl_tolerance(set), set.tol, set.max_iter);
        evaluations += g.evaluations;
        status = cross_checked(status, Verdict{true, depth}, Verdict{true, norm2(g.X - px, g.Y - py)}, s.b, set);
    }
    out->touching = 1;
    out->status = status;
    out->iterations = evaluations;
    out->overlap = depth;
    // the normal: the boundary's outward normal at the nearest point (along
    // P1 - P2 there, and defined however close the point is to the boundary)
    const CurvePoint p = curve_point(s, m.c, m.s);
    double nx, ny;
    unit(p.dy, -p.dx, &nx, &ny);
    out->normal[0] = c * nx - sn * ny;
    out->normal[1] = sn * nx + c * ny;
    to_global(s, q, c, sn, m.X, m.Y, out->p1);
    out->p2[0] = point[0];
    out->p2[1] = point[1];
    to_global(s, q, c, sn, 0.5 * (m.X + px), 0.5 * (m.Y + py), out->point);
    if (!finite_points(*out)) return unformable(out);
    return status;
}

int segment_query(const egg_shape &s, const egg_pose &q, const double end0[2], const double end1[2],
                  const Settings &set, egg_contact *out) {
    *out = egg_contact{};
    // scaled first, as the wall's normal is: any length squares safely
    const double ux = end1[0] - end0[0], uy = end1[1] - end0[1];
    const double umax = max2(std::fabs(ux), std::fabs(uy));
    const double hx = q.x - end0[0], hy = q.y - end0[1];  // mass centre from end 0
    if (!std::isfinite(umax) || !std::isfinite(hx) || !std::isfinite(hy)) return unformable(out);
    double tx, ty;
    unit(ux / umax, uy / umax, &tx, &ty);
    // the free side is the mass centre's (the left of end0 -> end1 when on the line)
    const double height = tx * hy - ty * hx;
    const double nx = height < 0.0 ? ty : -ty, ny = height < 0.0 ? -tx : tx;
    // the bounding circle against the segment: the distance to its nearest point
    const double along = tx * hx + ty * hy, length = tx * ux + ty * uy;
    const double beyond = along < 0.0 ? -along : (along > length ? along - length : 0.0);
    if (height * height + beyond * beyond > s.rcheck * s.rcheck) return EGG_OK;
    const double normal[2] = {nx, ny};
    const int status = wall_query(s, q, end0, normal, set, out);
    if (status == EGG_EINVAL || !out->touching) return status;
    // the wall's contact if its foot P2 is on the segment, else the nearer end's
    const double foot = tx * (out->p2[0] - end0[0]) + ty * (out->p2[1] - end0[1]);
    if (foot >= 0.0 && foot <= length) return status;
    const int iterations = out->iterations;
    const int end_status = point_query(s, q, foot < 0.0 ? end0 : end1, set, out);
    out->iterations += iterations;
    if (end_status == EGG_EINVAL) return end_status;
    const int worst = status != EGG_OK ? status : end_status;
    out->status = worst;
    return worst;
}

}  // namespace egg
