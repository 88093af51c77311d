/* ----------------------------------------------------------------------
   DPD-ROT: pair style dpd/rot/omp.
------------------------------------------------------------------------- */

#include "omp_compat.h"
#include "pair_dpd_rot_omp.h"
#include "pair_dpd_rot_impl.h"

#include "atom.h"
#include "comm.h"
#include "force.h"
#include "neigh_list.h"
#include "suffix.h"

using namespace LAMMPS_NS;

PairDPDRotOMP::PairDPDRotOMP(LAMMPS *lmp) : PairDPDRot(lmp), ThrOMP(lmp, THR_PAIR)
{
  suffix_flag |= Suffix::OMP;
  respa_enable = 0;
}

/* ---------------------------------------------------------------------- */

void PairDPDRotOMP::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  const int nall = atom->nlocal + atom->nghost;
  const int inum = list->inum;
  const int nthreads = comm->nthreads;

#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(eflag, vflag)
#endif
  {
    int ifrom, ito, tid;
    loop_setup_thr(ifrom, ito, tid, inum, nthreads);
    ThrData *thr = fix->get_thr(tid);
    thr->timer(Timer::START);
    ev_setup_thr(eflag, vflag, nall, eatom, vatom, nullptr, thr);

    const int nlocal = atom->nlocal;
    const int newton_pair = force->newton_pair;
    auto tally = [&](int i, int j, double evdwl, double fx, double fy, double fz, double dx,
                     double dy, double dz) {
      ev_tally_xyz_thr(this, i, j, nlocal, newton_pair, evdwl, 0.0, fx, fy, fz, dx, dy, dz, thr);
    };
    double **f = thr->get_f();
    double **torque = thr->get_torque();

    eval_dispatch(ifrom, ito, f, torque, tally);

    thr->timer(Timer::PAIR);
    reduce_thr(this, eflag, vflag, thr);
  }
}

/* ---------------------------------------------------------------------- */

double PairDPDRotOMP::memory_usage()
{
  double bytes = memory_usage_thr();
  bytes += PairDPDRot::memory_usage();
  return bytes;
}
