// What the host's checks share: a LIGGGHTS instance with the egg styles fed
// command by command, and the per-atom state gathered to rank 0.
#ifndef EGG_TEST_HOST_INSTANCE_HPP
#define EGG_TEST_HOST_INSTANCE_HPP

#include <fcntl.h>
#include <mpi.h>
#include <unistd.h>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "atom.h"
#include "egg_styles.hpp"
#include "input.h"
#include "lammps.h"

namespace host_test {

using LAMMPS_NS::LAMMPS;
using LAMMPS_NS::Atom;

// A check's program: MPI started and stderr silenced (a second LIGGGHTS
// instance in one process prints pages of warnings of duplicate entries in
// LIGGGHTS' style tables there, harmless; the checks report on stdout) ...
inline void start_checks(int *argc, char ***argv)
{
    MPI_Init(argc, argv);
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 2);
    close(null);
}

// ... and its exit status: 0 when no rank's check failed.
inline int finish_checks(int failures)
{
    int all = 0;
    MPI_Allreduce(&failures, &all, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
    MPI_Finalize();
    return all == 0 ? 0 : 1;
}

// A communicator of rank 0 alone (MPI_COMM_NULL on the other ranks), for
// the one-rank twin of a run on all of them.
inline MPI_Comm rank0_alone()
{
    int me;
    MPI_Comm_rank(MPI_COMM_WORLD, &me);
    MPI_Comm solo;
    MPI_Comm_split(MPI_COMM_WORLD, me == 0 ? 0 : MPI_UNDEFINED, 0, &solo);
    return solo;
}

// The checks' failures, counted; each check prints what it measured.
inline int failures = 0;

inline void check(bool ok, const char *what)
{
    if (!ok) failures++;
    std::printf("%s %s\n", ok ? "ok:  " : "FAIL:", what);
}

// One LIGGGHTS instance with the egg styles, quiet, fed command by command.
struct Instance {
    LAMMPS *lmp;
    explicit Instance(MPI_Comm comm)
    {
        const char *args[] = {"host_check", "-screen", "none", "-log", "none"};
        lmp = new LAMMPS(5, const_cast<char **>(args), comm);
        egg_host::register_styles(lmp);
    }
    ~Instance() { delete lmp; }
    void run(const std::string &lines)
    {
        size_t start = 0;
        while (start < lines.size()) {
            size_t end = lines.find('\n', start);
            if (end == std::string::npos) end = lines.size();
            const std::string line = lines.substr(start, end - start);
            if (!line.empty()) lmp->input->one(line.c_str());
            start = end + 1;
        }
    }
};

// Per-atom state by atom ID, gathered to rank 0 of the instance's world.
struct State {
    std::map<int, std::vector<double>> atoms;  // id -> x y vx vy omega fx fy torque
};

// Every rank's numbers, gathered to rank 0 in the order of the ranks.
inline std::vector<double> gather_rows(MPI_Comm world, const std::vector<double> &mine)
{
    int nprocs, me;
    MPI_Comm_size(world, &nprocs);
    MPI_Comm_rank(world, &me);
    int n = static_cast<int>(mine.size());
    std::vector<int> counts(nprocs), offsets(nprocs, 0);
    MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
    int total = 0;
    for (int p = 0; p < nprocs; p++) {
        offsets[p] = total;
        total += counts[p];
    }
    std::vector<double> all(me == 0 ? total : 0);
    MPI_Gatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, 0, world);
    return all;
}

inline State gather(Instance &in)
{
    Atom *atom = in.lmp->atom;
    std::vector<double> mine;
    for (int i = 0; i < atom->nlocal; i++) {
        const double row[9] = {static_cast<double>(atom->tag[i]), atom->x[i][0], atom->x[i][1], atom->v[i][0],
                               atom->v[i][1], atom->omega[i][2], atom->f[i][0], atom->f[i][1], atom->torque[i][2]};
        mine.insert(mine.end(), row, row + 9);
    }
    const std::vector<double> all = gather_rows(in.lmp->world, mine);
    State s;
    for (size_t k = 0; k + 9 <= all.size(); k += 9)
        s.atoms[static_cast<int>(all[k])] = std::vector<double>(all.begin() + k + 1, all.begin() + k + 9);
    return s;
}

}  // namespace host_test

#endif
