// Broad phase: a uniform grid of square cells twice the largest bounding
// radius wide (plus the margin), so that two particles whose bounding circles overlap lie in
// the same or in neighbouring cells.  Cells are hashed into a table of at
// least 2n buckets (a scene spread over a huge area costs no more memory
// than a packed one), filled by a counting sort: O(n) expected time for a
// packed assembly.  The exact test of each candidate is egg_precheck's.
#include "batch.hpp"

#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdlib>

namespace egg {
namespace {

struct Grid {
    std::int64_t *cx, *cy;  // each particle's cell
    std::uint32_t *start;   // bucket b holds order[start[b] .. start[b + 1])
    std::uint32_t *order;   // particles, sorted by bucket (then by index)
    std::uint32_t *bucket;  // each particle's bucket
    std::uint64_t mask;     // buckets - 1 (a power of two)
    void *memory;
};

inline std::uint64_t cell_hash(std::int64_t x, std::int64_t y, std::uint64_t mask) {
    std::uint64_t h = static_cast<std::uint64_t>(x) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<std::uint64_t>(y) + 0x632BE59BD9B4E019ull + (h << 6) + (h >> 2);
    h *= 0xBF58476D1CE4E5B9ull;
    return (h ^ (h >> 31)) & mask;
}

// The cell of coordinate v: cells are `side` wide from `low`.  Clamped far
// out (a scene of extreme spread only shares cells more).
inline std::int64_t cell_of(double v, double low, double side) {
    const double k = std::floor((v - low) / side);
    return k < 4e15 ? static_cast<std::int64_t>(k) : static_cast<std::int64_t>(4e15);
}

bool make_grid(const Scene &sc, double margin, Grid *g) {
    const std::size_t n = static_cast<std::size_t>(sc.n);
    std::size_t buckets = 16;
    while (buckets < 2 * n) buckets *= 2;
    const std::size_t bytes = n * (2 * sizeof(std::int64_t) + 2 * sizeof(std::uint32_t)) +
                              (buckets + 1) * sizeof(std::uint32_t);
    g->memory = std::malloc(bytes);
    if (!g->memory) return false;
    g->cx = static_cast<std::int64_t *>(g->memory);
    g->cy = g->cx + n;
    g->start = reinterpret_cast<std::uint32_t *>(g->cy + n);
    g->order = g->start + buckets + 1;
    g->bucket = g->order + n;
    g->mask = buckets - 1;

    double side = 0.0, xlow = HUGE_VAL, ylow = HUGE_VAL;
    for (std::size_t i = 0; i < n; ++i) {
        const double r = sc.shapes[sc.shape_of[i]].rcheck;
        side = r > side ? r : side;
        xlow = sc.poses[i].x < xlow ? sc.poses[i].x : xlow;
        ylow = sc.poses[i].y < ylow ? sc.poses[i].y : ylow;
    }
    side = 2.0 * side + margin;
    for (std::size_t b = 0; b <= buckets; ++b) g->start[b] = 0;
    for (std::size_t i = 0; i < n; ++i) {
        g->cx[i] = cell_of(sc.poses[i].x, xlow, side);
        g->cy[i] = cell_of(sc.poses[i].y, ylow, side);
        g->bucket[i] = static_cast<std::uint32_t>(cell_hash(g->cx[i], g->cy[i], g->mask));
        ++g->start[g->bucket[i] + 1];
    }
    for (std::size_t b = 0; b < buckets; ++b) g->start[b + 1] += g->start[b];
    // (start[b] runs ahead while filling, then is moved back by one bucket)
    for (std::size_t i = 0; i < n; ++i) g->order[g->start[g->bucket[i]]++] = static_cast<std::uint32_t>(i);
    for (std::size_t b = buckets; b > 0; --b) g->start[b] = g->start[b - 1];
    g->start[0] = 0;
    return true;
}

}  // namespace

int broad_phase(const Scene &sc, double margin, egg_pair *pairs, int capacity, int *count) {
    *count = 0;
    if (sc.n < 2) return EGG_OK;
    Grid g;
    if (!make_grid(sc, margin, &g)) return EGG_ENOMEM;
    long long total = 0;
    bool writing = true;  // false once a particle's pairs did not fit
    for (int i = 0; i < sc.n; ++i) {
        const egg_pose &qi = sc.poses[i];
        const double ri = sc.shapes[sc.shape_of[i]].rcheck;
        const long long first = total;
        for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
                const std::int64_t x = g.cx[i] + dx, y = g.cy[i] + dy;
                const std::uint64_t b = cell_hash(x, y, g.mask);
                for (std::uint32_t p = g.start[b]; p < g.start[b + 1]; ++p) {
                    const int j = static_cast<int>(g.order[p]);
                    if (j <= i || g.cx[j] != x || g.cy[j] != y) continue;  // (a hash collision)
                    const egg_pose &qj = sc.poses[j];
                    const double ddx = qi.x - qj.x, ddy = qi.y - qj.y;
                    const double rs = ri + sc.shapes[sc.shape_of[j]].rcheck + margin;
                    if (ddx * ddx + ddy * ddy > rs * rs) continue;  // (margin 0: egg_precheck's test)
                    if (writing && total < capacity) pairs[total] = egg_pair{i, j};
                    else writing = false;
                    ++total;
                }
            }
        }
        if (!writing) continue;
        // this particle's pairs, sorted by j (they came cell by cell)
        for (long long a = first + 1; a < total; ++a) {
            const egg_pair e = pairs[a];
            long long b = a;
            for (; b > first && pairs[b - 1].j > e.j; --b) pairs[b] = pairs[b - 1];
            pairs[b] = e;
        }
    }
    std::free(g.memory);
    if (total > INT_MAX) {
        *count = INT_MAX;
        return EGG_ERANGE;
    }
    *count = static_cast<int>(total);
    return total > capacity ? EGG_ERANGE : EGG_OK;
}

}  // namespace egg
