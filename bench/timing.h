/* Timing for the benchmarks: a monotonic clock in ns, and the median of a
 * set of runs (sorted in place). */
#ifndef EGG_BENCH_TIMING_H
#define EGG_BENCH_TIMING_H

#include <stdlib.h>
#include <time.h>

static inline double now_ns(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e9 + ts.tv_nsec;
}

static inline int cmp_double(const void *x, const void *y) {
    const double u = *(const double *)x, v = *(const double *)y;
    return (u > v) - (u < v);
}

/* the median of v[0 .. n), 0 for none; sorts v */
static inline double median(double *v, int n) {
    if (n == 0) return 0.0;
    qsort(v, (size_t)n, sizeof v[0], cmp_double);
    return v[n / 2];
}

#endif
