/* -*- c++ -*- ----------------------------------------------------------
   DPD-ROT: compute stress/rot/atom, the full (asymmetric) per-atom stress of
   noncentral forces: LAMMPS's compute stress/atom plus the transposed
   off-diagonal components.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(stress/rot/atom,ComputeStressRotAtom);
// clang-format on
#else

#ifndef LMP_COMPUTE_STRESS_ROT_ATOM_H
#define LMP_COMPUTE_STRESS_ROT_ATOM_H

#include "compute_stress_atom.h"

#include "dpdrot_asym_sources.h"

#include <vector>

namespace LAMMPS_NS {

class ComputeStressRotAtom : public ComputeStressAtom {
 public:
  ComputeStressRotAtom(class LAMMPS *, int, char **);
  ~ComputeStressRotAtom() override;
  void init() override;
  // xx yy zz xy xz yz (compute stress/atom's own) yx zx zy
  void compute_peratom() override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

 private:
  bool pairflag, fixflag;    // the base's keywords (its own flags are private)
  AsymSources sources;
  double **stress9;          // the output, nmax rows of 9
  int nmax9;
  double **base_stress;      // compute stress/atom's array (its array_atom when it made it)
  std::vector<double> asym;  // per-atom A, rows of 3, ghosts included
  bool reverse_asym;         // this compute's reverse comm of A, not the base's
};

}    // namespace LAMMPS_NS

#endif
#endif
