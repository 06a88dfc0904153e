// The egg styles of the LIGGGHTS host: pair_style egg (contacts between
// eggs), fix nve/egg (the integrator), fix wall/egg (lines and segments,
// fixed, moving or servo-held), fix insert/egg (insertion in 2-D), the
// contact computes (contact/egg/local, contact/egg/atom, fabric/egg) and the
// internal fix egg/history (tangential springs that travel with the atoms).
// The contact force itself is force_law.hpp, free of LIGGGHTS.
#ifndef EGG_STYLES_HPP
#define EGG_STYLES_HPP

#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "compute.h"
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

using LAMMPS_NS::bigint;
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
    void write_restart(FILE *fp) override;
    void read_restart(FILE *fp, const int major, const int minor) override;
    void write_restart_settings(FILE *fp) override;
    void read_restart_settings(FILE *fp, const int major, const int minor) override;

    // for fix nve/egg, fix wall/egg and the tests
    const egg_shape &shape(int type) const { return shapes_[type - 1]; }
    const egg_metrics &metrics(int type) const { return metrics_[type - 1]; }
    const ForceLaw &law() const { return law_; }
    const egg_options &options() const { return options_; }
    const FixEggHistory *history() const { return history_; }  // null without springs
    ContactDefinition definition() const { return definition_; }
    double *theta() const;  // per-atom angle, owned and ghost atoms

    // the last compute(): candidate pairs (local indices, the lower atom ID
    // first; a neighbour its gap still proves apart is left out), and for
    // each of its last_count() touching ones its index in `pairs` and its
    // contact
    const std::vector<egg_pair> &last_pairs() const { return pairs_; }
    int last_count() const { return ncontacts_; }
    const int *last_which() const { return which_.data(); }
    const egg_contact *last_contacts() const { return contacts_.data(); }
    const PairForce *last_forces() const { return forces_.data(); }  // on the lower-ID atom, by contact
    const std::vector<egg_pose> &last_poses() const { return poses_; }
    const std::vector<int> &last_shape_of() const { return shape_of_; }
    const std::vector<egg_shape> &shapes() const { return shapes_; }
    // the last compute()'s egg-egg contacts of this rank (each pair counted on
    // the rank that owns its lower-ID atom) and its largest overlap relative
    // to the smaller half-width b of the two eggs
    int contact_count() const { return contact_count_; }
    // the last compute()'s neighbour-list entries, and those left out, proved
    // still apart by their gaps
    int neighbours() const { return neighbours_; }
    int skipped() const { return skipped_; }
    double largest_overlap() const { return largest_overlap_; }

private:
    void allocate();
    void set_shape(int lo, int hi, const egg_shape &s);  // the shape of types lo..hi
    void contacts();
    void find_theta();

    ForceLaw law_;
    egg_options options_;
    ContactDefinition definition_ = kDefaultContact;
    bool announced_ = false;  // the contact named in the log once
    bool skip_apart_ = true;  // gaps yes: neighbours proved still apart are left out
    bool warm_ = true;        // warm yes (with gaps yes): each neighbour's depth search starts at its hint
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
    std::vector<PairForce> forces_;
    // Gaps (docs/definitions.md, "Gaps"): path_[i] bounds how far any point
    // of egg i has moved since the gaps were last dropped (the sum of its
    // steps' |dc| + rbound |dtheta|, |dc| bounded above by the octagon
    // norm), and expiry_[e], per neighbour-list
    // entry, is the gap egg_batch_contacts_gaps proved plus the two eggs'
    // paths then: while path_i + path_j stays below it, the pair has moved
    // less than its gap and is still apart (0: no gap, never skipped).
    std::vector<double> path_;    // by local and ghost atom
    std::vector<double> expiry_;  // by neighbour-list entry
    // and its hint (egg_batch_contacts_hinted): the state that last proved
    // it apart (meaningful while expiry_ > 0), or with warm its last answer
    std::vector<double> hint_;    // EGG_HINT_DOUBLES by neighbour-list entry
    std::vector<double> hints_;   // EGG_HINT_DOUBLES by candidate pair
    int path_steps_ = 0;          // steps since the paths were last zeroed
    struct Entry {
        int e, i, j;  // a candidate's neighbour-list entry and atoms, in the list's order
    };
    std::vector<Entry> entry_;   // by candidate, then by candidate pair
    std::vector<Entry> list_;    // by neighbour-list entry, made afresh with the gaps (one loop over
                                 // the entries: a loop per atom mispredicts its every end)
    std::vector<double> gaps_;   // by candidate pair
    // the tangential springs by neighbour-list entry too (the history's store
    // is by atom and partner ID, for the atoms' migration and restarts): an
    // entry's spring counts where spring_made_ is the last step's number;
    // after the list is rebuilt they are read from the store, once
    std::vector<double> spring_;         // 2 by neighbour-list entry
    std::vector<long long> spring_made_;  // the step (of steps_) that made it
    long long steps_ = 0;                // steps of the runs so far
    bool springs_from_store_ = true;
    int neighbours_ = 0, skipped_ = 0;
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

