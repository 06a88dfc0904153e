// Queries on validated input: pair contact (by level), and egg against wall.
// The C API edge (api.cpp) validates, then calls these.
#pragma once

#include "eggcontact.h"

// The pair query is compiled twice on x86-64 with GCC:
// for the baseline and for x86-64-v3 (AVX2), whose three-operand
// instructions need ~15% fewer instructions; the loader picks one per CPU (an
// ifunc: no state of ours).  Everything it calls is inlined into it
// (flatten), so the whole hot path gets the better code and no call
// boundaries.  Floating-point contraction is off in every build
// (-ffp-contract=off), so both clones give the same bits.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) && \
    !defined(EGG_NO_CLONES)
#define EGG_HOT_CLONES __attribute__((flatten, target_clones("arch=x86-64-v3", "default")))
#else
#define EGG_HOT_CLONES
#endif
// Off the hot path (and not inlined into it by flatten): the GSL solver, rare branches.
#if defined(__GNUC__)
#define EGG_COLD __attribute__((noinline, cold))
#else
#define EGG_COLD
#endif

namespace egg {

struct Settings {
    int solver;
    int max_iter;
    double tol;
    double check_tol;
};

enum class Level {
    kTouching,  // yes/no only: stop as soon as it is certain
    kContact,   // particular points, overlap, point, normal
};

// Status EGG_OK, EGG_ENOCONV or EGG_EMISMATCH; out fully written for
// kContact, only touching, status and iterations for kTouching.
int pair_query(const egg_shape &s1, const egg_pose &q1, const egg_shape &s2, const egg_pose &q2,
               const Settings &set, Level level, egg_contact *out);

// origin and normal finite, normal non-zero (normalised here).
int wall_query(const egg_shape &s, const egg_pose &q, const double origin[2], const double normal[2],
               const Settings &set, egg_contact *out);

}  // namespace egg
