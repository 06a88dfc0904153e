// The egg styles of the LIGGGHTS host: pair_style egg (contacts between
// eggs), fix nve/egg (the integrator), fix wall/egg (flat walls) and the
// internal fix egg/history (tangential springs that travel with the atoms).
// The contact force itself is force_law.hpp, free of LIGGGHTS.
#ifndef EGG_STYLES_HPP
#define EGG_STYLES_HPP

#include <string>
#include <vector>

#include "eggcontact.h"
#include "fix.h"
#include "force_law.hpp"
#include "lmptype.h"
#include "pair.h"

namespace LAMMPS_NS {
class Error;
class FixPropertyAtom;
}

namespace egg_host {

using LAMMPS_NS::tagint;

// Adds the egg styles to an instance's style tables (before any input).
void register_styles(LAMMPS_NS::LAMMPS *lmp);

// Name of the per-atom angle (fix property/atom, created by pair_style egg):
// `set ... property/atom eggTheta VALUE` sets it, `dump ... f_eggTheta` writes it.
constexpr const char *kThetaName = "eggTheta";

class FixEggHistory;

class PairEgg : public LAMMPS_NS::Pair {
public:
    explicit PairEgg(LAMMPS_NS::LAMMPS *lmp);
    ~PairEgg() override;
    void compute(int eflag, int vflag) override;
    void settings(int narg, char **arg) override;
    void coeff(int narg, char **arg) override;
    void init_style() override;
    double init_one(int i, int j) override;

    // for fix nve/egg, fix wall/egg and the tests
    const egg_shape &shape(int type) const { return shapes_[type - 1]; }
    const egg_metrics &metrics(int type) const { return metrics_[type - 1]; }
    const ForceLaw &law() const { return law_; }
    const egg_options &options() const { return options_; }
    const FixEggHistory *history() const { return history_; }  // null without springs
    ContactDefinition definition() const { return definition_; }
    double *theta() const;  // per-atom angle, owned and ghost atoms

    // the last compute(): candidate pairs (local indices, the lower atom ID
    // first), and for each of its last_count() touching ones its index in
    // `pairs` and its contact
    const std::vector<egg_pair> &last_pairs() const { return pairs_; }
    int last_count() const { return ncontacts_; }
    const int *last_which() const { return which_.data(); }
    const egg_contact *last_contacts() const { return contacts_.data(); }
    const std::vector<egg_pose> &last_poses() const { return poses_; }
    const std::vector<int> &last_shape_of() const { return shape_of_; }
    const std::vector<egg_shape> &shapes() const { return shapes_; }
    // the last compute()'s egg-egg contacts of this rank (each pair counted on
    // the rank that owns its lower-ID atom) and its largest overlap relative
    // to the smaller half-width b of the two eggs
    int contact_count() const { return contact_count_; }
    double largest_overlap() const { return largest_overlap_; }

private:
    void allocate();
    void contacts();
    void find_theta();

