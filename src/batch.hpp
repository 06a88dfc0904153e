// Scenes: the broad phase over many particles, and the contacts of a list
// of candidate pairs.  Particles refer to shared shape records by index.
// Inputs are validated by the C edge (api.cpp).
#pragma once

#include "eggcontact.h"
#include "query.hpp"
#include "sincos.hpp"

namespace egg {

struct Scene {
    const egg_shape *shapes;  // shape records
    const int *shape_of;      // particle -> shape index
    const egg_pose *poses;    // per particle
    int n;                    // particles
};

// Every pair i < j whose bounding circles come within margin (0: egg_precheck's
// test), sorted by i then j.  EGG_OK, EGG_ERANGE (count needed in *count) or EGG_ENOMEM.
int broad_phase(const Scene &scene, double margin, egg_pair *pairs, int capacity, int *count);

struct BatchOut {
    int *which;            // index of the candidate pair of each contact, or NULL
    egg_contact *contacts; // or NULL
    int capacity;
    int *count;
    egg_batch_stats *stats;  // or NULL
    double *gaps;            // per candidate pair (egg_batch_contacts_gaps), or NULL
    double *hints;           // EGG_HINT_DOUBLES per candidate pair, read and written
                             // (egg_batch_contacts_hinted; needs gaps), or NULL
    bool warm;               // and a hint that does not settle its pair starts its search
};

// A chunk's bounding-circle test, each pair's once: apart[k - begin] for
// pairs[k], and the angles of each pair whose circles meet asked ahead
// (AngleMemo::ask) for frame_with_angles.
inline void circles_and_angles(AngleMemo &angles, const Scene &sc, const egg_pair *pairs, int begin, int end,
                               bool *apart) {
    for (int k = begin; k < end; ++k) {
        const egg_pair &p = pairs[k];
        const egg_pose &q1 = sc.poses[p.i], &q2 = sc.poses[p.j];
        const bool meet = circles_meet(sc.shapes[sc.shape_of[p.i]], q1, sc.shapes[sc.shape_of[p.j]], q2);
        apart[k - begin] = !meet;
        angles.ask(p.i, q1.theta, meet);
        angles.ask(p.j, q2.theta, meet);
    }
    angles.compute_asked();
}

int batch_contacts(const Scene &scene, const egg_pair *pairs, int npairs, const Settings &set, Level level,
                   int threads, const BatchOut &out);

// EGG_LEVEL_DEPTH for pairs [begin, end): out[k - begin] and rejected[k -
// begin] as penetration_query gives them, to the bit; phase 0 in lock-step
// (penetration.cpp).  gap[k - begin] (gap may be NULL): the pair's proved
// gap, 0 where none (proved_gap, query.hpp).  hints (NULL, or with gap):
// pair k's at hints + EGG_HINT_DOUBLES k, tried first, then rewritten;
// warm: a hint that does not settle its pair starts the pair's first
// descent, and a touching pair's answer is its next hint.
void penetration_chunk(const Scene &scene, const egg_pair *pairs, int begin, int end, const Settings &set,
                       egg_contact *out, bool *rejected, double *gap, double *hints, bool warm);

}  // namespace egg
