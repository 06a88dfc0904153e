// Particular-point searches in lock-step: kLanes independent searches (of
// different pairs) held as a structure of arrays, advanced one objective
// evaluation per step by one loop over the lanes without branches, which the
// compiler vectorises.  Each lane takes exactly the steps of the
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

#include "newton.hpp"
#include "pair.hpp"

namespace egg {

constexpr int kLanes = 8;

// States of a lane (doubles, like the rest of the lane data, so that the
// step loop is one vector type).
constexpr double kStepping = 0.0;  // a trial step d is pending
constexpr double kLastStep = 1.0;  // converged by a last step to (c, s); its point still to compute
constexpr double kStopped = 2.0;   // stopped at (c, s) with value g and point (X, Y)
constexpr double kMaxIter = 3.0;   // max_iter reached: for the one-at-a-time path

struct LaneSearch {
    // A's boundary in B's scaled frame, per lane (CurveMap's fields)
    alignas(64) double P[kLanes], Q[kLanes], R[kLanes], S[kLanes], ox[kLanes], oy[kLanes];
    alignas(64) double KA[kLanes], qA[kLanes], KB[kLanes];
    // the two starts, as directions (x, y) ~ (cos t, sin t)
    alignas(64) double x1[kLanes], y1[kLanes], x2[kLanes], y2[kLanes];
    // the search: point (c, s), value, derivatives, point in B's scaled frame
    alignas(64) double c[kLanes], s[kLanes], g[kLanes], g1[kLanes], g2[kLanes], X[kLanes], Y[kLanes];
    alignas(64) double d[kLanes], radius[kLanes], evals[kLanes], state[kLanes];

