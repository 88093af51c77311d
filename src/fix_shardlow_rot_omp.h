/* -*- c++ -*- ----------------------------------------------------------
   DPD-ROT: fix shardlow/rot/omp, fix shardlow/rot with the work items of each
   phase on OpenMP threads (package omp N, or -sf omp -pk omp N). The work items
   of a phase share no atom, and each is swept in its fixed order, so the
   trajectory is that of fix shardlow/rot bit for bit for any number of threads.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(shardlow/rot/omp,FixShardlowRotOMP);
// clang-format on
#else

#ifndef LMP_FIX_SHARDLOW_ROT_OMP_H
#define LMP_FIX_SHARDLOW_ROT_OMP_H

#include "fix_shardlow_rot.h"

namespace LAMMPS_NS {

class FixShardlowRotOMP : public FixShardlowRot {
 public:
  FixShardlowRotOMP(class LAMMPS *lmp, int narg, char **arg) : FixShardlowRot(lmp, narg, arg) {}
  void init() override;
};

}    // namespace LAMMPS_NS

#endif
#endif
