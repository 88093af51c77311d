/* -*- c++ -*- ----------------------------------------------------------
   DPD-ROT: where computes pressure/rot and stress/rot/atom find the
   antisymmetric virial A (dpdrot_asym_virial.h): every pair style dpd/rot (also
   under pair_style hybrid or hybrid/overlay) and every fix, each through the
   DPDRotAsym::Source interface it implements (pair dpd/rot, fix shardlow/rot).
------------------------------------------------------------------------- */

#ifndef LMP_DPDROT_ASYM_SOURCES_H
#define LMP_DPDROT_ASYM_SOURCES_H

#include "pointers.h"

#include "dpdrot_asym_virial.h"

#include <utility>
#include <vector>

namespace LAMMPS_NS {

// The arguments of computes pressure/rot and stress/rot/atom (ID group style temp-ID
// [keywords]), checked before their base class reads them so that errors name the
// compute: the temperature compute (or NULL) and the keywords of compute pressure
// (pair/hybrid only where pair_hybrid).
void check_stress_args(LAMMPS *lmp, const char *style, int narg, char **arg, bool pair_hybrid);

class AsymSources : protected Pointers {
 public:
  explicit AsymSources(LAMMPS *lmp) : Pointers(lmp) {}

  // From a compute's init(): the sources of A among the contributions the compute sums
  // (its pair and fix keywords; pair_only: the pair/hybrid keyword's sub-style). Asks
  // every dpd/rot style for A (request: DPDRotAsym::GLOBAL, PERATOM), which fix
  // shardlow/rot follows too. Warns, once, if there is no dpd/rot style: A is then 0.
  void init(const char *compute_style, bool pairs_wanted, bool fixes_wanted, int request,
            class Pair *pair_only = nullptr);
  // this rank's A, summed over the sources
  void sum_global(double *a) const;
  // adds the per-atom A of the sources to rows of 3 values: the pair styles' rows < npair
  // (ghosts too with newton), the fixes' owned rows
  void add_peratom(double *a, int npair) const;
  // this rank's virial per type pair (a BYTYPE request), the pair styles' and the fixes'
  // tables summed into pair_part and fix_part, each NTYPEROW * (ntypes + 1)^2 values
  void sum_by_type(double *pair_part, double *fix_part) const;
  bool any_source() const { return !pairs.empty() || !fixes.empty(); }

 private:
  // the pair styles (with their compute_flag) and fixes that are sources
  std::vector<std::pair<class Pair *, DPDRotAsym::Source *>> pairs;
  std::vector<DPDRotAsym::Source *> fixes;
  bool warned = false;
};

}    // namespace LAMMPS_NS

#endif
