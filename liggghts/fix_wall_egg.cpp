// fix wall/egg: flat walls for eggs (egg_wall_query), with pair_style egg's
// force law; a wall is fixed, so the effective mass is the egg's.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "atom.h"
#include "egg_styles.hpp"
#include "error.h"
#include "memory.h"
#include "update.h"

#include <mpi.h>

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::FixConst;

namespace egg_host {

// fix ID group wall/egg xplane LO HI yplane LO HI   (NULL: no wall on that side)
FixWallEgg::FixWallEgg(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
{
    for (int iarg = 3; iarg < narg; iarg += 3) {
        int axis = 0;
        if (std::strcmp(arg[iarg], "xplane") == 0) axis = 0;
        else if (std::strcmp(arg[iarg], "yplane") == 0) axis = 1;
        else {
            const std::string msg = std::string("fix wall/egg: unknown keyword '") + arg[iarg] +
                                    "' (xplane LO HI, yplane LO HI)";
            error->all(FLERR, msg.c_str());
        }
        if (iarg + 2 >= narg) error->all(FLERR, "fix wall/egg: xplane and yplane take two positions, LO and HI (or NULL)");
        for (int side = 0; side < 2; side++) {
            const char *text = arg[iarg + 1 + side];
            if (std::strcmp(text, "NULL") == 0) continue;
            const double at = parse_number(error, std::string("fix wall/egg: ") + arg[iarg] + (side == 0 ? " LO" : " HI"),
                                           text, NumberRange::kFinite);
            if (nplanes_ == kMaxPlanes) error->all(FLERR, "fix wall/egg: at most four walls");
            Plane &p = planes_[nplanes_++];
            p.origin[0] = axis == 0 ? at : 0.0;
            p.origin[1] = axis == 1 ? at : 0.0;
            p.normal[0] = axis == 0 ? (side == 0 ? 1.0 : -1.0) : 0.0;
            p.normal[1] = axis == 1 ? (side == 0 ? 1.0 : -1.0) : 0.0;
        }
    }
    if (nplanes_ == 0) error->all(FLERR, "fix wall/egg: no wall given (xplane LO HI, yplane LO HI)");
    // f_ID: the energy of the walls' springs (thermo output, the energy balance)
    scalar_flag = 1;
    global_freq = 1;
    extscalar = 1;
    create_attribute = 1;
    grow_arrays(atom->nmax);
    atom->add_callback(0);
    for (int i = 0; i < atom->nlocal; i++) set_arrays(i);
}

FixWallEgg::~FixWallEgg()
{
    atom->delete_callback(id, 0);
    memory->destroy(shear_);
}

int FixWallEgg::setmask() { return POST_FORCE; }

void FixWallEgg::init() { pair_ = find_pair_egg(lmp, "fix wall/egg"); }

void FixWallEgg::setup(int vflag) { post_force(vflag); }

void FixWallEgg::post_force(int)
{
    double **x = atom->x, **v = atom->v, **omega = atom->omega;
    double **f = atom->f, **torque = atom->torque;
    const double *rmass = atom->rmass, *theta = pair_->theta();
    const int *type = atom->type, *mask = atom->mask;
    const bool advance = !update->setupflag;
    const ForceLaw &law = pair_->law();
    energy_ = 0.0;
    for (int i = 0; i < atom->nlocal; i++) {
        if (!(mask[i] & groupbit)) continue;
        const egg_shape &s = pair_->shape(type[i]);
        const egg_pose q = {x[i][0], x[i][1], theta[i]};
        for (int w = 0; w < nplanes_; w++) {
            const Plane &p = planes_[w];
            double *shear = &shear_[i][2 * w];
            // the bounding circle first: most eggs are far from every wall
            const double gap = (x[i][0] - p.origin[0]) * p.normal[0] + (x[i][1] - p.origin[1]) * p.normal[1];
            if (gap < 0.0) behind(i, w);
            egg_contact c;
            c.touching = 0;
            if (gap < s.rcheck) {
                const int status = egg_wall_query(&s, &q, p.origin, p.normal, &pair_->options(), &c);
                if (status == EGG_EINVAL) stop_one(lmp, FLERR, "fix wall/egg: the wall query refused an egg (a position or angle not finite?)");
            }
            if (!c.touching) {
                if (advance) shear[0] = shear[1] = 0.0;
                continue;
            }
            const Body bi = {{x[i][0], x[i][1]}, {v[i][0], v[i][1]}, omega[i][2]};
            const Body wall = {{c.p2[0], c.p2[1]}, {0.0, 0.0}, 0.0};
            const double en[2] = {-c.normal[0], -c.normal[1]};  // from the wall into the egg
            const PairForce pf = contact_force(law, en, c.point, c.overlap, bi, wall, rmass[i], update->dt, shear, advance);
            energy_ += spring_energy(law, c.overlap, shear);
            f[i][0] += pf.f[0];
            f[i][1] += pf.f[1];
            torque[i][2] += pf.torque_i;
        }
    }
}

// An egg whose mass centre has crossed a wall is not pushed back: the run
// stops.  Such an egg has overlapped the wall by half its size or more, so
// the time step or the stiffness does not fit its speed, and a wall force
// from there on would be a guess.
void FixWallEgg::behind(int i, int w) const
{
    const Plane &p = planes_[w];
    const bool xplane = p.normal[0] != 0.0;
    const bool lo = (xplane ? p.normal[0] : p.normal[1]) > 0.0;
    const double *v = atom->v[i];
    char msg[512];
    std::snprintf(msg, sizeof msg,
                  "fix wall/egg: egg %ld (atom ID) has its mass centre behind the wall %s %s = %g, moving at "
                  "%g m/s: the time step is too long or kn too small for that speed",
                  static_cast<long>(atom->tag[i]), xplane ? "xplane" : "yplane", lo ? "LO" : "HI",
                  xplane ? p.origin[0] : p.origin[1], std::sqrt(v[0] * v[0] + v[1] * v[1]));
    stop_one(lmp, FLERR, msg);
}

double FixWallEgg::compute_scalar()
{
    double all = 0.0;
    MPI_Allreduce(&energy_, &all, 1, MPI_DOUBLE, MPI_SUM, world);
    return all;
}

void FixWallEgg::grow_arrays(int nmax) { memory->grow(shear_, nmax, 2 * kMaxPlanes, "wall/egg:shear"); }

void FixWallEgg::copy_arrays(int i, int j, int) { std::memcpy(shear_[j], shear_[i], sizeof(double) * 2 * kMaxPlanes); }

void FixWallEgg::set_arrays(int i)
{
    for (int k = 0; k < 2 * kMaxPlanes; k++) shear_[i][k] = 0.0;
}

int FixWallEgg::pack_exchange(int i, double *buf)
{
    for (int k = 0; k < 2 * kMaxPlanes; k++) buf[k] = shear_[i][k];
    return 2 * kMaxPlanes;
}

int FixWallEgg::unpack_exchange(int nlocal, double *buf)
{
    for (int k = 0; k < 2 * kMaxPlanes; k++) shear_[nlocal][k] = buf[k];
    return 2 * kMaxPlanes;
}

}  // namespace egg_host
