// Queries on validated input: pair contact (by level), and egg against wall.
// The C API edge (api.cpp) validates, then calls these.
#pragma once

#include "eggcontact.h"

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

// Status EGG_OK, EGG_ENOCONV or EGG_EMISMATCH; out fully written.
int pair_query(const egg_shape &s1, const egg_pose &q1, const egg_shape &s2, const egg_pose &q2,
               const Settings &set, Level level, egg_contact *out);

// origin and normal finite, normal non-zero (normalised here).
int wall_query(const egg_shape &s, const egg_pose &q, const double origin[2], const double normal[2],
               const Settings &set, egg_contact *out);

}  // namespace egg
