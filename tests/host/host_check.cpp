// Checks of the LIGGGHTS host, each an instance (or two) of LIGGGHTS with the
// egg styles inside this process:
//
//   host_check circles   pair_style egg on circles against LIGGGHTS' own
//                        pair_style gran model hooke/stiffness tangential history:
//                        forces and torques on snapshots
//   host_check circles-run   the same, positions over a run without friction
//   host_check ranks     (under mpirun -np 2) the same settling run on 2 ranks
//                        and on 1 rank, with the default contact
//   host_check crowd     (under mpirun -np 2) a large disc touched by 44 small
//                        ones, on 2 ranks and on 1: every spring kept, also
//                        through a restart file written on 2 ranks
//   host_check library   the pair style's contacts and forces against
//                        egg_batch_contacts over all pairs (contact gp) or
//                        egg_penetration_query pair by pair (contact depth) and
//                        the force law, by hand
//
// Exit status 0 when every check holds; each prints what it measured.
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "atom.h"
#include "egg_styles.hpp"
#include "force.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"
#include "instance.hpp"

using namespace LAMMPS_NS;

using namespace host_test;

namespace {

// ---- circles: pair_style egg against pair_style gran ----

// 144 circles of radius 1 mm in a periodic square, about half of it covered,
// with velocities and spins that make many contacts in the first steps.
// The neighbour lists are built every step: LIGGGHTS keeps the spring of a
// pair that has come apart until the next build (and reuses it if the pair
// touches again before), where pair_style egg drops it at once; with a build
// every step the two rules are one.
std::string circle_scene(bool walls = false)
{
    return std::string("dimension 2\nunits si\natom_style sphere\natom_modify map array\n") +
           (walls ? "boundary f f p\n" : "boundary p p p\n") + "newton off\n"
           "communicate single vel yes\n"
           "region box block 0 0.03 0 0.03 -0.001 0.001 units box\ncreate_box 1 box\n"
           "neighbor 0.0004 bin\nneigh_modify delay 0 every 1 check no\n"
           "lattice sq 0.0025 origin 0.5 0.5 0\ncreate_atoms 1 box\n"
           "set group all diameter 0.002\nset group all mass 0.0078\n"
           "variable px atom x+0.0002*sin(id*3.1)\nvariable py atom y+0.0002*cos(id*1.3)\n"
           "set group all x v_px y v_py\n"
           "variable vx atom 0.4*sin(id*1.7)\nvariable vy atom 0.4*cos(id*2.3)\nvariable wz atom 300*sin(id*0.9)\n"
           "set group all vx v_vx vy v_vy omegaz v_wz\n";
}

// walls on the four sides (circle_scene(true)): LIGGGHTS' primitive walls
// and fix wall/egg
const char *gran_walls =
    "fix wx0 all wall/gran model hooke/stiffness tangential history primitive type 1 xplane 0.0\n"
    "fix wx1 all wall/gran model hooke/stiffness tangential history primitive type 1 xplane 0.03\n"
    "fix wy0 all wall/gran model hooke/stiffness tangential history primitive type 1 yplane 0.0\n"
    "fix wy1 all wall/gran model hooke/stiffness tangential history primitive type 1 yplane 0.03\n";
const char *egg_walls = "fix walls all wall/egg xplane 0.0 0.03 yplane 0.0 0.03\n";

std::string gran_style(double mu)
{
    char b[1024];
    std::snprintf(b, sizeof b,
                  "fix m1 all property/global kn peratomtypepair 1 4e5\n"
                  "fix m2 all property/global kt peratomtypepair 1 1.1e5\n"
                  "fix m3 all property/global gamman peratomtypepair 1 1.2e4\n"
                  "fix m4 all property/global gammat peratomtypepair 1 6e3\n"
                  "fix m5 all property/global coefficientFriction peratomtypepair 1 %g\n"
                  "pair_style gran model hooke/stiffness tangential history\npair_coeff * *\n"
                  "fix integrate all nve/sphere\nfix plane all enforce2d\ntimestep 2e-5\n",
                  mu);
    return b;
}

std::string egg_style(double mu)
{
    char b[512];
    std::snprintf(b, sizeof b,
                  "pair_style egg kn 4e5 kt 1.1e5 gamman 1.2e4 gammat 6e3 mu %g\npair_coeff 1 1 0.001 0.001 0\n"
                  "fix integrate all nve/egg\nfix plane all enforce2d\ntimestep 2e-5\n",
                  mu);
    return b;
}

// largest |a - b| over the columns [c0, c1) of every atom, relative to the
// largest |b| of those columns over all atoms
double largest_difference(const State &a, const State &b, int c0, int c1, double *scale)
{
    double diff = 0.0, big = 0.0;
    for (const auto &kv : b.atoms) {
        const auto it = a.atoms.find(kv.first);
        if (it == a.atoms.end()) return INFINITY;
        for (int c = c0; c < c1; c++) {
            diff = std::max(diff, std::fabs(it->second[c] - kv.second[c]));
            big = std::max(big, std::fabs(kv.second[c]));
        }
    }
    if (scale) *scale = big;
    return a.atoms.size() == b.atoms.size() ? diff : INFINITY;
}

// Snapshots of one run of the circles from the same start, pair_style egg
// against pair_style gran: forces and torques after 20, 100 and 400 steps
// (springs loaded, some at the Coulomb cap).  walls: in a box with four walls,
// fix wall/egg against LIGGGHTS' primitive walls (fix wall/gran, the same
// model), and some circles must be pressed into one.
void circle_snapshots(bool walls)
{
    Instance gran(MPI_COMM_WORLD), egg(MPI_COMM_WORLD);
    gran.run(circle_scene(walls) + gran_style(0.5) + (walls ? gran_walls : ""));
    egg.run(circle_scene(walls) + egg_style(0.5) + (walls ? egg_walls : ""));
    int done = 0;
    for (int steps : {20, 100, 400}) {
        gran.run("run " + std::to_string(steps - done));
        egg.run("run " + std::to_string(steps - done));
        done = steps;
        const State g = gather(gran), e = gather(egg);
        double fscale = 0, tscale = 0;
        const double df = largest_difference(e, g, 5, 7, &fscale);
        const double dt = largest_difference(e, g, 7, 8, &tscale);
        int on_wall = 0;  // circles pressed into a wall now
        for (const auto &kv : e.atoms)
            for (int d = 0; d < 2; d++) on_wall += kv.second[d] < 1e-3 || kv.second[d] > 0.03 - 1e-3;
        char what[256];
        if (walls)
            std::snprintf(what, sizeof what,
                          "circles and walls, after %d steps (%d circles on a wall): forces differ by %.2e of the "
                          "largest (%.3g N), torques by %.2e (of %.3g N m); allowed 1e-10",
                          steps, on_wall, df / fscale, fscale, dt / tscale, tscale);
        else
            std::snprintf(what, sizeof what,
                          "circles, after %d steps: forces differ by %.2e of the largest (%.3g N), torques by %.2e "
                          "(of %.3g N m); allowed 1e-10",
                          steps, df / fscale, fscale, dt / tscale, tscale);
        check(df <= 1e-10 * fscale && dt <= 1e-10 * tscale && fscale > 0 && tscale > 0 && (!walls || on_wall > 0),
              what);
    }
}

void circles()
{
    circle_snapshots(false);
    circle_snapshots(true);
}

void circles_run()
{
    // positions over a run of repeated collisions, friction off (the
    // spin then never feeds back into the motion); the step up to which they
    // agree to 1e-8 of the radius
    Instance gran(MPI_COMM_WORLD), egg(MPI_COMM_WORLD);
    gran.run(circle_scene() + gran_style(0.0));
    egg.run(circle_scene() + egg_style(0.0));
    int agree_until = 0;
    double at_1000 = 0.0;
    for (int step = 100; step <= 3000; step += 100) {
        gran.run("run 100");
        egg.run("run 100");
        const double d = largest_difference(gather(egg), gather(gran), 0, 2, nullptr);
        if (step == 1000) at_1000 = d;
        if (d <= 1e-8 * 1e-3 && agree_until == step - 100) agree_until = step;
    }
    char what[256];
    std::snprintf(what, sizeof what,
                  "circles, friction off: positions agree to 1e-8 of the radius for %d steps (difference at step 1000: "
                  "%.2e of the radius); needed 1000",
                  agree_until, at_1000 / 1e-3);
    check(agree_until >= 1000, what);
}

// ---- ranks: 2 ranks against 1 ----

// About 300 eggs of three shapes on a lattice, settling under gravity in a
// box with walls.  The atoms are made one by one, so that their IDs (and the
// types and angles that follow from the IDs) do not depend on the number of
// ranks, as create_atoms on a region's IDs do.  No contact: the default.
std::string settle_scene(const char *contact = nullptr)
{
    std::string in =
        "dimension 2\nunits si\natom_style sphere\natom_modify map array\nboundary f f p\nnewton off\n"
        "communicate single vel yes\nprocessors * 1 1\n"
        "region box block 0 0.05 0 0.05 -0.001 0.001 units box\ncreate_box 3 box\n"
        "neighbor 0.0004 bin\nneigh_modify delay 0\n";
    char line[128];
    for (int row = 0; row < 17; row++)
        for (int col = 0; col < 18; col++) {
            std::snprintf(line, sizeof line, "create_atoms 1 single %.6f %.6f 0 units box\n", 0.0015 + 0.0026 * col,
                          0.0015 + 0.0026 * row);
            in += line;
        }
    return in +
           "variable kind atom 1+id-3*floor(id/3)\nset group all type v_kind\n"
           "pair_style egg kn 4e5 kt 1.1e5 gamman 1.2e4 gammat 6e3 mu 0.5" + (contact ? std::string(" contact ") + contact : "") + "\n"
           "pair_coeff 1 1 0.0010 0.0007 0.30\npair_coeff 2 2 0.0011 0.0005 0.00\npair_coeff 3 3 0.0009 0.0007 0.80\n"
           "fix integrate all nve/egg density 2500\nfix walls all wall/egg xplane 0.0 0.05 yplane 0.0 NULL\n"
           "fix gravity all gravity 9.81 vector 0.0 -1.0 0.0\nfix plane all enforce2d\nrun 0\n"
           "variable golden atom id*0.6180339887\nvariable angle atom 6.283185307*(v_golden-floor(v_golden))\n"
           "set group all property/atom eggTheta v_angle\ntimestep 4e-5\n"
           "thermo_style custom step f_integrate[1] f_integrate[2]\n";
}

void ranks()
{
    int me, nprocs;
    MPI_Comm_rank(MPI_COMM_WORLD, &me);
    MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
    if (nprocs != 2) {
        if (me == 0) std::printf("FAIL: host_check ranks runs under mpirun -np 2\n");
        failures++;
        return;
    }
    MPI_Comm solo = rank0_alone();
    Instance two(MPI_COMM_WORLD);
    Instance *one = me == 0 ? new Instance(solo) : nullptr;
    two.run(settle_scene());
    if (one) one->run(settle_scene());
    int agree_until = 0, natoms_two = 0, natoms_one = 0;
    bool same_atoms = true, same_contacts_while_agreeing = true;
    double worst_late = 0.0;
    for (int step = 0; step < 5000;) {
        const int chunk = step < 2000 ? 20 : 500;
        step += chunk;
        two.run("run " + std::to_string(chunk));
        if (one) one->run("run " + std::to_string(chunk));
        const State s2 = gather(two);
        const double c2 = two.lmp->modify->fix[two.lmp->modify->find_fix("integrate")]->compute_vector(0);
        if (me != 0) continue;
        const State s1 = gather(*one);
        const double c1 = one->lmp->modify->fix[one->lmp->modify->find_fix("integrate")]->compute_vector(0);
        natoms_two = static_cast<int>(s2.atoms.size());
        natoms_one = static_cast<int>(s1.atoms.size());
        if (natoms_two != natoms_one || natoms_one != static_cast<int>(one->lmp->atom->natoms)) same_atoms = false;
        const double d = largest_difference(s2, s1, 0, 2, nullptr);
        if (d <= 1e-12 && agree_until == step - chunk) {
            agree_until = step;
            if (c1 != c2) same_contacts_while_agreeing = false;
        }
        worst_late = d;
    }
    if (me == 0) {
        char what[300];
        std::snprintf(what, sizeof what, "ranks: %d atoms on 2 ranks, %d on 1, none lost", natoms_two, natoms_one);
        check(same_atoms && natoms_one > 300, what);
        std::snprintf(what, sizeof what,
                      "ranks: positions on 2 and on 1 rank equal to 1e-12 m (1e-9 of the size) for %d of 5000 steps, "
                      "with the same contact count; at step 5000 they differ by %.2e m; needed 1000",
                      agree_until, worst_late);
        check(agree_until >= 1000 && same_contacts_while_agreeing, what);
    }
    delete one;
    if (solo != MPI_COMM_NULL) MPI_Comm_free(&solo);
}

// ---- library: the pair style against egg_batch_contacts and the force law ----

void library(const char *contact)
{
    const bool depth = std::strcmp(contact, "depth") == 0;
    Instance in(MPI_COMM_WORLD);
    in.run(settle_scene(contact) + "run 3000\nunfix gravity\nunfix walls\nrun 0");
    Atom *atom = in.lmp->atom;
    auto *pair = static_cast<egg_host::PairEgg *>(in.lmp->force->pair);
    const int n = atom->nlocal;
    // every pair of eggs, lower ID first, with poses read from the atoms
    std::vector<egg_pose> poses(n);
    std::vector<int> shape_of(n);
    for (int i = 0; i < n; i++) {
        poses[i] = {atom->x[i][0], atom->x[i][1], pair->theta()[i]};
        shape_of[i] = atom->type[i] - 1;
    }
    std::vector<egg_pair> all;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            if (atom->tag[i] < atom->tag[j]) all.push_back({i, j});
    std::vector<int> which(all.size());
    std::vector<egg_contact> contacts(all.size());
    int count = 0;
    if (depth) {  // the true depth of every pair, one at a time
        for (size_t k = 0; k < all.size(); k++) {
            const egg_pair &p = all[k];
            egg_penetration_query(&pair->shapes()[shape_of[p.i]], &poses[p.i], &pair->shapes()[shape_of[p.j]],
                                  &poses[p.j], &pair->options(), &contacts[count]);
            if (contacts[count].touching) which[count++] = static_cast<int>(k);
        }
    } else {
        egg_batch_contacts(n, pair->shapes().data(), static_cast<int>(pair->shapes().size()), shape_of.data(),
                           poses.data(), all.data(), static_cast<int>(all.size()), EGG_LEVEL_CONTACT,
                           &pair->options(), 1, which.data(), contacts.data(), static_cast<int>(all.size()), &count,
                           nullptr);
    }
    // the pair style's, by the IDs of the pair
    std::map<std::pair<int, int>, egg_contact> style;
    for (int k = 0; k < pair->last_count(); k++) {
        const egg_pair &p = pair->last_pairs()[pair->last_which()[k]];
        style[{atom->tag[p.i], atom->tag[p.j]}] = pair->last_contacts()[k];
    }
    int same = 0;
    std::vector<double> f(3 * n, 0.0);
    egg_host::FixEggHistory *history = nullptr;
    for (int k = 0; k < in.lmp->modify->nfix; k++)
        if (std::strcmp(in.lmp->modify->fix[k]->style, "egg/history") == 0)
            history = static_cast<egg_host::FixEggHistory *>(in.lmp->modify->fix[k]);
    int with_spring = 0;
    for (int k = 0; k < count; k++) {
        const egg_pair &p = all[which[k]];
        const auto it = style.find({atom->tag[p.i], atom->tag[p.j]});
        if (it != style.end() && std::memcmp(&it->second, &contacts[k], sizeof(egg_contact)) == 0) same++;
        // the force law by hand, with the spring the history holds
        const egg_contact &c = contacts[k];
        const int i = p.i, j = p.j;
        const egg_host::Body bi = {{atom->x[i][0], atom->x[i][1]}, {atom->v[i][0], atom->v[i][1]}, atom->omega[i][2]};
        const egg_host::Body bj = {{atom->x[j][0], atom->x[j][1]}, {atom->v[j][0], atom->v[j][1]}, atom->omega[j][2]};
        const double en[2] = {-c.normal[0], -c.normal[1]};
        const double meff = atom->rmass[i] * atom->rmass[j] / (atom->rmass[i] + atom->rmass[j]);
        double shear[2];
        history->find(i, atom->tag[j], shear);
        if (shear[0] != 0.0 || shear[1] != 0.0) with_spring++;
        const egg_host::PairForce pf =
            egg_host::contact_force(pair->law(), en, c.point, c.overlap, bi, bj, meff, in.lmp->update->dt, shear, false);
        f[3 * i] += pf.f[0];
        f[3 * i + 1] += pf.f[1];
        f[3 * i + 2] += pf.torque_i;
        f[3 * j] -= pf.f[0];
        f[3 * j + 1] -= pf.f[1];
        f[3 * j + 2] += pf.torque_j;
    }
    char what[300];
    std::snprintf(what, sizeof what,
                  "library, contact %s: %d touching pairs of %zu (all pairs of %d eggs); the pair style found %zu, %d "
                  "of them the same to the bit",
                  contact, count, all.size(), n, style.size(), same);
    check(count > n && same == count && static_cast<int>(style.size()) == count, what);
    double df = 0, dt = 0, fs = 0, ts = 0;
    for (int i = 0; i < n; i++) {
        df = std::max({df, std::fabs(f[3 * i] - atom->f[i][0]), std::fabs(f[3 * i + 1] - atom->f[i][1])});
        dt = std::max(dt, std::fabs(f[3 * i + 2] - atom->torque[i][2]));
        fs = std::max({fs, std::fabs(f[3 * i]), std::fabs(f[3 * i + 1])});
        ts = std::max(ts, std::fabs(f[3 * i + 2]));
    }
    std::snprintf(what, sizeof what,
                  "library, contact %s: forces equal the force law to %.2e of the largest, torques to %.2e (%d "
                  "contacts with a spring); allowed 1e-13 (summation order)",
                  contact, df / fs, dt / ts, with_spring);
    check(df <= 1e-13 * fs && dt <= 1e-13 * ts && with_spring > 0, what);
}

// ---- crowd: one large disc touched by many small ones ----

// A disc of radius 5 mm ringed by kCrowd discs of radius 0.35 mm, each
// overlapping it by 0.02 mm.  fix move carries them all along x at one
// velocity, so the geometry stays put while the large disc crosses from one
// rank to the other (neighbour lists and migration every step), and the
// large disc spins: every spring grows by its contact's tangential velocity
// times dt each step, a sum the check repeats by hand.  With kept lists the
// lists are rebuilt only when an atom has moved half the skin (every 25
// steps): between, the pair style keeps each spring by list entry, and at a
// rebuild takes it from the history's store.
constexpr int kCrowd = 44;
constexpr int kCrowdSteps = 100;

double crowd_mass(int type) { return type == 1 ? 2500.0 * M_PI * 0.005 * 0.005 : 2500.0 * M_PI * 0.00035 * 0.00035; }

std::string mass_text(double m)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", m);
    return text;
}

