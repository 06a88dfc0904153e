// egg_collisions: binary collisions, the test DEM codes are verified by.
//
//   egg_collisions [--n N] [--seed S]   the table (N collisions per row, 1000)
//   egg_collisions --check              the CTest check binary_collisions: the
//                                       default contact (kDefaultContact)
//
// Two eggs at random angles approach at 1 (relative speed) along x with a
// random offset across it, and collide; the force is the LIGGGHTS host's
// (liggghts/force_law.hpp: normal spring kn delta, dashpot gamman), normal
// only (no friction: the elastic case is exact), integrated by velocity
// Verlet as fix nve/egg does (a half kick, the drift of position and angle,
// the force at the new poses, a half kick).  A collision ends when the
// bounding circles are apart again; its energy ratio is the kinetic energy
// (translation and rotation) after over before.  kn puts a head-on overlap
// at 2% of the smaller b; dt is the head-on contact time pi sqrt(m/kn)
// divided by the steps per contact asked for.  Elastic (e = 1) and with a
// restitution coefficient of 0.5 (the dashpot that gives two circles
// meeting head-on e = 0.5), with the GP contact and the depth, at two time
// steps.  The angular momentum about the origin is kept by the force law
// for any contact (both bodies take the force at one point); the table
// shows it is, to rounding.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "eggcontact.h"
#include "force_law.hpp"

using egg_host::Body;
using egg_host::ContactDefinition;
using egg_host::ForceLaw;

