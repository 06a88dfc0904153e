#include "gsl_solver.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <cfloat>

namespace egg {
namespace {

struct SlopeCall {
    const Objective1D *f;
};

// GSL reports a non-finite function value through its process-global error
// handler (which aborts by default); the objective is finite for valid
// input, and this keeps it so, whatever happens.
double slope_trampoline(double t, void *p) {
    const Objective1D *f = static_cast<SlopeCall *>(p)->f;
    const double v = f->slope(f->ctx, t);
    if (v != v) return 0.0;
    if (v > DBL_MAX) return DBL_MAX;
    if (v < -DBL_MAX) return -DBL_MAX;
    return v;
}

// Brent on [lo, hi], where the slope goes from <= 0 to >= 0.  The solver
// lives on the stack: no allocation (so no allocation failure, the one error
// GSL would report through its handler here), nothing shared between threads.
// The calls that can fail on bad arguments get none: lo < hi, the ends
// straddle zero, the slope is finite, the tolerances are positive.
// *converged: the bracket got below `enough` (it aims at `tol`).
double brent_root(const Objective1D &f, double lo, double hi, double tol, double enough, int max_iter, int *iters,
                  bool *converged) {
    const gsl_root_fsolver_type *type = gsl_root_fsolver_brent;
    alignas(16) unsigned char state[512];
    if (type->size > sizeof state) return 0.5 * (lo + hi);  // not the GSL we were built for
    SlopeCall call{&f};
    gsl_function fn;
    fn.function = &slope_trampoline;
    fn.params = &call;
    gsl_root_fsolver solver;
    solver.type = type;
    solver.function = nullptr;
    solver.root = 0.0;
    solver.x_lower = lo;
    solver.x_upper = hi;
    solver.state = state;
    // GSL would report ends that do not straddle zero through the error
    // handler (by default: abort the host).  The grid saw a sign change, but
    // a slope within rounding of zero can read otherwise now: then either end
    // is the minimum, to the grid's resolution.
    const double fl = slope_trampoline(lo, &call), fh = slope_trampoline(hi, &call);
    *converged = true;
    if ((fl < 0.0 && fh < 0.0) || (fl > 0.0 && fh > 0.0)) return fl > 0.0 ? lo : hi;
    *converged = false;
    if (gsl_root_fsolver_set(&solver, &fn, lo, hi) != GSL_SUCCESS) return 0.5 * (lo + hi);
    for (int i = 0; i < max_iter; ++i) {
        ++*iters;
        if (gsl_root_fsolver_iterate(&solver) != GSL_SUCCESS) break;
        const double a = gsl_root_fsolver_x_lower(&solver), b = gsl_root_fsolver_x_upper(&solver);
        *converged = gsl_root_test_interval(a, b, enough, 0.0) == GSL_SUCCESS;
        if (gsl_root_test_interval(a, b, tol, 0.0) == GSL_SUCCESS) break;
    }
    return gsl_root_fsolver_root(&solver);
}

}  // namespace

Minimum gsl_minimize(const Objective1D &f, int samples, double tol, double enough, int max_iter) {
    Minimum best{1.0, 0.0, 0.0, 0.0, 0.0, 0, true};
    const double h = kTwoPi / samples;
    double X, Y;
    bool have = false;
    auto consider = [&](double t) {
        const double v = f.value(f.ctx, t, &X, &Y);
        if (!have || v < best.g) {
            best.g = v;
            best.c = std::cos(t);
            best.s = std::sin(t);
            best.X = X;
            best.Y = Y;
            have = true;
        }
    };
    double d0 = f.slope(f.ctx, 0.0);
    double dprev = d0;
    double tprev = 0.0;
    for (int i = 1; i <= samples; ++i) {
        const double t = i * h;
        const double d = i == samples ? d0 : f.slope(f.ctx, t);
        ++best.evaluations;
        if (dprev < 0.0 && d >= 0.0) {  // a minimum in [tprev, t]
            int it = 0;
            bool ok = false;
            consider(brent_root(f, tprev, t, tol, enough, max_iter, &it, &ok));
            best.evaluations += it;
            if (!ok) best.converged = false;
        }
        dprev = d;
        tprev = t;
    }
    if (!have) consider(0.0);  // a constant objective: any point is a minimum
    return best;
}

}  // namespace egg
