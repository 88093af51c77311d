/* -*- c++ -*- ----------------------------------------------------------
   DPD-ROT: fix reneighbor/shear, neighbor-list rebuilds by the displacements relative
   to the affine shear of the box (Lees-Edwards flow under fix deform xy), in place of
   LAMMPS's check, which spends the skin on the moving corners of the box.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(reneighbor/shear,FixReneighborShear);
// clang-format on
#else

#ifndef LMP_FIX_RENEIGHBOR_SHEAR_H
#define LMP_FIX_RENEIGHBOR_SHEAR_H

#include "fix.h"

#include <vector>

namespace LAMMPS_NS {

class FixReneighborShear : public Fix {
 public:
  FixReneighborShear(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup_post_neighbor() override;
  void post_neighbor() override;
  void post_integrate() override;
  double compute_scalar() override;
  double memory_usage() override;

 private:
  std::vector<double> xhold;    // owned atoms' positions at the last build
  int nhold = 0;                // owned atoms then
  double hold_box[9];           // lx, ly, lz, xy, xz, yz, boxlo at the last build
  double half_subdomain = 0.0;  // half the narrowest sub-domain then (all ranks)
  bigint builds = 0;            // builds this fix asked for

  void remember();
};

}    // namespace LAMMPS_NS

#endif
#endif
