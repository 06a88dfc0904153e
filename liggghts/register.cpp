// Adds the egg styles to an instance of LIGGGHTS.  LIGGGHTS 3.8 has no plugin
// loader; its pair table is public, its fix and compute tables private.  They are
// reached through a pointer to member named in an explicit instantiation,
// which the language allows for private members (C++17 [temp.explicit]/12),
// so no header is edited or redefined.
#include <map>
#include <string>

#include "egg_styles.hpp"
#include "force.h"
#include "lammps.h"
#include "compute.h"
#include "modify.h"

using namespace LAMMPS_NS;

namespace egg_host {

namespace {

typedef Fix *(*FixFactory)(LAMMPS *, int, char **);
typedef std::map<std::string, FixFactory> FixTable;

FixTable *Modify::*fix_table();
template <FixTable *Modify::*Member>
struct FixTableKey {
    friend FixTable *Modify::*fix_table() { return Member; }
};
template struct FixTableKey<&Modify::fix_map>;

typedef Compute *(*ComputeFactory)(LAMMPS *, int, int, char **);
typedef std::map<std::string, ComputeFactory> ComputeTable;

ComputeTable *Modify::*compute_table();
template <ComputeTable *Modify::*Member>
struct ComputeTableKey {
    friend ComputeTable *Modify::*compute_table() { return Member; }
};
template struct ComputeTableKey<&Modify::compute_map>;

Pair *make_pair_egg(LAMMPS *lmp) { return new PairEgg(lmp); }

template <class F>
Fix *make_fix(LAMMPS *lmp, int narg, char **arg)
{
    return new F(lmp, narg, arg);
}

template <class C>
Compute *make_compute(LAMMPS *lmp, int iarg, int narg, char **arg)
{
    return new C(lmp, iarg, narg, arg);
}

}  // namespace

void register_styles(LAMMPS *lmp)
{
    (*lmp->force->pair_map)["egg"] = &make_pair_egg;
    FixTable &fixes = *(lmp->modify->*fix_table());
    fixes["nve/egg"] = &make_fix<FixNVEEgg>;
    fixes["wall/egg"] = &make_fix<FixWallEgg>;
    fixes["egg/history"] = &make_fix<FixEggHistory>;
    fixes["insert/egg"] = &make_fix<FixInsertEgg>;
    ComputeTable &computes = *(lmp->modify->*compute_table());
    computes["contact/egg/local"] = &make_compute<ComputeEggLocal>;
    computes["contact/egg/atom"] = &make_compute<ComputeEggAtom>;
    computes["fabric/egg"] = &make_compute<ComputeEggFabric>;
}

}  // namespace egg_host
