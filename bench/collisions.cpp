// egg_collisions: binary collisions, the test DEM codes are verified by.
//
//   egg_collisions [--n N] [--seed S]   the table (N collisions per row, 1000)
//   egg_collisions --check              the CTest check binary_collisions: the
//                                       default contact (kDefaultContact)
//
// Each collision is collide.h's: two eggs at random angles and a random
// offset, the host's force law (normal spring and dashpot, no friction: the
// elastic case is exact) and fix nve/egg's velocity Verlet; its energy ratio
// is the kinetic energy (translation and rotation) after over before.
// Elastic (e = 1) and with a restitution coefficient of 0.5, with the GP
// contact and the depth, at two time steps (50 and 200 steps per head-on
// contact: the part of the error that shrinks with dt is the integration's).
// The angular momentum about the origin is kept by the force law for any
// contact (both bodies take the force at one point); the table shows it is,
// to rounding.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "collide.h"
#include "eggcontact.h"
#include "force_law.hpp"
#include "pairs.h"

using egg_host::ContactDefinition;

namespace {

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

struct Setup {
    ShapePair pair;
    ContactDefinition def;
    double restitution;
    double steps_per_contact;
    double offset;  // < 0: random
};

int library_query(void *ctx, const egg_shape *s1, const egg_pose *q1, const egg_shape *s2, const egg_pose *q2,
                  egg_contact *out)
{
    return *static_cast<const ContactDefinition *>(ctx) == ContactDefinition::DEPTH
               ? egg_penetration_query(s1, q1, s2, q2, nullptr, out)
               : egg_contact_query(s1, q1, s2, q2, nullptr, out);
}

collide_outcome collide_once(const Setup &set, unsigned long long *seed)
{
    const collide_setup cs = {set.pair.s1.a, set.pair.s1.b, set.pair.s1.K, set.pair.s2.a, set.pair.s2.b,
                              set.pair.s2.K, set.restitution, set.steps_per_contact, set.offset};
    ContactDefinition def = set.def;
    return collide(&cs, library_query, &def, seed);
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
Row run(const Setup &set, int n, unsigned long long seed)
{
    Row row;
    for (int tries = 0; row.collisions < n && tries < 20 * n; tries++) {
        const collide_outcome o = collide_once(set, &seed);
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

// Is the force a gradient?  For a spring kn delta along n (from egg 1 to
// egg 2) at the point c to conserve energy, kn delta^2 / 2 must be its
// potential: moving egg 2 must change delta by -n dx, and turning it by
// -((c - x2) x n) dtheta.  Central differences (steps of 1e-7 of the size)
// at light overlaps (1e-3 to 1e-2 of the smaller b), against the contact's
// own normal and lever arm: the angle between -grad delta and n, and the
// turning term's error relative to |c - x2|.
struct Gradient {
    std::vector<double> angle, turn;
};

Gradient gradient_check(const ShapePair &pair, ContactDefinition def, int n, unsigned long long seed)
{
    egg_shape s1, s2;
    egg_shape_init(&s1, pair.s1.a, pair.s1.b, pair.s1.K);
    egg_shape_init(&s2, pair.s2.a, pair.s2.b, pair.s2.K);
    const double bmin = std::min(std::min(s1.a, s1.b), std::min(s2.a, s2.b));
    const double size = std::max(s1.rbound, s2.rbound);
    auto depth = [&](const egg_pose &q1, const egg_pose &q2, egg_contact *c) {
        library_query(&def, &s1, &q1, &s2, &q2, c);
        return c->touching ? c->overlap : 0.0;
    };
    Gradient g;
    while (static_cast<int>(g.angle.size()) < n) {
        const egg_pose q1 = {0.0, 0.0, 2.0 * M_PI * collide_uniform(&seed)};
        const double phi = 2.0 * M_PI * collide_uniform(&seed), theta2 = 2.0 * M_PI * collide_uniform(&seed);
        const double ux = std::cos(phi), uy = std::sin(phi);
        const double touch = contact_distance(&s1, &q1, &s2, {0.0, 0.0, theta2}, ux, uy);
        const double push = bmin * std::pow(10.0, -3.0 + collide_uniform(&seed));
        const egg_pose q2 = {(touch - push) * ux, (touch - push) * uy, theta2};
        egg_contact c, moved;
        if (depth(q1, q2, &c) <= 0.0) continue;
        const double h = 1e-7 * size;
        double grad[3];
        for (int k = 0; k < 3; k++) {  // x, y, theta (a turn by h / size moves points by h)
            const double step[3] = {k == 0 ? h : 0.0, k == 1 ? h : 0.0, k == 2 ? h / size : 0.0};
            const egg_pose plus = {q2.x + step[0], q2.y + step[1], q2.theta + step[2]};
            const egg_pose minus = {q2.x - step[0], q2.y - step[1], q2.theta - step[2]};
            grad[k] = (depth(q1, plus, &moved) - depth(q1, minus, &moved)) / (2.0 * step[k]);
        }
        const double dot = -(grad[0] * c.normal[0] + grad[1] * c.normal[1]);
        const double cross = -(grad[0] * c.normal[1] - grad[1] * c.normal[0]);
        g.angle.push_back(std::fabs(std::atan2(cross, dot)));
        const double rx = c.point[0] - q2.x, ry = c.point[1] - q2.y;
        const double arm = rx * c.normal[1] - ry * c.normal[0];  // (c - x2) x n
        g.turn.push_back(std::fabs(grad[2] + arm) / std::hypot(rx, ry));
    }
    return g;
}

// The check: the default contact keeps the energy of elastic collisions to
// 1e-3 at 100 steps per head-on contact (50 or more in every collision),
// its spring energy is its force's potential, and two circles meeting
// head-on with e = 0.5 keep e^2 of the energy.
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
    // why: the contact's spring energy is the force's potential
    for (const ShapePair &pair : kPairs) {
        const Gradient g = gradient_check(pair, egg_host::kDefaultContact, 50, 99);
        const double angle = *std::max_element(g.angle.begin(), g.angle.end());
        const double turn = *std::max_element(g.turn.begin(), g.turn.end());
        const bool ok = angle < 1e-6 && turn < 1e-6;
        std::printf("%s %-22s kn delta^2 / 2 is the force's potential: -grad delta against the normal %.1e rad, the "
                    "turning term %.1e (each below 1e-6, 50 light overlaps)\n",
                    ok ? "ok:  " : "FAIL:", pair.name, angle, turn);
        failures += !ok;
    }
    // restitution: two circles meeting head-on keep e^2 of the energy
    {
        Setup set = {kPairs[0], egg_host::kDefaultContact, 0.5, 100.0, 0.0};
        unsigned long long seed = 7;
        const collide_outcome o = collide_once(set, &seed);
        const bool ok = o.finished && std::fabs(o.ratio - 0.25) < 1e-3;
        std::printf("%s circles head-on, e = 0.5: E1/E0 = %.5f (e^2 = 0.25, within 1e-3)\n", ok ? "ok:  " : "FAIL:",
                    o.ratio);
        failures += !ok;
    }
    std::printf("%d passed, %d failed\n", 2 * static_cast<int>(sizeof kPairs / sizeof kPairs[0]) + 1 - failures, failures);
    return failures ? 1 : 0;
}

}  // namespace

int main(int argc, char **argv)
{
    int n = 1000;
    unsigned long long seed = 2026;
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
    const int ng = std::max(1, n / 5);
    std::printf("\nis the force a gradient?  %d light overlaps per row (1e-3 to 1e-2 of the smaller b): the angle between\n"
                "-grad delta (moving egg 2) and the contact normal, rad, and the error of d delta / d theta2 against\n"
                "-(c - x2) x n over |c - x2|: median and worst (central differences of 1e-7 of the size: ~1e-7 is zero)\n\n",
                ng);
    std::printf("%-22s %-5s | %9s %9s | %9s %9s\n", "shapes", "cont.", "angle", "worst", "turning", "worst");
    for (const ShapePair &pair : kPairs)
        for (ContactDefinition def : {ContactDefinition::GP, ContactDefinition::DEPTH}) {
            Gradient g = gradient_check(pair, def, ng, seed);
            std::sort(g.angle.begin(), g.angle.end());
            std::sort(g.turn.begin(), g.turn.end());
            std::printf("%-22s %-5s | %9.2g %9.2g | %9.2g %9.2g\n", pair.name, name_of(def), g.angle[g.angle.size() / 2],
                        g.angle.back(), g.turn[g.turn.size() / 2], g.turn.back());
        }
    return 0;
}
