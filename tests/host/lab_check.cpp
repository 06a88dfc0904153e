// Checks of the host's experiment tools, each under mpirun -np 2:
//
//   lab_check insert    fix insert/egg on 2 ranks and on 1: the same eggs
//                       (IDs, types, poses to the bit), none touching another
//                       by egg_touching (periodic images too), orientations
//                       uniform (Kolmogorov-Smirnov)
//   lab_check contacts  compute contact/egg/local against egg_batch_contacts
//                       and egg_wall_query on the gathered poses, to the bit;
//                       compute fabric/egg against its rows
//   lab_check walls     a wall moving by an equal-style variable moves as told;
//                       a hopper of segments holds eggs on its faces and ends;
//                       servo walls hold their stress within 1% in a static
//                       pack; the average stress of the contacts equals the
//                       walls' within 2% (the average stress theorem)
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
#include "compute.h"
#include "domain.h"
#include "egg_styles.hpp"
#include "instance.hpp"
#include "modify.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace host_test;

namespace {

// Every egg: id -> type, x, y, theta (rank 0).
std::map<int, std::vector<double>> eggs(Instance &in)
{
    Atom *atom = in.lmp->atom;
    egg_host::PairEgg *pair = egg_host::find_pair_egg(in.lmp, "lab_check");
    std::vector<double> mine;
    for (int i = 0; i < atom->nlocal; i++) {
        const double row[5] = {static_cast<double>(atom->tag[i]), static_cast<double>(atom->type[i]), atom->x[i][0],
                               atom->x[i][1], pair->theta()[i]};
        mine.insert(mine.end(), row, row + 5);
    }
    const std::vector<double> all = gather_rows(in.lmp->world, mine);
    std::map<int, std::vector<double>> out;
    for (size_t k = 0; k + 5 <= all.size(); k += 5)
        out[static_cast<int>(all[k])] = std::vector<double>(all.begin() + k + 1, all.begin() + k + 5);
    return out;
}

int rank()
{
    int me;
    MPI_Comm_rank(MPI_COMM_WORLD, &me);
    return me;
}

// ---- insert ----

// A strip periodic in x, walls below and above; three shapes (K = 0.3, an
// egg of a/b = 3 with K = 0.95, a circle); 450 eggs at once, then 3 x 60
// every 5 steps.
const char *insert_scene =
    "dimension 2\nunits si\natom_style sphere\natom_modify map array\nboundary p f p\nnewton off\n"
    "communicate single vel yes\nprocessors * 1 1\n"
    "region box block 0 0.08 0 0.06 -0.001 0.001 units box\ncreate_box 3 box\n"
    "neighbor 0.0003 bin\nneigh_modify delay 0\n"
    "pair_style egg kn 1e6 kt 2.5e5 gamman 5e3 gammat 2.5e3 mu 0.5\n"
    "pair_coeff 1 1 0.0012 0.0008 0.3\npair_coeff 2 2 0.0017 0.00057 0.95\npair_coeff 3 3 0.0009 0.0009 0\n"
    "fix integrate all nve/egg density 2500\nfix plane all enforce2d\n"
    "fix walls all wall/egg yplane 0 0.06\n"
    "region lower block INF INF 0.0 0.045 -0.001 0.001 units box\n"
    "region upper block INF INF 0.045 0.06 -0.001 0.001 units box\n"
    "fix once all insert/egg seed 2024 region lower number 450 types 1 2 3 fractions 0.4 0.4 0.2 density 2500\n"
    "fix rate all insert/egg seed 77 region upper number 60 every 5 types 1 3 fractions 0.5 0.5 density 2500\n"
    "timestep 1e-6\nthermo 0\n"
    "run 12\n";

void insert()
{
    MPI_Comm solo = rank0_alone();
    Instance two(MPI_COMM_WORLD);
    two.run(insert_scene);
    const auto e2 = eggs(two);
    if (rank() != 0) {
        return;
    }
    std::map<int, std::vector<double>> e1;
    Instance *one = new Instance(solo);
    one->run(insert_scene);
    e1 = eggs(*one);
    char what[400];
    std::snprintf(what, sizeof what, "insert: %zu eggs on 2 ranks, %zu on 1 (450 at once, 3 x 60 at a rate): the same IDs, types and poses to the bit",
                  e2.size(), e1.size());
    check(e1 == e2 && e1.size() == 630, what);

    // none touching, periodic images included (the strip's width)
    egg_host::PairEgg *pair = egg_host::find_pair_egg(one->lmp, "lab_check");
    const double width = one->lmp->domain->xprd;
    std::vector<std::pair<int, std::vector<double>>> list(e1.begin(), e1.end());
    long tested = 0, touching = 0, across = 0;
    for (size_t a = 0; a < list.size(); a++)
        for (size_t b = a + 1; b < list.size(); b++) {
            const std::vector<double> &p = list[a].second, &q = list[b].second;
            double dx = q[1] - p[1];
            if (dx > 0.5 * width) dx -= width;
            if (dx < -0.5 * width) dx += width;
            const egg_shape &sp = pair->shape(static_cast<int>(p[0])), &sq = pair->shape(static_cast<int>(q[0]));
            const egg_pose pp = {p[1], p[2], p[3]}, pq = {p[1] + dx, q[2], q[3]};
            if (!egg_precheck(&sp, &pp, &sq, &pq)) continue;
            tested++;
            across += std::fabs(q[1] - p[1]) > 0.5 * width;
            int t = 0;
            egg_touching(&sp, &pp, &sq, &pq, nullptr, &t);
            touching += t;
        }
    std::snprintf(what, sizeof what,
                  "insert: no two eggs touch by egg_touching: %ld touching of %ld pairs within their bounding circles "
                  "(%ld across the periodic side)",
                  touching, tested, across);
    check(touching == 0 && tested > 500 && across > 0, what);

    // orientations uniform in [-pi, pi): Kolmogorov-Smirnov at 1%
    std::vector<double> u;
    for (const auto &kv : e1) u.push_back((kv.second[3] + M_PI) / (2 * M_PI));
    std::sort(u.begin(), u.end());
    double d = 0.0;
    const double n = static_cast<double>(u.size());
    for (size_t k = 0; k < u.size(); k++) d = std::max({d, (k + 1) / n - u[k], u[k] - k / n});
    const double critical = 1.628 / std::sqrt(n);
    std::snprintf(what, sizeof what,
                  "insert: orientations uniform: Kolmogorov-Smirnov D = %.4f for %zu eggs (1%% critical value %.4f)",
                  d, u.size(), critical);
    check(d < critical && u.front() >= 0.0 && u.back() < 1.0, what);
    delete one;
    MPI_Comm_free(&solo);
}

// ---- a compressed sample: the contacts and walls checks ----

// 220 eggs of two shapes inserted into a square of four frictionless servo
// walls, compressed to 1e4 N/m; `extra` follows.
std::string sample_scene(const std::string &extra)
{
    return std::string(
               "dimension 2\nunits si\natom_style sphere\natom_modify map array\nboundary f f p\nnewton off\n"
               "communicate single vel yes\nprocessors * 1 1\n"
               "region box block -0.001 0.041 -0.001 0.041 -0.001 0.001 units box\ncreate_box 2 box\n"
               "neighbor 0.0003 bin\nneigh_modify delay 0\n"
               // (warm no: cold searches, so that the rows are egg_batch_contacts' to the bit)
               "pair_style egg kn 1e6 kt 2.5e5 gamman 5e3 gammat 2.5e3 mu 0.5 warm no\n"
               "pair_coeff 1 1 0.0012 0.0008 0.6\npair_coeff 2 2 0.0010 0.0010 0\n"
               "fix integrate all nve/egg density 2500\nfix plane all enforce2d\n"
               "region inside block 0 0.04 0 0.04 -0.001 0.001 units box\n"
               "fix insert all insert/egg seed 5 region inside number 220 types 1 2 fractions 0.5 0.5 density 2500\n"
               "variable width equal f_right[5]-f_left[5]\nvariable height equal f_top[6]-f_bottom[6]\n"
               "variable area equal v_width*v_height\n"
               "fix left all wall/egg line 0 0 1 0 servo target_val 1e4 vel_max 0.05 kp 1 length v_height mu 0\n"
               "fix right all wall/egg line 0.04 0 -1 0 servo target_val 1e4 vel_max 0.05 kp 1 length v_height mu 0\n"
               "fix bottom all wall/egg line 0 0 0 1 servo target_val 1e4 vel_max 0.05 kp 1 length v_width mu 0\n"
               "fix top all wall/egg line 0 0.04 0 -1 servo target_val 1e4 vel_max 0.05 kp 1 length v_width mu 0\n"
               "compute rows all contact/egg/local\ncompute fabric all fabric/egg area v_area\n"
               "timestep 2e-5\nthermo 0\nrun 12000\n") +
           extra;
}

egg_host::FixWallEgg *wall(Instance &in, const char *id)
{
    return static_cast<egg_host::FixWallEgg *>(in.lmp->modify->fix[in.lmp->modify->find_fix(id)]);
}

Compute *compute(Instance &in, const char *id) { return in.lmp->modify->compute[in.lmp->modify->find_compute(id)]; }

// This step's rows of compute contact/egg/local, gathered to rank 0.
std::vector<double> local_rows(Instance &in)
{
    Compute *c = compute(in, "rows");
    c->compute_local();
    std::vector<double> mine;
    for (int r = 0; r < c->size_local_rows; r++) mine.insert(mine.end(), c->array_local[r], c->array_local[r] + 13);
    return gather_rows(in.lmp->world, mine);
}

void contacts()
{
    Instance in(MPI_COMM_WORLD);
    in.run(sample_scene(""));
    const std::vector<double> rows = local_rows(in);
    const auto all = eggs(in);
    double wall_line[4][4];  // the walls now: point and normal
    const char *ids[4] = {"left", "right", "bottom", "top"};
    const double normals[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (int w = 0; w < 4; w++) {
        egg_host::FixWallEgg *f = wall(in, ids[w]);
        wall_line[w][0] = f->compute_vector(4);
        wall_line[w][1] = f->compute_vector(5);
        wall_line[w][2] = normals[w][0];
        wall_line[w][3] = normals[w][1];
    }
    Compute *fabric = compute(in, "fabric");
    fabric->compute_vector();
    if (rank() != 0) return;
    egg_host::PairEgg *pair = egg_host::find_pair_egg(in.lmp, "lab_check");
    // the scene as the library sees it, eggs in ID order
    std::vector<int> ids_of;
    std::vector<egg_pose> poses;
    std::vector<int> shape_of;
    std::map<int, int> index;
    for (const auto &kv : all) {
        index[kv.first] = static_cast<int>(poses.size());
        ids_of.push_back(kv.first);
        poses.push_back(egg_pose{kv.second[1], kv.second[2], kv.second[3]});
        shape_of.push_back(static_cast<int>(kv.second[0]) - 1);
    }
    const int n = static_cast<int>(poses.size());
    int npairs = 0;
    egg_broad_phase(n, pair->shapes().data(), 2, shape_of.data(), poses.data(), 0.0, nullptr, 0, &npairs);
    std::vector<egg_pair> pairs(npairs);
    egg_broad_phase(n, pair->shapes().data(), 2, shape_of.data(), poses.data(), 0.0, pairs.data(), npairs, &npairs);
    std::vector<int> which(npairs);
    std::vector<egg_contact> out(npairs);
    int count = 0;
    egg_batch_contacts(n, pair->shapes().data(), 2, shape_of.data(), poses.data(), pairs.data(), npairs,
                       EGG_LEVEL_DEPTH, &pair->options(), 1, which.data(), out.data(), npairs, &count, nullptr);
    std::map<std::pair<int, int>, egg_contact> library;
    for (int k = 0; k < count; k++) library[{ids_of[pairs[which[k]].i], ids_of[pairs[which[k]].j]}] = out[k];
    int pair_rows = 0, pair_same = 0, wall_rows = 0, wall_same = 0;
    double sum[3] = {0, 0, 0};
    for (size_t r = 0; r + 13 <= rows.size(); r += 13) {
        const double *v = &rows[r];
        const int i = static_cast<int>(v[0]), j = static_cast<int>(v[1]);
        sum[0] += v[11] * v[9];
        sum[1] += v[12] * v[10];
        sum[2] += 0.5 * (v[11] * v[10] + v[12] * v[9]);
        if (j != 0) {
            pair_rows++;
            const auto it = library.find({i, j});
            if (it != library.end() && it->second.point[0] == v[2] && it->second.point[1] == v[3] &&
                it->second.normal[0] == v[4] && it->second.normal[1] == v[5] && it->second.overlap == v[6])
                pair_same++;
            continue;
        }
        wall_rows++;
        const int k = index[i];
        const egg_shape &s = pair->shape(shape_of[k] + 1);
        for (int w = 0; w < 4; w++) {
            egg_contact c;
            egg_wall_query(&s, &poses[k], wall_line[w], wall_line[w] + 2, &pair->options(), &c);
            if (c.touching && c.point[0] == v[2] && c.point[1] == v[3] && c.normal[0] == v[4] &&
                c.normal[1] == v[5] && c.overlap == v[6])
                wall_same++;
        }
    }
    char what[400];
    std::snprintf(what, sizeof what,
                  "contacts: %d egg-egg rows of compute contact/egg/local, %d equal to egg_batch_contacts (depth) on "
                  "the %d eggs' poses to the bit, of its %d contacts",
                  pair_rows, pair_same, n, count);
    check(pair_rows == count && pair_same == count && count > 300, what);
    std::snprintf(what, sizeof what, "contacts: %d wall rows, %d equal to egg_wall_query on the walls' lines to the bit",
                  wall_rows, wall_same);
    check(wall_rows > 40 && wall_same == wall_rows, what);
    const double area = (wall_line[1][0] - wall_line[0][0]) * (wall_line[3][1] - wall_line[2][1]);
    double worst = 0.0;
    for (int k = 0; k < 3; k++)
        worst = std::max(worst, std::fabs(fabric->vector[5 + k] + sum[k] / area) / std::fabs(fabric->vector[5]));
    std::snprintf(what, sizeof what,
                  "contacts: compute fabric/egg's stress equals -(1/A) sum l f of the rows to %.1e; %g contacts, "
                  "coordination %.3f, fabric trace %.6f",
                  worst, fabric->vector[0], fabric->vector[1], fabric->vector[2] + fabric->vector[3]);
    check(worst < 1e-12 && fabric->vector[0] == count && std::fabs(fabric->vector[2] + fabric->vector[3] - 1) < 1e-12,
          what);
}

// ---- walls ----

void walls()
{
    // a wall moved by an equal-style variable: y = y0 + sum of v dt, against
    // the integral of v = 0.05 cos(2 pi t / T)
    {
        Instance in(MPI_COMM_WORLD);
        in.run("dimension 2\nunits si\natom_style sphere\nboundary f f p\nnewton off\ncommunicate single vel yes\n"
               "region box block 0 0.05 0 0.05 -0.001 0.001 units box\ncreate_box 1 box\n"
               "pair_style egg kn 1e6 kt 2.5e5 gamman 5e3 gammat 2.5e3 mu 0.5\npair_coeff 1 1 0.001 0.0007 0.5\n"
               "create_atoms 1 single 0.025 0.025 0 units box\nfix integrate all nve/egg density 2500\n"
               "variable vy equal 0.05*cos(2*PI*time/0.01)\n"
               "fix lid all wall/egg line 0 0.045 0 -1 vel 0 v_vy\ntimestep 1e-6\nthermo 0\nrun 2500\n");
        egg_host::FixWallEgg *lid = wall(in, "lid");
        const double t = 2500 * 1e-6, expected = 0.045 + 0.05 * 0.01 / (2 * M_PI) * std::sin(2 * M_PI * t / 0.01);
        const double y = lid->compute_vector(5), v = lid->compute_vector(6);
        char what[300];
        std::snprintf(what, sizeof what,
                      "walls: a wall moved by v_vy = 0.05 cos(2 pi t/T) is at y = %.9f after a quarter period, "
                      "the integral says %.9f (Euler's error dt v/2 = 2.5e-8 allowed); normal velocity %.4f",
                      y, expected, v);
        if (rank() == 0) check(std::fabs(y - expected) < 5e-8 && std::fabs(y - 0.045) > 1e-5, what);
    }
    // a hopper of two segments whose outlet (1.2 mm) is narrower than any
    // egg: eggs poured into it under gravity rest on its faces and on the
    // outlet's two ends; none passes through a face
    {
        Instance in(MPI_COMM_WORLD);
        in.run("dimension 2\nunits si\natom_style sphere\natom_modify map array\nboundary f f p\nnewton off\n"
               "communicate single vel yes\nprocessors * 1 1\n"
               "region box block 0 0.04 0 0.05 -0.001 0.001 units box\ncreate_box 1 box\n"
               "neighbor 0.0003 bin\nneigh_modify delay 0\n"
               "pair_style egg kn 1e6 kt 2.5e5 gamman 5e3 gammat 2.5e3 mu 0.5\npair_coeff 1 1 0.0012 0.0008 0.6\n"
               "fix integrate all nve/egg density 2500\nfix plane all enforce2d\n"
               "region pour block 0.004 0.036 0.03 0.048 -0.001 0.001 units box\n"
               "fix insert all insert/egg seed 3 region pour number 60 types 1 density 2500\n"
               "fix hopper all wall/egg segment 0.0 0.03 0.0194 0.01 segment 0.0206 0.01 0.04 0.03\n"
               "fix gravity all gravity 9.81 vector 0 -1 0\ncompute rows all contact/egg/local\n"
               "timestep 2e-5\nthermo 0\nrun 15000\n");
        const std::vector<double> rows = local_rows(in);
        const auto all = eggs(in);
        if (rank() == 0) {
            int faces = 0, ends = 0, below = 0;
            for (size_t r = 0; r + 13 <= rows.size(); r += 13) {
                if (rows[r + 1] != 0) continue;
                // an end's contact has its point halfway between the end and the egg's nearest point
                const double px = rows[r + 2], py = rows[r + 3];
                const bool at_end = std::hypot(px - 0.0194, py - 0.01) < 2e-4 || std::hypot(px - 0.0206, py - 0.01) < 2e-4;
                (at_end ? ends : faces)++;
            }
            for (const auto &kv : all) {
                const double x = kv.second[1], y = kv.second[2];
                // below the face of its side (the faces: y = 0.03 - 0.02 (x / 0.0194) and mirrored)
                const double face = x < 0.02 ? 0.03 - 0.02 * x / 0.0194 : 0.01 + 0.02 * (x - 0.0206) / 0.0194;
                below += y < face && y > 0.0;
            }
            char what[300];
            std::snprintf(what, sizeof what,
                          "walls: a hopper of two segments holds %zu poured eggs: %d contacts on its faces, %d on "
                          "the outlet's ends, %d eggs through a face",
                          all.size(), faces, ends, below);
            check(all.size() == 60 && faces > 10 && ends >= 1 && below == 0, what);
        }
    }
    // the servo walls holding a static pack, sampled every 10 steps over the
    // last 1000 of 4000 more; the contacts' stress every 50
    Instance in(MPI_COMM_WORLD);
    in.run(sample_scene("run 3000\n"));
    const char *ids[4] = {"left", "right", "bottom", "top"};
    double held[4] = {0, 0, 0, 0}, walls_xy[2] = {0, 0}, contacts_xy[2] = {0, 0};
    int samples = 0, stress_samples = 0;
    for (int step = 0; step < 1000; step += 10) {
        in.run("run 10 pre no post no");
        for (int w = 0; w < 4; w++) held[w] += wall(in, ids[w])->compute_vector(3);
        samples++;
        if (step % 50 != 40) continue;
        const std::vector<double> rows = local_rows(in);
        double width = wall(in, "right")->compute_vector(4) - wall(in, "left")->compute_vector(4);
        double height = wall(in, "top")->compute_vector(5) - wall(in, "bottom")->compute_vector(5);
        double lf[2] = {0, 0};
        for (size_t r = 0; r + 13 <= rows.size(); r += 13) {
            lf[0] += rows[r + 11] * rows[r + 9];
            lf[1] += rows[r + 12] * rows[r + 10];
        }
        contacts_xy[0] -= lf[0] / (width * height);
        contacts_xy[1] -= lf[1] / (width * height);
        walls_xy[0] += 0.5 * (wall(in, "left")->compute_vector(3) + wall(in, "right")->compute_vector(3));
        walls_xy[1] += 0.5 * (wall(in, "bottom")->compute_vector(3) + wall(in, "top")->compute_vector(3));
        stress_samples++;
    }
    if (rank() != 0) return;
    char what[400];
    double worst = 0.0;
    for (int w = 0; w < 4; w++) worst = std::max(worst, std::fabs(held[w] / samples / 1e4 - 1.0));
    std::snprintf(what, sizeof what,
                  "walls: four servo walls hold 1e4 N/m on a static pack of 220 eggs: time averages over the last 1000 "
                  "steps %.1f %.1f %.1f %.1f N/m (within %.2f%%, 1%% allowed)",
                  held[0] / samples, held[1] / samples, held[2] / samples, held[3] / samples, 100 * worst);
    check(worst < 0.01, what);
    double theorem = 0.0;
    for (int d = 0; d < 2; d++) theorem = std::max(theorem, std::fabs(contacts_xy[d] / walls_xy[d] - 1.0));
    std::snprintf(what, sizeof what,
                  "walls: average stress theorem: -(1/A) sum l f over the contacts %.1f, %.1f N/m; the walls' %.1f, "
                  "%.1f N/m (xx, yy; within %.2f%%, 2%% allowed)",
                  contacts_xy[0] / stress_samples, contacts_xy[1] / stress_samples, walls_xy[0] / stress_samples,
                  walls_xy[1] / stress_samples, 100 * theorem);
    check(theorem < 0.02, what);
}

}  // namespace

int main(int argc, char **argv)
{
    start_checks(&argc, &argv);
    const std::string what = argc > 1 ? argv[1] : "";
    if (what == "insert") insert();
    else if (what == "contacts") contacts();
    else if (what == "walls") walls();
    else {
        if (rank() == 0) std::fprintf(stdout, "usage: lab_check insert|contacts|walls\n");
        failures = 1;
    }
    return finish_checks(failures);
}