std::string crowd_scene(bool kept_lists)
{
    std::string in =
        "dimension 2\nunits si\natom_style sphere\natom_modify map array\nboundary f f p\nnewton off\n"
        "communicate single vel yes\nprocessors * 1 1\n"
        "region box block 0 0.04 0 0.02 -0.001 0.001 units box\ncreate_box 2 box\n"
        "neighbor 0.001 bin\n" +
        std::string(kept_lists ? "neigh_modify every 1 delay 0 check yes\n" : "neigh_modify every 1 delay 0 check no\n") +
        "create_atoms 1 single 0.019 0.01 0 units box\n";
    char line[128];
    const double ring = 0.005 + 0.00035 - 0.00002;
    for (int k = 0; k < kCrowd; k++) {
        const double phi = 2.0 * M_PI * (k + 0.5) / kCrowd;
        std::snprintf(line, sizeof line, "create_atoms 2 single %.17g %.17g 0 units box\n", 0.019 + ring * std::cos(phi),
                      0.01 + ring * std::sin(phi));
        in += line;
    }
    return in +
           "pair_style egg kn 1e5 kt 1e4 gamman 0 gammat 100 mu 0.5\n"
           "pair_coeff 1 1 0.005 0.005 0\npair_coeff 2 2 0.00035 0.00035 0\n"
           "set type 1 mass " + mass_text(crowd_mass(1)) + "\nset type 2 mass " + mass_text(crowd_mass(2)) + "\n"
           "fix carry all move linear 20 0 0\nset atom 1 omegaz 10\nfix plane all enforce2d\n"
           "timestep 1e-6\nthermo_style custom step atoms\nrun " + std::to_string(kCrowdSteps) + "\n";
}

