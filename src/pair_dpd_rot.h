/* -*- c++ -*- ----------------------------------------------------------
   DPD-ROT: pair style dpd/rot, rotational DPD with noncentral shear
   dissipation (Pan, Caswell & Karniadakis, Langmuir 26 (2010) 133).
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(dpd/rot,PairDPDRot);
// clang-format on
#else

#ifndef LMP_PAIR_DPD_ROT_H
#define LMP_PAIR_DPD_ROT_H

#include "pair.h"

#include "dpd_rot_kernel.h"
#include "dpd_rot_noise.h"
#include "dpdrot_asym_virial.h"
#include "dpdrot_cells.h"
#include "dpdrot_contracts.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class PairDPDRot : public Pair, public DPDRot::SweptPair, public DPDRotAsym::Source {
 public:
  PairDPDRot(class LAMMPS *);
  ~PairDPDRot() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;
  double single(int, int, int, int, double, double, double, double &) override;
  void *extract(const char *, int &) override;
  double memory_usage() override;

  // Pair loop over ilist[iifrom..iito), shared by the serial and OpenMP styles:
  // forces and torques go to f/torque, tally(i, j, evdwl, fx, fy, fz, dx, dy, dz)
  // books energy and virial.
  template <int EVFLAG, int EFLAG, int NEWTON_PAIR, int NOISE, int DISSIPATIVE, class Tally>
  void eval_range(int iifrom, int iito, double **f, double **torque, Tally &&tally);
  // picks the eval_range specialisation from evflag, eflag_either, newton and noise
  template <class Tally>
  void eval_dispatch(int iifrom, int iito, double **f, double **torque, Tally &&tally);

  // true if any type pair carries shear friction (torques possible)
  bool any_shear() const;

  // The contract with fix shardlow/rot (DPDRot::SweptPair, dpdrot_contracts.h), which
  // integrates the friction and noise of every pair exactly.
  void use_conservative_only() override { conservative_only = true; }
  using View = DPDRot::PairView;
  View view() const override;
  // this style's own half list (per-type cells, dpdrot_cells.h), refreshed by compute()
  // after every neighbor build; nullptr where the style uses LAMMPS's list (init_style)
  class NeighList *own_neighbor_list() const override
  {
    return own_list_active ? own_list : nullptr;
  }
  void request_ghost_pairs() override { ghost_pairs_requested = true; }
  class NeighList *ghost_neighbor_list() const override
  {
    return ghost_pairs_requested ? own_ghost_list : nullptr;
  }

  // The contract with computes pressure/rot and stress/rot/atom, the stress of noncentral
  // forces (DPDRotAsym::Source): their init() asks for the antisymmetric part A of the
  // virial (dpdrot_asym_virial.h), DPDRotAsym::GLOBAL and/or PERATOM. From then until this
  // style's next init_style(), compute() tallies A on the steps it tallies the virial
  // (vflag_global, vflag_atom), beside it; fix shardlow/rot follows the same request for
  // its impulses. Without a request nothing is tallied: forces and the loop without
  // virial do not change.
  void request_asymmetric_virial(int which) override { asym_request |= which; }
  int asymmetric_request() const override { return asym_request; }
  // this rank's A of the last compute() (xy, xz, yz), and per atom (rows of 3, local
  // atoms, ghosts too with newton_pair); valid on the steps they were tallied
  const double *asymmetric_virial() const override { return asym_virial; }
  const double *asymmetric_vatom() const override
  {
    return asym_vatom.empty() ? nullptr : asym_vatom.data();
  }
  // this rank's virial per type pair (DPDRotAsym::BYTYPE request; rows of NTYPEROW, see
  // DPDRotAsym::Tally), valid on the steps the global virial was tallied
  const double *type_virial() const override { return type_vir.empty() ? nullptr : type_vir.data(); }

 protected:
  double temperature, cut_global;    // T in temperature units: kT = boltz T
  int torque_free = 0;    // extract("torque_free"): no pair has shear friction (set there)
  int seed;
  int noise_kind;
  DPDRot::PairNoise noise;

  // user coefficients per type pair (for restart, data files, fix adapt)
  double **a, **gammaC, **gammaS, **sexp, **cut;
  double **bexp;    // exponential steepness b; 0 = linear law

  // precomputed per type pair, flat (ntypes+1)^2
  std::vector<DPDRot::PairCoeffs> coeffs;
  std::vector<DPDRot::Kind> kinds;
  int coeff_stride = 0;    // ntypes + 1

  bool box_checked;
  bool conservative_only = false;    // fix shardlow/rot handles friction and noise

  // the neighbor list: own per-type cells (neigh own, the default, where the scene
  // allows: init_style) or LAMMPS's (neigh lammps)
  bool neigh_own = true;
  bool own_list_active = false;
  class NeighList *own_list = nullptr;
  bool ghost_pairs_requested = false;
  class NeighList *own_ghost_list = nullptr;
  bigint own_list_build = -1;    // neighbor->ncalls of the build the own list belongs to
  DPDRot::TypeCells cells;
  bool own_list_possible(std::string &why) const;
  void refresh_own_list();
  // the rows are filled on list_threads threads (the /omp style: package omp's), each from
  // its own page of the list: the same rows for any number
  int list_threads = 1;
  int own_list_pages = 0, own_ghost_list_pages = 0;    // pages (threads) of each list
  void fill_list(class NeighList *l, int pages, int nrows, bool all_copies);
  void paged_list(class NeighList *&l, int &pages, bool ghost);

  int asym_request = DPDRotAsym::NONE;
  double asym_virial[DPDRotAsym::NASYM] = {0.0, 0.0, 0.0};
  // per atom; the /omp style keeps one block of nall rows per thread, as Pair::vatom
  std::vector<double> asym_vatom;
  std::vector<double> type_vir;    // (ntypes + 1)^2 rows of NTYPEROW
  // zero A where this step tallies it, as ev_init zeroes the virial (after ev_init)
  DPDRotAsym::Tally asym_setup(int nthreads);

  double kT() const;
  void allocate();
  void coeffs_to_kernel(int i, int j);
  void check_periodic_images();
  void check_finite_forces() const;
};

}    // namespace LAMMPS_NS

#endif
#endif
