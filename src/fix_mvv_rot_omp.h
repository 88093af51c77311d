/* -*- c++ -*- ----------------------------------------------------------
   DPD-ROT: fix mvv/rot/omp, fix mvv/rot with its per-atom loops on OpenMP
   threads (package omp N, or -sf omp -pk omp N): the same numbers for any
   number of threads.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(mvv/rot/omp,FixMVVRotOMP);
// clang-format on
#else

#ifndef LMP_FIX_MVV_ROT_OMP_H
#define LMP_FIX_MVV_ROT_OMP_H

#include "fix_mvv_rot.h"

namespace LAMMPS_NS {

class FixMVVRotOMP : public FixMVVRot {
 public:
  FixMVVRotOMP(class LAMMPS *lmp, int narg, char **arg) : FixMVVRot(lmp, narg, arg) {}
  void init() override;
};

}    // namespace LAMMPS_NS

#endif
#endif
