// fix egg/history: the tangential springs of pair_style egg, per owned atom.
#include <cstring>

#include "atom.h"
#include "egg_styles.hpp"
#include "error.h"
#include "memory.h"

using namespace LAMMPS_NS;

namespace egg_host {

FixEggHistory::FixEggHistory(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
{
    if (narg != 3) error->all(FLERR, "fix egg/history is made by pair_style egg and takes no arguments");
    create_attribute = 1;
    grow_arrays(atom->nmax);
    atom->add_callback(0);
    for (int i = 0; i < atom->nlocal; i++) count_[i] = 0;
}

FixEggHistory::~FixEggHistory()
{
    atom->delete_callback(id, 0);
    memory->destroy(count_);
    memory->destroy(partner_);
    memory->destroy(shear_);
}

void FixEggHistory::grow_arrays(int nmax)
{
    memory->grow(count_, nmax, "egg/history:count");
    memory->grow(partner_, nmax, kMaxPartners, "egg/history:partner");
    memory->grow(shear_, nmax, 2 * kMaxPartners, "egg/history:shear");
}

void FixEggHistory::copy_arrays(int i, int j, int)
{
    count_[j] = count_[i];
    std::memcpy(partner_[j], partner_[i], sizeof(tagint) * count_[i]);
    std::memcpy(shear_[j], shear_[i], sizeof(double) * 2 * count_[i]);
}

void FixEggHistory::set_arrays(int i) { count_[i] = 0; }

int FixEggHistory::pack_exchange(int i, double *buf)
{
    int m = 0;
    buf[m++] = count_[i];
    for (int k = 0; k < count_[i]; k++) {
        buf[m++] = static_cast<double>(partner_[i][k]);  // IDs are exact in a double
        buf[m++] = shear_[i][2 * k];
        buf[m++] = shear_[i][2 * k + 1];
    }
    return m;
}

int FixEggHistory::unpack_exchange(int nlocal, double *buf)
{
    int m = 0;
    count_[nlocal] = static_cast<int>(buf[m++]);
    for (int k = 0; k < count_[nlocal]; k++) {
        partner_[nlocal][k] = static_cast<tagint>(buf[m++]);
        shear_[nlocal][2 * k] = buf[m++];
        shear_[nlocal][2 * k + 1] = buf[m++];
    }
    return m;
}

double FixEggHistory::memory_usage()
{
    return static_cast<double>(atom->nmax) * (sizeof(int) + kMaxPartners * (sizeof(tagint) + 2 * sizeof(double)));
}

void FixEggHistory::find(int i, tagint partner, double shear[2]) const
{
    shear[0] = shear[1] = 0.0;
    for (int k = 0; k < count_[i]; k++)
        if (partner_[i][k] == partner) {
            shear[0] = shear_[i][2 * k];
            shear[1] = shear_[i][2 * k + 1];
            return;
        }
}

void FixEggHistory::begin(int nlocal)
{
    next_count_.assign(nlocal, 0);
    next_partner_.resize(static_cast<size_t>(nlocal) * kMaxPartners);
    next_shear_.resize(static_cast<size_t>(nlocal) * 2 * kMaxPartners);
}

void FixEggHistory::add(int i, tagint partner, const double shear[2])
{
    int &n = next_count_[i];
    if (n == kMaxPartners) stop_one(lmp, FLERR, "pair_style egg: an egg touches more than 16 others at once");
    const size_t k = static_cast<size_t>(i) * kMaxPartners + n;
    next_partner_[k] = partner;
    next_shear_[2 * k] = shear[0];
    next_shear_[2 * k + 1] = shear[1];
    n++;
}

void FixEggHistory::commit(int nlocal)
{
    for (int i = 0; i < nlocal; i++) {
        count_[i] = next_count_[i];
        const size_t k = static_cast<size_t>(i) * kMaxPartners;
        std::memcpy(partner_[i], &next_partner_[k], sizeof(tagint) * count_[i]);
        std::memcpy(shear_[i], &next_shear_[2 * k], sizeof(double) * 2 * count_[i]);
    }
}

}  // namespace egg_host
