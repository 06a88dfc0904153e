// Contact queries: the geometric-potential pair contact at the level asked
// for, and the egg against a wall.  Everything is computed in egg 2's (or
// the egg's) local frame from pose differences, and only the final points
// are moved to global coordinates.
//
// The hot path, top to bottom:
//   egg_contact_query (api.cpp: validation)
//   -> pair_query_impl    bounding circles, frame (frame_of_pair)
//   -> classify           the pair's class and path (classify.hpp): same
//                         set, GSL, circles, Newton or deep
//   -> solve              by path: gsl_gp, circles_gp, or newton_gp<> by the
//                         shape kinds
//   -> newton_gp          deep pairs on to newton_gp_deep (out of line), the
//                         rest solved here
//   -> newton_gp_solve    the two searches' objectives; a SearchRequest made
//                         into starts and Samples
//   -> gp_solve           P1, the verdict, P2, the deep and missed-valley checks
//   -> newton_from        gather_starts (facing or hint, sampled), search_best
//                         (the second look), search_valleys (arc-length sampling)
//   -> newton_minimize    the modified Newton loop (newton.hpp)
//   -> potential_along    egg B's potential along egg A's boundary (pair.hpp)
//   <- finish_contact     overlap, normal, global points
// The batch (batch.cpp) classifies each pair the same way, runs the common
// path's searches in lock-step (lockstep.hpp, a mirror of newton_from's and
// newton_minimize's steps for two starts, by design) and hands every other
// pair to pair_query.
#include "query.hpp"

#include "gsl_solver.hpp"
#include "newton.hpp"
#include "support.hpp"
#include "sincos.hpp"

#include <cmath>