    ForceLaw law_;
    egg_options options_;
    ContactDefinition definition_ = kDefaultContact;
    bool announced_ = false;  // the contact named in the log once
    std::vector<bool> has_shape_;     // by type
    std::vector<egg_shape> shapes_;    // by type - 1
    std::vector<egg_metrics> metrics_;
    LAMMPS_NS::FixPropertyAtom *theta_ = nullptr;
    FixEggHistory *history_ = nullptr;
    // scratch reused from step to step
    std::vector<egg_pose> poses_;
    std::vector<int> shape_of_;
    std::vector<egg_pair> pairs_;
    std::vector<int> which_;
    std::vector<egg_contact> contacts_;
    int ncontacts_ = 0;
    int contact_count_ = 0;
    double largest_overlap_ = 0.0;
};

// Error::one for the egg styles (one rank found the problem): LIGGGHTS'
// writes the line to that rank's screen unflushed, and not to the log, before
// MPI_Abort, so a screen that is a pipe or a file loses it.  This one
// flushes it to the screen (stderr on ranks without one) and to the log.
[[noreturn]] void stop_one(LAMMPS_NS::LAMMPS *lmp, const char *file, int line, const std::string &msg);

// What a number given to a style may be.
enum class NumberRange { kFinite, kNonNegative, kPositive };

// The one parser of the styles' numbers: the whole of `text` a finite
// number in `range`, else an error on every rank (they all read the same
// input) naming `what` (the style and its argument) and the text.
double parse_number(LAMMPS_NS::Error *error, const std::string &what, const char *text, NumberRange range);

// Finds pair_style egg (the shapes and the force law) or stops with an error
// naming the caller.
PairEgg *find_pair_egg(LAMMPS_NS::LAMMPS *lmp, const char *caller);

// Tangential springs of the egg-egg contacts, per owned atom and keyed by
// the partner's atom ID, so that they migrate with the atom between ranks.
// Both atoms of a pair hold the same spring (the pair is computed with the
// lower ID first), so no sign flips and no reverse communication are needed.
// An atom holds as many springs as it has contacts: its own run of a flat
// store (first_, count_), rebuilt each step from that step's contacts, and
// appended to by atoms that arrive from another rank.
class FixEggHistory : public LAMMPS_NS::Fix {
public:
    FixEggHistory(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg);
    ~FixEggHistory() override;
    int setmask() override { return 0; }
    void grow_arrays(int nmax) override;
    void copy_arrays(int i, int j, int delflag) override;
    void set_arrays(int i) override;
    int pack_exchange(int i, double *buf) override;
    int unpack_exchange(int nlocal, double *buf) override;
    double memory_usage() override;
    double compute_scalar() override;  // f_egg_history: the most springs one egg holds

    // the spring of owned atom i with the atom of ID partner (0, 0 if none)
    void find(int i, tagint partner, double shear[2]) const;
    // a step's new springs: begin, add every touching pair's, commit
    void begin(int nlocal);
    void add(int i, tagint partner, const double shear[2]);
    void commit(int nlocal);
    // the springs owned atom i holds
    int count(int i) const { return count_[i]; }

private:
    struct Spring {
        tagint partner;
        double shear[2];
    };
    struct Added {
        int i;
        Spring spring;
    };
    int *count_ = nullptr;  // springs of each atom
    int *first_ = nullptr;  // where its run starts in store_
    std::vector<Spring> store_;
    std::vector<Added> added_;  // this step's, in the order of the contacts
    int most(int nlocal) const;  // the springs of this rank's atom with the most
};

class FixNVEEgg : public LAMMPS_NS::Fix {
public:
    FixNVEEgg(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg);
    int setmask() override;
    void init() override;
    void initial_integrate(int vflag) override;
    void final_integrate() override;
    // f_ID[1]: egg-egg contacts, f_ID[2]: largest overlap / smaller b,
    // f_ID[3]: kinetic energy, translation and rotation (the group's)
    double compute_vector(int n) override;

private:
    void kick(int i);
    int extensive_[3] = {0, 0, 1};  // which of f_ID[1..3] are extensive
    double density_ = 0.0;  // > 0: masses set to density x area
    double dtv_ = 0.0, dtf_ = 0.0;
    PairEgg *pair_ = nullptr;
    std::vector<double> inertia_per_mass_;  // J / A by type - 1
};

class FixWallEgg : public LAMMPS_NS::Fix {
public:
    static constexpr int kMaxPlanes = 4;
    FixWallEgg(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg);
    ~FixWallEgg() override;
    int setmask() override;
    void init() override;
    void setup(int vflag) override;
    void post_force(int vflag) override;
    double compute_scalar() override;  // f_ID: the walls' spring energy
    void grow_arrays(int nmax) override;
    void copy_arrays(int i, int j, int delflag) override;
    void set_arrays(int i) override;
    int pack_exchange(int i, double *buf) override;
    int unpack_exchange(int nlocal, double *buf) override;

private:
    struct Plane {
        double origin[2];
        double normal[2];  // out of the solid, into the box
    };
    void behind(int i, int w) const;

    Plane planes_[kMaxPlanes];
    int nplanes_ = 0;
    double energy_ = 0.0;  // this rank's, at the last post_force
    PairEgg *pair_ = nullptr;
    double **shear_ = nullptr;  // 2 per plane
};

}  // namespace egg_host

#endif
