// The contact force law of the egg styles, free of any DEM engine: a linear
// normal spring-dashpot and an incremental tangential spring with history,
// capped by Coulomb friction.  It is LIGGGHTS' `model hooke/stiffness
// tangential history` (relative damping: gamma times the effective mass;
// tangential damping only while sticking), written for a contact that sits
// anywhere on the particles, so that a normal force has a lever arm too.
// For two circles it is that model: the contact point lies on the line of
// centres, the normal force has no torque and the tangential velocity at the
// point is LIGGGHTS' vt + (delta x wr).  README, "The LIGGGHTS host".
#ifndef EGG_FORCE_LAW_HPP
#define EGG_FORCE_LAW_HPP

#include <cmath>
#include <limits>

namespace egg_host {

// The contact geometry a force acts along: `GP` is the paper's
// (egg_contact_query: overlap |P1 - P2|, along P1 - P2), `DEPTH` the common
// normal (egg_penetration_query: the minimum translation distance, along the
// direction in which the two surface normals are opposite).
enum class ContactDefinition { GP, DEPTH };

// The default of pair_style egg and of the collision checks (bench/
// collisions.cpp).  The depth: its gradient with respect to a translation is
// its normal and with respect to a turn the torque of that normal at the
// support points, so kn depth^2 / 2 is a potential and an elastic collision
// keeps its energy.  The GP force along P1 - P2 is no potential's gradient
// and does work over a collision (README, "Which contact to use").
constexpr ContactDefinition kDefaultContact = ContactDefinition::DEPTH;

struct ForceLaw {
    double kn = 0, kt = 0;          // normal and tangential stiffness (force / length)
    double gamman = 0, gammat = 0;  // damping per unit effective mass (1 / time)
    double mu = 0;                  // Coulomb friction coefficient
    bool tangential = true;         // false: normal forces only (no history)
};

// One side of a contact: mass centre, its velocity and the angular velocity.
struct Body {
    double x[2];
    double v[2];
    double omega;
};

// Force on body i at the contact; body j gets its opposite.  `en` is the unit
// normal from j towards i, `point` the contact point, `delta` the overlap.
// `shear` is the tangential spring's elongation, kept in the global frame:
// advanced by vt dt and rotated into the current tangent plane when `advance`
// (a step of the run, not its set-up), and cut back to the Coulomb limit.
struct PairForce {
    double f[2];       // on i
    double torque_i;   // about i's mass centre
    double torque_j;   // about j's mass centre (of -f)
    double fn;         // the signed normal force (positive: repulsive)
};

inline PairForce contact_force(const ForceLaw &law, const double en[2], const double point[2], double delta,
                               const Body &bi, const Body &bj, double meff, double dt, double shear[2],
                               bool advance)
{
    // lever arms and the relative velocity of the two surfaces at the point
    const double ri[2] = {point[0] - bi.x[0], point[1] - bi.x[1]};
    const double rj[2] = {point[0] - bj.x[0], point[1] - bj.x[1]};
    const double vc[2] = {(bi.v[0] - bi.omega * ri[1]) - (bj.v[0] - bj.omega * rj[1]),
                          (bi.v[1] + bi.omega * ri[0]) - (bj.v[1] + bj.omega * rj[0])};
    // for circles the spin's part is tangential and vn is LIGGGHTS' (v_i - v_j).en;
    // for eggs a spinning particle closes or opens the gap at the point too
    const double vn = vc[0] * en[0] + vc[1] * en[1];
    const double vt[2] = {vc[0] - vn * en[0], vc[1] - vn * en[1]};

    PairForce out;
    const double fn = law.kn * delta - law.gamman * meff * vn;
    out.fn = fn;
    double ft[2] = {0.0, 0.0};
    if (law.tangential) {
        double s[2] = {shear[0], shear[1]};
        if (advance) {
            s[0] += vt[0] * dt;
            s[1] += vt[1] * dt;
            const double sn = s[0] * en[0] + s[1] * en[1];
            s[0] -= sn * en[0];
            s[1] -= sn * en[1];
        }
        ft[0] = -law.kt * s[0];
        ft[1] = -law.kt * s[1];
        // sliding where kt |s| > mu |fn|, compared squared: most contacts
        // stick, and their step then need not wait on a square root (2% of
        // a pack's step); the square roots compare where kt^2 |s|^2 overflows
        const double s2 = s[0] * s[0] + s[1] * s[1];
        const double ft_friction = law.mu * std::fabs(fn), ft_shear2 = law.kt * law.kt * s2;
        if (ft_shear2 > ft_friction * ft_friction ||
            (ft_shear2 > std::numeric_limits<double>::max() && law.kt * std::sqrt(s2) > ft_friction)) {
            const double ft_shear = law.kt * std::sqrt(s2);
            const double ratio = ft_friction / ft_shear;
            ft[0] *= ratio;
            ft[1] *= ratio;
            if (advance) {
                s[0] = -ft[0] / law.kt;
                s[1] = -ft[1] / law.kt;
            }
        } else {
            ft[0] -= law.gammat * meff * vt[0];
            ft[1] -= law.gammat * meff * vt[1];
        }
        if (advance) {
            shear[0] = s[0];
            shear[1] = s[1];
        }
    }
    out.f[0] = fn * en[0] + ft[0];
    out.f[1] = fn * en[1] + ft[1];
    out.torque_i = ri[0] * out.f[1] - ri[1] * out.f[0];
    out.torque_j = -(rj[0] * out.f[1] - rj[1] * out.f[0]);
    return out;
}

// The energy held by a contact's springs: kn delta^2 / 2 + kt |shear|^2 / 2
// (the tangential spring only where it is on).
inline double spring_energy(const ForceLaw &law, double delta, const double shear[2])
{
    double e = 0.5 * law.kn * delta * delta;
    if (law.tangential) e += 0.5 * law.kt * (shear[0] * shear[0] + shear[1] * shear[1]);
    return e;
}

}  // namespace egg_host

#endif