    void set_map(int l, const CurveMap &M) {
        P[l] = M.P; Q[l] = M.Q; R[l] = M.R; S[l] = M.S; ox[l] = M.oxi; oy[l] = M.oeta;
        KA[l] = M.KA; qA[l] = M.qA; KB[l] = M.KB;
    }
    CurveMap map(int l) const {
        CurveMap M;
        M.P = P[l]; M.Q = Q[l]; M.R = R[l]; M.S = S[l]; M.oxi = ox[l]; M.oeta = oy[l];
        M.KA = KA[l]; M.qA = qA[l]; M.KB = KB[l];
        return M;
    }
    // the lane's result is not the one-at-a-time search's: repeat it
    bool fallback(int l) const { return state[l] == kMaxIter || on_ghost_line(KB[l], X[l]); }
};

#if defined(__GNUC__) && !defined(__clang__)
#define EGG_LANE_LOOP _Pragma("omp simd")
#else
#define EGG_LANE_LOOP
#endif

// From the point e at (c, s) (a start, or a step just taken), what
// newton_minimize does before its next evaluation: stop, take the last
// step, or set the next trial step d.
EGG_INLINE void lane_decide(const PotentialAlong &e, double *c, double *s, double *g, double radius, double evals,
                            double tol, double max_iter, bool sign, double *d, double *state) {
    const double step = newton_step(e, radius);
    double cl = *c, sl = *s;
    rotate(&cl, &sl, step);
    const bool inside = sign && e.g < 0.0;  // a boundary point inside: certain
    const bool last = !inside && std::fabs(step) < tol;
    const bool miss = !inside && !last && sign && miss_certain(e, step);
    const bool spent = !inside && !last && !miss && evals >= max_iter;
    *state = inside || miss ? kStopped : last ? kLastStep : spent ? kMaxIter : kStepping;
    *c = last ? cl : *c;
    *s = last ? sl : *s;
    *g = last ? value_after(e, step) : e.g;
    *d = step;
}

// Runs lanes [0, n) to the end.  Inputs: the maps and the starts; outputs
// per lane: state, (c, s), g, (X, Y) in B's scaled frame, evals.
EGG_INLINE void lanes_run(LaneSearch &L, int n, double tol, int max_iter, Goal goal) {
    const bool sign = goal == Goal::kSign;
    const double iter_cap = max_iter;
    // The starts (newton_from): the first, and the second unless the first
    // is inside or near a minimum, kept when it is lower.
    bool any_second = false;
    EGG_LANE_LOOP for (int l = 0; l < kLanes; ++l) {
        const CurveMap M = L.map(l);
        double c, s;
        unit(L.x1[l], L.y1[l], &c, &s);
        const PotentialAlong e = potential_along<true, true>(M, c, s);
        L.c[l] = c; L.s[l] = s; L.g[l] = e.g; L.g1[l] = e.g1; L.g2[l] = e.g2; L.X[l] = e.X; L.Y[l] = e.Y;
        const bool second = l < n && !(e.g < 0.0 || near_minimum(e));
        L.state[l] = second ? 1.0 : 0.0;  // (for now: the second start is wanted)
        any_second = any_second || second;
    }
    if (any_second) {
        EGG_LANE_LOOP for (int l = 0; l < kLanes; ++l) {
            const CurveMap M = L.map(l);
            double c, s;
            unit(L.x2[l], L.y2[l], &c, &s);
            const PotentialAlong e = potential_along<true, true>(M, c, s);
            const bool take = L.state[l] == 1.0 && (c != L.c[l] || s != L.s[l]) && e.g < L.g[l];
            L.c[l] = take ? c : L.c[l];
            L.s[l] = take ? s : L.s[l];
            L.g[l] = take ? e.g : L.g[l];
            L.g1[l] = take ? e.g1 : L.g1[l];
            L.g2[l] = take ? e.g2 : L.g2[l];
            L.X[l] = take ? e.X : L.X[l];
            L.Y[l] = take ? e.Y : L.Y[l];
        }
    }
    bool any = false;
    EGG_LANE_LOOP for (int l = 0; l < kLanes; ++l) {
        const PotentialAlong e{L.g[l], L.g1[l], L.g2[l], L.X[l], L.Y[l], 0.0, 0.0};
        L.radius[l] = kMaxStep;
        L.evals[l] = 0.0;
        lane_decide(e, &L.c[l], &L.s[l], &L.g[l], kMaxStep, 0.0, tol, iter_cap, sign, &L.d[l], &L.state[l]);
        L.state[l] = l < n ? L.state[l] : kStopped;  // (padding lanes idle)
        any = any || L.state[l] == kStepping;
    }
    // newton_minimize's loop, one evaluation per lane and step
    while (any) {
        any = false;
        EGG_LANE_LOOP for (int l = 0; l < kLanes; ++l) {
            const CurveMap M = L.map(l);
            const bool active = L.state[l] == kStepping;
            const double c = L.c[l], s = L.s[l], d = L.d[l];
            const PotentialAlong e{L.g[l], L.g1[l], L.g2[l], L.X[l], L.Y[l], 0.0, 0.0};
            double ct = c, st = s;
            rotate(&ct, &st, d);
            const PotentialAlong t = potential_along<true, true>(M, ct, st);
            const double evals = active ? L.evals[l] + 1.0 : L.evals[l];
            const bool taken = step_taken(t, e, d);
            // taken: move there, then stop on a ghost line or decide the next step
            const double radius_t = min2(kMaxStep, 2.0 * std::fabs(d));
            double cn = ct, sn = st, gn, dn, state_t;
            lane_decide(t, &cn, &sn, &gn, radius_t, evals, tol, iter_cap, sign, &dn, &state_t);
            const bool ghost = on_ghost_line(M.KB, t.X);
            // refused: halve the step, unless the iterations are spent or no descent is left
            const double half = 0.5 * d;
            const double state_r = evals >= iter_cap ? kMaxIter : std::fabs(half) < tol ? kStopped : kStepping;
            const bool move = active && taken;
            L.c[l] = move ? (ghost ? ct : cn) : c;
            L.s[l] = move ? (ghost ? st : sn) : s;
            L.g[l] = move ? (ghost ? t.g : gn) : e.g;
            L.g1[l] = move ? t.g1 : e.g1;
            L.g2[l] = move ? t.g2 : e.g2;
            L.X[l] = move ? t.X : e.X;
            L.Y[l] = move ? t.Y : e.Y;
            L.d[l] = move ? dn : half;
            L.radius[l] = move ? radius_t : L.radius[l];
            L.evals[l] = evals;
            L.state[l] = !active ? L.state[l] : taken ? (ghost ? kStopped : state_t) : state_r;
            any = any || L.state[l] == kStepping;
        }
    }
    // the last step's point (X, Y) in B's scaled frame
    EGG_LANE_LOOP for (int l = 0; l < kLanes; ++l) {
        const CurveMap M = L.map(l);
        double X, Y;
        point_along<true>(M, L.c[l], L.s[l], &X, &Y);
        const bool last = L.state[l] == kLastStep;
        L.X[l] = last ? X : L.X[l];
        L.Y[l] = last ? Y : L.Y[l];
    }
}

}  // namespace egg
