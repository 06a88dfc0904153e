// The modified Newton method of the paper: minimise a smooth function of the
// boundary parameter t, carried as (cos t, sin t) and rotated per step so the
// loop calls no trigonometric function.  Safeguards: a step limit, descent
// with backtracking, and a fixed-size fallback step where the curvature is not
// positive.  No allocation, no state outside the call.
#pragma once

#include "pair.hpp"

#include <cmath>

namespace egg {

struct Minimum {
    double c, s;     // (cos t, sin t) at the minimum
    double g;        // the objective there
    double X, Y;     // the point, in the objective's frame
    int evaluations; // objective evaluations spent (the "iterations")
    bool converged;  // false: stopped at max_iter
};

enum class Goal {
    kMinimum,  // converge to |step| < tol
    kSign,     // stop as soon as the sign of the minimum is certain
};

// Rotate (c, s) by the angle 2 atan(d/2) (= d - d^3/12 + ...): an exact
// rotation from one division, which keeps (c, s) on the unit circle.
template <class T>
inline void rotate(T *c, T *s, T d) {
    const T u = 0.5 * d, den = 1.0 / (1.0 + u * u);
    const T cd = (1.0 - u * u) * den, sd = 2.0 * u * den;
    const T c0 = *c;
    *c = c0 * cd - *s * sd;
    *s = *s * cd + c0 * sd;
}

// The decisions of the Newton loop, shared with the lock-step loop
// (lockstep.hpp), which must take exactly the same steps.
constexpr double kMaxStep = 1.0;     // rad; keeps a far start from jumping basins blindly
constexpr double kQuadratic = 1e-4;  // below this step the quadratic model is trusted

// The Newton step from e, or a fixed step downhill where the curvature is
// not positive, within the trust radius.
inline double newton_step(const PotentialAlong &e, double radius) {
    const double d = e.g2 > 0.0 ? -e.g1 / e.g2 : (e.g1 > 0.0 ? -radius : radius);
    return std::fabs(d) > radius ? std::copysign(radius, d) : d;
}
template <class T>  // (the lanes: both sides computed, one selected)
inline T newton_step(const PotentialAlongT<T> &e, T radius) {
    const T d = select(e.g2 > 0.0, -e.g1 / e.g2, select(e.g1 > 0.0, -radius, radius));
    return select(abs_of(d) > radius, copysign_of(radius, d), d);
}

// The trial t, a step d from e, is taken.
template <class T>
inline auto step_taken(const PotentialAlongT<T> &t, const PotentialAlongT<T> &e, T d) {
    return any_of(t.g <= e.g, all_of(e.g2 > 0.0, abs_of(d) < kQuadratic));
}

// kSign on a near miss: the quadratic model's minimum, g - |g1 d|/2, is
// above 0 by the decrease it predicts (a cubic term as large as the
// quadratic one would still leave it positive).
template <class T>
inline auto miss_certain(const PotentialAlongT<T> &e, T d) {
    return all_of(all_of(e.g2 > 0.0, abs_of(d) < 0.25), e.g > abs_of(e.g1 * d));
}

// A start from which Newton takes a short step towards a minimum.
template <class T>
inline auto near_minimum(const PotentialAlongT<T> &e) { return all_of(e.g2 > 0.0, abs_of(e.g1) < 0.5 * e.g2); }

// The quadratic model's change of the value over a step d from a point of
// slope g1 and curvature g2, and the value it predicts after the last
// (tiny) step from e (error ~ g3 d^3).
template <class T>
inline T model_change(T g1, T g2, T d) { return d * (g1 + 0.5 * d * g2); }
template <class T>
inline T value_after(const PotentialAlongT<T> &e, T d) { return e.g + model_change(e.g1, e.g2, d); }

// A last step the model is not trusted over (its value is evaluated where
// it lands): beyond kQuadratic in t, or one over which the model changes
// the value by kModelChange or more.  On a converged step the change is a
// rounding's worth (at most 1.1e-11 over the tests' and benchmarks' pairs);
// a larger one means the step crosses more than the model sees: a boundary
// racing through the other egg's frame (a needle's tip past a sliver a
// million times thinner, 4e8 of its radii per radian) from a start beyond
// a ghost line, whose model predicted -1 where the value was 3.3.
constexpr double kModelChange = 1e-9;
inline bool untrusted_last_step(double d, double change) {
    return std::fabs(d) >= kQuadratic || std::fabs(change) >= kModelChange;
}

// The clamped potential at a point of B's scaled frame is at least xi^2 - 1
// (the y term is never negative).  The Taylor value is held to that: where
// rounding swamps the derivatives (an egg thinner than the rounding of the
// pair's coordinates, b_B = 1e-44 at distance 1) the quadratic model can
// predict any value, and a negative one would be a false contact.
template <class T>
inline T potential_floor(T xi) { return xi * xi - 1.0; }

// obj(c, s) returns a PotentialAlong (value, two derivatives, point),
// obj.point(c, s, &X, &Y) the point alone, obj.floor(X) a lower bound of the
// objective at a point of abscissa X, and obj.suspicious(point) tells where the search should stop and be looked at
// again by the caller (a ghost-line valley, see query.cpp).  e is the
// objective already evaluated at the start (c, s).  max_iter bounds the
// evaluations of this loop (the start's are not counted).
template <class Obj>
Minimum newton_minimize(const Obj &obj, PotentialAlong e, double c, double s, double tol, int max_iter,
                        Goal goal) {
    double radius = kMaxStep;  // trust radius: grows after success, shrinks on failure
    Minimum m{c, s, e.g, e.X, e.Y, 0, false};
    for (;;) {
        if (goal == Goal::kSign && e.g < 0.0) {  // a boundary point inside: certain
            m.converged = true;
            break;
        }
        double d = newton_step(e, radius);
        if (std::fabs(d) < tol) {
            // converged: take the last step; the point where it lands
            // exactly, the value by Taylor, no derivatives -- where the
            // quadratic model is trusted.  An untrusted last step (a tol
            // above kQuadratic, or a change beyond kModelChange) gets the
            // value evaluated there: the model can predict anything over it,
            // a false contact included.
            rotate(&c, &s, d);
            const double change = model_change(e.g1, e.g2, d);
            if (untrusted_last_step(d, change)) {
                const PotentialAlong t = obj(c, s);
                return Minimum{c, s, t.g, t.X, t.Y, m.evaluations + 1, true};
            }
            m = Minimum{c, s, e.g + change, 0.0, 0.0, m.evaluations, true};
            obj.point(c, s, &m.X, &m.Y);
            m.g = max2(m.g, obj.floor(m.X));
            return m;
        }
        if (goal == Goal::kSign && miss_certain(e, d)) {
            m.converged = true;
            break;
        }
        if (m.evaluations >= max_iter) break;
        double ct, st;
        PotentialAlong t;
        for (;;) {
            ct = c;
            st = s;
            rotate(&ct, &st, d);
            t = obj(ct, st);
            ++m.evaluations;
            if (step_taken(t, e, d)) break;
            if (m.evaluations >= max_iter) {
                m.c = c; m.s = s; m.g = e.g; m.X = e.X; m.Y = e.Y;
                return m;
            }
            d *= 0.5;
            if (std::fabs(d) < tol) {  // no descent left: a minimum up to rounding
                m.c = c; m.s = s; m.g = e.g; m.X = e.X; m.Y = e.Y;
                m.converged = true;
                return m;
            }
        }
        radius = min2(kMaxStep, 2.0 * std::fabs(d));
        c = ct;
        s = st;
        e = t;
        if (obj.suspicious(e)) {  // hand back to the caller, which looks again
            m.converged = true;
            break;
        }
    }
    m.c = c; m.s = s; m.g = e.g; m.X = e.X; m.Y = e.Y;
    return m;
}

}  // namespace egg
