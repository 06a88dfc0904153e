// Adds the egg styles to an instance of LIGGGHTS.  LIGGGHTS 3.8 has no plugin
// loader; its pair table is public, its fix table private.  The fix table is
// reached through a pointer to member named in an explicit instantiation,
// which the language allows for private members (C++17 [temp.explicit]/12),
// so no header is edited or redefined.
#include <map>
#include <string>

#include "egg_styles.hpp"
#include "force.h"
#include "lammps.h"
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

Pair *make_pair_egg(LAMMPS *lmp) { return new PairEgg(lmp); }

template <class F>
Fix *make_fix(LAMMPS *lmp, int narg, char **arg)
{
    return new F(lmp, narg, arg);
}

}  // namespace

void register_styles(LAMMPS *lmp)
{
    (*lmp->force->pair_map)["egg"] = &make_pair_egg;
    FixTable &fixes = *(lmp->modify->*fix_table());
    fixes["nve/egg"] = &make_fix<FixNVEEgg>;
    fixes["wall/egg"] = &make_fix<FixWallEgg>;
    fixes["egg/history"] = &make_fix<FixEggHistory>;
}

}  // namespace egg_host