// The springs the large disc (ID 1) holds, on its owner rank; -1 on none.
int crowd_springs(Instance &in)
{
    LAMMPS *lmp = in.lmp;
    const egg_host::FixEggHistory *history = egg_host::find_pair_egg(lmp, "host_check")->history();
    int mine = -1, held = -1;
    for (int i = 0; i < lmp->atom->nlocal; i++)
        if (lmp->atom->tag[i] == 1) mine = history ? history->count(i) : -1;
    MPI_Allreduce(&mine, &held, 1, MPI_INT, MPI_MAX, lmp->world);
    return held;
}

// The forces and torques of the run against the force law applied by hand
// to the library's contacts, each spring advanced kCrowdSteps times.
void crowd_check(Instance &in, bool kept, const char *label)
{
    LAMMPS *lmp = in.lmp;
    egg_host::PairEgg *pair = egg_host::find_pair_egg(lmp, "host_check");
    const int held = crowd_springs(in);
    int nprocs, me;
    MPI_Comm_size(lmp->world, &nprocs);
    MPI_Comm_rank(lmp->world, &me);
    const State st = gather(in);
    if (me != 0) return;
    // by hand: every pair the library finds touching, the lower ID first
    std::map<int, std::vector<double>> expect;  // id -> fx fy torque
    for (const auto &a : st.atoms) expect[a.first] = {0.0, 0.0, 0.0};
    const double dt = lmp->update->dt;
    int contacts = 0;
    for (auto i = st.atoms.begin(); i != st.atoms.end(); ++i)
        for (auto j = std::next(i); j != st.atoms.end(); ++j) {
            const std::vector<double> &u = i->second, &w = j->second;  // x y vx vy omega fx fy torque
            const int ti = i->first == 1 ? 1 : 2, tj = j->first == 1 ? 1 : 2;
            const egg_pose qi = {u[0], u[1], 0.0}, qj = {w[0], w[1], 0.0};
            egg_contact c;
            egg_penetration_query(&pair->shape(ti), &qi, &pair->shape(tj), &qj, &pair->options(), &c);
            if (!c.touching) continue;
            contacts++;
            const egg_host::Body bi = {{u[0], u[1]}, {u[2], u[3]}, u[4]}, bj = {{w[0], w[1]}, {w[2], w[3]}, w[4]};
            const double en[2] = {-c.normal[0], -c.normal[1]};
            const double mi = crowd_mass(ti), mj = crowd_mass(tj);
            double shear[2] = {0.0, 0.0};
            egg_host::PairForce pf{};
            for (int step = 0; step < kCrowdSteps; step++)
                pf = egg_host::contact_force(pair->law(), en, c.point, c.overlap, bi, bj, mi * mj / (mi + mj), dt, shear, true);
            expect[i->first][0] += pf.f[0];
            expect[i->first][1] += pf.f[1];
            expect[i->first][2] += pf.torque_i;
            expect[j->first][0] -= pf.f[0];
            expect[j->first][1] -= pf.f[1];
            expect[j->first][2] += pf.torque_j;
        }
    double df = 0.0, fs = 0.0, dtq = 0.0, ts = 0.0;
    for (const auto &a : st.atoms) {
        const std::vector<double> &e = expect[a.first];
        df = std::max(df, std::hypot(a.second[5] - e[0], a.second[6] - e[1]));
        fs = std::max(fs, std::hypot(e[0], e[1]));
        dtq = std::max(dtq, std::fabs(a.second[7] - e[2]));
        ts = std::max(ts, std::fabs(e[2]));
    }
    char what[320];
    std::snprintf(what, sizeof what,
                  "crowd, %s (%d rank%s): the large disc touches %d small ones and holds %d springs (%zu atoms)",
                  label, nprocs, nprocs == 1 ? "" : "s", contacts, held, st.atoms.size());
    check(held == kCrowd && contacts == kCrowd && st.atoms.size() == kCrowd + 1u, what);
    const long long builds = lmp->neighbor->ncalls;
    std::snprintf(what, sizeof what, "crowd, %s: %lld neighbour list builds over %d steps", label, builds, kCrowdSteps);
    check(kept ? builds >= 3 && builds <= kCrowdSteps / 10 : builds >= kCrowdSteps, what);
    std::snprintf(what, sizeof what,
                  "crowd, %s: forces equal the force law with the springs summed by hand to %.2e of the largest, "
                  "torques to %.2e (allowed 1e-9: the geometry moves by rounding)",
                  label, df / fs, dtq / ts);
    check(df <= 1e-9 * fs && dtq <= 1e-9 * ts && ts > 0.0, what);
}

