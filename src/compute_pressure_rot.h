/* -*- c++ -*- ----------------------------------------------------------
   DPD-ROT: compute pressure/rot, the full (asymmetric) pressure tensor of
   noncentral forces: LAMMPS's compute pressure plus the transposed off-diagonal
   components.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(pressure/rot,ComputePressureRot);
// clang-format on
#else

#ifndef LMP_COMPUTE_PRESSURE_ROT_H
#define LMP_COMPUTE_PRESSURE_ROT_H

#include "compute_pressure.h"

#include "dpdrot_asym_sources.h"

namespace LAMMPS_NS {

class ComputePressureRot : public ComputePressure {
 public:
  ComputePressureRot(class LAMMPS *, int, char **);
  void init() override;
  // pxx pyy pzz pxy pxz pyz (compute pressure's own) pyx pzx pzy
  void compute_vector() override;

 private:
  AsymSources sources;
};

}    // namespace LAMMPS_NS

#endif
#endif
