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
    for (int t = 1; t <= ntypes; t++) inertia_per_mass_[t - 1] = pair_->metrics(t).J / pair_->metrics(t).area;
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

// Half a step of velocity and spin from the force and torque of an atom,
// with the atom arrays read once per loop: through atom-> at every atom
// (which the compiler cannot hoist) the fix took 19% of a demo gas run's
// instructions, 9% this way.
struct HalfKick {
    double **v, **f, **omega, **torque;
    const double *rmass, *inertia_per_mass;  // (J / A by type - 1)
    const int *type;
    double dtf;

    void operator()(int i) const
    {
        const double dtfm = dtf / rmass[i];
        v[i][0] += dtfm * f[i][0];
        v[i][1] += dtfm * f[i][1];
        omega[i][2] += dtfm / inertia_per_mass[type[i] - 1] * torque[i][2];
    }
};

HalfKick half_kick(const Atom *atom, double dtf, const std::vector<double> &inertia_per_mass)
{
    return HalfKick{atom->v, atom->f, atom->omega, atom->torque, atom->rmass, inertia_per_mass.data(), atom->type, dtf};
}

}  // namespace

void FixNVEEgg::initial_integrate(int)
{
    const HalfKick kick = half_kick(atom, dtf_, inertia_per_mass_);
    double **x = atom->x, **v = atom->v, **omega = atom->omega;
    double *theta = pair_->theta();
    const int *mask = atom->mask;
    const double dtv = dtv_;
    for (int i = 0; i < atom->nlocal; i++) {
        if (!(mask[i] & groupbit)) continue;
        kick(i);
        x[i][0] += dtv * v[i][0];
        x[i][1] += dtv * v[i][1];
        // kept in [-pi, pi]: an angle that grows loses its last digits
        double t = theta[i] + dtv * omega[i][2];
        if (t > M_PI) t -= 2.0 * M_PI;
        else if (t < -M_PI) t += 2.0 * M_PI;
        theta[i] = t;
    }
}

void FixNVEEgg::final_integrate()
{
    const HalfKick kick = half_kick(atom, dtf_, inertia_per_mass_);
    const int *mask = atom->mask;
    for (int i = 0; i < atom->nlocal; i++)
        if (mask[i] & groupbit) kick(i);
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
