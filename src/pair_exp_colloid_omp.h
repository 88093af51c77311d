/* -*- c++ -*- ----------------------------------------------------------
   DPD-ROT: pair style exp/colloid/omp, OpenMP version of exp/colloid.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(exp/colloid/omp,PairExpColloidOMP);
// clang-format on
#else

#ifndef LMP_PAIR_EXP_COLLOID_OMP_H
#define LMP_PAIR_EXP_COLLOID_OMP_H

#include "pair_exp_colloid.h"
#include "dpdrot_thr_omp.h"

namespace LAMMPS_NS {

class PairExpColloidOMP : public PairExpColloid, public DPDRotThrOMP {
 public:
  PairExpColloidOMP(class LAMMPS *);
  void compute(int, int) override;
  double memory_usage() override;
};

}    // namespace LAMMPS_NS

#endif
#endif
