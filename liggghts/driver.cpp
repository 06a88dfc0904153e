// liggghts-egg: LIGGGHTS with the egg styles.  The command line is
// LIGGGHTS' own (-in, -var, -log, -echo, -screen, ...); run it under mpirun.
#include <mpi.h>

#include "egg_styles.hpp"
#include "input.h"
#include "lammps.h"

int main(int argc, char **argv)
{
    MPI_Init(&argc, &argv);
    LAMMPS_NS::LAMMPS *lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
    egg_host::register_styles(lmp);
    lmp->input->file();
    delete lmp;
    MPI_Finalize();
    return 0;
}
