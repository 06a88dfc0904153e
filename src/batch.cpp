// The contacts of many candidate pairs.  Pairs are taken in chunks; in a
// chunk, the pairs whose class (classify.hpp) takes the common path
// (on_common_path: Newton from the two cheap starts) have their
// particular-point searches run in lock-step (lockstep.hpp), kLanes at a
// time; every other pair, and every lane that leaves the common path, goes
// through the one-at-a-time query.  Either way a pair's contact is the one
// egg_contact_query (or egg_touching) gives, to the bit.  Chunks are shared
// among threads (OpenMP) and their contacts written in pair order, so that
// the output is the same for any number of threads.  No allocation: a chunk
// lives on its thread's stack.
#include "batch.hpp"

#include "lockstep.hpp"
#include "sincos.hpp"

#include <climits>
#include <cmath>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace egg {
namespace {

// pairs per chunk: the unit of work of a thread (128: fewer part-filled
// lock-step groups at the chunks' ends than 64, extreme gas -2.4%)
constexpr int kChunk = 128;

// A pair on its way through the lock-step searches.
struct PairWork {
    const egg_shape *s1, *s2;
    const egg_pose *q2;
    PairFrame f;
    PairClass c;           // its class (classify.hpp)
    SearchSetup u;         // and the searches' set-up
    double m1g, m1x, m1y;  // search 1: egg 2's potential at P1, and P1 in egg 2's frame
    int evaluations;
};

struct Chunk {
    egg_contact out[kChunk];
    bool rejected[kChunk];  // apart by the bounding circles
    double gap[kChunk];     // proved gaps (BatchOut::gaps)
    PairWork work[kChunk];
    int list[kChunk];       // slots waiting for a lock-step search
};

// Runs the searches of `slots` kLanes at a time: fill(L, lane, slot) sets a
// lane up, take(L, lane, slot) reads its result.  Padding lanes repeat the
// group's first slot (valid numbers) and are not read.
template <class Fill, class Take>
EGG_INLINE void run_lockstep(const int *slots, int n, const Settings &set, Goal goal, Fill fill, Take take) {
    LaneSearch L;
    for (int i = 0; i < n; i += kLanes) {
        const int m = n - i < kLanes ? n - i : kLanes;
        for (int l = 0; l < kLanes; ++l) fill(L, l, slots[i + (l < m ? l : 0)]);
        lanes_run(L, m, set.tol, set.max_iter, goal);
        for (int l = 0; l < m; ++l) take(L, l, slots[i + l]);
    }
}

// A pair's frame and class, and its way on: settled (apart), the
// one-at-a-time query, or the lock-step searches (*rejected: the circles'
// verdict, circles_and_angles').  (The bounds' axes, exact, are
// tested first on every pair: cheap next to a search, they settle a fifth
// of a gas's near misses.)
enum class Route { kSettled, kOneAtATime, kLockstep };

Route prepare(const Scene &sc, const egg_pair &p, const Settings &set, Level level, AngleMemo &angles, PairWork &w,
              bool *rejected, double *gap) {
    const egg_shape &s1 = sc.shapes[sc.shape_of[p.i]], &s2 = sc.shapes[sc.shape_of[p.j]];
    const egg_pose &q1 = sc.poses[p.i], &q2 = sc.poses[p.j];
    if (!*rejected) frame_with_angles(s1, q1, s2, q2, angles.of(p.i), angles.of(p.j), &w.f);
    // (apart by the circles, *rejected as circles_and_angles found it, or
    // by the axes: not touching, out stays zero)
    if (gap && *rejected) *gap = circles_gap(s1, q1, s2, q2);
    if (*rejected || axes_settle(s1, s2, w.f.T12, gap)) return Route::kSettled;
    w.c = classify(s1, s2, w.f.T12, level, set.solver, &w.u);
    if (!on_common_path(w.c)) return Route::kOneAtATime;
    w.s1 = &s1;
    w.s2 = &s2;
    w.q2 = &q2;
    return Route::kLockstep;
}

// Fills lane l for a search along A's boundary towards B (map T), from two
// starts (query.hpp).
inline void fill_lane(LaneSearch &L, int l, const egg_shape &A, const egg_shape &B, const Frame &T,
                      const TwoStarts &st) {
    L.set_map(l, CurveMap(A, B, T));
    LaneSearch::at(L.x1, l) = st.x1;
    LaneSearch::at(L.y1, l) = st.y1;
    LaneSearch::at(L.x2, l) = st.x2;
    LaneSearch::at(L.y2, l) = st.y2;
}

// The contact of pairs[k], slot k - begin of the chunk.
EGG_HOT_CLONES void solve_chunk(const Scene &sc, const egg_pair *pairs, int begin, int end, const Settings &set,
                                Level level, bool gaps, double *hints, bool warm, Chunk &ch) {
    if (hints && (level != Level::kDepth || set.solver != EGG_SOLVER_NEWTON))  // (not used: none after the call)
        for (int k = begin; k < end; ++k) hints[EGG_HINT_DOUBLES * k] = hints[EGG_HINT_DOUBLES * k + 1] = 0.0;
    if (level == Level::kDepth)
        return penetration_chunk(sc, pairs, begin, end, set, ch.out, ch.rejected, gaps ? ch.gap : nullptr, hints, warm);
    auto one_at_a_time = [&](int slot) {
        const egg_pair &p = pairs[begin + slot];
        clear_contact(&ch.out[slot]);
        pair_query(sc.shapes[sc.shape_of[p.i]], sc.poses[p.i], sc.shapes[sc.shape_of[p.j]], sc.poses[p.j], set,
                   level, &ch.out[slot]);
    };
    int n1 = 0;
    AngleMemo angles;  // (each particle's cos and sin once per chunk)
    circles_and_angles(angles, sc, pairs, begin, end, ch.rejected);
    for (int k = begin; k < end; ++k) {
        const int slot = k - begin;
        clear_contact(&ch.out[slot]);
        if (gaps) ch.gap[slot] = 0.0;  // (a search's miss proves no gap)
        const Route route = prepare(sc, pairs[k], set, level, angles, ch.work[slot], &ch.rejected[slot],
                                    gaps ? &ch.gap[slot] : nullptr);
        if (route == Route::kOneAtATime) one_at_a_time(slot);
        if (route == Route::kLockstep) ch.list[n1++] = slot;
    }
    const Goal goal = level == Level::kTouching ? Goal::kSign : Goal::kMinimum;

    // P1: egg 2's potential along egg 1's boundary, from the facing starts
    run_lockstep(
        ch.list, n1, set, goal,
        [&](LaneSearch &L, int l, int slot) {
            const PairWork &w = ch.work[slot];
            fill_lane(L, l, *w.s1, *w.s2, w.f.T12, facing_starts(*w.s1, w.u.st.u1x, w.u.st.u1y));
        },
        [&](const LaneSearch &L, int l, int slot) {
            PairWork &w = ch.work[slot];
            if (L.fallback(l)) {
                one_at_a_time(slot);
                w.evaluations = -1;  // done
                return;
            }
            w.m1g = LaneSearch::at(L.g, l);
            w.m1x = LaneSearch::at(L.X, l) * w.s2->a;
            w.m1y = LaneSearch::at(L.Y, l) * w.s2->b;
            w.evaluations = static_cast<int>(LaneSearch::at(L.evals, l));
        });
    int n2 = 0;
    for (int i = 0; i < n1; ++i) {
        const int slot = ch.list[i];
        const PairWork &w = ch.work[slot];
        if (w.evaluations < 0) continue;
        egg_contact &out = ch.out[slot];
        out.touching = w.m1g < 0.0;
        out.iterations = w.evaluations;
        if (!out.touching && confirms_miss(w.c.kind, *w.s1, *w.s2)) {
            one_at_a_time(slot);  // a near miss the second search confirms
            continue;
        }
        if (out.touching && level == Level::kContact) ch.list[n2++] = slot;
    }

    // P2: egg 1's potential along egg 2's boundary, from P1's projection
    // onto it and the facing point
    run_lockstep(
        ch.list, n2, set, goal,
        [&](LaneSearch &L, int l, int slot) {
            const PairWork &w = ch.work[slot];
            fill_lane(L, l, *w.s2, *w.s1, w.u.T21, hint_starts(*w.s2, w.m1x, w.m1y, w.u.st.u2x, w.u.st.u2y));
        },
        [&](const LaneSearch &L, int l, int slot) {
            const PairWork &w = ch.work[slot];
            if (L.fallback(l) || missed_valley(w.m1g, LaneSearch::at(L.g, l), w.u.st.near12)) {
                one_at_a_time(slot);  // (a missed valley: searched densely there)
                return;
            }
            GpResult r{};
            r.touching = true;
            r.converged = true;
            r.evaluations = w.evaluations + static_cast<int>(LaneSearch::at(L.evals, l));
            r.p1x = w.m1x;
            r.p1y = w.m1y;
            w.f.T12.apply(LaneSearch::at(L.X, l) * w.s1->a, LaneSearch::at(L.Y, l) * w.s1->b, &r.p2x, &r.p2y);
            egg_contact &out = ch.out[slot];
            out = egg_contact{};
            pair_finish(*w.s1, *w.s2, *w.q2, w.f, r, EGG_OK, r.evaluations, set, &out);
        });
}

}  // namespace

