/* ----------------------------------------------------------------------
   DPD-ROT: pair style exp/colloid/omp.
------------------------------------------------------------------------- */

#include "pair_exp_colloid_omp.h"
#include "pair_exp_colloid_impl.h"

#include "atom.h"
#include "comm.h"
#include "force.h"
#include "neigh_list.h"
#include "suffix.h"

using namespace LAMMPS_NS;

PairExpColloidOMP::PairExpColloidOMP(LAMMPS *lmp) : PairExpColloid(lmp), DPDRotThrOMP(lmp)
{
  suffix_flag |= Suffix::OMP;
  respa_enable = 0;
}

void PairExpColloidOMP::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  compute_threaded(this, eflag, vflag, atom, list, comm->nthreads,
                   [&](int ifrom, int ito, ThrData *thr) {
    auto tally = [&](int i, int j, double evdwl, double fpair, double dx, double dy, double dz) {
      ev_tally_thr(this, i, j, nlocal, newton_pair, evdwl, 0.0, fpair, dx, dy, dz, thr);
    };
    eval_dispatch(ifrom, ito, thr->get_f(), tally);
  });
}

double PairExpColloidOMP::memory_usage()
{
  return memory_usage_thr() + PairExpColloid::memory_usage();
}
