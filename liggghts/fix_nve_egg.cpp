// fix nve/egg: velocity Verlet for eggs in the plane, the scheme of
// LIGGGHTS' nve/sphere with each type's own rotational inertia, and the
// angle of the pointed end integrated with the angular velocity.
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "atom.h"
#include "egg_styles.hpp"
#include "error.h"
#include "force.h"
#include "update.h"

#include <mpi.h>

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::FixConst;

namespace egg_host {

// fix ID group nve/egg [density RHO]
FixNVEEgg::FixNVEEgg(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
{
    time_integrate = 1;
    vector_flag = 1;
    size_vector = 3;
    global_freq = 1;
    // the kinetic energy is extensive (thermo_modify norm yes divides it by
    // the atoms), the contact count and the overlap are not
    extvector = -1;
    extlist = extensive_;
    for (int iarg = 3; iarg < narg; iarg += 2) {
        if (std::strcmp(arg[iarg], "density") == 0 && iarg + 1 < narg) {
            density_ = parse_number(error, "fix nve/egg: density (mass per area)", arg[iarg + 1], NumberRange::kPositive);
        } else {
            const std::string msg = std::string("fix nve/egg: unknown keyword '") + arg[iarg] + "' (density RHO)";
            error->all(FLERR, msg.c_str());
        }
    }
    if (!atom->sphere_flag) error->all(FLERR, "fix nve/egg needs atom_style sphere");
}

int FixNVEEgg::setmask() { return INITIAL_INTEGRATE | FINAL_INTEGRATE; }

void FixNVEEgg::init()
{
    dtv_ = update->dt;
    dtf_ = 0.5 * update->dt * force->ftm2v;
    pair_ = find_pair_egg(lmp, "fix nve/egg");
    const int ntypes = atom->ntypes;
    inertia_per_mass_.resize(ntypes);
    mass_per_inertia_.resize(ntypes);
    for (int t = 1; t <= ntypes; t++) {
        inertia_per_mass_[t - 1] = pair_->metrics(t).J / pair_->metrics(t).area;
        mass_per_inertia_[t - 1] = pair_->metrics(t).area / pair_->metrics(t).J;
    }
    // the mass of a uniform egg; and the atom radius its bounding radius,
    // which is what LIGGGHTS' own tools (time-step checks, dumps) read
    double *rmass = atom->rmass, *radius = atom->radius;
    const int *type = atom->type, *mask = atom->mask;
    for (int i = 0; i < atom->nlocal; i++)
        if (mask[i] & groupbit) {
            if (density_ > 0.0) rmass[i] = density_ * pair_->metrics(type[i]).area;
            radius[i] = pair_->shape(type[i]).rbound;
            if (!(rmass[i] > 0.0)) stop_one(lmp, FLERR, "fix nve/egg: an egg has no mass (give density RHO or set mass)");
        }
}

namespace {

// Half a step of velocity and spin from the force and torque of an atom.
// The arrays are LAMMPS' contiguous n x 3 blocks (x[0], v[0], ...) behind
// restrict pointers: through the row pointers every store could move a row,
// so each line reloaded them, and nve/egg took 12% of an extreme gas run's
// instructions.  Divisions, not loads, were then most of its time: one per
// atom is left, the spin's is a product with the type's A / J.  (Dividing
// the dt / 2m in a vectorised loop of their own was no faster.)
struct HalfKick {
    double *__restrict v, *__restrict omega;
    const double *__restrict f, *__restrict torque, *__restrict rmass, *__restrict mass_per_inertia;
    const int *__restrict type;
    double dtf;

    // (the new velocity and spin returned too: read back from memory, they
    // waited on their own stores)
    struct Kicked {
        double vx, vy, spin;
    };
    Kicked operator()(int i) const
    {
        const double dtfm = dtf / rmass[i];
        const Kicked k = {v[3 * i] + dtfm * f[3 * i], v[3 * i + 1] + dtfm * f[3 * i + 1],
                          omega[3 * i + 2] + dtfm * mass_per_inertia[type[i] - 1] * torque[3 * i + 2]};
        v[3 * i] = k.vx;
        v[3 * i + 1] = k.vy;
        omega[3 * i + 2] = k.spin;
        return k;
    }
};

HalfKick half_kick(const Atom *atom, double dtf, const std::vector<double> &mass_per_inertia)
{
    const int n = atom->nlocal;
    return HalfKick{atom_block(atom->v, n),      atom_block(atom->omega, n),  atom_block(atom->f, n),
                    atom_block(atom->torque, n), atom->rmass, mass_per_inertia.data(), atom->type, dtf};
}

}  // namespace

void FixNVEEgg::initial_integrate(int)
{
    const HalfKick kick = half_kick(atom, dtf_, mass_per_inertia_);
    const int n = atom->nlocal;
    double *__restrict x = atom_block(atom->x, n);
    double *__restrict theta = pair_->theta();
    const int *__restrict mask = atom->mask;
    const int bit = groupbit;
    const double dtv = dtv_;
    for (int i = 0; i < n; i++) {
        if (!(mask[i] & bit)) continue;
        const HalfKick::Kicked k = kick(i);
        x[3 * i] += dtv * k.vx;
        x[3 * i + 1] += dtv * k.vy;
        // kept in [-pi, pi]: an angle that grows loses its last digits
        double t = theta[i] + dtv * k.spin;
        if (t > M_PI) t -= 2.0 * M_PI;
        else if (t < -M_PI) t += 2.0 * M_PI;
        theta[i] = t;
    }
}

void FixNVEEgg::final_integrate()
{
    const HalfKick kick = half_kick(atom, dtf_, mass_per_inertia_);
    const int n = atom->nlocal, bit = groupbit;
    const int *__restrict mask = atom->mask;
    for (int i = 0; i < n; i++)
        if (mask[i] & bit) kick(i);
}

}  // namespace egg_host

namespace egg_host {

double FixNVEEgg::compute_vector(int n)
{
    if (n == 2) {
        // translation and rotation, with each egg's own inertia (nve/sphere's
        // 2/5 m r^2 and compute erotate/sphere are a sphere's)
        double **v = atom->v, **omega = atom->omega;
        const double *rmass = atom->rmass;
        const int *type = atom->type, *mask = atom->mask;
        double mine = 0.0;
        for (int i = 0; i < atom->nlocal; i++)
            if (mask[i] & groupbit)
                mine += 0.5 * rmass[i] *
                        (v[i][0] * v[i][0] + v[i][1] * v[i][1] +
                         inertia_per_mass_[type[i] - 1] * omega[i][2] * omega[i][2]);
        double all = 0.0;
        MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, world);
        return all;
    }
    if (n == 0) {
        const double mine = pair_->contact_count();
        double all = 0.0;
        MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, world);
        return all;
    }
    const double mine = pair_->largest_overlap();
    double all = 0.0;
    MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_MAX, world);
    return all;
}

}  // namespace egg_host
