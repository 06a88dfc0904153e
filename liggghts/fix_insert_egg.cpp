// fix insert/egg: eggs of several types inserted into a region in 2-D, with
// uniformly random orientations, none touching another egg by the library's
// exact test (egg_touching), at once or every M steps.  LIGGGHTS' own
// insertion (fix insert/pack with fix particletemplate/sphere) is 3-D only.
// Every rank draws the same candidates from the same seed and tests them
// against the same eggs (all of them gathered), so that the inserted eggs,
// their atom IDs included, are the same on any number of ranks; each rank
// then creates those in its own sub-domain.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include "atom.h"
#include "atom_vec.h"
#include "comm.h"
#include "domain.h"
#include "egg_styles.hpp"
#include "error.h"
#include "modify.h"
#include "region.h"
#include "update.h"

#include <mpi.h>

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::FixConst;

namespace egg_host {

namespace {

constexpr double kTwoPi = 6.283185307179586477;

// Eggs on a uniform grid of cells (the largest egg's bounding diameter):
// a candidate is tested against the eggs of its own and the eight
// neighbouring cells only.
class EggGrid {
public:
    explicit EggGrid(double cell) : cell_(cell) {}
    void add(const egg_pose &q, int type) {
        eggs_.push_back({q, type});
        cells_[key(cell_of(q.x), cell_of(q.y))].push_back(static_cast<int>(eggs_.size()) - 1);
    }
    // Does the egg (s, q) touch any egg of the grid?
    bool touches(const PairEgg &pair, const egg_shape &s, const egg_pose &q) const {
        const long cx = cell_of(q.x), cy = cell_of(q.y);
        for (long dx = -1; dx <= 1; dx++)
            for (long dy = -1; dy <= 1; dy++) {
                const auto it = cells_.find(key(cx + dx, cy + dy));
                if (it == cells_.end()) continue;
                for (int k : it->second) {
                    const Placed &o = eggs_[k];
                    const egg_shape &so = pair.shape(o.type);
                    if (!egg_precheck(&s, &q, &so, &o.pose)) continue;
                    int touching = 1;
                    if (egg_touching(&s, &q, &so, &o.pose, &pair.options(), &touching) == EGG_EINVAL) return true;
                    if (touching) return true;
                }
            }
        return false;
    }

private:
    struct Placed {
        egg_pose pose;
        int type;
    };
    long cell_of(double v) const { return static_cast<long>(std::floor(v / cell_)); }
    static long long key(long x, long y) { return (static_cast<long long>(x) << 32) ^ (y & 0xffffffffLL); }
    double cell_;
    std::vector<Placed> eggs_;
    std::unordered_map<long long, std::vector<int>> cells_;
};

}  // namespace

// fix ID group insert/egg seed S region R number N types T1 [T2 ...] fractions F1 [F2 ...]
//     [density RHO] [every M] [maxattempt A] [vel VX VY]
FixInsertEgg::FixInsertEgg(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
{
    const std::string style = "fix insert/egg";
    bool have_seed = false, have_number = false;
    for (int iarg = 3; iarg < narg;) {
        const std::string key = arg[iarg];
        auto value = [&](const char *what) -> const char * {
            if (iarg + 1 >= narg) {
                const std::string msg = style + ": " + key + " needs " + what;
                error->all(FLERR, msg.c_str());
            }
            return arg[iarg + 1];
        };
        if (key == "seed") {
            seed_ = static_cast<unsigned long long>(parse_number(error, style + ": seed", value("a number"), NumberRange::kPositive));
            have_seed = true;
            iarg += 2;
        } else if (key == "region") {
            region_ = value("a region ID");
            iarg += 2;
        } else if (key == "number") {
            number_ = static_cast<int>(parse_number(error, style + ": number", value("a number"), NumberRange::kPositive));
            have_number = true;
            iarg += 2;
        } else if (key == "types" || key == "fractions") {
            std::vector<double> &list = key == "types" ? types_ : fractions_;
            list.clear();
            iarg++;
            while (iarg < narg && (std::isdigit(static_cast<unsigned char>(arg[iarg][0])) || arg[iarg][0] == '.')) {
                list.push_back(parse_number(error, style + ": " + key, arg[iarg], NumberRange::kPositive));
                iarg++;
            }
            if (list.empty()) {
                const std::string msg = style + ": " + key + " needs at least one value";
                error->all(FLERR, msg.c_str());
            }
        } else if (key == "density") {
            density_ = parse_number(error, style + ": density", value("a number"), NumberRange::kPositive);
            iarg += 2;
        } else if (key == "every") {
            every_ = static_cast<int>(parse_number(error, style + ": every", value("a number"), NumberRange::kNonNegative));
            iarg += 2;
        } else if (key == "maxattempt") {
            max_attempts_ = static_cast<int>(parse_number(error, style + ": maxattempt", value("a number"), NumberRange::kPositive));
            iarg += 2;
        } else if (key == "vel") {
            if (iarg + 2 >= narg) error->all(FLERR, "fix insert/egg: vel needs VX VY");
            vel_[0] = parse_number(error, style + ": vel VX", arg[iarg + 1], NumberRange::kFinite);
            vel_[1] = parse_number(error, style + ": vel VY", arg[iarg + 2], NumberRange::kFinite);
            iarg += 3;
        } else {
            const std::string msg = style + ": unknown keyword '" + key +
                                    "' (seed S region R number N types T.. fractions F.. density RHO every M "
                                    "maxattempt A vel VX VY)";
            error->all(FLERR, msg.c_str());
        }
    }
    if (!have_seed || !have_number || region_.empty() || types_.empty() || density_ <= 0.0)
        error->all(FLERR, "fix insert/egg needs seed, region, number, types and density");
    if (fractions_.empty() && types_.size() == 1) fractions_.push_back(1.0);
    if (fractions_.size() != types_.size())
        error->all(FLERR, "fix insert/egg: give as many fractions as types");
    double sum = 0.0;
    for (double f : fractions_) sum += f;
    if (std::fabs(sum - 1.0) > 1e-9) error->all(FLERR, "fix insert/egg: the fractions must add up to 1");
    for (double t : types_)
        if (t != std::floor(t) || t < 1 || t > atom->ntypes) error->all(FLERR, "fix insert/egg: a type out of range");
    if (domain->dimension != 2) error->all(FLERR, "fix insert/egg is 2-D only");
    random_.seed(seed_);
    force_reneighbor = 1;
    next_reneighbor = update->ntimestep + 1;
    restart_global = 1;  // the random stream and the schedule: a restarted run inserts as the whole one
    scalar_flag = 1;  // f_ID: eggs inserted so far
    global_freq = 1;
    extscalar = 0;
}

int FixInsertEgg::setmask() { return PRE_EXCHANGE; }

void FixInsertEgg::init()
{
    pair_ = find_pair_egg(lmp, "fix insert/egg");
    iregion_ = domain->find_region(region_.c_str());
    if (iregion_ < 0) {
        const std::string msg = "fix insert/egg: no region " + region_;
        error->all(FLERR, msg.c_str());
    }
    if (!domain->regions[iregion_]->bboxflag) error->all(FLERR, "fix insert/egg: the region has no bounding box");
}

double FixInsertEgg::uniform() { return static_cast<double>(random_() >> 11) * 0x1.0p-53; }

void FixInsertEgg::pre_exchange()
{
    if (next_reneighbor != update->ntimestep) return;
    next_reneighbor = every_ > 0 ? update->ntimestep + every_ : -1;
    insert();
}

void FixInsertEgg::insert()
{
    const double *theta = pair_->theta();
    double **x = atom->x;
    // every egg of every rank, in the order of the ranks (the tests below do
    // not depend on the order)
    const int nlocal = atom->nlocal;
    std::vector<double> mine(4 * nlocal);
    for (int i = 0; i < nlocal; i++) {
        mine[4 * i] = x[i][0];
        mine[4 * i + 1] = x[i][1];
        mine[4 * i + 2] = theta[i];
        mine[4 * i + 3] = atom->type[i];
    }
    int nprocs = comm->nprocs, count = 4 * nlocal;
    std::vector<int> counts(nprocs), offsets(nprocs, 0);
    MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
    for (int p = 1; p < nprocs; p++) offsets[p] = offsets[p - 1] + counts[p - 1];
    std::vector<double> all(offsets[nprocs - 1] + counts[nprocs - 1]);
    MPI_Allgatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, world);

    double largest = 0.0;
    for (int t = 1; t <= atom->ntypes; t++) largest = std::max(largest, pair_->shape(t).rbound);
    EggGrid grid(2.0 * largest);
    // a periodic box: the images of the eggs near its faces too
    auto add = [&](const egg_pose &q, int type) {
        const double r = 2.0 * largest;
        for (int ix = -1; ix <= 1; ix++)
            for (int iy = -1; iy <= 1; iy++) {
                if ((ix && !domain->xperiodic) || (iy && !domain->yperiodic)) continue;
                egg_pose image = q;
                image.x += ix * domain->xprd;
                image.y += iy * domain->yprd;
                if (image.x < domain->boxlo[0] - r || image.x > domain->boxhi[0] + r ||
                    image.y < domain->boxlo[1] - r || image.y > domain->boxhi[1] + r)
                    continue;
                grid.add(image, type);
            }
    };
    for (size_t k = 0; k < all.size(); k += 4) add(egg_pose{all[k], all[k + 1], all[k + 2]}, static_cast<int>(all[k + 3]));

    tagint maxtag = 0;
    for (int i = 0; i < nlocal; i++) maxtag = std::max(maxtag, atom->tag[i]);
    tagint maxtag_all = 0;
    MPI_Allreduce(&maxtag, &maxtag_all, 1, MPI_LMP_TAGINT, MPI_MAX, world);

    Region *region = domain->regions[iregion_];
    // the region's bounding box within the simulation box (a region bounded
    // by INF reaches beyond it)
    const double lo[2] = {std::max(region->extent_xlo, domain->boxlo[0]), std::max(region->extent_ylo, domain->boxlo[1])};
    const double hi[2] = {std::min(region->extent_xhi, domain->boxhi[0]), std::min(region->extent_yhi, domain->boxhi[1])};
    int inserted = 0;
    for (int n = 0; n < number_; n++) {
        bool placed = false;
        for (int attempt = 0; attempt < max_attempts_ && !placed; attempt++) {
            // the draws of one candidate, always all four, so that every
            // rank's stream stays the same
            const double ux = uniform(), uy = uniform(), ut = uniform(), uk = uniform();
            int type = static_cast<int>(types_.back());
            double cumulative = 0.0;
            for (size_t k = 0; k < types_.size(); k++) {
                cumulative += fractions_[k];
                if (uk < cumulative) {
                    type = static_cast<int>(types_[k]);
                    break;
                }
            }
            const egg_shape &s = pair_->shape(type);
            const egg_pose q = {lo[0] + ux * (hi[0] - lo[0]), lo[1] + uy * (hi[1] - lo[1]), -M_PI + kTwoPi * ut};
            // inside the region: the mass centre and its bounding circle's four extremes
            const double r = s.rbound;
            if (!region->match(q.x, q.y, 0.0) || !region->match(q.x - r, q.y, 0.0) || !region->match(q.x + r, q.y, 0.0) ||
                !region->match(q.x, q.y - r, 0.0) || !region->match(q.x, q.y + r, 0.0))
                continue;
            if (grid.touches(*pair_, s, q)) continue;
            add(q, type);
            placed = true;
            inserted++;
            const tagint tag = maxtag_all + inserted;
            if (q.x >= domain->sublo[0] && q.x < domain->subhi[0] && q.y >= domain->sublo[1] &&
                q.y < domain->subhi[1])
                create(type, tag, q, s);
        }
        if (!placed) break;
    }
    bigint added = inserted;
    atom->natoms += added;
    inserted_ += inserted;
    if (inserted < number_ && comm->me == 0) {
        const std::string msg = "fix insert/egg: inserted " + std::to_string(inserted) + " of " +
                                std::to_string(number_) + " eggs (no room found in " +
                                std::to_string(max_attempts_) + " attempts for the next one)";
        error->warning(FLERR, msg.c_str());
    }
    if (atom->map_style) {
        atom->nghost = 0;
        atom->map_init();
        atom->map_set();
    }
}

void FixInsertEgg::create(int type, tagint tag, const egg_pose &q, const egg_shape &s)
{
    double coord[3] = {q.x, q.y, 0.0};
    atom->avec->create_atom(type, coord);
    const int n = atom->nlocal - 1;
    atom->tag[n] = tag;
    atom->mask[n] = 1 | groupbit;
    atom->v[n][0] = vel_[0];
    atom->v[n][1] = vel_[1];
    atom->v[n][2] = 0.0;
    atom->omega[n][0] = atom->omega[n][1] = atom->omega[n][2] = 0.0;
    atom->radius[n] = s.rbound;
    atom->rmass[n] = density_ * pair_->metrics(type).area;
    for (int m = 0; m < modify->nfix; m++)
        if (modify->fix[m]->create_attribute) modify->fix[m]->set_arrays(n);
    pair_->theta()[n] = q.theta;
}

double FixInsertEgg::compute_scalar() { return static_cast<double>(inserted_); }

// The restart file: the eggs inserted, the next insertion's step and the
// random stream's state (as the standard library writes it, in text), so
// that the same fix given again after read_restart neither inserts twice
// nor draws other eggs.
void FixInsertEgg::write_restart(FILE *fp)
{
    if (comm->me != 0) return;
    std::ostringstream state;
    state << static_cast<long long>(inserted_) << ' ' << static_cast<long long>(next_reneighbor) << ' ' << random_;
    const std::string text = state.str();
    const int size = static_cast<int>(text.size()) + 1;
    std::fwrite(&size, sizeof(int), 1, fp);
    std::fwrite(text.c_str(), 1, size, fp);
}

void FixInsertEgg::restart(char *buf)
{
    std::istringstream state(buf);
    long long inserted = 0, next = 0;
    state >> inserted >> next >> random_;
    if (!state) error->all(FLERR, "fix insert/egg: the restart file's state of this fix is unreadable");
    inserted_ = inserted;
    next_reneighbor = next;
}

}  // namespace egg_host