// The nth fix's record of atom i in LAMMPS' per-atom restart data (past the
// count of doubles each record leads with), for unpack_restart.
double *restart_record(LAMMPS_NS::LAMMPS *lmp, int i, int nth);

// Finds pair_style egg (the shapes and the force law) or stops with an error
// naming the caller.
PairEgg *find_pair_egg(LAMMPS_NS::LAMMPS *lmp, const char *caller);

// The contiguous n x 3 block behind one of LAMMPS' per-atom arrays (x, v,
// f, omega, torque: memory->create makes each one block, row i at 3 i);
// null for a rank without atoms, whose array may have no rows.
inline double *atom_block(double **a, int n) { return n > 0 ? a[0] : nullptr; }

// Tangential springs of the egg-egg contacts, per owned atom and keyed by
// the partner's atom ID, so that they migrate with the atom between ranks.
// Both atoms of a pair hold the same spring (the pair is computed with the
// lower ID first), so no sign flips and no reverse communication are needed.
// Each step's springs are added as its contacts are made (pair_style egg
// keeps them by neighbour-list entry too, and reads them from here only
// after the list is rebuilt); they are grouped by atom when first asked
// for (find, exchange, restart, sorting): an atom's own run of a flat store
// (first_, count_), appended to by atoms that arrive from another rank.
class FixEggHistory : public LAMMPS_NS::Fix {
public:
    FixEggHistory(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg);
    ~FixEggHistory() override;
    int setmask() override;
    // grouped before atoms migrate (the exchange buffer's room for the atom
    // with the most springs is set then) and after a run
    void setup_pre_exchange() override { group(); }
    void pre_exchange() override { group(); }
    void post_run() override { group(); }
    void grow_arrays(int nmax) override;
    void copy_arrays(int i, int j, int delflag) override;
    void set_arrays(int i) override;
    int pack_exchange(int i, double *buf) override;
    int unpack_exchange(int nlocal, double *buf) override;
    int pack_restart(int i, double *buf) override;
    void unpack_restart(int nlocal, int nth) override;
    int size_restart(int i) override;
    int maxsize_restart() override;
    double memory_usage() override;
    double compute_scalar() override;  // f_egg_history: the most springs one egg holds