int batch_contacts(const Scene &sc, const egg_pair *pairs, int npairs, const Settings &set, Level level,
                   int threads, const BatchOut &out) {
    int total = 0, rejected = 0, status = EGG_OK;
    double iterations = 0.0;
    const int nchunks = npairs / kChunk + (npairs % kChunk != 0);
#ifdef _OPENMP
    const int nthreads = threads > 0 ? threads : omp_get_max_threads();
#pragma omp parallel for ordered schedule(static, 1) num_threads(nthreads) if (nthreads > 1 && nchunks > 1)
#else
    (void)threads;
#endif
    for (int c = 0; c < nchunks; ++c) {
        Chunk ch;
        const int begin = c * kChunk, end = npairs - begin < kChunk ? npairs : begin + kChunk;
        solve_chunk(sc, pairs, begin, end, set, level, out.gaps || out.hints, out.hints, out.warm, ch);
#ifdef _OPENMP
#pragma omp ordered
#endif
        for (int k = begin; k < end; ++k) {
            const egg_contact &r = ch.out[k - begin];
            if (out.gaps) out.gaps[k] = ch.gap[k - begin];
            rejected += ch.rejected[k - begin];
            iterations += r.iterations;
            if (status == EGG_OK) status = r.status;  // the first failure, in pair order
            if (!r.touching) continue;
            if (total < out.capacity) {
                if (out.contacts) out.contacts[total] = r;
                if (out.which) out.which[total] = k;
            }
            ++total;
        }
    }
    *out.count = total;
    if (out.stats) {
        *out.stats = egg_batch_stats{};
        out.stats->pairs = npairs;
        out.stats->rejected = rejected;
        out.stats->touching = total;
        out.stats->iterations = iterations;
    }
    return total > out.capacity ? EGG_ERANGE : status;
}

}  // namespace egg
