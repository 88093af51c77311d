/* -*- c++ -*- ----------------------------------------------------------
   DPD-ROT: pair style dpd/rot/omp, the OpenMP version of dpd/rot. Same pair
   loop and the same counter-based noise, so results agree with the serial
   style to round-off for any number of threads.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(dpd/rot/omp,PairDPDRotOMP);
// clang-format on
#else

#ifndef LMP_PAIR_DPD_ROT_OMP_H
#define LMP_PAIR_DPD_ROT_OMP_H

#include "pair_dpd_rot.h"
#include "dpdrot_thr_omp.h"

#include <vector>

namespace LAMMPS_NS {

class PairDPDRotOMP : public PairDPDRot, public DPDRotThrOMP {
 public:
  PairDPDRotOMP(class LAMMPS *);
  void compute(int, int) override;
  double memory_usage() override;

 private:
  std::vector<double> asym_thr;    // each thread's A, a cache line apart
  std::vector<double> type_thr;    // each thread's virial per type pair
};

}    // namespace LAMMPS_NS

#endif
#endif