    // the spring of owned atom i with the atom of ID partner (0, 0 if none)
    void find(int i, tagint partner, double shear[2]) const;
    // a step's new springs: room for n from begin, every touching pair's
    // written there (by the caller's own count: a member's would chain the
    // writes through memory), then commit with the count
    struct Spring {
        tagint partner;
        double shear[2];
    };
    struct Added {
        int i;  // the owned atom that holds it
        Spring spring;
    };
    Added *begin(int n)
    {
        if (static_cast<int>(adding_.size()) < n) adding_.resize(n);
        return adding_.data();
    }
    void commit(int nlocal, int count);
    // the springs owned atom i holds
    int count(int i) const
    {
        group();
        return count_[i];
    }

private:
    std::vector<Added> adding_;  // this step's, in the order of the contacts
    std::vector<Added> added_;   // the last step's, the first nadded_
    int nadded_ = 0;
    int added_nlocal_ = 0;       // its owned atoms
    // added_ grouped by atom, when asked for: a cache of it (mutable)
    mutable bool grouped_ = true;  // count_, first_ and store_ hold added_'s springs
    int *count_ = nullptr;         // springs of each atom
    int *first_ = nullptr;         // where its run starts in store_
    mutable std::vector<Spring> store_;
    mutable std::vector<int> owners_;    // the atoms holding springs, the first nowners_, as the last grouping left them
    mutable int nowners_ = 0;            // how many atoms hold springs
    mutable bool owners_known_ = false;  // owners_ lists them (false once atoms moved in the arrays since)
    void group() const;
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
    int extensive_[3] = {0, 0, 1};  // which of f_ID[1..3] are extensive
    double density_ = 0.0;  // > 0: masses set to density x area
    double dtv_ = 0.0, dtf_ = 0.0;
    PairEgg *pair_ = nullptr;
    std::vector<double> inertia_per_mass_;  // J / A by type - 1
    std::vector<double> mass_per_inertia_;  // A / J by type - 1 (the kicks multiply)
};

// A number of an input line or an equal-style variable (v_NAME), read when used.
struct InputValue {
    double number = 0.0;
    std::string variable;  // empty: the number
    int index = -1;        // the variable's, found at init
    void parse(LAMMPS_NS::Error *error, const std::string &what, const char *text, NumberRange range);
    void init(LAMMPS_NS::LAMMPS *lmp, const std::string &what);
    double value(LAMMPS_NS::LAMMPS *lmp) const;
};

// One contact of a wall with an egg, as the last post_force found it.
struct WallContact {
    int i;                 // the egg (local index)
    egg_contact contact;   // from the egg towards the wall
    double f[2];           // force on the egg
    double fn, ft;         // normal (repulsive positive) and tangential force on the egg
};

class FixWallEgg : public LAMMPS_NS::Fix {
public:
    static constexpr int kMaxWalls = 8;
    FixWallEgg(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg);
    ~FixWallEgg() override;
    int setmask() override;
    void init() override;
    void setup(int vflag) override;
    void initial_integrate(int vflag) override;
    void post_force(int vflag) override;
    int modify_param(int narg, char **arg) override;
    double compute_scalar() override;  // f_ID: the walls' spring energy
    double compute_vector(int n) override;  // f_ID[1..7]: force, stress, position, velocity
    void grow_arrays(int nmax) override;
    void copy_arrays(int i, int j, int delflag) override;
    void set_arrays(int i) override;
    int pack_exchange(int i, double *buf) override;
    int unpack_exchange(int nlocal, double *buf) override;
    void write_restart(FILE *fp) override;
    void restart(char *buf) override;
    int pack_restart(int i, double *buf) override;
    void unpack_restart(int nlocal, int nth) override;
    int size_restart(int) override { return 2 * kMaxWalls + 1; }
    int maxsize_restart() override { return 2 * kMaxWalls + 1; }

    // this rank's contacts at the last post_force (for compute contact/egg/local)
    const std::vector<WallContact> &last_contacts() const { return contacts_; }

private:
    enum class Kind { kLine, kSegment };
    struct Wall {
        Kind kind;
        double p[2];  // a point of the line / the first end, as given
        double q[2];  // the line's normal (out of the solid) / the second end
        std::string name;  // for messages
    };
    struct Servo {
        bool on = false;
        InputValue target;  // force per unit length, compressive positive
        double vel_max = 0.0, kp = 0.0, ki = 0.0, kd = 0.0;
    };
    void parse_servo(int narg, char **arg, int *iarg);
    void behind(int i, const Wall &w) const;
    void normal_of(const Wall &w, double n[2]) const;  // the servo's axis: a line's normal, a segment's left
    double length();  // for the stress: `length`, or a single segment's own
    double normal_force() const;  // of the eggs on the first wall, compressive positive (force_all_)
    void reduce_force();  // force_all_ from every rank's force_mine_, once per force
    void servo_velocity();