namespace egg {
namespace {


// How a search samples its starts beyond the two cheap ones.
enum class Sampling {
    kLocal,  // none: the two cheap starts alone, for a search that something
             // else backs (gp_solve: a certificate, or a sampled search after)
    kPair,   // the pair's sampled starts (PairKind::samples: none for most pairs)
    kDense,  // by arc length, a twentieth of the other egg's size apart: the
             // second look when an overlap is certain but hidden
    kDeep,   // by arc length, a quarter apart: the check of deep pairs, whose
             // valleys are as wide as the other egg
};

// One particular-point search along the searched egg's boundary.
struct SearchRequest {
    double ux, uy;  // from its mass centre towards the other egg's, in its frame
    bool hint;      // (hx, hy) set: a point of its frame near the expected answer
    double hx, hy;
    Goal goal;
    Sampling sampling;
};

// The starts newton_from samples besides its two: `even` evenly spaced in
// the boundary parameter, or (arc > 0) spaced by arc length in the other
// egg's scaled frame, with the lowest sampled valleys searched too.
struct Samples {
    int even;
    double arc;
};

// A dense search replaces a local one only when clearly lower: equal valleys
// (a minimum that is not unique) keep the local result, and its bits.
inline bool clearly_lower(const Minimum &dense, const Minimum &local) {
    return dense.g < local.g - 1e-9 * (1.0 + std::fabs(local.g));
}

// The GP method for one pair, whatever solves the two 1-D searches:
// search1(request) gives P1 (in egg 2's frame), search2(request) P2 (in egg
// 1's frame), apart(m1) proves a miss from the first search's answer (or
// cannot: false).
// Touching: f2(P1) < 0, or one egg inside the other (a mass centre inside):
// every case of docs/definitions.md, the same set included, with one search
// on a near miss.  Where the first search may miss (`confirm()`, asked only
// then: classify.hpp's confirms_miss) a near miss is first put to apart(),
// then confirmed by the second search, and P1 searched again from P2 if
// that one finds an overlap (the overlap is then certain, P1 hides in a
// narrow valley: rare, allowed to cost).  `Deep` (Path::kDeep; Newton only:
// GSL's grid is global): the searches can stop in a local minimum, so a
// near miss is decided by a sampled search, and with `deep_points` the
// particular points are checked by sampled searches.
// Elongated pairs (`sampled`, not deep) search from their two cheap starts
// alone first, and all over again with their sampled starts only where that
// is not certain: a miss that apart() does not prove, or an overlap that is
// not light (|P1 - P2| of light_overlap or more: either boundary may then
// hold several valleys inside the other egg).
template <bool Deep, class Confirm, class Apart, class Search1, class Search2>
GpResult gp_solve(const Frame &T12, const PairStarts &st, Level level, bool sampled, double light_overlap,
                  Confirm confirm, Apart apart, bool deep_points, Search1 search1, Search2 search2) {
    const double near12 = st.near12;
    const bool centre_in = st.near21 < 0.0 || near12 < 0.0;  // a mass centre inside the other egg
    const Goal goal = level == Level::kTouching ? Goal::kSign : Goal::kMinimum;
    auto from_centre = [&](double ux, double uy, Sampling sampling) {
        return SearchRequest{ux, uy, false, 0.0, 0.0, goal, sampling};
    };
    auto near_point = [&](double ux, double uy, double hx, double hy, Sampling sampling) {
        return SearchRequest{ux, uy, true, hx, hy, goal, sampling};
    };
    GpResult r{};
    r.converged = true;
    if (level == Level::kTouching && centre_in) {
        r.touching = true;  // a mass centre inside the other egg: certain, no search
        return r;
    }
    // (one call site per search, each inlined once: a loop over the attempts)
    Sampling sampling = sampled && !Deep ? Sampling::kLocal : Sampling::kPair;
    int spent = 0;  // the evaluations of an attempt given up
    for (;;) {
        const bool local = sampling == Sampling::kLocal;
        Minimum m1 = search1(from_centre(st.u1x, st.u1y, sampling));
        r.evaluations = spent + m1.evaluations;
        r.converged = m1.converged;
        r.touching = m1.g < 0.0 || centre_in;
        // (confirm() holds for every sampled pair: classify.hpp's confirms_miss)
        if (!r.touching && (Deep || confirm())) {
            if (apart(m1)) return r;  // a separating line: certain
            if (local) {
                sampling = Sampling::kPair;
                spent = r.evaluations;
                continue;
            }
            const Minimum m2 = search2(from_centre(st.u2x, st.u2y, Sampling::kPair));
            r.evaluations += m2.evaluations;
            if (m2.g < 0.0) {  // the first search missed the overlap
                r.touching = true;
                if (level == Level::kTouching) return r;
                // from the point where egg 2 enters egg 1: the cheap starts
                // (almost always enough: the valley is at hand), then densely
                // (a twentieth of egg 2's size apart)
                Minimum again{};
                for (int pass = 0; pass < 2; ++pass) {
                    const Sampling s = pass == 0 ? Sampling::kLocal : Sampling::kDense;
                    again = search1(near_point(st.u1x, st.u1y, m2.X, m2.Y, s));
                    r.evaluations += again.evaluations;
                    if (again.g < 0.0) break;
                }
                if (again.g < m1.g) m1 = again;
                r.converged = m1.converged && m2.converged;
            }
        }
        // one sampled search for a deep pair: it decides a near miss that
        // both searches saw (the boundaries cross or not), and checks a P1
        // that may sit in a local valley
        const bool decide = Deep && !r.touching, check = deep_points && r.touching && level == Level::kContact;
        if (decide || check) {
            const Minimum again = search1(from_centre(st.u1x, st.u1y, Sampling::kDeep));
            r.evaluations += again.evaluations;
            if (decide ? again.g < m1.g : clearly_lower(again, m1)) m1 = again;
            r.touching = r.touching || m1.g < 0.0;
            r.converged = (decide || r.converged) && m1.converged;
        }
        if (!r.touching || level == Level::kTouching) return r;
        // P2 from P1, where egg 1 enters egg 2 (the boundaries cross near
        // it); a missed valley is searched for densely (rare); deep pairs
        // search densely anyway
        Minimum m2 = search2(near_point(st.u2x, st.u2y, m1.X, m1.Y, sampling));
        r.evaluations += m2.evaluations;
        const bool missed = missed_valley(m1.g, m2.g, near12);
        if (missed || deep_points) {
            const Minimum again =
                search2(near_point(st.u2x, st.u2y, m1.X, m1.Y, missed ? Sampling::kDense : Sampling::kDeep));
            r.evaluations += again.evaluations;
            if (missed ? again.g < m2.g : clearly_lower(again, m2)) m2 = again;
        }
        T12.apply(m2.X, m2.Y, &r.p2x, &r.p2y);
        if (local && !(norm2(m1.X - r.p2x, m1.Y - r.p2y) < light_overlap)) {
            sampling = Sampling::kPair;  // not a light overlap
            spent = r.evaluations;
            continue;
        }
        r.p1x = m1.X;
        r.p1y = m1.Y;
        r.converged = r.converged && m2.converged;
        return r;
    }
}

// B's potential along A's boundary, for the Newton loop.
template <bool EggA, bool EggB>
struct AlongBoundary {
    CurveMap M;
    EGG_INLINE PotentialAlong operator()(double c, double s) const { return potential_along<EggA, EggB>(M, c, s); }
    void point(double c, double s, double *X, double *Y) const { point_along<EggA>(M, c, s, X, Y); }
    double floor(double X) const { return potential_floor(X); }
    template <class P>
    bool suspicious(const P &m) const { return EggB && on_ghost_line(M.KB, m.X); }
    double ghost_line_K() const { return EggB ? M.KB : 0.0; }
    // half-width in t of A's blunt face and its rounded edges, where sampling
    // needs to be denser than uniform (high K), else 0
    double blunt_face_width() const { return EggA && M.KA > kHighK ? 4.0 * std::sqrt(2.0 * M.qA) : 0.0; }
};

// The same objective without the stop at a ghost line.
template <class Obj>
struct GhostLineKept {
    const Obj &obj;
    EGG_INLINE PotentialAlong operator()(double c, double s) const { return obj(c, s); }
    void point(double c, double s, double *X, double *Y) const { obj.point(c, s, X, Y); }
    double floor(double X) const { return obj.floor(X); }
    template <class P>
    bool suspicious(const P &) const { return false; }
};

// A candidate start of the Newton search.
struct Start {
    PotentialAlong e;
    double c, s;
};

// A valley at egg B's ghost line, where the searches stop early to try
// other starts, searched to its bottom: a minimum just off the line, or the
// clamped potential's kink on it (where Newton cannot converge: there the
// point where A's boundary crosses the line, 1 + K_B xi = 0, by Newton on
// xi).
template <class Obj>
Minimum ghost_bottom(const Obj &along, Minimum m, const Settings &set, Goal goal) {
    if (!along.suspicious(m)) return m;
    const GhostLineKept<Obj> plain{along};
    Minimum p = newton_minimize(plain, along(m.c, m.s), m.c, m.s, set.tol, set.max_iter, goal);
    m.evaluations += p.evaluations + 1;
    if (p.converged) {
        if (p.g <= m.g) m = Minimum{p.c, p.s, p.g, p.X, p.Y, m.evaluations, true};
        return m;
    }
    const double KB = along.ghost_line_K();
    double c = p.c, s = p.s;
    for (int i = 0; i < set.max_iter; ++i) {
        const PotentialAlong e = along(c, s);
        ++m.evaluations;
        const double dL = KB * e.X1;
        if (!(dL != 0.0)) break;
        double d = -(1.0 + KB * e.X) / dL;
        d = std::fabs(d) > 0.1 ? std::copysign(0.1, d) : d;
        rotate(&c, &s, d);
        if (std::fabs(d) < set.tol) {
            const PotentialAlong k = along(c, s);
            ++m.evaluations;
            if (k.g <= m.g) m = Minimum{c, s, k.g, k.X, k.Y, m.evaluations, true};
            break;
        }
    }
    return m;
}

// With sampling by arc length, the lowest sampled valleys other than the
// best sample's, each searched after the main search (for pairs with
// valleys of near depth), lowest first.
struct SampledValleys {
    static constexpr int kMost = 3;
    Start valley[kMost];
    int count = 0;

