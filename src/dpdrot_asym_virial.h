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

   On request they also tally the whole nine-component virial per pair of atom types
   (BYTYPE; compute pressure/rot/types): the stress carried by solvent-solvent,
   colloid-solvent and colloid-colloid pairs separately, and within it the part of the
   force normal to r_ij (the shear friction and its noise: the torque-carrying part).
------------------------------------------------------------------------- */

#ifndef LMP_DPDROT_ASYM_VIRIAL_H
#define LMP_DPDROT_ASYM_VIRIAL_H

#include <cstddef>

namespace DPDRotAsym {

constexpr int NASYM = 3;       // xy, xz, yz
constexpr int NVIRIAL = 9;     // xx yy zz xy xz yz yx zx zy, each sum r_a F_b
constexpr int NTYPEROW = 2 * NVIRIAL;    // per type pair: the whole force, its noncentral part

// what a compute asks of a pair style: the global A, per atom, the virial per type pair
enum Request { NONE = 0, GLOBAL = 1, PERATOM = 2, BYTYPE = 4 };

// Where one step's A goes: global (3 values) and per atom (rows of 3), each nullptr when
// not tallied this step; by_type: the nine-component virial of the pairs of types
// (ti <= tj) at rows of NTYPEROW, index ti * stride + tj (stride = ntypes + 1): that of the
// force, then that of its part normal to r (F - (F.r) r / r^2). Called once
// per pair as Pair::ev_tally_xyz: without newton_pair a pair with a ghost counts half on
// this rank, and each atom gets half of A.
// values of a per-type-pair table: NTYPEROW per (ti, tj), ti and tj in 0..ntypes
inline size_t type_table_size(int ntypes)
{
  return static_cast<size_t>(NTYPEROW) * (ntypes + 1) * (ntypes + 1);
}

struct Tally {
  double *global = nullptr;
  double *atom = nullptr;
  double *by_type = nullptr;
  const int *type = nullptr;
  int stride = 0;

  bool any() const { return global || atom || by_type; }

  // tally the virial per type pair into table (sized and zeroed here)
  template <class Table> void attach_by_type(Table &table, int ntypes, const int *atom_type)
  {
    table.assign(type_table_size(ntypes), 0.0);
    by_type = table.data();
    stride = ntypes + 1;
    type = atom_type;
  }

  void operator()(int i, int j, int nlocal, int newton_pair, double fx, double fy, double fz,
                  double dx, double dy, double dz) const
  {
    if (!any()) return;
    const double a[NASYM] = {dx * fy - dy * fx, dx * fz - dz * fx, dy * fz - dz * fy};
    const bool own_i = newton_pair || i < nlocal, own_j = newton_pair || j < nlocal;
    const double share = newton_pair ? 1.0 : 0.5 * (own_i + own_j);
    if (global)
      for (int k = 0; k < NASYM; k++) global[k] += share * a[k];
    if (by_type) {
      const int ti = type[i] < type[j] ? type[i] : type[j];
      const int tj = type[i] < type[j] ? type[j] : type[i];
      const double rsq = dx * dx + dy * dy + dz * dz;
      const double along = rsq > 0.0 ? (fx * dx + fy * dy + fz * dz) / rsq : 0.0;
      const double nx = fx - along * dx, ny = fy - along * dy, nz = fz - along * dz;
      const double w[NTYPEROW] = {dx * fx, dy * fy, dz * fz, dx * fy, dx * fz, dy * fz,
                                  dy * fx, dz * fx, dz * fy,
                                  dx * nx, dy * ny, dz * nz, dx * ny, dx * nz, dy * nz,
                                  dy * nx, dz * nx, dz * ny};
      double *row = by_type + NTYPEROW * (ti * stride + tj);
      for (int k = 0; k < NTYPEROW; k++) row[k] += share * w[k];
    }
    if (atom) {
      for (int k = 0; k < NASYM; k++) {
        if (own_i) atom[NASYM * i + k] += 0.5 * a[k];
        if (own_j) atom[NASYM * j + k] += 0.5 * a[k];
      }
    }
  }
};

// A source of A (pair styles dpd/rot, fix shardlow/rot), as the stress computes read it
// (dpdrot_asym_sources.h): found by a cast to this interface, not to the source's class.
class Source {
 public:
  // a compute's request (Request bits): a pair style tallies from then on; a fix follows
  // its pair style's request and ignores this
  virtual void request_asymmetric_virial(int /*which*/) {}
  // this rank's A (xy, xz, yz), per atom (rows of NASYM, or nullptr), the virial per type
  // pair (rows of NTYPEROW, or nullptr), valid on the steps they were tallied
  virtual const double *asymmetric_virial() const = 0;
  virtual const double *asymmetric_vatom() const = 0;
  virtual const double *type_virial() const = 0;

 protected:
  ~Source() = default;
};

}    // namespace DPDRotAsym

#endif
