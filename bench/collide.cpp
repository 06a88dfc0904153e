// One binary collision (collide.h): the host's force law, fix nve/egg's
// velocity Verlet, the contact from a callback.
#include "collide.h"

#include <algorithm>
#include <cmath>

#include "force_law.hpp"

namespace {

using egg_host::Body;
using egg_host::ForceLaw;

double uniform(unsigned long long *s)  // splitmix64: the same draws everywhere
{
    unsigned long long z = (*s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
}

struct Particle {
    egg_shape shape;
    double m, I;
    Body body;
    double theta;
    double f[2], torque;
    egg_pose pose() const { return {body.x[0], body.x[1], theta}; }
};

double kinetic(const Particle &p)
{
    return 0.5 * p.m * (p.body.v[0] * p.body.v[0] + p.body.v[1] * p.body.v[1]) + 0.5 * p.I * p.body.omega * p.body.omega;
}

double angular_momentum(const Particle &p)
{
    return p.m * (p.body.x[0] * p.body.v[1] - p.body.x[1] * p.body.v[0]) + p.I * p.body.omega;
}

struct Run {
    collide_query query;
    void *ctx;
    ForceLaw law;
    double meff, dt;
    int status = EGG_OK;

    // the force on both from their contact now; whether they touch
    bool forces(Particle &p1, Particle &p2)
    {
        p1.f[0] = p1.f[1] = p1.torque = 0.0;
        p2.f[0] = p2.f[1] = p2.torque = 0.0;
        const egg_pose q1 = p1.pose(), q2 = p2.pose();
        if (!egg_precheck(&p1.shape, &q1, &p2.shape, &q2)) return false;
        egg_contact c;
        c.touching = 0;
        const int st = query(ctx, &p1.shape, &q1, &p2.shape, &q2, &c);
        if (st != EGG_OK && status == EGG_OK) status = st;
        if (!c.touching) return false;
        const double en[2] = {-c.normal[0], -c.normal[1]};  // from egg 2 towards egg 1
        double shear[2] = {0.0, 0.0};
        const egg_host::PairForce pf =
            egg_host::contact_force(law, en, c.point, c.overlap, p1.body, p2.body, meff, dt, shear, true);
        p1.f[0] = pf.f[0];
        p1.f[1] = pf.f[1];
        p1.torque = pf.torque_i;
        p2.f[0] = -pf.f[0];
        p2.f[1] = -pf.f[1];
        p2.torque = pf.torque_j;
        return true;
    }
};

void kick(Particle &p, double half)
{
    p.body.v[0] += half * p.f[0] / p.m;
    p.body.v[1] += half * p.f[1] / p.m;
    p.body.omega += half * p.torque / p.I;
}

void drift(Particle &p, double dt)
{
    p.body.x[0] += dt * p.body.v[0];
    p.body.x[1] += dt * p.body.v[1];
    p.theta += dt * p.body.omega;
}

// Free flight before and after the contact is drift alone: the start is put
// just before the first touch, and after the contact the time goes on in
// strides of this many steps (a contact lasts 50 or more, so none is missed
// but a graze whose force does nothing).
constexpr int kFreeStride = 8;

// Where egg 2, coming in along -x at the offset, first touches egg 1 (the
// exact test, egg_touching; neither turns before the contact), less 1% of
// the smaller half-axis; `along` if it never does.
double first_touch(const Particle p[2], double offset, double along, double bmin)
{
    const egg_pose q1 = p[0].pose();
    auto touches = [&](double x) {
        const egg_pose q2 = {x, offset, p[1].theta};
        int t = 0;
        egg_touching(&p[0].shape, &q1, &p[1].shape, &q2, nullptr, &t);
        return t != 0;
    };
    const double stride = 0.05 * bmin;
    for (double x = along; x > -along; x -= stride)
        if (touches(x)) {
            double lo = x, hi = x + stride;  // touching at lo, not at hi
            for (int k = 0; k < 20; k++) {
                const double mid = 0.5 * (lo + hi);
                (touches(mid) ? lo : hi) = mid;
            }
            return std::min(along, hi + 0.01 * bmin);
        }
    return along;
}

}  // namespace

extern "C" double collide_uniform(unsigned long long *seed) { return uniform(seed); }

extern "C" collide_outcome collide(const collide_setup *set, collide_query query, void *ctx, unsigned long long *seed)
{
    Particle p[2];
    const double abK[2][3] = {{set->a1, set->b1, set->K1}, {set->a2, set->b2, set->K2}};
    for (int k = 0; k < 2; k++) {
        egg_shape_init(&p[k].shape, abK[k][0], abK[k][1], abK[k][2]);
        egg_metrics met;
        egg_shape_metrics(&p[k].shape, &met);
        p[k].m = met.area;  // density 1
        p[k].I = met.J;
        p[k].theta = 2.0 * M_PI * uniform(seed);
    }
    Run run = {query, ctx, ForceLaw(), p[0].m * p[1].m / (p[0].m + p[1].m), 0.0};
    const double bmin = std::min(std::min(set->a1, set->b1), std::min(set->a2, set->b2));
    const double v0 = 1.0;
    run.law.tangential = false;
    run.law.kn = run.meff * v0 * v0 / (0.02 * bmin * 0.02 * bmin);
    const double omega0 = std::sqrt(run.law.kn / run.meff);
    const double log_e = std::log(set->restitution);
    run.law.gamman = 2.0 * omega0 * (-log_e / std::sqrt(M_PI * M_PI + log_e * log_e));  // 2 zeta omega0
    run.dt = M_PI / omega0 / set->steps_per_contact;
    const double dt = run.dt;
    // egg 2 starts where its bounding circle just clears egg 1's, then is
    // moved in to just before the first touch
    const double reach = p[0].shape.rbound + p[1].shape.rbound;
    const double offset = reach * (set->offset >= 0.0 ? set->offset : 2.0 * uniform(seed) - 1.0);
    const double along = std::sqrt(reach * reach - offset * offset) + 1e-3 * bmin;
    // the mass centre at rest: m1 v1 + m2 v2 = 0, v1 - v2 = v0
    p[0].body = {{0.0, 0.0}, {v0 * p[1].m / (p[0].m + p[1].m), 0.0}, 0.0};
    p[1].body = {{along, offset}, {-v0 * p[0].m / (p[0].m + p[1].m), 0.0}, 0.0};
    p[1].body.x[0] = first_touch(p, offset, along, bmin);

    collide_outcome out = {0, 0, 0, EGG_OK, 0.0, 0.0};
    const double e0 = kinetic(p[0]) + kinetic(p[1]);
    const double l0 = angular_momentum(p[0]) + angular_momentum(p[1]);
    bool touching = run.forces(p[0], p[1]);
    // long enough to cross each other's bounding circles twice over
    const long max_steps = static_cast<long>(8.0 * reach / v0 / dt) + 100;
    for (long step = 0; step < max_steps; step++) {
        if (out.touched && !touching) {
            // free flight: a stride, or back to single steps where it would touch
            const Particle saved[2] = {p[0], p[1]};
            for (Particle &q : p) drift(q, kFreeStride * dt);
            const egg_pose q1 = p[0].pose(), q2 = p[1].pose();
            if (!egg_precheck(&p[0].shape, &q1, &p[1].shape, &q2)) {
                out.finished = 1;
                break;
            }
            int again = 0;
            egg_touching(&p[0].shape, &q1, &p[1].shape, &q2, nullptr, &again);
            if (!again) {
                step += kFreeStride - 1;
                continue;
            }
            p[0] = saved[0];
            p[1] = saved[1];
        }
        for (Particle &q : p) kick(q, 0.5 * dt);
        for (Particle &q : p) drift(q, dt);
        touching = run.forces(p[0], p[1]);
        for (Particle &q : p) kick(q, 0.5 * dt);
        if (touching) {
            out.touched = 1;
            out.contact_steps++;
        }
    }
    out.status = run.status;
    out.ratio = (kinetic(p[0]) + kinetic(p[1])) / e0;
    out.momentum = std::fabs(angular_momentum(p[0]) + angular_momentum(p[1]) - l0) / (run.meff * v0 * reach);
    return out;
}