namespace {

struct Rng {  // splitmix64: the same collisions everywhere
    uint64_t s;
    double uniform()
    {
        uint64_t z = (s += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
    }
};

struct Shape {
    double a, b, K;
};

struct ShapePair {
    const char *name;
    Shape s1, s2;
};

// circles, ellipses, eggs of low, middle and high K, and a mix
const ShapePair kPairs[] = {
    {"circles", {1.0, 1.0, 0.0}, {0.8, 0.8, 0.0}},
    {"ellipses a/b = 3", {1.5, 0.5, 0.0}, {1.5, 0.5, 0.0}},
    {"eggs K = 0.3", {1.0, 0.7, 0.3}, {1.0, 0.7, 0.3}},
    {"eggs K = 0.6", {1.0, 0.7, 0.6}, {1.0, 0.7, 0.6}},
    {"eggs K = 0.95", {1.0, 0.7, 0.95}, {1.0, 0.7, 0.95}},
    {"K = 0.95 / ellipse 3", {1.0, 0.7, 0.95}, {1.5, 0.5, 0.0}},
};

struct Particle {
    egg_shape shape;
    double m, I;
    Body body;
    double theta;
    double f[2], torque;
};

struct Outcome {
    bool touched = false, finished = false;
    double ratio = 0.0;          // kinetic energy after / before
    double momentum = 0.0;       // |L after - L before| / (m v0 (R1 + R2)): rounding
    int contact_steps = 0;       // steps in contact
    int status = EGG_OK;
};

double kinetic(const Particle &p)
{
    return 0.5 * p.m * (p.body.v[0] * p.body.v[0] + p.body.v[1] * p.body.v[1]) + 0.5 * p.I * p.body.omega * p.body.omega;
}

double angular_momentum(const Particle &p)
{
    return p.m * (p.body.x[0] * p.body.v[1] - p.body.x[1] * p.body.v[0]) + p.I * p.body.omega;
}

// The force on both from their contact now; returns whether they touch.
bool forces(Particle &p1, Particle &p2, ContactDefinition def, const ForceLaw &law, double meff, double dt,
            int *status)
{
    p1.f[0] = p1.f[1] = p1.torque = 0.0;
    p2.f[0] = p2.f[1] = p2.torque = 0.0;
    const egg_pose q1 = {p1.body.x[0], p1.body.x[1], p1.theta};
    const egg_pose q2 = {p2.body.x[0], p2.body.x[1], p2.theta};
    if (!egg_precheck(&p1.shape, &q1, &p2.shape, &q2)) return false;
    egg_contact c;
    const int st = def == ContactDefinition::DEPTH ? egg_penetration_query(&p1.shape, &q1, &p2.shape, &q2, nullptr, &c)
                                                   : egg_contact_query(&p1.shape, &q1, &p2.shape, &q2, nullptr, &c);
    if (st != EGG_OK) *status = st;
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

struct Setup {
    ShapePair pair;
    ContactDefinition def;
    double restitution;
    double steps_per_contact;  // of the head-on contact time
    double offset = -1.0;      // across the approach, in R1 + R2; < 0: random in (-1, 1)
};

// Free flight before and after the contact is drift alone: the start is put
// just before the first touch, and after the contact the time goes on in
// strides of this many steps (a contact lasts 50 or more, so none is missed
// but a graze whose force does nothing).
constexpr int kFreeStride = 8;

// Where egg 2, coming in along -x at the offset, first touches egg 1 (at
// rest relative to it, neither turning before the contact), less 1% of the
// smaller half-axis; `along` if it never does.
double first_touch(const Particle p[2], double offset, double along, double bmin)
{
    const egg_pose q1 = {p[0].body.x[0], p[0].body.x[1], p[0].theta};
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

// One collision from a random start.
Outcome collide(const Setup &set, Rng &rng)
{
    Particle p[2];
    const Shape *sh[2] = {&set.pair.s1, &set.pair.s2};
    for (int k = 0; k < 2; k++) {
        egg_shape_init(&p[k].shape, sh[k]->a, sh[k]->b, sh[k]->K);
        egg_metrics met;
        egg_shape_metrics(&p[k].shape, &met);
        p[k].m = met.area;  // density 1
        p[k].I = met.J;
        p[k].theta = 2.0 * M_PI * rng.uniform();
    }
    const double meff = p[0].m * p[1].m / (p[0].m + p[1].m);
    const double bmin = std::min(std::min(sh[0]->a, sh[0]->b), std::min(sh[1]->a, sh[1]->b));
    const double v0 = 1.0;
    ForceLaw law;
    law.tangential = false;
    law.kn = meff * v0 * v0 / (0.02 * bmin * 0.02 * bmin);
    const double omega0 = std::sqrt(law.kn / meff);
    const double log_e = std::log(set.restitution);
    law.gamman = 2.0 * omega0 * (-log_e / std::sqrt(M_PI * M_PI + log_e * log_e));  // 2 zeta omega0
    const double dt = M_PI / omega0 / set.steps_per_contact;
    // egg 2 starts where its bounding circle just clears egg 1's, offset
    // across the line of approach by up to the sum of the radii
    const double reach = p[0].shape.rbound + p[1].shape.rbound;
    const double offset = reach * (set.offset >= 0.0 ? set.offset : 2.0 * rng.uniform() - 1.0);
    const double along = std::sqrt(reach * reach - offset * offset) + 1e-3 * bmin;
    // the mass centre at rest: m1 v1 + m2 v2 = 0, v1 - v2 = v0
    p[0].body = {{0.0, 0.0}, {v0 * p[1].m / (p[0].m + p[1].m), 0.0}, 0.0};
    p[1].body = {{along, offset}, {-v0 * p[0].m / (p[0].m + p[1].m), 0.0}, 0.0};
    p[1].body.x[0] = first_touch(p, offset, along, bmin);

    Outcome out;
    const double e0 = kinetic(p[0]) + kinetic(p[1]);
    const double l0 = angular_momentum(p[0]) + angular_momentum(p[1]);
    bool touching = forces(p[0], p[1], set.def, law, meff, dt, &out.status);
    // long enough to cross each other's bounding circles twice over
    const long max_steps = static_cast<long>(8.0 * reach / v0 / dt) + 100;
    for (long step = 0; step < max_steps; step++) {
        if (out.touched && !touching) {
            // in free flight (no force) a stride of kFreeStride steps is the
            // same drift; back to single steps where it would touch
            const Particle saved[2] = {p[0], p[1]};
            for (Particle &q : p) drift(q, kFreeStride * dt);
            const egg_pose q1 = {p[0].body.x[0], p[0].body.x[1], p[0].theta};
            const egg_pose q2 = {p[1].body.x[0], p[1].body.x[1], p[1].theta};
            int again = 0;
            if (!egg_precheck(&p[0].shape, &q1, &p[1].shape, &q2)) {
                out.finished = true;
                break;
            }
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
        touching = forces(p[0], p[1], set.def, law, meff, dt, &out.status);
        for (Particle &q : p) kick(q, 0.5 * dt);
        if (touching) {
            out.touched = true;
            out.contact_steps++;
        }
    }
    out.ratio = (kinetic(p[0]) + kinetic(p[1])) / e0;
    out.momentum = std::fabs(angular_momentum(p[0]) + angular_momentum(p[1]) - l0) / (meff * v0 * reach);
    return out;
}

struct Row {
    int collisions = 0, unfinished = 0, failed = 0;
    std::vector<double> ratio, steps;
    double momentum = 0.0;
    double quantile(std::vector<double> v, double q) const
    {
        if (v.empty()) return 0.0;
        std::sort(v.begin(), v.end());
        return v[static_cast<size_t>(q * (v.size() - 1) + 0.5)];
    }
    double farthest_from(double target) const
    {
        double worst = target;
        for (double r : ratio)
            if (std::fabs(r - target) > std::fabs(worst - target)) worst = r;
        return worst;
    }
};

// n touching collisions of one setup (a miss is drawn again)
Row run(const Setup &set, int n, uint64_t seed)
{
    Rng rng = {seed};
    Row row;
    for (int tries = 0; row.collisions < n && tries < 20 * n; tries++) {
        const Outcome o = collide(set, rng);
        if (!o.touched) continue;
        row.collisions++;
        if (o.status != EGG_OK) row.failed++;
        if (!o.finished) {
            row.unfinished++;
            continue;
        }
        row.ratio.push_back(o.ratio);
        row.steps.push_back(o.contact_steps);
        row.momentum = std::max(row.momentum, o.momentum);
    }
    return row;
}

const char *name_of(ContactDefinition def) { return def == ContactDefinition::DEPTH ? "depth" : "gp"; }

void print_row(const Setup &set, const Row &row)
{
    const double target = set.restitution == 1.0 ? 1.0 : row.quantile(row.ratio, 0.5);
    std::printf("%-22s %-5s %4.1f %4.0f | %7.5f %7.5f %7.5f %8.5f | %4.0f %4.0f | %7.1e | %d%s%s\n", set.pair.name,
                name_of(set.def), set.restitution, set.steps_per_contact, row.quantile(row.ratio, 0.5),
                row.quantile(row.ratio, 0.05), row.quantile(row.ratio, 0.95),
                set.restitution == 1.0 ? row.farthest_from(target) : *std::max_element(row.ratio.begin(), row.ratio.end()),
                row.quantile(row.steps, 0.05), row.quantile(row.steps, 0.5), row.momentum, row.collisions,
                row.unfinished ? " (unfinished: " : "", row.unfinished ? (std::to_string(row.unfinished) + ")").c_str() : "");
}

// The check: the default contact keeps the energy of elastic collisions to
// 1e-3 at 100 steps per head-on contact (50 or more in every collision),
// and two circles meeting head-on with e = 0.5 keep e^2 of it.
int check()
{
    const int n = 200;
    int failures = 0;
    std::printf("binary collisions, default contact (%s), elastic, %d per shape pair, 100 steps per head-on contact\n",
                name_of(egg_host::kDefaultContact), n);
    for (const ShapePair &pair : kPairs) {
        const Setup set = {pair, egg_host::kDefaultContact, 1.0, 100.0, -1.0};
        const Row row = run(set, n, 12345);
        double worst = 0.0;
        for (double r : row.ratio) worst = std::max(worst, std::fabs(r - 1.0));
        const double fewest = row.steps.empty() ? 0.0 : *std::min_element(row.steps.begin(), row.steps.end());
        const bool ok = row.unfinished == 0 && row.failed == 0 && row.collisions == n && worst <= 1e-3 && fewest >= 50 &&
                        row.momentum < 1e-9;
        std::printf("%s %-22s worst |E1/E0 - 1| = %.2e (at most 1e-3), fewest steps in contact %.0f (at least 50), "
                    "angular momentum %.1e, %d collisions, %d unfinished, %d not EGG_OK\n",
                    ok ? "ok:  " : "FAIL:", pair.name, worst, fewest, row.momentum, row.collisions, row.unfinished,
                    row.failed);
        failures += !ok;
    }
    // restitution: two circles meeting head-on keep e^2 of the energy
    {
        Setup set = {kPairs[0], egg_host::kDefaultContact, 0.5, 100.0, 0.0};
        Rng rng = {7};
        const Outcome o = collide(set, rng);
        const bool ok = o.finished && std::fabs(o.ratio - 0.25) < 1e-3;
        std::printf("%s circles head-on, e = 0.5: E1/E0 = %.5f (e^2 = 0.25, within 1e-3)\n", ok ? "ok:  " : "FAIL:",
                    o.ratio);
        failures += !ok;
    }
    std::printf("%d passed, %d failed\n", static_cast<int>(sizeof kPairs / sizeof kPairs[0]) + 1 - failures, failures);
    return failures ? 1 : 0;
}

}  // namespace

int main(int argc, char **argv)
{
    int n = 1000;
    uint64_t seed = 2026;
    for (int i = 1; i < argc; i++) {
        if (std::strcmp(argv[i], "--check") == 0) return check();
        if (std::strcmp(argv[i], "--n") == 0 && i + 1 < argc) n = std::atoi(argv[++i]);
        else if (std::strcmp(argv[i], "--seed") == 0 && i + 1 < argc) seed = std::strtoull(argv[++i], nullptr, 10);
        else {
            std::fprintf(stderr, "usage: egg_collisions [--n N] [--seed S] | --check\n");
            return 2;
        }
    }
    if (n < 1) n = 1;
    std::printf("binary collisions: %d per row; E1/E0 = kinetic energy after / before (translation and rotation);\n"
                "steps per head-on contact sets dt; 'steps' is the steps in contact (5%%, median); L: largest change of\n"
                "the angular momentum about the origin over m v0 (R1 + R2); for e = 1 'worst' is the farthest from 1,\n"
                "for e = 0.5 the largest\n\n",
                n);
    std::printf("%-22s %-5s %4s %4s | %7s %7s %7s %8s | %9s | %7s | %s\n", "shapes", "cont.", "e", "dt/", "median", "5%",
                "95%", "worst", "steps", "L", "collisions");
    for (const ShapePair &pair : kPairs)
        for (double e : {1.0, 0.5})
            for (ContactDefinition def : {ContactDefinition::GP, ContactDefinition::DEPTH})
                for (double steps : {50.0, 200.0}) {
                    const Setup set = {pair, def, e, steps, -1.0};
                    print_row(set, run(set, n, seed));
                }
    return 0;
}
