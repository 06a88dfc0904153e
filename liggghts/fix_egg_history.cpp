// fix egg/history: the tangential springs of pair_style egg, per owned atom,
// as many as its contacts.
#include <algorithm>

#include "atom.h"
#include "comm.h"
#include "egg_styles.hpp"
#include "error.h"
#include "memory.h"

#include <mpi.h>

using namespace LAMMPS_NS;

namespace egg_host {

namespace {
constexpr int kPerSpring = 3;  // exchanged doubles: partner ID, two shear components
}

FixEggHistory::FixEggHistory(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
{
    if (narg != 3) error->all(FLERR, "fix egg/history is made by pair_style egg and takes no arguments");
    create_attribute = 1;
    restart_peratom = 1;  // the springs are in the restart file: a run continues exactly
    scalar_flag = 1;
    global_freq = 1;
    extscalar = 0;
    grow_arrays(atom->nmax);
    atom->add_callback(0);
    atom->add_callback(1);
    for (int i = 0; i < atom->nlocal; i++) set_arrays(i);
}

int FixEggHistory::setmask() { return LAMMPS_NS::FixConst::PRE_EXCHANGE; }

FixEggHistory::~FixEggHistory()
{
    atom->delete_callback(id, 0);
    atom->delete_callback(id, 1);
    memory->destroy(count_);
    memory->destroy(first_);
}

void FixEggHistory::grow_arrays(int nmax)
{
    group();
    memory->grow(count_, nmax, "egg/history:count");
    memory->grow(first_, nmax, "egg/history:first");
    owners_known_ = false;  // (atoms are being added)
}

// (the run stays in the store: j takes i's)
void FixEggHistory::copy_arrays(int i, int j, int)
{
    group();
    count_[j] = count_[i];
    first_[j] = first_[i];
    owners_known_ = false;
}

void FixEggHistory::set_arrays(int i)
{
    group();
    count_[i] = 0;
    first_[i] = 0;
}

int FixEggHistory::pack_exchange(int i, double *buf)
{
    group();
    int m = 0;
    buf[m++] = count_[i];
    for (int k = first_[i]; k < first_[i] + count_[i]; k++) {
        buf[m++] = static_cast<double>(store_[k].partner);  // IDs are exact in a double
        buf[m++] = store_[k].shear[0];
        buf[m++] = store_[k].shear[1];
    }
    return m;
}

int FixEggHistory::unpack_exchange(int nlocal, double *buf)
{
    group();
    owners_known_ = false;
    int m = 0;
    count_[nlocal] = static_cast<int>(buf[m++]);
    first_[nlocal] = static_cast<int>(store_.size());
    for (int k = 0; k < count_[nlocal]; k++) {
        Spring s;
        s.partner = static_cast<tagint>(buf[m++]);
        s.shear[0] = buf[m++];
        s.shear[1] = buf[m++];
        store_.push_back(s);
    }
    return m;
}

// The restart file: an atom's springs as exchanged, after the count of
// doubles that LAMMPS' per-atom restart records lead with.
int FixEggHistory::pack_restart(int i, double *buf)
{
    const int n = pack_exchange(i, buf + 1);
    buf[0] = n + 1;
    return n + 1;
}

void FixEggHistory::unpack_restart(int nlocal, int nth) { unpack_exchange(nlocal, restart_record(lmp, nlocal, nth)); }

int FixEggHistory::size_restart(int i) { return 2 + kPerSpring * count(i); }

// The record size of every rank's atoms: LAMMPS writes rank 0's answer
// into the file as the room each atom's record gets when it is read (a
// rank's own most springs truncated the records of an atom elsewhere with
// more: host_restart_2 found it).
int FixEggHistory::maxsize_restart()
{
    group();
    int mine = most(atom->nlocal), all = 0;
    MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MAX, world);
    return 2 + kPerSpring * all;
}

double FixEggHistory::memory_usage()
{
    return static_cast<double>(atom->nmax) * 2 * sizeof(int) + static_cast<double>(store_.capacity()) * sizeof(Spring) +
           static_cast<double>(added_.capacity() + adding_.capacity()) * sizeof(Added) +
           static_cast<double>(owners_.capacity()) * sizeof(int);
}

void FixEggHistory::find(int i, tagint partner, double shear[2]) const
{
    group();
    shear[0] = shear[1] = 0.0;
    for (int k = first_[i]; k < first_[i] + count_[i]; k++)
        if (store_[k].partner == partner) {
            shear[0] = store_[k].shear[0];
            shear[1] = store_[k].shear[1];
            return;
        }
}

// The step's springs become the last step's; grouped when first asked for.
void FixEggHistory::commit(int nlocal, int count)
{
    added_.swap(adding_);
    nadded_ = count;
    added_nlocal_ = nlocal;
    grouped_ = false;
}

// The last step's springs grouped by atom (a counting sort, in the order
// added; count_ is the cursor of the second pass).  Where few atoms held
// springs at the last grouping (a gas), only the atoms that hold them are
// visited: the last grouping's, their counts made 0, and this one's, listed
// as counted.  Elsewhere (a pack), or after atoms moved in the arrays
// (sorted, exchanged, read from a restart file), every count is made 0 and
// every atom visited: listing the owners would cost more than the plain
// passes.  Atoms do not move in the arrays before this runs: every callback
// that moves them groups first.
void FixEggHistory::group() const
{
    if (grouped_) return;
    grouped_ = true;
    const int nlocal = added_nlocal_;
    const Added *const added = added_.data(), *const end = added + nadded_;
    if (owners_known_)
        for (int k = 0; k < nowners_; k++) count_[owners_[k]] = 0;
    else
        std::fill(count_, count_ + nlocal, 0);
    int at = 0, most = 0;
    owners_known_ = 4 * nowners_ < nlocal;
    if (owners_known_) {
        if (static_cast<int>(owners_.size()) < nadded_) owners_.resize(nadded_);
        int *const owners = owners_.data();
        nowners_ = 0;
        for (const Added *a = added; a < end; a++) {
            owners[nowners_] = a->i;
            nowners_ += count_[a->i]++ == 0;
        }
        for (int k = 0; k < nowners_; k++) {
            const int i = owners[k];
            first_[i] = at;
            at += count_[i];
            most = std::max(most, count_[i]);
            count_[i] = 0;
        }
    } else {
        for (const Added *a = added; a < end; a++) count_[a->i]++;
        nowners_ = 0;
        for (int i = 0; i < nlocal; i++) {
            first_[i] = at;
            at += count_[i];
            most = std::max(most, count_[i]);
            nowners_ += count_[i] > 0;
            count_[i] = 0;
        }
    }
    store_.resize(nadded_);
    for (const Added *a = added; a < end; a++) store_[first_[a->i] + count_[a->i]++] = a->spring;
    // room in the exchange buffer for the atom with the most springs
    // (LIGGGHTS' convention, as its shear history does)
    comm->maxexchange_fix = std::max(comm->maxexchange_fix, kPerSpring * most + 1);
}

int FixEggHistory::most(int nlocal) const
{
    int m = 0;
    for (int i = 0; i < nlocal; i++) m = std::max(m, count_[i]);
    return m;
}

double FixEggHistory::compute_scalar()
{
    group();
    double mine = most(atom->nlocal), all = 0.0;
    MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_MAX, world);
    return all;
}

}  // namespace egg_host
