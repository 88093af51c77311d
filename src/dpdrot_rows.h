/* -*- c++ -*- ----------------------------------------------------------
   DPD-ROT: flat access to LAMMPS's per-atom 3-vectors.
------------------------------------------------------------------------- */

#ifndef LMP_DPDROT_ROWS_H
#define LMP_DPDROT_ROWS_H

namespace LAMMPS_NS {

// LAMMPS's per-atom 3-vectors (x, v, omega, f, torque) are contiguous rows: index them
// directly (as the OPT and OPENMP styles do) instead of through the row-pointer table,
// one dependent load fewer per access
template <class T> inline T *flat_rows(T *const *a)
{
  return a ? a[0] : nullptr;
}

}    // namespace LAMMPS_NS

#endif