    void keep(const Start &v) {
        int k = count < kMost ? count++ : kMost;
        while (k > 0 && v.e.g < valley[k - 1].e.g) {
            if (k < kMost) valley[k] = valley[k - 1];
            --k;
        }
        if (k < kMost) valley[k] = v;
    }
};

// The starts a search gathers: the best, and the best off the ghost lines
// otherwise.  (Kept apart from SampledValleys, an array in memory: these
// two stay in registers.)
template <class Obj>
struct StartPool {
    const Obj &obj;
    Start first, second;

    void consider(const Start &st) {
        if (st.e.g < first.e.g) {
            if (!obj.suspicious(first.e)) second = first;
            first = st;
        } else if (st.e.g < second.e.g && !obj.suspicious(st.e)) {
            second = st;
        }
    }
    void add(double c, double s) { consider(Start{obj(c, s), c, s}); }
    // n samples from t0 on, h apart
    void add_arc(int n, double t0, double h) {
        const double ch = std::cos(h), sh = std::sin(h);
        double sc = std::cos(t0), ss = std::sin(t0);
        for (int i = 0; i < n; ++i) {
            add(sc, ss);
            const double t = sc * ch - ss * sh;
            ss = ss * ch + sc * sh;
            sc = t;
        }
    }
    // n even samples of the whole boundary, and (high K) the flat blunt face
    // again, which spans only ~2 sqrt(2 (1 - K)) of t: an even grid can miss it
    void add_even(int n) {
        add_arc(n, 0.0, kTwoPi / n);
        const double w = obj.blunt_face_width();
        if (w > 0.0) add_arc(17, kPi - w, w / 8.0);
    }
    // samples `spacing` apart by arc length, keeping the sampled valleys
    void add_by_arc_length(double spacing, SampledValleys *valleys) {
        double sc = 1.0, ss = 0.0, t = 0.0;
        Start before{}, last{};  // the two samples before this one
        before.e.g = last.e.g = HUGE_VAL;
        for (int i = 0; i < 4096 && t < kTwoPi; ++i) {
            const Start now{obj(sc, ss), sc, ss};
            consider(now);
            const double speed = norm2(now.e.X1, now.e.Y1);
            if (last.e.g < before.e.g && last.e.g <= now.e.g) valleys->keep(last);
            before = last;
            last = now;
            // (at least 2 pi / 4000: the 4096 samples cover the whole boundary)
            const double h = speed > 0.0 ? min2(max2(spacing / speed, 1.5708e-3), 0.05) : 0.05;
            const double ch = std::cos(h), sh = std::sin(h), c0 = sc;
            // (both lanes written as additions: the same IEEE results, and
            // GCC's vectorizer cannot fuse the pair into vfmaddsub, which
            // -ffp-contract=off does not stop: tests/consumers/no_fma.sh)
            sc = c0 * ch + ss * -sh;
            ss = ss * ch + c0 * sh;
            t += h;
        }
    }
};

// Phase 1: the first start, then the others.  A first start already inside
// the other egg is in the basin of the overlap (a light overlap has one),
// and one from which Newton takes a short step towards a minimum is near
// one: the other starts are for the rest, and for pairs with several valleys.
template <class Obj>
void gather_starts(StartPool<Obj> &pool, const TwoStarts &two, Samples smp, SampledValleys *valleys) {
    double c, s;
    unit(two.x1, two.y1, &c, &s);
    pool.first = Start{pool.obj(c, s), c, s};
    pool.second.e.g = HUGE_VAL;
    const bool in_basin = pool.first.e.g < 0.0 || near_minimum(pool.first.e);
    if (in_basin && smp.even == 0 && !(smp.arc > 0.0)) return;
    unit(two.x2, two.y2, &c, &s);
    if (c != pool.first.c || s != pool.first.s) pool.add(c, s);
    if (smp.arc > 0.0) pool.add_by_arc_length(smp.arc, valleys);
    else if (smp.even > 0) pool.add_even(smp.even);
}

// Phase 2: Newton from the best start.  A stop on the other egg's ghost
// line is searched past it (ghost_bottom): behind a flat blunt face (K near
// 1) the real valley can lie just beyond the clamped potential's kink, too
// narrow in t for any grid of starts.  A result that still did not
// converge, or stays on the line, is searched again from the best other
// start (the second look: 32 even samples at least), and the lower minimum
// kept.  (Inlined: out of line, the objective and the pool go to memory and
// every search pays.)
template <class Obj>
Minimum search_best(StartPool<Obj> &pool, Samples smp, const Settings &set, Goal goal) {
    const Obj &obj = pool.obj;
    Minimum m = newton_minimize(obj, pool.first.e, pool.first.c, pool.first.s, set.tol, set.max_iter, goal);
    if (m.converged && !obj.suspicious(m)) return m;
    if (m.converged) {
        m = ghost_bottom(obj, m, set, goal);
        if (!obj.suspicious(m)) return m;
    }
    pool.first.e.g = -HUGE_VAL;  // used: only `second` takes new starts now
    if (smp.even < 32) pool.add_even(32);
    if (!(pool.second.e.g < HUGE_VAL)) return m;
    Minimum m2 = newton_minimize(obj, pool.second.e, pool.second.c, pool.second.s, set.tol, set.max_iter, goal);
    m2.evaluations += m.evaluations;
    // A search that stopped on a ghost line has a minimum >= 1/K^2 - 1 > 0
    // there; its exact place does not matter (no contact comes from it).
    if (m2.g < m.g || (!m.converged && m2.converged && m2.g <= m.g)) return m2;
    m.evaluations = m2.evaluations;
    return m;
}

// Phase 3 (sampling by arc length): the bottom of a ghost-line valley, and
// the other sampled valleys, each kept when clearly lower.
template <class Obj>
Minimum search_valleys(const Obj &obj, const SampledValleys &valleys, Minimum m, const Settings &set, Goal goal) {
    m = ghost_bottom(obj, m, set, goal);
    for (int k = 0; k < valleys.count; ++k) {
        const Start &v0 = valleys.valley[k];
        Minimum v = newton_minimize(obj, v0.e, v0.c, v0.s, set.tol, set.max_iter, goal);
        v = ghost_bottom(obj, v, set, goal);
        v.evaluations += m.evaluations;
        m.evaluations = v.evaluations;
        if (v.converged && clearly_lower(v, m)) m = v;
    }
    return m;
}

// Newton along obj from two cheap starts, given as directions (x, y) ~
// (cos t, sin t), and the samples asked for.
template <class Obj>
Minimum newton_from(const Obj &obj, const TwoStarts &two, Samples smp, const Settings &set, Goal goal) {
    StartPool<Obj> pool{obj, {}, {}};
    SampledValleys valleys;
    gather_starts(pool, two, smp, &valleys);
    const Minimum m = search_best(pool, smp, set, goal);
    return smp.arc > 0.0 ? search_valleys(obj, valleys, m, set, goal) : m;
}


// A miss made certain by a separating line: at P1 (the first search's
// answer, egg 1's point where egg 2's potential is least, in egg 2's frame)
// egg 2's potential gradient d is along egg 1's normal, so the line normal
// to d through P1 is the natural candidate.  It separates the eggs (both
// convex) when egg 2's support along d lies below egg 1's least point along
// d, each support point found by Newton along its boundary (unimodal there).
// A boundary point never overshoots its support, and a converged one falls
// short of it by far less than the margin: the test is exact to the margin
// (1e-12 of the sizes, as axes_apart's).  Its own tolerance, apart from the user's, keeps it
// so.  (It fails, and the caller searches on, wherever the eggs touch.)
// (Out of line: asked only on near misses, inlined into every search's
// clone it doubled the library's compile time.)
constexpr double kCertificateTol = 1e-8;
template <bool Egg1, bool Egg2>
EGG_SIDE_CLONES bool separated_at(const egg_shape &s1, const egg_shape &s2, const Frame &T12, const Minimum &m1,
                  const Settings &set) {
    double gx, gy, dx, dy, c, s;
    potential_gradient(s2, m1.X, m1.Y, &gx, &gy);
    unit(gx, gy, &dx, &dy);
    // egg 2's support along d, from its ellipse's
    unit(s2.a * dx, s2.b * dy, &c, &s);
    const Support w2 = support_along<Egg2>(s2, dx, dy, c, s, kCertificateTol, set.max_iter);
    // egg 1's least point along d: its support along -d (in its frame,
    // -R^T d), from P1
    const double ex = -(T12.r00 * dx + T12.r10 * dy), ey = -(T12.r01 * dx + T12.r11 * dy);
    const Support w1 = support_along<Egg1>(s1, ex, ey, m1.c, m1.s, kCertificateTol, set.max_iter);
    if (!w1.converged || !w2.converged) return false;
    // d . (R p + o) = d . o - e . p for egg 1's point p
    const double gap = (dx * T12.ox + dy * T12.oy - (ex * w1.x + ey * w1.y)) - (dx * w2.x + dy * w2.y);
    return gap > 1e-12 * (s1.rbound + s2.rbound);
}

// The Newton GP solve, for deep pairs (Deep) or the others.
template <bool Egg1, bool Egg2, bool Deep>
GpResult newton_gp_solve(const egg_shape &s1, const egg_shape &s2, const Frame &T12, const Frame &T21,
                         const PairStarts &st, const PairKind &kind, bool deep_points, Level level,
                         const Settings &set) {
    const AlongBoundary<Egg1, Egg2> along1{CurveMap(s1, s2, T12)};
    const AlongBoundary<Egg2, Egg1> along2{CurveMap(s2, s1, T21)};
    const int samples = kind.samples;
    // Starts (query.hpp): with a hint point, the boundary point it projects
    // to, then the point whose (ellipse) normal is along u; without, that
    // point, then the point in direction u.
    // (The searches work in the other egg's scaled frame; their points come
    // back in its plain frame.)
    auto search = [&](const egg_shape &A, const egg_shape &B, const auto &along, const SearchRequest &q) {
        const Samples smp{q.sampling == Sampling::kPair ? samples : 0,
                          q.sampling == Sampling::kDense ? 0.05 : q.sampling == Sampling::kDeep ? 0.25 : 0.0};
        // (two call sites, each inlined into the hot clone: one call taking
        // either pair of starts costs light overlaps more)
        Minimum m = q.hint ? newton_from(along, hint_starts(A, q.hx, q.hy, q.ux, q.uy), smp, set, q.goal)
                           : newton_from(along, facing_starts(A, q.ux, q.uy), smp, set, q.goal);
        m.X *= B.a;
        m.Y *= B.b;
        return m;
    };
    auto search1 = [&](const SearchRequest &q) { return search(s1, s2, along1, q); };
    auto search2 = [&](const SearchRequest &q) { return search(s2, s1, along2, q); };
    auto confirm = [&]() { return confirms_miss(kind, s1, s2); };
    auto apart = [&](const Minimum &m1) { return separated_at<Egg1, Egg2>(s1, s2, T12, m1, set); };
    const double light_overlap = kLightOverlap * min2(s1.b, s2.b);
    return gp_solve<Deep>(T12, st, level, kind.hard(), light_overlap, confirm, apart, deep_points, search1, search2);
}

// Deep pairs, out of line: their sampled searches, inlined into the hot
// clone beside the other pairs' searches, would cost those registers.
// Cloned and flattened on its own (EGG_SIDE_CLONES), the deep solve gets
// registers of its own and the hot path's code.
template <bool Egg1, bool Egg2>
EGG_SIDE_CLONES GpResult newton_gp_deep(const egg_shape &s1, const egg_shape &s2, const Frame &T12,
                                        const Frame &T21, const PairStarts &st, PairKind kind,
                                        bool deep_points, Level level, const Settings &set) {
    return newton_gp_solve<Egg1, Egg2, true>(s1, s2, T12, T21, st, kind, deep_points, level, set);
}

template <bool Egg1, bool Egg2>
GpResult newton_gp(const egg_shape &s1, const egg_shape &s2, const Frame &T12, const PairClass &c,
                   const SearchSetup &u, Level level, const Settings &set) {
    if (c.path == Path::kDeep)
        return newton_gp_deep<Egg1, Egg2>(s1, s2, T12, u.T21, u.st, c.kind, c.deep_points, level, set);
    return newton_gp_solve<Egg1, Egg2, false>(s1, s2, T12, u.T21, u.st, c.kind, false, level, set);
}

// Two circles: the particular points lie on the line of centres.
GpResult circles_gp(const egg_shape &s1, const egg_shape &s2, const Frame &T12) {
    const CirclePoints c = circle_points(s1, s2, T12);
    GpResult r{};
    r.converged = true;
    r.touching = norm2(T12.ox, T12.oy) < s1.a + s2.a;
    r.p1x = c.p1x;
    r.p1y = c.p1y;
    r.p2x = c.p2x;
    r.p2y = c.p2y;
    return r;
}

// ---- the GSL path: its own chain rule, t-parametrised, global grid ----

struct GslPairCtx {
    const egg_shape *A, *B;
    const Frame *T;
};

double gsl_pair_value(const void *p, double t, double *X, double *Y) {
    const GslPairCtx &q = *static_cast<const GslPairCtx *>(p);
    const CurvePoint cp = curve_point(*q.A, std::cos(t), std::sin(t));
    q.T->apply(cp.x, cp.y, X, Y);
    return potential(*q.B, *X, *Y);
}

double gsl_pair_slope(const void *p, double t) {
    const GslPairCtx &q = *static_cast<const GslPairCtx *>(p);
    const CurvePoint cp = curve_point(*q.A, std::cos(t), std::sin(t));
    double X, Y, gx, gy;
    q.T->apply(cp.x, cp.y, &X, &Y);
    potential_gradient(*q.B, X, Y, &gx, &gy);
    return gx * (q.T->r00 * cp.dx + q.T->r01 * cp.dy) + gy * (q.T->r10 * cp.dx + q.T->r11 * cp.dy);
}

// Grid fine enough that no two minima of the potential share a cell: finer
// for elongated eggs and for very different sizes.

int gsl_samples(const egg_shape &A, const egg_shape &B) {
    const double size = A.rbound > B.rbound ? A.rbound / B.rbound : B.rbound / A.rbound;
    // ... and for K near 1, some 40 samples across the flat blunt face, which
    // spans only 2 sqrt(2 (1 - K)) of t
    const double face = 90.0 / std::sqrt(1.0 - max2(A.K, B.K));
    const double n = 128.0 + 32.0 * (A.aspect + B.aspect + size) + (either_high_k(A, B) ? face : 0.0);
    return n > 8192.0 ? 8192 : static_cast<int>(n);
}

EGG_COLD GpResult gsl_gp(const egg_shape &s1, const egg_shape &s2, const Frame &T12, Level level,
                         const Settings &set) {
    const Frame T21 = T12.inverse();
    const GslPairCtx ctx1{&s1, &s2, &T12}, ctx2{&s2, &s1, &T21};
    const Objective1D f1{&gsl_pair_value, &gsl_pair_slope, &ctx1};
    const Objective1D f2{&gsl_pair_value, &gsl_pair_slope, &ctx2};
    const int n = gsl_samples(s1, s2);
    auto search1 = [&](const SearchRequest &) { return gsl_minimize(f1, n, gsl_tolerance(set), set.tol, set.max_iter); };
    auto search2 = [&](const SearchRequest &) { return gsl_minimize(f2, n, gsl_tolerance(set), set.tol, set.max_iter); };
    auto never = [](const Minimum &) { return false; };
    return gp_solve<false>(T12, pair_starts(s1, s2, T12, T21), level, false, 0.0, [] { return false; }, never,
                           false, search1, search2);
}

// The particular points along the pair's path (any but kSameSet).
GpResult solve(const egg_shape &s1, const egg_shape &s2, const Frame &T12, const PairClass &c, const SearchSetup &u,
               Level level, const Settings &set) {
    if (c.path == Path::kGsl) return gsl_gp(s1, s2, T12, level, set);
    if (c.path == Path::kCircles) return circles_gp(s1, s2, T12);
    const bool e1 = s1.kind == EGG_KIND_EGG, e2 = s2.kind == EGG_KIND_EGG;
    if (e1)
        return e2 ? newton_gp<true, true>(s1, s2, T12, c, u, level, set)
                  : newton_gp<true, false>(s1, s2, T12, c, u, level, set);
    return e2 ? newton_gp<false, true>(s1, s2, T12, c, u, level, set)
              : newton_gp<false, false>(s1, s2, T12, c, u, level, set);
}

// The normal (in egg 2's frame, from 1 to 2) when P1 - P2 is below h_small,
// where its direction drowns in rounding (the points are known to ~1e-16 of
// the size).  Its limit as the overlap vanishes is a constant of the
// configuration (docs/definitions.md), so take it from the same pair pushed to overlap
// h_small along the common normal: continuous at h_small, and within about
// h_small/size rad of the limit below it.  Rare: kept off the hot path.
EGG_COLD void small_overlap_normal(const egg_shape &s1, const egg_shape &s2, const Frame &T12, const GpResult &r,
                                   double h, double h_small, const Settings &set, double *nx, double *ny,
                                   int *evaluations) {
    double g1x, g1y, g2x, g2y, cx, cy, q2x, q2y, ux, uy, vx, vy;
    potential_gradient(s2, r.p1x, r.p1y, &g2x, &g2y);  // egg 2's outward normal at P1
    T12.inverse().apply(r.p2x, r.p2y, &q2x, &q2y);
    potential_gradient(s1, q2x, q2y, &g1x, &g1y);      // egg 1's outward normal at P2
    unit(g2x, g2y, &ux, &uy);
    unit(T12.r00 * g1x + T12.r01 * g1y, T12.r10 * g1x + T12.r11 * g1y, &vx, &vy);
    unit(vx - ux, vy - uy, &cx, &cy);  // common normal estimate, from 1 to 2
    Frame deeper = T12;
    deeper.ox += (h_small - h) * cx;
    deeper.oy += (h_small - h) * cy;
    const int solver = set.solver == EGG_SOLVER_GSL ? EGG_SOLVER_GSL : EGG_SOLVER_NEWTON;
    SearchSetup u;
    const PairClass c = classify(s1, s2, deeper, Level::kContact, solver, &u);
    const bool searched = c.path != Path::kSameSet;  // (impossible, overlapping)
    const GpResult d = searched ? solve(s1, s2, deeper, c, u, Level::kContact, set) : GpResult{};
    *evaluations += d.evaluations;
    *nx = cx;
    *ny = cy;
    // (P1 - P2 is about h_small >= 1e-57 long in the range: its square is normal)
    if (d.touching && (d.p1x != d.p2x || d.p1y != d.p2y)) unit(d.p1x - d.p2x, d.p1y - d.p2y, nx, ny);
}

// The contact of a touching pair (kContact) from its particular points.
// Inlined into the hot path; pair_finish is the same for the batch path.
EGG_INLINE int finish_contact(const egg_shape &s1, const egg_shape &s2, const egg_pose &q2, const PairFrame &f,
                              const GpResult &r, int status, int evaluations, const Settings &set,
                              egg_contact *out) {
    out->touching = 1;
    out->status = status;
    double nx = r.p1x - r.p2x, ny = r.p1y - r.p2y, ux, uy;
    const double h = norm2(nx, ny);
    const double h_small = 1e-7 * min2(min2(s1.a, s1.b), min2(s2.a, s2.b));
    if (both_circles(s1, s2)) {
        // P1 - P2 lies on the line of centres, but as a difference of two
        // points it cancels at small overlaps: the line itself, exact (from
        // egg 1's centre, T12's offset, towards egg 2's, the origin)
        unit_scaled(0.0 - f.T12.ox, 0.0 - f.T12.oy, &ux, &uy);
    } else {
        if (h < h_small) small_overlap_normal(s1, s2, f.T12, r, h, h_small, set, &nx, &ny, &evaluations);
        unit(nx, ny, &ux, &uy);
    }
    out->iterations = evaluations;
    out->overlap = h;
    write_points(s2, q2, f, ux, uy, r.p1x, r.p1y, r.p2x, r.p2y, out);
    return status;
}

// The same set (kContact): P1 = P2 = egg 1's pointed tip, the normal along
// its axis (docs/definitions.md).
int same_set_contact(const egg_shape &s1, const egg_shape &s2, const egg_pose &q2, const PairFrame &f,
                     egg_contact *out) {
    out->touching = 1;
    double px, py;
    f.T12.apply(s1.a, 0.0, &px, &py);
    to_global(s2, q2, f.c2, f.sn2, px, py, out->p1);
    out->p2[0] = out->point[0] = out->p1[0];
    out->p2[1] = out->point[1] = out->p1[1];
    out->normal[0] = f.c1;
    out->normal[1] = f.sn1;
    return EGG_OK;
}

// EGG_SOLVER_CHECKED compares verdicts and overlaps (0 when apart).
Verdict gp_verdict(const GpResult &r) {
    return Verdict{r.touching, norm2(r.p1x - r.p2x, r.p1y - r.p2y) * r.touching};
}

// A tie: the same minimum values (to kTieValue relative: both solvers reach
// a minimum's value to far better) at points farther apart than kTiePoints
// times min(b1, b2) (far beyond the rounding of either solver's points, so
// that check_tol = 0 still tells their rounding apart).
constexpr double kTieValue = 1e-9;
constexpr double kTiePoints = 1e-6;
inline bool same_value(double f, double g) { return std::fabs(f - g) <= kTieValue * (1.0 + std::fabs(f)); }

// Newton and GSL found the same minimum values at different points: a
// minimum that is not unique (a ghost line crossing the other boundary
// twice, a symmetric pair), not a disagreement.
// (The values evaluated again here, off the hot path: f2 at P1, f1 at P2,
// both points given in egg 2's frame.)
EGG_COLD bool gp_tie(const egg_shape &s1, const egg_shape &s2, const Frame &T12, const GpResult &r,
                     const GpResult &g) {
    if (!r.touching || !g.touching) return false;
    const Frame T21 = T12.inverse();
    auto f1_at = [&](double x, double y) {
        double X, Y;
        T21.apply(x, y, &X, &Y);
        return potential(s1, X, Y);
    };
    const bool same = same_value(potential(s2, r.p1x, r.p1y), potential(s2, g.p1x, g.p1y)) &&
                      same_value(f1_at(r.p2x, r.p2y), f1_at(g.p2x, g.p2y));
    const double apart = max2(norm2(r.p1x - g.p1x, r.p1y - g.p1y), norm2(r.p2x - g.p2x, r.p2y - g.p2y));
    return same && apart > kTiePoints * min2(s1.b, s2.b);
}

EGG_INLINE bool frame_of_pair(const egg_shape &s1, const egg_pose &q1, const egg_shape &s2, const egg_pose &q2,
                              PairFrame *f) {
    return frame_from_angles(s1, q1, s2, q2, sincos_angle, sincos_angle, f);
}

// The pair query; internal, so that its clones' dispatcher (an ifunc, which
// GCC exports whatever the visibility) stays out of the library's symbols.
EGG_HOT_CLONES int pair_query_impl(const egg_shape &s1, const egg_pose &q1, const egg_shape &s2,
                                   const egg_pose &q2, const Settings &set, Level level, egg_contact *out) {
    // kTouching fills touching, status and iterations only
    if (level == Level::kContact) *out = egg_contact{};
    out->touching = 0;
    out->status = EGG_OK;
    out->iterations = 0;
    PairFrame f;
    if (!frame_of_pair(s1, q1, s2, q2, &f)) return EGG_OK;
    const Frame &T12 = f.T12;
    SearchSetup u;
    const PairClass c = classify(s1, s2, T12, level, set.solver, &u);
    if (c.path == Path::kSameSet) return same_set_contact(s1, s2, q2, f, out);
    const GpResult r = solve(s1, s2, T12, c, u, level, set);
    int status = r.converged ? EGG_OK : EGG_ENOCONV;
    int evaluations = r.evaluations;
    if (c.cross_check) {
        const GpResult g = gsl_gp(s1, s2, T12, level, set);
        evaluations += g.evaluations;
        status = cross_checked(status, gp_verdict(r), gp_verdict(g), min2(s1.b, s2.b), set,
                               level == Level::kContact && gp_tie(s1, s2, T12, r, g));
    }
    out->touching = r.touching;
    out->status = status;
    if (!r.touching || level == Level::kTouching) {
        out->iterations = evaluations;
        return status;
    }
    return finish_contact(s1, s2, q2, f, r, status, evaluations, set, out);
}

}  // namespace

bool pair_frame(const egg_shape &s1, const egg_pose &q1, const egg_shape &s2, const egg_pose &q2, PairFrame *f) {
    return frame_of_pair(s1, q1, s2, q2, f);
}

int pair_finish(const egg_shape &s1, const egg_shape &s2, const egg_pose &q2, const PairFrame &f,
                const GpResult &r, int status, int evaluations, const Settings &set, egg_contact *out) {
    return finish_contact(s1, s2, q2, f, r, status, evaluations, set, out);
}

int pair_query(const egg_shape &s1, const egg_pose &q1, const egg_shape &s2, const egg_pose &q2,
               const Settings &set, Level level, egg_contact *out) {
    return pair_query_impl(s1, q1, s2, q2, set, level, out);
}

// ---- egg against a wall ----

namespace {

// (the height's minimum: below 0, the overlap)
Verdict wall_verdict(const Minimum &m) { return Verdict{m.g < 0.0, m.g < 0.0 ? -m.g : 0.0}; }

template <bool IsEgg>
Minimum wall_newton(const egg_shape &s, double vx, double vy, double w0, const Settings &set) {
    const WallHeight<IsEgg> h{s, vx, vy, w0};
    // start: the ellipse's support point along -v (the height is unimodal
    // along a convex curve: no samples needed)
    const TwoStarts two{-s.a * vx, -s.b * vy, -s.a * vx, -s.b * vy};
    return newton_from(h, two, Samples{0, 0.0}, set, Goal::kMinimum);
}

// The wall query, cloned as the pair query is, and internal for the same reason.
EGG_HOT_CLONES int wall_impl(const egg_shape &s, const egg_pose &q, const double origin[2], const double normal[2],
                             const Settings &set, egg_contact *out) {
    *out = egg_contact{};
    // the caller's normal may have any length, 1e-300 or 1e300: scaled first,
    // so that its square neither underflows nor overflows
    const double nmax = max2(std::fabs(normal[0]), std::fabs(normal[1]));
    double nx, ny;
    unit(normal[0] / nmax, normal[1] / nmax, &nx, &ny);
    // differences of coordinates near the largest doubles overflow: no
    // answer can be formed (EGG_EINVAL), rather than an Inf one
    const double dx = q.x - origin[0], dy = q.y - origin[1];
    const double height = nx * dx + ny * dy;  // of the mass centre
    if (!std::isfinite(height)) return unformable(out);
    if (height > s.rcheck) return EGG_OK;  // clear of the wall
    double c, sn;
    sincos_angle(q.theta, &c, &sn);
    const double vx = c * nx + sn * ny, vy = -sn * nx + c * ny;  // wall normal in the egg's frame
    const double w0 = height - vx * s.xc;
    Minimum m;
    int status = EGG_OK, evaluations = 0;
    const GslWallCtx ctx{&s, vx, vy, w0};
    const Objective1D f{&gsl_wall_value, &gsl_wall_slope, &ctx};
    if (set.solver == EGG_SOLVER_GSL) {
        m = gsl_minimize(f, 128, gsl_tolerance(set), set.tol, set.max_iter);
    } else {
        m = s.kind == EGG_KIND_EGG ? wall_newton<true>(s, vx, vy, w0, set) : wall_newton<false>(s, vx, vy, w0, set);
    }
    evaluations = m.evaluations;
    if (!m.converged) status = EGG_ENOCONV;
    if (set.solver == EGG_SOLVER_CHECKED) {
        const Minimum g = gsl_minimize(f, 128, gsl_tolerance(set), set.tol, set.max_iter);
        evaluations += g.evaluations;
        status = cross_checked(status, wall_verdict(m), wall_verdict(g), s.b, set);
    }
    out->iterations = evaluations;
    out->status = status;
    if (!(m.g < 0.0)) return status;
    out->touching = 1;
    out->overlap = -m.g;
    to_global(s, q, c, sn, m.X, m.Y, out->p1);
    // P2: P1 projected onto the wall line; the contact point halfway
    out->p2[0] = out->p1[0] + out->overlap * nx;
    out->p2[1] = out->p1[1] + out->overlap * ny;
    out->point[0] = out->p1[0] + 0.5 * out->overlap * nx;
    out->point[1] = out->p1[1] + 0.5 * out->overlap * ny;
    out->normal[0] = 0.0 - nx;  // (0.0 - x, not -x: no negative zero)
    out->normal[1] = 0.0 - ny;
    // a pose within reach of the largest doubles: its points may overflow
    if (!(std::isfinite(out->p1[0]) && std::isfinite(out->p1[1]) && std::isfinite(out->p2[0]) &&
          std::isfinite(out->p2[1]) && std::isfinite(out->point[0]) && std::isfinite(out->point[1])))
        return unformable(out);
    return status;
}

}  // namespace

int wall_query(const egg_shape &s, const egg_pose &q, const double origin[2], const double normal[2],
               const Settings &set, egg_contact *out) {
    return wall_impl(s, q, origin, normal, set, out);
}

}  // namespace egg
