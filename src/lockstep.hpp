// Particular-point searches in lock-step: kLanes independent searches (of
// different pairs) held as a structure of arrays of 4-lane vectors
// (lanes.hpp), advanced one objective evaluation per step without branches
// (every decision a lane mask; GCC's auto-vectoriser gave up on the plain
// loop over lanes, hence explicit vectors).  Each lane takes exactly the steps of the
// one-at-a-time search of a pair without sampled starts (newton_from with
// two starts, then newton_minimize: the same helper functions, the same
// operations in the same order, so the same bits).  A lane that leaves that
// common path -- max_iter reached, or stopped on a ghost line, where the
// one-at-a-time search looks again from more starts -- is flagged, and the
// caller repeats its pair one at a time.
//
// Ellipses and circles run as eggs with K = 0, which gives the same values
// as their own templates (every K term is an exact zero; at most the sign
// of a zero differs).
#pragma once

#include "lanes.hpp"
#include "newton.hpp"
#include "pair.hpp"

namespace egg {

constexpr int kLanes = 8;                  // searches in lock-step
constexpr int kGroups = kLanes / kWidth;   // vectors per lane array

// States of a lane (doubles, like the rest of the lane data).
constexpr double kStepping = 0.0;  // a trial step d is pending
constexpr double kLastStep = 1.0;  // converged by a last step to (c, s); its point still to compute
constexpr double kStopped = 2.0;   // stopped at (c, s) with value g and point (X, Y)
constexpr double kMaxIter = 3.0;   // max_iter reached: for the one-at-a-time path

struct LaneSearch {
    // A's boundary in B's scaled frame (CurveMap's fields)
    Vd P[kGroups], Q[kGroups], R[kGroups], S[kGroups], ox[kGroups], oy[kGroups];
    Vd KA[kGroups], qA[kGroups], KB[kGroups];
    // the two starts, as directions (x, y) ~ (cos t, sin t)
    Vd x1[kGroups], y1[kGroups], x2[kGroups], y2[kGroups];
    // the search: point (c, s), value, derivatives, point in B's scaled frame
    Vd c[kGroups], s[kGroups], g[kGroups], g1[kGroups], g2[kGroups], X[kGroups], Y[kGroups];
    Vd d[kGroups], radius[kGroups], evals[kGroups], state[kGroups];

