/* -*- c++ -*- ----------------------------------------------------------
   DPD-ROT: box geometry shared by the pair style and fix shardlow/rot.
------------------------------------------------------------------------- */

#ifndef LMP_DPDROT_BOX_H
#define LMP_DPDROT_BOX_H

#include "domain.h"

#include <cmath>

namespace LAMMPS_NS {

// distance between opposite faces of the (possibly triclinic) box along each axis:
// for a triclinic box 1 / |row of h_inv|, the spacing of the lattice planes
inline void box_widths(const Domain *domain, double *width)
{
  if (domain->triclinic) {
    const double *hi = domain->h_inv;
    width[0] = 1.0 / std::sqrt(hi[0] * hi[0] + hi[5] * hi[5] + hi[4] * hi[4]);
    width[1] = 1.0 / std::sqrt(hi[1] * hi[1] + hi[3] * hi[3]);
    width[2] = 1.0 / std::fabs(hi[2]);
  } else {
    width[0] = domain->xprd;
    width[1] = domain->yprd;
    width[2] = domain->zprd;
  }
}

}    // namespace LAMMPS_NS

#endif
