// The cross-check solver: a global search over t that brackets every sign
// change of d(objective)/dt on a grid and polishes each with GSL's Brent
// root finder.  It shares only the geometry with the Newton path.
#pragma once

#include "newton.hpp"

namespace egg {

// A smooth function of the boundary parameter t, as the GSL path sees it.
struct Objective1D {
    double (*value)(const void *ctx, double t, double *X, double *Y);  // also the point
    double (*slope)(const void *ctx, double t);                        // d/dt
    const void *ctx;
};

// Global minimum over t in [0, 2 pi) from `samples` grid points, each
// bracket polished by Brent towards tol in t (at most max_iter iterations
// each); a bracket that stays wider than `enough` counts as not converged.
Minimum gsl_minimize(const Objective1D &f, int samples, double tol, double enough, int max_iter);

}  // namespace egg
