// pair_style egg: contacts between eggs on LIGGGHTS' neighbour list, through
// egg_batch_contacts, and the force law of force_law.hpp.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <string>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "egg_styles.hpp"
#include "error.h"
#include "fix_property_atom.h"
#include "lammps.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "update.h"

#include <mpi.h>

using namespace LAMMPS_NS;

namespace egg_host {

double parse_number(Error *error, const std::string &what, const char *text, NumberRange range)
{
    char *end = nullptr;
    const double v = std::strtod(text, &end);
    const bool number = end != text && *end == '\0' && std::isfinite(v);
    const bool in_range = range == NumberRange::kFinite || (range == NumberRange::kNonNegative ? v >= 0.0 : v > 0.0);
    if (!number || !in_range) {
        const char *kind = range == NumberRange::kFinite      ? "a number"
                         : range == NumberRange::kNonNegative ? "a non-negative number"
                                                              : "a positive number";
        const std::string msg = what + " must be " + kind + ", not '" + text + "'";
        error->all(FLERR, msg.c_str());
    }
    return v;
}

PairEgg::PairEgg(LAMMPS *lmp) : Pair(lmp)
{
    single_enable = 0;
    no_virial_fdotr_compute = 1;
    // restart files hold the force law, the options and the shapes (the
    // angles and springs are the fixes'): a run continues exactly
    restartinfo = 1;
    egg_options_default(&options_);
}

PairEgg::~PairEgg()
{
    if (allocated) {
        memory->destroy(setflag);
        memory->destroy(cutsq);
    }
}

void PairEgg::allocate()
{
    allocated = 1;
    const int n = atom->ntypes;
    memory->create(setflag, n + 1, n + 1, "pair:setflag");
    memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
    // LIGGGHTS' own check of the coefficients would only say "All pair coeffs
    // are not set": every type pair is marked set, and init_style names the
    // type that has no shape
    for (int i = 0; i <= n; i++)
        for (int j = 0; j <= n; j++) setflag[i][j] = 1;
    has_shape_.assign(n + 1, false);
    shapes_.assign(n, egg_shape());
    metrics_.assign(n, egg_metrics());
}

// pair_style egg kn K kt K gamman G gammat G mu M [contact gp|depth]
//            [tangential history|off] [tol T] [max_iter N] [gaps yes|no] [warm yes|no]
void PairEgg::settings(int narg, char **arg)
{
    const char *style = "pair_style egg";
    // a pair_style line again starts from the defaults
    definition_ = kDefaultContact;
    law_.tangential = true;
    skip_apart_ = true;
    warm_ = true;
    egg_options_default(&options_);
    announced_ = false;
    bool have[5] = {false, false, false, false, false};
    const char *names[5] = {"kn", "kt", "gamman", "gammat", "mu"};
    double *values[5] = {&law_.kn, &law_.kt, &law_.gamman, &law_.gammat, &law_.mu};
    for (int iarg = 0; iarg < narg; iarg += 2) {
        const char *key = arg[iarg];
        if (iarg + 1 >= narg) {
            const std::string msg = std::string(style) + ": keyword '" + key + "' needs a value";
            error->all(FLERR, msg.c_str());
        }
        const char *value = arg[iarg + 1];
        bool known = false;
        for (int k = 0; k < 5; k++)
            if (std::strcmp(key, names[k]) == 0) {
                *values[k] = parse_number(error, std::string(style) + ": " + key, value,
                                          k != 0 ? NumberRange::kNonNegative : NumberRange::kPositive);
                have[k] = known = true;
            }
        if (known) continue;
        if (std::strcmp(key, "contact") == 0) {
            if (std::strcmp(value, "gp") == 0) definition_ = ContactDefinition::GP;
            else if (std::strcmp(value, "depth") == 0) definition_ = ContactDefinition::DEPTH;
            else error->all(FLERR, "pair_style egg: contact must be gp or depth");
        } else if (std::strcmp(key, "tangential") == 0) {
            if (std::strcmp(value, "history") == 0) law_.tangential = true;
            else if (std::strcmp(value, "off") == 0) law_.tangential = false;
            else error->all(FLERR, "pair_style egg: tangential must be history or off");
        } else if (std::strcmp(key, "gaps") == 0) {
            if (std::strcmp(value, "yes") == 0) skip_apart_ = true;
            else if (std::strcmp(value, "no") == 0) skip_apart_ = false;
            else error->all(FLERR, "pair_style egg: gaps must be yes or no");
        } else if (std::strcmp(key, "warm") == 0) {
            if (std::strcmp(value, "yes") == 0) warm_ = true;
            else if (std::strcmp(value, "no") == 0) warm_ = false;
            else error->all(FLERR, "pair_style egg: warm must be yes or no");
        } else if (std::strcmp(key, "tol") == 0) {
            options_.tol = parse_number(error, std::string(style) + ": tol", value, NumberRange::kPositive);
        } else if (std::strcmp(key, "max_iter") == 0) {
            const double n = parse_number(error, std::string(style) + ": max_iter", value, NumberRange::kPositive);
            if (n < 1 || n > EGG_MAX_ITER_LIMIT || n != std::floor(n)) {
                const std::string msg = std::string(style) + ": max_iter must be a whole number from 1 to " +
                                        std::to_string(EGG_MAX_ITER_LIMIT);
                error->all(FLERR, msg.c_str());
            }
            options_.max_iter = static_cast<int>(n);
        } else {
            const std::string msg = std::string(style) + ": unknown keyword '" + key +
                                    "' (kn kt gamman gammat mu contact tangential tol max_iter gaps)";
            error->all(FLERR, msg.c_str());
        }
    }
    for (int k = 0; k < 5; k++)
        if (!have[k]) {
            const std::string msg = std::string(style) + ": keyword " + names[k] + " is missing";
            error->all(FLERR, msg.c_str());
        }
    find_theta();
}

// The per-atom angle: one fix property/atom, made here unless the input made it.
void PairEgg::find_theta()
{
    theta_ = static_cast<FixPropertyAtom *>(
        modify->find_fix_property(kThetaName, "property/atom", "scalar", 0, 0, "pair_style egg", false));
    if (theta_) return;
    const char *args[] = {kThetaName, "all", "property/atom", kThetaName, "scalar", "yes", "yes", "no", "0.0"};
    theta_ = modify->add_fix_property_atom(9, const_cast<char **>(args), "pair_style egg");
}

double *PairEgg::theta() const { return theta_->vector_atom; }

// pair_coeff I I a b K: the shape of atom type I (a shape belongs to a type,
// so I and J name the same types).
void PairEgg::coeff(int narg, char **arg)
{
    if (narg != 5) error->all(FLERR, "pair_coeff for pair_style egg: give pair_coeff I I a b K");
    if (!allocated) allocate();
    int ilo, ihi, jlo, jhi;
    force->bounds(arg[0], atom->ntypes, ilo, ihi);
    force->bounds(arg[1], atom->ntypes, jlo, jhi);
    if (ilo != jlo || ihi != jhi)
        error->all(FLERR, "pair_coeff for pair_style egg: a shape belongs to atom types, "
                          "give the same types twice (pair_coeff I I a b K)");
    // (any number here: egg_shape_init's refusal below names the bound)
    double v[3];
    const char *names[3] = {"a", "b", "K"};
    for (int k = 0; k < 3; k++)
        v[k] = parse_number(error, std::string("pair_coeff for pair_style egg: ") + names[k], arg[2 + k],
                            NumberRange::kFinite);
    egg_shape s;
    const int status = egg_shape_init(&s, v[0], v[1], v[2]);
    if (status != EGG_OK) {
        const double aspect = v[0] > v[1] ? v[0] / v[1] : v[1] / v[0];
        const char *why = !(v[0] > 0.0) ? "a must be positive"
                        : !(v[1] > 0.0) ? "b must be positive"
                        : !(v[2] >= 0.0 && v[2] < 1.0) ? "K must be in [0, 1)"
                        : !(v[2] <= EGG_MAX_K) ? "K must be at most 1 - 1e-9 (EGG_MAX_K)"
                        : !(aspect <= EGG_MAX_ASPECT) ? "a/b and b/a must be at most 1e4 (EGG_MAX_ASPECT)"
                                                        : egg_strerror(status);
        const std::string msg = std::string("pair_coeff for pair_style egg: a = ") + arg[2] + ", b = " + arg[3] +
                                ", K = " + arg[4] + ": " + why;
        error->all(FLERR, msg.c_str());
    }
    set_shape(ilo, ihi, s);
}

void PairEgg::set_shape(int lo, int hi, const egg_shape &s)
{
    egg_metrics m;
    egg_shape_metrics(&s, &m);
    for (int i = lo; i <= hi; i++) {
        shapes_[i - 1] = s;
        metrics_[i - 1] = m;
        has_shape_[i] = true;
    }
}

void PairEgg::init_style()
{
    if (domain->dimension != 2) error->all(FLERR, "pair_style egg is 2-D only: the input needs dimension 2");
    if (!atom->sphere_flag)
        error->all(FLERR, "pair_style egg needs atom_style sphere (omega, torque and per-atom mass)");
    if (!atom->rmass_flag) error->all(FLERR, "pair_style egg needs per-atom masses (atom_style sphere)");
    if (force->newton_pair)
        error->all(FLERR, "pair_style egg needs newton off (each rank computes the pairs it owns an atom of)");
    if (!comm->ghost_velocity)
        error->all(FLERR, "pair_style egg needs the velocities of ghost atoms: communicate single vel yes");
    for (int i = 1; i <= atom->ntypes; i++)
        if (!has_shape_[i]) {
            const std::string msg = "pair_style egg: atom type " + std::to_string(i) +
                                    " has no shape (pair_coeff " + std::to_string(i) + " " +
                                    std::to_string(i) + " a b K)";
            error->all(FLERR, msg.c_str());
        }
    find_theta();
    // the springs' store: one, made on the first run
    history_ = nullptr;
    for (int i = 0; i < modify->nfix; i++)
        if (std::strcmp(modify->fix[i]->style, "egg/history") == 0)
            history_ = static_cast<FixEggHistory *>(modify->fix[i]);
    if (!history_ && law_.tangential) {
        const char *args[] = {"egg_history", "all", "egg/history"};
        modify->add_fix(3, const_cast<char **>(args), nullptr);
        history_ = static_cast<FixEggHistory *>(modify->fix[modify->nfix - 1]);
    }
    neighbor->request(this);
    if (!announced_ && comm->me == 0) {
        const char *what = definition_ == ContactDefinition::DEPTH
                               ? "pair_style egg: contact depth (the common normal, egg_penetration_query; "
                                 "elastic collisions keep their energy)\n"
                               : "pair_style egg: contact gp (the paper's GP contact, egg_contact_query; its force "
                                 "does work over a collision: README, \"Which contact to use\")\n";
        if (screen) std::fputs(what, screen);
        if (logfile) std::fputs(what, logfile);
    }
    announced_ = true;
}

// The neighbour cutoff of a type pair: the bounding circles about the mass
// centres (atom positions are mass centres) just touch.
double PairEgg::init_one(int i, int j)
{
    if (!has_shape_[i] || !has_shape_[j]) {
        const int t = has_shape_[i] ? j : i;
        const std::string msg = "pair_style egg: atom type " + std::to_string(t) + " has no shape (pair_coeff " +
                                std::to_string(t) + " " + std::to_string(t) + " a b K)";
        error->all(FLERR, msg.c_str());
    }
    return shapes_[i - 1].rcheck + shapes_[j - 1].rcheck;
}

namespace {
// The paths are summed step by step in doubles: over at most kPathSteps
// steps their rounding stays below 4 (kPathSteps + 4) 2^-53 < 1e-12 of
// them, so a skip test that first scales them up by kPathUp cannot round a
// pair that has moved by its gap into one still apart (the gap's own
// rounding is the library's margin, docs/definitions.md, "Gaps").
constexpr int kPathSteps = 1024;
constexpr double kPathUp = 1.0 + 1e-12;
constexpr double kOctagon = 0.41421357;  // (above sqrt 2 - 1 = 0.414213562...)
}  // namespace

// The touching pairs of this rank's neighbour list: every pair is handed to
// the library with the lower atom ID first, so that the two ranks that see a
// pair across their boundary compute it to the same bits.  A neighbour that
// was proved apart by a gap it has not yet moved through is left out (it is
// still apart: the contacts are the same to the bit without the gaps).
void PairEgg::contacts()
{
    const int nlocal = atom->nlocal;
    const int nall = nlocal + atom->nghost;
    double **x = atom->x;
    const int *type = atom->type;
    const tagint *tag = atom->tag;
    const double *th = theta();
    int entries = 0;
    for (int ii = 0; ii < list->inum; ii++) entries += list->numneigh[list->ilist[ii]];
    // gaps hold while the list does (atom indices stay put until it is
    // rebuilt): a new list, a run's set-up and a long-lived list's
    // kPathSteps-th step start afresh
    const bool new_list = neighbor->ago == 0 || update->setupflag;
    const bool fresh = new_list || path_steps_ >= kPathSteps || static_cast<int>(path_.size()) != nall ||
                       static_cast<int>(expiry_.size()) != entries;
    // a new list: its entries' springs come from the history's store
    if (history_ && law_.tangential && (new_list || static_cast<int>(spring_made_.size()) != entries)) {
        spring_made_.assign(entries, -1);
        spring_.resize(2 * static_cast<size_t>(entries));
        springs_from_store_ = true;
    }
    poses_.resize(nall);
    shape_of_.resize(nall);
    egg_pose *const poses = poses_.data();
    if (fresh) {
        path_.assign(nall, 0.0);
        expiry_.assign(entries, 0.0);
        if (skip_apart_) hint_.assign(static_cast<size_t>(entries) * EGG_HINT_DOUBLES, 0.0);
        path_steps_ = 0;
        list_.resize(entries);
        for (int ii = 0, e = 0; ii < list->inum; ii++) {
            const int i = list->ilist[ii];
            const int *jlist = list->firstneigh[i];
            for (int jj = 0; jj < list->numneigh[i]; jj++, e++) list_[e] = Entry{e, i, jlist[jj] & NEIGHMASK};
        }
    }
    // this step's poses, and each path's step since the last (poses_ still
    // holds the last step's); x is LAMMPS' contiguous n x 3 block
    const double *const xs = atom_block(x, nall);
    const bool paths = !fresh && skip_apart_;
    double *const path = path_.data();
    int *const shape_of = shape_of_.data();
    for (int i = 0; i < nall; i++) {
        const double px = xs[3 * i], py = xs[3 * i + 1], t = th[i];
        if (paths) {
            const double dx = px - poses[i].x, dy = py - poses[i].y;
            // |dc| bounded without a square root: max + (sqrt 2 - 1) min of
            // |dx|, |dy| is at least it and at most 8.2% above
            const double ax = std::fabs(dx), ay = std::fabs(dy);
            path[i] += std::max(ax, ay) + kOctagon * std::min(ax, ay) +
                       shapes_[shape_of[i]].rbound * std::fabs(t - poses[i].theta);
        }
        poses[i].x = px;
        poses[i].y = py;
        poses[i].theta = t;
        shape_of[i] = type[i] - 1;
    }
    path_steps_ += paths;
    // the candidates, without a branch per entry: in a gas most entries are
    // left out, and which is unpredictable (gaps no: every expiry stays 0)
    if (static_cast<int>(entry_.size()) < entries) entry_.resize(entries);
    Entry *const cand = entry_.data();
    const double *const expiry = expiry_.data();
    const Entry *const in_list = list_.data();
    int npairs = 0;
    for (int e = 0; e < entries; e++) {
        const Entry c = in_list[e];
        cand[npairs] = c;
        npairs += !((path[c.i] + path[c.j]) * kPathUp < expiry[e]);
    }
    pairs_.resize(npairs);
    for (int k = 0; k < npairs; k++) {
        const int i = cand[k].i, j = cand[k].j;
        if (tag[i] == tag[j]) stop_one(lmp, FLERR, "pair_style egg: an egg meets its own periodic image (box too small)");
        // (the lower tag first, by a mask: which is first is a coin toss, and
        // GCC branched on it)
        const int swap = -static_cast<int>(tag[j] < tag[i]), other = (i ^ j) & swap;
        pairs_[k].i = i ^ other;
        pairs_[k].j = j ^ other;
    }
    // grown, never shrunk: value-initialising them every step would cost more
    // than the contacts of a granular gas
    if (static_cast<int>(contacts_.size()) < npairs) {
        which_.resize(npairs);
        contacts_.resize(npairs);
        gaps_.resize(npairs);
        hints_.resize(static_cast<size_t>(npairs) * EGG_HINT_DOUBLES);
    }
    // without warm, an entry's hint counts only while it has a gap (the
    // library writes one only with a gap): the rest, most of a pack, are
    // handed on as none
    if (skip_apart_)
        for (int k = 0; k < npairs; k++) {
            double *const h = &hints_[k * EGG_HINT_DOUBLES];
            if (warm_ || expiry[cand[k].e] > 0.0)
                std::memcpy(h, &hint_[cand[k].e * EGG_HINT_DOUBLES], sizeof(double) * EGG_HINT_DOUBLES);
            else
                h[0] = h[1] = 0.0;  // (a zero direction: no hint)
        }
    int count = 0;
    const int level = definition_ == ContactDefinition::GP ? EGG_LEVEL_CONTACT : EGG_LEVEL_DEPTH;
    const int status = egg_batch_contacts_hinted(nall, shapes_.data(), static_cast<int>(shapes_.size()),
                                                 shape_of_.data(), poses_.data(), pairs_.data(), npairs, level,
                                                 &options_, 1, which_.data(), contacts_.data(), npairs, &count,
                                                 nullptr, skip_apart_ ? gaps_.data() : nullptr,
                                                 skip_apart_ ? hints_.data() : nullptr, warm_ ? 1 : 0);
    if (status == EGG_EINVAL || status == EGG_ERANGE) {
        const std::string msg = std::string("pair_style egg: the contact query refused the step: ") +
                                egg_strerror(status) + " (a position or angle not finite?)";
        stop_one(lmp, FLERR, msg);
    }
    if (skip_apart_) {
        double *const expiry_of = expiry_.data(), *const hint = hint_.data();
        const double *const gaps = gaps_.data(), *const written = hints_.data();
        const bool warm = warm_;
        for (int k = 0; k < npairs; k++) {
            const Entry &c = cand[k];
            // gaps[k] > 0 ? gaps[k] + paths : 0, by a mask on the bits:
            // which is a coin toss in a gas, and GCC made a branch of a
            // product by (gaps[k] > 0)
            const double sum = gaps[k] + (path[c.i] + path[c.j]);
            std::uint64_t bits;
            std::memcpy(&bits, &sum, sizeof bits);
            bits &= -static_cast<std::uint64_t>(gaps[k] > 0.0);
            std::memcpy(&expiry_of[c.e], &bits, sizeof bits);
            if (warm || gaps[k] > 0.0)
                std::memcpy(&hint[c.e * EGG_HINT_DOUBLES], &written[k * EGG_HINT_DOUBLES], sizeof(double) * EGG_HINT_DOUBLES);
        }
    }
    neighbours_ = entries;
    skipped_ = entries - npairs;
    ncontacts_ = count;
}

void PairEgg::compute(int eflag, int vflag)
{
    if (eflag || vflag) ev_setup(eflag, vflag);
    else evflag = vflag_fdotr = 0;

    // angles of the ghost atoms as they are now
    theta_->do_forward_comm();
    contacts();

    const int nlocal = atom->nlocal;
    double **x = atom->x, **v = atom->v, **omega = atom->omega;
    double **f = atom->f, **torque = atom->torque;
    const double *rmass = atom->rmass;
    const tagint *tag = atom->tag;
    const bool advance = !update->setupflag;
    const bool springs = law_.tangential && history_;
    FixEggHistory::Added *const added = springs && advance ? history_->begin(2 * ncontacts_) : nullptr;
    int nadded = 0;
    const long long last = steps_;  // (the last step's springs were made at last)
    if (springs && advance) steps_++;
    forces_.resize(ncontacts_);
    // The loop reads locals: the members, through this, the compiler
    // reloaded after every store that could change them (the law and the
    // time step behind update, a reference: 7% of a pack's step), and
    // after the rare calls into the history's store.
    const ForceLaw law = law_;
    const double dt = update->dt;
    const int ncontacts = ncontacts_;
    const long long now = steps_;
    const bool from_store = springs_from_store_;
    const egg_contact *const contacts = contacts_.data();
    const egg_pair *const pairs = pairs_.data();
    const int *const which = which_.data();
    const Entry *const entry = entry_.data();
    const egg_shape *const shapes = shapes_.data();
    const int *const shape_of = shape_of_.data();
    long long *const spring_made = spring_made_.data();
    double *const spring = spring_.data();
    PairForce *const forces = forces_.data();
    int count = 0;
    double largest = 0.0;

    for (int k = 0; k < ncontacts; k++) {
        const egg_contact &c = contacts[k];
        const int i = pairs[which[k]].i, j = pairs[which[k]].j;
        const Body bi = {{x[i][0], x[i][1]}, {v[i][0], v[i][1]}, omega[i][2]};
        const Body bj = {{x[j][0], x[j][1]}, {v[j][0], v[j][1]}, omega[j][2]};
        const double en[2] = {-c.normal[0], -c.normal[1]};  // from j towards i
        const double meff = rmass[i] * rmass[j] / (rmass[i] + rmass[j]);
        double shear[2] = {0.0, 0.0};
        const int e = entry[which[k]].e;
        if (springs) {
            if (from_store) {
                if (i < nlocal) history_->find(i, tag[j], shear);
                else history_->find(j, tag[i], shear);
            } else if (spring_made[e] == last) {
                shear[0] = spring[2 * e];
                shear[1] = spring[2 * e + 1];
            }
        }
        // (made in its slot: a copy from a temporary cost a store-forwarding stall)
        forces[k] = contact_force(law, en, c.point, c.overlap, bi, bj, meff, dt, shear, advance);
        const PairForce &pf = forces[k];
        if (i < nlocal) {
            count++;
            largest = std::max(largest, c.overlap / std::min(shapes[shape_of[i]].b, shapes[shape_of[j]].b));
        }
        if (springs && advance) {
            spring[2 * e] = shear[0];
            spring[2 * e + 1] = shear[1];
            spring_made[e] = now;
            if (i < nlocal) added[nadded++] = {i, {tag[j], {shear[0], shear[1]}}};
            if (j < nlocal) added[nadded++] = {j, {tag[i], {shear[0], shear[1]}}};
        }
        if (i < nlocal) {
            f[i][0] += pf.f[0];
            f[i][1] += pf.f[1];
            torque[i][2] += pf.torque_i;
        }
        if (j < nlocal) {
            f[j][0] -= pf.f[0];
            f[j][1] -= pf.f[1];
            torque[j][2] += pf.torque_j;
        }
        if (evflag) {
            // the springs' energy as the pair's (compute pe)
            const double energy = eflag_either ? spring_energy(law, c.overlap, shear) : 0.0;
            ev_tally_xyz(i, j, nlocal, 0, energy, 0.0, pf.f[0], pf.f[1], 0.0, x[i][0] - x[j][0], x[i][1] - x[j][1], 0.0);
        }
    }
    contact_count_ = count;
    largest_overlap_ = largest;
    if (springs && advance) {
        history_->commit(nlocal, nadded);
        springs_from_store_ = false;
    }
}

// ---- restart files: the force law, the options, the shapes ----

namespace {
constexpr int kLawDoubles = 7;  // kn kt gamman gammat mu tol check_tol
}

void PairEgg::write_restart_settings(FILE *fp)
{
    const double law[kLawDoubles] = {law_.kn, law_.kt, law_.gamman, law_.gammat, law_.mu, options_.tol,
                                     options_.check_tol};
    const int flags[4] = {law_.tangential ? 1 : 0, definition_ == ContactDefinition::GP ? 1 : 0, options_.solver,
                          options_.max_iter};
    std::fwrite(law, sizeof(double), kLawDoubles, fp);
    std::fwrite(flags, sizeof(int), 4, fp);
}

void PairEgg::read_restart_settings(FILE *fp, const int, const int)
{
    double law[kLawDoubles];
    int flags[4];
    if (comm->me == 0) {
        if (std::fread(law, sizeof(double), kLawDoubles, fp) != kLawDoubles || std::fread(flags, sizeof(int), 4, fp) != 4)
            error->one(FLERR, "pair_style egg: the restart file ends inside the pair's settings");
    }
    MPI_Bcast(law, kLawDoubles, MPI_DOUBLE, 0, world);
    MPI_Bcast(flags, 4, MPI_INT, 0, world);
    law_.kn = law[0];
    law_.kt = law[1];
    law_.gamman = law[2];
    law_.gammat = law[3];
    law_.mu = law[4];
    egg_options_default(&options_);
    options_.tol = law[5];
    options_.check_tol = law[6];
    law_.tangential = flags[0] != 0;
    definition_ = flags[1] ? ContactDefinition::GP : ContactDefinition::DEPTH;
    options_.solver = flags[2];
    options_.max_iter = flags[3];
}

// Per type: has a shape, then a, b, K (the derived fields are remade by
// egg_shape_init, to the same bits).
void PairEgg::write_restart(FILE *fp)
{
    write_restart_settings(fp);
    for (int t = 1; t <= atom->ntypes; t++) {
        const int has = has_shape_[t] ? 1 : 0;
        std::fwrite(&has, sizeof(int), 1, fp);
        if (has) {
            const double abk[3] = {shapes_[t - 1].a, shapes_[t - 1].b, shapes_[t - 1].K};
            std::fwrite(abk, sizeof(double), 3, fp);
        }
    }
}

void PairEgg::read_restart(FILE *fp, const int major, const int minor)
{
    read_restart_settings(fp, major, minor);
    allocate();
    for (int t = 1; t <= atom->ntypes; t++) {
        int has = 0;
        double abk[3] = {0.0, 0.0, 0.0};
        if (comm->me == 0) {
            if (std::fread(&has, sizeof(int), 1, fp) != 1 || (has && std::fread(abk, sizeof(double), 3, fp) != 3))
                error->one(FLERR, "pair_style egg: the restart file ends inside the shapes");
        }
        MPI_Bcast(&has, 1, MPI_INT, 0, world);
        MPI_Bcast(abk, 3, MPI_DOUBLE, 0, world);
        if (!has) continue;
        egg_shape s;
        if (egg_shape_init(&s, abk[0], abk[1], abk[2]) != EGG_OK)
            error->all(FLERR, "pair_style egg: the restart file holds a shape egg_shape_init refuses");
        set_shape(t, t, s);
    }
}

void stop_one(LAMMPS *lmp, const char *file, int line, const std::string &msg)
{
    int me = 0;
    MPI_Comm_rank(lmp->world, &me);
    for (FILE *out : {lmp->screen ? lmp->screen : stderr, lmp->logfile})
        if (out) {
            std::fprintf(out, "ERROR on proc %d: %s (%s:%d)\n", me, msg.c_str(), file, line);
            std::fflush(out);
        }
    MPI_Abort(lmp->world, 1);
    std::abort();  // (MPI_Abort does not return)
}

double *restart_record(LAMMPS *lmp, int i, int nth)
{
    double *record = lmp->atom->extra[i];
    for (int k = 0; k < nth; k++) record += static_cast<int>(record[0]);
    return record + 1;
}

PairEgg *find_pair_egg(LAMMPS *lmp, const char *caller)
{
    Pair *p = lmp->force->pair_match("egg", 1);
    if (!p) {
        const std::string msg = std::string(caller) + " needs pair_style egg (it holds the shapes and the force law)";
        lmp->error->all(FLERR, msg.c_str());
    }
    return static_cast<PairEgg *>(p);
}

}  // namespace egg_host