// A restart file written with the large disc on rank 1, where rank 0's
// eggs hold a spring each, read back on the same ranks: the large disc
// keeps its springs (each atom's record has room for the most that an atom
// of any rank holds, not rank 0's most: FixEggHistory::maxsize_restart).
void crowd_restart(Instance &written)
{
    const char *file = "host_check_crowd.restart";
    int me, owner = -1, mine = -1;
    MPI_Comm_rank(MPI_COMM_WORLD, &me);
    for (int i = 0; i < written.lmp->atom->nlocal; i++)
        if (written.lmp->atom->tag[i] == 1) mine = me;
    MPI_Allreduce(&mine, &owner, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    written.run(std::string("write_restart ") + file + "\n");
    Instance back(MPI_COMM_WORLD);
    back.run(std::string("newton off\ncommunicate single vel yes\nread_restart ") + file +
             "\nneighbor 0.001 bin\nneigh_modify every 1 delay 0 check no\n"
             "pair_style egg kn 1e5 kt 1e4 gamman 0 gammat 100 mu 0.5\n"
             "pair_coeff 1 1 0.005 0.005 0\npair_coeff 2 2 0.00035 0.00035 0\nfix plane all enforce2d\nrun 0\n");
    const int held = crowd_springs(back);
    if (me != 0) return;
    char what[200];
    std::snprintf(what, sizeof what, "crowd, written on 2 ranks with the large disc on rank %d and read back: it holds %d "
                  "springs (%d before)", owner, held, kCrowd);
    check(owner == 1 && held == kCrowd, what);
}

void crowd()
{
    int me, nprocs;
    MPI_Comm_rank(MPI_COMM_WORLD, &me);
    MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
    MPI_Comm solo = rank0_alone();
    for (const bool kept : {false, true}) {
        const std::string lists = kept ? ", kept lists" : "";
        {
            Instance all(MPI_COMM_WORLD);
            all.run(crowd_scene(kept));
            crowd_check(all, kept, ((nprocs == 1 ? "one rank" : "the large disc crossing between the ranks") + lists).c_str());
            if (nprocs == 2 && !kept) crowd_restart(all);
        }
        if (me == 0 && nprocs > 1) {
            Instance one(solo);
            one.run(crowd_scene(kept));
            crowd_check(one, kept, ("one rank" + lists).c_str());
        }
    }
    if (solo != MPI_COMM_NULL) MPI_Comm_free(&solo);
}

}  // namespace

