/* -*- c++ -*- ----------------------------------------------------------
   DPD-ROT: compute pressure/rot/types, the nine-component virial stress of
   pair dpd/rot and of fix shardlow/rot's impulses per pair of atom types.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(pressure/rot/types,ComputePressureRotTypes);
// clang-format on
#else

#ifndef LMP_COMPUTE_PRESSURE_ROT_TYPES_H
#define LMP_COMPUTE_PRESSURE_ROT_TYPES_H

#include "compute.h"

#include "dpdrot_asym_sources.h"

#include <vector>

namespace LAMMPS_NS {

class ComputePressureRotTypes : public Compute {
 public:
  ComputePressureRotTypes(class LAMMPS *, int, char **);
  ~ComputePressureRotTypes() override;
  void init() override;
  // rows: the type pairs I <= J (11, 12, ..., 1n, 22, ...); columns: the pair styles'
  // pxx pyy pzz pxy pxz pyz pyx pzx pzy, the fixes' nine, then the same eighteen of the
  // forces' parts normal to r_ij
  void compute_array() override;

 private:
  AsymSources sources;
  std::vector<double> pair_part, fix_part, mine, all;
};

}    // namespace LAMMPS_NS

#endif
#endif