    Wall walls_[kMaxWalls];
    int nwalls_ = 0;
    InputValue vel_[2];       // set velocity (vel VX VY)
    bool moving_ = false;
    Servo servo_;
    bool servo_paused_ = false;  // fix_modify: moving at a set velocity or stopped instead
    InputValue length_;
    bool has_length_ = false;
    double mu_ = 0.0;  // the walls' friction coefficient (pair_style egg's unless given)
    bool has_mu_ = false;
    // the walls' motion: displacement from the given positions and velocity
    double shift_[2] = {0.0, 0.0};
    double v_[2] = {0.0, 0.0};
    // the servo's state: integral of the error, last normal force
    double error_sum_ = 0.0, last_force_ = 0.0;
    bool have_last_force_ = false;
    // the force the eggs put on the walls: this rank's and all ranks' (at the last reduce)
    double force_mine_[2] = {0.0, 0.0}, force_all_[2] = {0.0, 0.0};
    bigint reduced_at_ = -1;
    double energy_ = 0.0;  // this rank's, at the last post_force
    PairEgg *pair_ = nullptr;
    double **shear_ = nullptr;  // 2 per wall
    std::vector<WallContact> contacts_;
};

class FixInsertEgg : public LAMMPS_NS::Fix {
public:
    FixInsertEgg(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg);
    int setmask() override;
    void init() override;
    void pre_exchange() override;
    double compute_scalar() override;  // f_ID: the eggs inserted so far
    void write_restart(FILE *fp) override;
    void restart(char *buf) override;

private:
    void insert();
    void create(int type, tagint tag, const egg_pose &q, const egg_shape &s);
    double uniform();  // in [0, 1), 53 random bits
    unsigned long long seed_ = 0;
    std::string region_;
    int iregion_ = -1;
    int number_ = 0, every_ = 0, max_attempts_ = 1000;
    std::vector<double> types_, fractions_;
    double density_ = 0.0, vel_[2] = {0.0, 0.0};
    std::mt19937_64 random_;
    bigint inserted_ = 0;
    PairEgg *pair_ = nullptr;
};

// One contact of the last force computation, as the computes give it: i the
// egg of the lower atom ID (an egg-egg pair belongs to the rank that owns
// i), j the partner's atom ID or 0 for a wall; normal from i towards j (or
// the wall), f the force on i, fn its normal part (repulsive positive), ft
// its part along the normal turned +90 degrees; l from i's mass centre to
// j's (for a wall, to the contact point), so that the average stress is
// -(1/A) sum l f.
struct ContactRow {
    tagint i, j;
    double point[2], normal[2], overlap, fn, ft, f[2], l[2];
};

// This rank's contacts of the last force computation (pairs with both eggs
// in the group, wall contacts of eggs in it), pairs first.
std::vector<ContactRow> contact_rows(LAMMPS_NS::LAMMPS *lmp, int groupbit);

class ComputeEggLocal : public LAMMPS_NS::Compute {
public:
    ComputeEggLocal(LAMMPS_NS::LAMMPS *lmp, int &iarg, int narg, char **arg);
    ~ComputeEggLocal() override;
    void init() override {}
    void compute_local() override;
    double memory_usage() override;

private:
    double **rows_ = nullptr;
    int capacity_ = 0;
};

class ComputeEggAtom : public LAMMPS_NS::Compute {
public:
    ComputeEggAtom(LAMMPS_NS::LAMMPS *lmp, int &iarg, int narg, char **arg);
    ~ComputeEggAtom() override;
    void init() override {}
    void compute_peratom() override;
    double memory_usage() override;

private:
    double *count_ = nullptr;
    int nmax_ = 0;
};

class ComputeEggFabric : public LAMMPS_NS::Compute {
public:
    static constexpr int kSize = 8;
    ComputeEggFabric(LAMMPS_NS::LAMMPS *lmp, int &iarg, int narg, char **arg);
    void init() override;
    void compute_vector() override;

private:
    InputValue area_;
    bool has_area_ = false;
    double values_[kSize] = {0, 0, 0, 0, 0, 0, 0, 0};
};

}  // namespace egg_host

#endif
