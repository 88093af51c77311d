/* -*- c++ -*- ----------------------------------------------------------
   DPD-ROT: the contracts between the package's styles, as interfaces, so that no
   style depends on another's class (a /kk variant implements the same ones):

   - SweptPair: what fix shardlow/rot needs of its pair style (the conservative-only
     switch, the coefficients, the neighbor lists, the request for A);
   - DPDRotAsym::Source (dpdrot_asym_virial.h): what the stress computes read of a
     source of the antisymmetric virial (pair styles and fix shardlow/rot).

   The styles find their partners by a cast to the interface.
------------------------------------------------------------------------- */

#ifndef LMP_DPDROT_CONTRACTS_H
#define LMP_DPDROT_CONTRACTS_H

#include "dpd_rot_kernel.h"
#include "dpdrot_asym_virial.h"

namespace LAMMPS_NS {
class NeighList;
}

namespace DPDRot {

// what a pair style tells the sweep of its coefficients, valid until its next init
struct PairView {
  const PairCoeffs *coeffs = nullptr;    // per type pair, flat (ntypes+1)^2
  const Kind *kinds = nullptr;
  int stride = 0;                        // ntypes + 1
  double kT = 0.0;                       // boltz T, energy units
  int seed = 0;

  const PairCoeffs &coeff(int itype, int jtype) const { return coeffs[itype * stride + jtype]; }
  Kind kind(int itype, int jtype) const { return kinds[itype * stride + jtype]; }
};

// A pair style whose friction and noise a sweep (fix shardlow/rot) integrates. The
// sweep's init() calls use_conservative_only(): from then until the style's next
// init_style(), its compute() adds the conservative forces only.
class SweptPair {
 public:
  virtual void use_conservative_only() = 0;
  virtual PairView view() const = 0;
  // the style's own half list, refreshed by its compute() after every neighbor build;
  // nullptr where it uses LAMMPS's list
  virtual LAMMPS_NS::NeighList *own_neighbor_list() const = 0;
  // on several ranks, with the own list: a second list from the same cells, every pair
  // of two copies (owned or ghost) once (asked in the sweep's init)
  virtual void request_ghost_pairs() = 0;
  virtual LAMMPS_NS::NeighList *ghost_neighbor_list() const = 0;
  // the computes' request for A (DPDRotAsym::Request), which the sweep follows
  virtual int asymmetric_request() const = 0;

 protected:
  ~SweptPair() = default;
};

}    // namespace DPDRot

#endif
