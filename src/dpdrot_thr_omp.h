/* -*- c++ -*- ----------------------------------------------------------
   DPD-ROT: the OpenMP compute() skeleton shared by the package's /omp pair
   styles: thread setup, per-thread force/torque arrays, reduction. The body
   gets (ifrom, ito, thr) and runs the style's pair loop on that range.
------------------------------------------------------------------------- */

#ifndef LMP_DPDROT_THR_OMP_H
#define LMP_DPDROT_THR_OMP_H

#include "omp_compat.h"
#include "thr_omp.h"

#include "atom.h"
#include "comm.h"
#include "neigh_list.h"
#include "pair.h"

namespace LAMMPS_NS {

class DPDRotThrOMP : public ThrOMP {
 public:
  DPDRotThrOMP(LAMMPS *lmp) : ThrOMP(lmp, THR_PAIR) {}

 protected:
  template <class Body>
  void compute_threaded(Pair *pair, int eflag, int vflag, Atom *atom, NeighList *list,
                        int nthreads, Body &&body)
  {
    const int nall = atom->nlocal + atom->nghost;
    const int inum = list->inum;
#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(eflag, vflag)
#endif
    {
      int ifrom, ito, tid;
      loop_setup_thr(ifrom, ito, tid, inum, nthreads);
      ThrData *thr = fix->get_thr(tid);
      thr->timer(Timer::START);
      ev_setup_thr(eflag, vflag, nall, pair->eatom, pair->vatom, nullptr, thr);
      body(ifrom, ito, thr);
      thr->timer(Timer::PAIR);
      reduce_thr(pair, eflag, vflag, thr);
    }
  }
};

}    // namespace LAMMPS_NS

#endif
