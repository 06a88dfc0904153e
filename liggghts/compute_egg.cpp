// The egg contacts as output, in the manner of LIGGGHTS' compute
// pair/gran/local and contact/atom: every contact of the last force
// computation (egg-egg from pair_style egg, egg-wall from each fix wall/egg).
//   compute ID group contact/egg/local    rows for dump local
//   compute ID group contact/egg/atom     the coordination number of each egg
//   compute ID group fabric/egg [area A]  contacts, mean coordination, fabric
//                                         tensor, average stress (global vector)
// A pair counts when both eggs are in the group, a wall contact when its egg is.
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "atom.h"
#include "domain.h"
#include "egg_styles.hpp"
#include "error.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <mpi.h>

using namespace LAMMPS_NS;

namespace egg_host {

std::vector<ContactRow> contact_rows(LAMMPS *lmp, int groupbit)
{
    std::vector<ContactRow> rows;
    PairEgg *pair = find_pair_egg(lmp, "the egg contact computes");
    const int nlocal = lmp->atom->nlocal;
    const int *mask = lmp->atom->mask;
    const tagint *tag = lmp->atom->tag;
    double **x = lmp->atom->x;
    const egg_contact *contacts = pair->last_contacts();
    const PairForce *forces = pair->last_forces();
    for (int k = 0; k < pair->last_count(); k++) {
        const egg_pair &p = pair->last_pairs()[pair->last_which()[k]];
        if (p.i >= nlocal || !(mask[p.i] & groupbit) || !(mask[p.j] & groupbit)) continue;
        const egg_contact &c = contacts[k];
        ContactRow r;
        r.i = tag[p.i];
        r.j = tag[p.j];
        std::memcpy(r.point, c.point, sizeof r.point);
        std::memcpy(r.normal, c.normal, sizeof r.normal);
        r.overlap = c.overlap;
        r.fn = forces[k].fn;
        r.f[0] = forces[k].f[0];
        r.f[1] = forces[k].f[1];
        r.ft = r.f[0] * -c.normal[1] + r.f[1] * c.normal[0];
        r.l[0] = x[p.j][0] - x[p.i][0];  // (a ghost's coordinates are its nearest image's)
        r.l[1] = x[p.j][1] - x[p.i][1];
        rows.push_back(r);
    }
    for (int m = 0; m < lmp->modify->nfix; m++) {
        if (std::strcmp(lmp->modify->fix[m]->style, "wall/egg") != 0) continue;
        const FixWallEgg *wall = static_cast<const FixWallEgg *>(lmp->modify->fix[m]);
        for (const WallContact &w : wall->last_contacts()) {
            if (w.i >= nlocal || !(mask[w.i] & groupbit)) continue;
            ContactRow r;
            r.i = tag[w.i];
            r.j = 0;
            std::memcpy(r.point, w.contact.point, sizeof r.point);
            std::memcpy(r.normal, w.contact.normal, sizeof r.normal);
            r.overlap = w.contact.overlap;
            r.fn = w.fn;
            r.ft = w.ft;
            r.f[0] = w.f[0];
            r.f[1] = w.f[1];
            r.l[0] = w.contact.point[0] - x[w.i][0];
            r.l[1] = w.contact.point[1] - x[w.i][1];
            rows.push_back(r);
        }
    }
    return rows;
}

namespace {

// The columns of compute contact/egg/local, in order.
constexpr int kColumns = 13;

}  // namespace

// ---- compute contact/egg/local ----

ComputeEggLocal::ComputeEggLocal(LAMMPS *lmp, int &iarg, int narg, char **arg) : Compute(lmp, iarg, narg, arg)
{
    if (iarg != narg) error->all(FLERR, "compute contact/egg/local takes no arguments");
    local_flag = 1;
    size_local_cols = kColumns;
}

ComputeEggLocal::~ComputeEggLocal() { memory->destroy(rows_); }

void ComputeEggLocal::compute_local()
{
    invoked_local = update->ntimestep;
    const std::vector<ContactRow> rows = contact_rows(lmp, groupbit);
    if (static_cast<int>(rows.size()) > capacity_) {
        capacity_ = static_cast<int>(rows.size());
        memory->destroy(rows_);
        memory->create(rows_, capacity_, kColumns, "contact/egg/local:rows");
    }
    for (size_t k = 0; k < rows.size(); k++) {
        const ContactRow &r = rows[k];
        const double v[kColumns] = {static_cast<double>(r.i), static_cast<double>(r.j), r.point[0], r.point[1],
                                    r.normal[0], r.normal[1], r.overlap, r.fn, r.ft, r.f[0], r.f[1], r.l[0], r.l[1]};
        std::memcpy(rows_[k], v, sizeof v);
    }
    size_local_rows = static_cast<int>(rows.size());
    array_local = rows_;
}

double ComputeEggLocal::memory_usage() { return static_cast<double>(capacity_) * kColumns * sizeof(double); }

// ---- compute contact/egg/atom ----

ComputeEggAtom::ComputeEggAtom(LAMMPS *lmp, int &iarg, int narg, char **arg) : Compute(lmp, iarg, narg, arg)
{
    if (iarg != narg) error->all(FLERR, "compute contact/egg/atom takes no arguments");
    peratom_flag = 1;
    size_peratom_cols = 0;
}

ComputeEggAtom::~ComputeEggAtom() { memory->destroy(count_); }

// Egg-egg contacts of each owned egg (both eggs of a pair are counted on the
// ranks that own them); walls are not counted.
void ComputeEggAtom::compute_peratom()
{
    invoked_peratom = update->ntimestep;
    if (atom->nmax > nmax_) {
        nmax_ = atom->nmax;
        memory->destroy(count_);
        memory->create(count_, nmax_, "contact/egg/atom:count");
        vector_atom = count_;
    }
    const int nlocal = atom->nlocal;
    const int *mask = atom->mask;
    for (int i = 0; i < nlocal; i++) count_[i] = 0.0;
    PairEgg *pair = find_pair_egg(lmp, "compute contact/egg/atom");
    for (int k = 0; k < pair->last_count(); k++) {
        const egg_pair &p = pair->last_pairs()[pair->last_which()[k]];
        if (!(mask[p.i] & groupbit) || !(mask[p.j] & groupbit)) continue;
        if (p.i < nlocal) count_[p.i] += 1.0;
        if (p.j < nlocal) count_[p.j] += 1.0;
    }
    vector_atom = count_;
}

double ComputeEggAtom::memory_usage() { return static_cast<double>(nmax_) * sizeof(double); }

// ---- compute fabric/egg ----

// compute ID group fabric/egg [area A|v_NAME]
ComputeEggFabric::ComputeEggFabric(LAMMPS *lmp, int &iarg, int narg, char **arg) : Compute(lmp, iarg, narg, arg)
{
    for (; iarg < narg; iarg += 2) {
        if (std::strcmp(arg[iarg], "area") == 0 && iarg + 1 < narg) {
            area_.parse(error, "compute fabric/egg: area", arg[iarg + 1], NumberRange::kPositive);
            has_area_ = true;
        } else {
            const std::string msg = std::string("compute fabric/egg: unknown keyword '") + arg[iarg] + "' (area A)";
            error->all(FLERR, msg.c_str());
        }
    }
    vector_flag = 1;
    size_vector = kSize;
    extvector = 0;
    vector = values_;
}

void ComputeEggFabric::init() { area_.init(lmp, "compute fabric/egg: area"); }

// [1] egg-egg contacts, [2] mean coordination number 2C/N, [3..5] fabric
// (1/C) sum n n (xx, yy, xy), [6..8] the average stress -(1/A) sum l f
// over egg-egg and egg-wall contacts (compressive positive: xx, yy, xy;
// the mean of l f and f l), A the area (the box's unless given).
void ComputeEggFabric::compute_vector()
{
    invoked_vector = update->ntimestep;
    const std::vector<ContactRow> rows = contact_rows(lmp, groupbit);
    double mine[8] = {0, 0, 0, 0, 0, 0, 0, 0};  // contacts, eggs, nn (3), lf (3)
    for (const ContactRow &r : rows) {
        if (r.j != 0) {
            mine[0] += 1.0;
            mine[2] += r.normal[0] * r.normal[0];
            mine[3] += r.normal[1] * r.normal[1];
            mine[4] += r.normal[0] * r.normal[1];
        }
        mine[5] += r.l[0] * r.f[0];
        mine[6] += r.l[1] * r.f[1];
        mine[7] += 0.5 * (r.l[0] * r.f[1] + r.l[1] * r.f[0]);
    }
    for (int i = 0; i < atom->nlocal; i++)
        if (atom->mask[i] & groupbit) mine[1] += 1.0;
    double all[8];
    MPI_Allreduce(mine, all, 8, MPI_DOUBLE, MPI_SUM, world);
    const double area = has_area_ ? area_.value(lmp) : domain->xprd * domain->yprd;
    const double c = all[0];
    values_[0] = c;
    values_[1] = all[1] > 0.0 ? 2.0 * c / all[1] : 0.0;
    for (int k = 0; k < 3; k++) values_[2 + k] = c > 0.0 ? all[2 + k] / c : 0.0;
    for (int k = 0; k < 3; k++) values_[5 + k] = -all[5 + k] / area;
}

}  // namespace egg_host
