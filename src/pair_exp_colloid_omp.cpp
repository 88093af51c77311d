/* ----------------------------------------------------------------------
   DPD-ROT: pair style exp/colloid/omp.
------------------------------------------------------------------------- */

#include "omp_compat.h"
#include "pair_exp_colloid_omp.h"
#include "pair_exp_colloid_impl.h"

#include "atom.h"
#include "comm.h"
#include "force.h"
#include "neigh_list.h"
#include "suffix.h"

using namespace LAMMPS_NS;

PairExpColloidOMP::PairExpColloidOMP(LAMMPS *lmp) : PairExpColloid(lmp), ThrOMP(lmp, THR_PAIR)
{
  suffix_flag |= Suffix::OMP;
  respa_enable = 0;
}

void PairExpColloidOMP::compute(int eflag, int vflag)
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
    auto tally = [&](int i, int j, double evdwl, double fpair, double dx, double dy, double dz) {
      ev_tally_thr(this, i, j, nlocal, newton_pair, evdwl, 0.0, fpair, dx, dy, dz, thr);
    };
    eval_dispatch(ifrom, ito, thr->get_f(), tally);
    thr->timer(Timer::PAIR);
    reduce_thr(this, eflag, vflag, thr);
  }
}

double PairExpColloidOMP::memory_usage()
{
  return memory_usage_thr() + PairExpColloid::memory_usage();
}