    static double &at(Vd *v, int l) { return reinterpret_cast<double *>(v)[l]; }
    static double at(const Vd *v, int l) { return reinterpret_cast<const double *>(v)[l]; }
    void set_map(int l, const CurveMap &M) {
        at(P, l) = M.P; at(Q, l) = M.Q; at(R, l) = M.R; at(S, l) = M.S; at(ox, l) = M.oxi; at(oy, l) = M.oeta;
        at(KA, l) = M.KA; at(qA, l) = M.qA; at(KB, l) = M.KB;
    }
    CurveMapT<Vd> map(int v) const {
        CurveMapT<Vd> M;
        M.P = P[v]; M.Q = Q[v]; M.R = R[v]; M.S = S[v]; M.oxi = ox[v]; M.oeta = oy[v];
        M.KA = KA[v]; M.qA = qA[v]; M.KB = KB[v];
        return M;
    }
    // the lane's result is not the one-at-a-time search's: repeat it (an
    // untrusted last step: newton_minimize evaluates its value; g1, g2 are
    // still those the step was taken from)
    bool fallback(int l) const {
        return at(state, l) == kMaxIter || on_ghost_line(at(KB, l), at(X, l)) ||
               (at(state, l) == kLastStep &&
                untrusted_last_step(at(d, l), model_change(at(g1, l), at(g2, l), at(d, l))));
    }
};

// From the point e at (c, s) (a start, or a step just taken), what
// newton_minimize does before its next evaluation: stop, take the last
// step, or set the next trial step d.
EGG_INLINE void lanes_decide(const PotentialAlongT<Vd> &e, Vd *c, Vd *s, Vd *g, Vd radius, Vd evals, double tol,
                             double max_iter, bool sign, Vd *d, Vd *state) {
    const Vd step = newton_step(e, radius);
    Vd cl = *c, sl = *s;
    rotate(&cl, &sl, step);
    const Vm none = Vd{} != Vd{};
    const Vm inside = sign ? e.g < 0.0 : none;  // a boundary point inside: certain
    const Vm last = all_of(not_of(inside), abs_of(step) < tol);
    const Vm miss = sign ? all_of(not_of(any_of(inside, last)), miss_certain(e, step)) : none;
    const Vm spent = all_of(not_of(any_of(any_of(inside, last), miss)), evals >= max_iter);
    *state = select(any_of(inside, miss), splat(kStopped),
                    select(last, splat(kLastStep), select(spent, splat(kMaxIter), splat(kStepping))));
    *c = select(last, cl, *c);
    *s = select(last, sl, *s);
    *g = select(last, value_after(e, step), e.g);
    *d = step;
}

// Runs lanes [0, n) to the end.  Inputs: the maps and the starts; outputs
// per lane: state, (c, s), g, (X, Y) in B's scaled frame, evals.
EGG_INLINE void lanes_run(LaneSearch &L, int n, double tol, int max_iter, Goal goal) {
    const bool sign = goal == Goal::kSign;
    const double iter_cap = max_iter;
    const Vd lane0 = {0.0, 1.0, 2.0, 3.0};
    Vm wants_second[kGroups];
    // The starts (newton_from): the first, and the second unless the first
    // is inside or near a minimum, kept when it is lower.
    bool any_second = false;
    for (int v = 0; v < kGroups; ++v) {
        const CurveMapT<Vd> M = L.map(v);
        Vd c, s;
        unit(L.x1[v], L.y1[v], &c, &s);
        const PotentialAlongT<Vd> e = potential_along<true, true>(M, c, s);
        L.c[v] = c; L.s[v] = s; L.g[v] = e.g; L.g1[v] = e.g1; L.g2[v] = e.g2; L.X[v] = e.X; L.Y[v] = e.Y;
        const Vm used = lane0 + static_cast<double>(v * kWidth) < static_cast<double>(n);
        wants_second[v] = all_of(used, not_of(any_of(e.g < 0.0, near_minimum(e))));
        any_second = any_second || any_lane(wants_second[v]);
        L.state[v] = select(used, splat(kStepping), splat(kStopped));  // (padding lanes idle)
    }
    if (any_second) {
        for (int v = 0; v < kGroups; ++v) {
            const CurveMapT<Vd> M = L.map(v);
            Vd c, s;
            unit(L.x2[v], L.y2[v], &c, &s);
            const PotentialAlongT<Vd> e = potential_along<true, true>(M, c, s);
            const Vm take = all_of(all_of(wants_second[v], any_of(c != L.c[v], s != L.s[v])), e.g < L.g[v]);
            L.c[v] = select(take, c, L.c[v]);
            L.s[v] = select(take, s, L.s[v]);
            L.g[v] = select(take, e.g, L.g[v]);
            L.g1[v] = select(take, e.g1, L.g1[v]);
            L.g2[v] = select(take, e.g2, L.g2[v]);
            L.X[v] = select(take, e.X, L.X[v]);
            L.Y[v] = select(take, e.Y, L.Y[v]);
        }
    }
    bool any = false;
    for (int v = 0; v < kGroups; ++v) {
        const PotentialAlongT<Vd> e{L.g[v], L.g1[v], L.g2[v], L.X[v], L.Y[v], Vd{}, Vd{}};
        const Vm used = L.state[v] == kStepping;
        L.radius[v] = splat(kMaxStep);
        L.evals[v] = Vd{};
        Vd state;
        lanes_decide(e, &L.c[v], &L.s[v], &L.g[v], L.radius[v], L.evals[v], tol, iter_cap, sign, &L.d[v], &state);
        L.state[v] = select(used, state, splat(kStopped));
        any = any || any_lane(L.state[v] == kStepping);
    }
    // newton_minimize's loop, one evaluation per lane and step
    while (any) {
        any = false;
        for (int v = 0; v < kGroups; ++v) {
            const Vm active = L.state[v] == kStepping;
            if (!any_lane(active)) continue;
            const CurveMapT<Vd> M = L.map(v);
            const Vd c = L.c[v], s = L.s[v], d = L.d[v];
            const PotentialAlongT<Vd> e{L.g[v], L.g1[v], L.g2[v], L.X[v], L.Y[v], Vd{}, Vd{}};
            Vd ct = c, st = s;
            rotate(&ct, &st, d);
            const PotentialAlongT<Vd> t = potential_along<true, true>(M, ct, st);
            const Vd evals = select(active, L.evals[v] + 1.0, L.evals[v]);
            const Vm taken = step_taken(t, e, d);
            // taken: move there, then stop on a ghost line or decide the next step
            const Vd radius_t = min2(splat(kMaxStep), 2.0 * abs_of(d));
            Vd cn = ct, sn = st, gn, dn, state_t;
            lanes_decide(t, &cn, &sn, &gn, radius_t, evals, tol, iter_cap, sign, &dn, &state_t);
            const Vm ghost = on_ghost_line(M.KB, t.X);
            // refused: halve the step, unless the iterations are spent or no descent is left
            const Vd half = 0.5 * d;
            const Vd state_r = select(evals >= iter_cap, splat(kMaxIter),
                                      select(abs_of(half) < tol, splat(kStopped), splat(kStepping)));
            const Vm move = all_of(active, taken);
            L.c[v] = select(move, select(ghost, ct, cn), c);
            L.s[v] = select(move, select(ghost, st, sn), s);
            L.g[v] = select(move, select(ghost, t.g, gn), e.g);
            L.g1[v] = select(move, t.g1, e.g1);
            L.g2[v] = select(move, t.g2, e.g2);
            L.X[v] = select(move, t.X, e.X);
            L.Y[v] = select(move, t.Y, e.Y);
            L.d[v] = select(move, dn, half);
            L.radius[v] = select(move, radius_t, L.radius[v]);
            L.evals[v] = evals;
            L.state[v] = select(active, select(taken, select(ghost, splat(kStopped), state_t), state_r), L.state[v]);
            any = any || any_lane(L.state[v] == kStepping);
        }
    }
    // the last step's point (X, Y) in B's scaled frame
    for (int v = 0; v < kGroups; ++v) {
        const CurveMapT<Vd> M = L.map(v);
        Vd X, Y;
        point_along<true>(M, L.c[v], L.s[v], &X, &Y);
        const Vm last = L.state[v] == kLastStep;
        L.X[v] = select(last, X, L.X[v]);
        L.Y[v] = select(last, Y, L.Y[v]);
        L.g[v] = select(last, max2(L.g[v], potential_floor(X)), L.g[v]);  // (as newton_minimize)
    }
}

}  // namespace egg
