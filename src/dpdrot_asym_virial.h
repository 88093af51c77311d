/* -*- c++ -*- ----------------------------------------------------------
   DPD-ROT: the antisymmetric part of the virial of noncentral pair forces.

   LAMMPS keeps six virial components, ab = xx yy zz xy xz yz, each the sum of
   r_a F_b over pairs (r = x_i - x_j, F the force on i). For noncentral forces the
   tensor is not symmetric: the transposed components are ba = ab - A_ab with

       A_ab = sum over pairs of (r_a F_b - r_b F_a),   stored as (xy, xz, yz).

   (A_xy, -A_xz, A_yz) is the sum of r x F over pairs, z, y and x components: minus
   the total pair torque. Pair dpd/rot (and dpd/rot/omp) and fix shardlow/rot tally A
   beside their virial, on the same steps, when a compute of this package asks for it
   (PairDPDRot::request_asymmetric_virial); computes pressure/rot and stress/rot/atom
   read it.
------------------------------------------------------------------------- */

#ifndef LMP_DPDROT_ASYM_VIRIAL_H
#define LMP_DPDROT_ASYM_VIRIAL_H

namespace DPDRotAsym {

constexpr int NASYM = 3;    // xy, xz, yz

// what a compute asks of a pair style: the global A, and per atom too
enum Request { NONE = 0, GLOBAL = 1, PERATOM = 2 };

// Where one step's A goes: global (3 values) and per atom (rows of 3), each nullptr when
// not tallied this step. Called once per pair as Pair::ev_tally_xyz: without newton_pair
// a pair with a ghost counts half on this rank, and each atom gets half of A.
struct Tally {
  double *global = nullptr;
  double *atom = nullptr;

  void operator()(int i, int j, int nlocal, int newton_pair, double fx, double fy, double fz,
                  double dx, double dy, double dz) const
  {
    if (!global && !atom) return;
    const double a[NASYM] = {dx * fy - dy * fx, dx * fz - dz * fx, dy * fz - dz * fy};
    const bool own_i = newton_pair || i < nlocal, own_j = newton_pair || j < nlocal;
    if (global) {
      const double share = newton_pair ? 1.0 : 0.5 * (own_i + own_j);
      for (int k = 0; k < NASYM; k++) global[k] += share * a[k];
    }
    if (atom) {
      for (int k = 0; k < NASYM; k++) {
        if (own_i) atom[NASYM * i + k] += 0.5 * a[k];
        if (own_j) atom[NASYM * j + k] += 0.5 * a[k];
      }
    }
  }
};

}    // namespace DPDRotAsym

#endif