// ---- gaps: leaving out the neighbours still proved apart changes nothing ----

// A granular gas of eggs on 2 ranks (the bench's, 30 x 30, periodic) with
// gaps yes and gaps no, side by side: with warm no, the same state to the
// bit, forces included, every 25 steps; with warm yes (the default: each
// depth search starts at its neighbour's hint, the same minimum found to
// the same tolerance, not to the bit: contacts that differ within the
// depth's accuracy bars, about 1e-9 of the size, which the collisions of
// 400 steps carry into the positions) positions within 1e-11 m (1e-8 of
// the size; measured 1.3e-12) and forces within 1e-6 of the largest
// (measured 9e-9); most neighbours left out.
void gaps()
{
    int me;
    MPI_Comm_rank(MPI_COMM_WORLD, &me);
    auto gas = [](const char *gaps) {
        return std::string(
                   "dimension 2\nunits si\natom_style sphere\natom_modify map array\nboundary p p p\nnewton off\n"
                   "communicate single vel yes\nprocessors * 1 1\n"
                   "region box block 0 0.078 0 0.078 -0.001 0.001 units box\ncreate_box 3 box\n"
                   "neighbor 0.0004 bin\nneigh_modify delay 0\nlattice sq 0.0026 origin 0.5 0.5 0\n"
                   "create_atoms 1 box\nvariable cell atom floor(x/0.0026)+floor(y/0.0026)\n"
                   "variable kind atom 1+v_cell-3*floor(v_cell/3)\nset group all type v_kind\n"
                   "variable vx atom 0.3*sin(x*2711+y*1009)\nvariable vy atom 0.3*cos(x*1297+y*3001)\n"
                   "set group all vx v_vx vy v_vy\n"
                   "pair_style egg kn 4e5 kt 1.1e5 gamman 1.2e4 gammat 6e3 mu 0.5 ") +
               gaps +
               "\npair_coeff 1 1 0.0010 0.0007 0.95\npair_coeff 2 2 0.0011 0.0004 0.00\n"
               "pair_coeff 3 3 0.0009 0.0007 0.80\nfix integrate all nve/egg density 2500\nfix plane all enforce2d\n"
               "run 0\nvariable golden atom (x*0.6180339887+y*0.4142135624)/0.0026\n"
               "variable angle atom 6.283185307*(v_golden-floor(v_golden))\n"
               "set group all property/atom eggTheta v_angle\ntimestep 2e-5\n";
    };
    Instance with(MPI_COMM_WORLD), without(MPI_COMM_WORLD), warm(MPI_COMM_WORLD);
    with.run(gas("gaps yes warm no"));
    without.run(gas("gaps no"));
    warm.run(gas("gaps yes"));
    egg_host::PairEgg *pair = egg_host::find_pair_egg(with.lmp, "host_check gaps");
    bool same = true;
    double moved = 0.0, pushed = 0.0;
    long long left_out = 0, neighbours = 0;
    int contacts = 0;
    for (int step = 0; step < 400; step += 25) {
        with.run("run 25");
        without.run("run 25");
        warm.run("run 25");
        const State a = gather(with), b = gather(without), w = gather(warm);
        if (me == 0 && (a.atoms.size() != b.atoms.size() || largest_difference(a, b, 0, 8, nullptr) != 0.0))
            same = false;
        if (me == 0) {
            double fmax = 0.0;
            moved = std::max(moved, largest_difference(w, b, 0, 2, nullptr));
            const double df = largest_difference(w, b, 5, 7, &fmax);
            pushed = std::max(pushed, fmax > 0.0 ? df / fmax : df);
        }
        long long mine[2] = {pair->skipped(), pair->neighbours()}, all[2] = {0, 0};
        MPI_Allreduce(mine, all, 2, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
        left_out += all[0];
        neighbours += all[1];
        int c = pair->contact_count(), call = 0;
        MPI_Allreduce(&c, &call, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
        contacts += call;
    }
    if (me == 0) {
        char what[300];
        std::snprintf(what, sizeof what,
                      "gaps: a gas of 900 eggs on 2 ranks, 400 steps (%d contacts at the 16 checks): gaps yes and no "
                      "the same to the bit (warm no)",
                      contacts);
        check(same && contacts > 100, what);
        std::snprintf(what, sizeof what,
                      "gaps: warm yes against gaps no: positions within %.2g m (allowed 1e-11), forces within %.2g "
                      "of the largest (allowed 1e-6)",
                      moved, pushed);
        check(moved <= 1e-11 && pushed <= 1e-6, what);
        std::snprintf(what, sizeof what, "gaps: %.2f of the neighbours left out (the last step of each 25), needed 0.5",
                      static_cast<double>(left_out) / static_cast<double>(neighbours > 0 ? neighbours : 1));
        check(left_out > neighbours / 2, what);
    }
}

int main(int argc, char **argv)
{
    start_checks(&argc, &argv);
    int me;
    MPI_Comm_rank(MPI_COMM_WORLD, &me);
    const std::string what = argc > 1 ? argv[1] : "";
    if (what == "circles") circles();
    else if (what == "circles-run") circles_run();
    else if (what == "ranks") ranks();
    else if (what == "crowd") crowd();
    else if (what == "gaps") gaps();
    else if (what == "library") {
        library("gp");
        library("depth");
    }
    else {
        if (me == 0) std::fprintf(stderr, "usage: host_check circles|circles-run|ranks|library|crowd|gaps\n");
        failures = 1;
    }
    return finish_checks(failures);
}
