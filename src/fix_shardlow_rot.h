/* -*- c++ -*- ----------------------------------------------------------
   DPD-ROT: fix shardlow/rot, exact pairwise integration of the friction and
   noise of pair style dpd/rot (Shardlow splitting).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(shardlow/rot,FixShardlowRot);
// clang-format on
#else

#ifndef LMP_FIX_SHARDLOW_ROT_H
#define LMP_FIX_SHARDLOW_ROT_H

#include "fix.h"
#include "platform.h"

#include "dpd_rot_noise.h"
#include "dpd_rot_shardlow.h"
#include "dpdrot_asym_virial.h"
#include "dpdrot_contracts.h"
#include "dpdrot_sweep_list.h"

#include <cstdint>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace LAMMPS_NS {

class FixShardlowRot : public Fix, public DPDRotAsym::Source {
 public:
  FixShardlowRot(class LAMMPS *, int, char **);

  int setmask() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  void setup(int) override;
  void initial_integrate(int) override;
  void post_run() override;

  // The stress of noncentral forces (DPDRotAsym::Source, for computes pressure/rot and
  // stress/rot/atom): this rank's antisymmetric virial A of the step's impulses (J/dt
  // along r_ij, as the virial), xy xz yz, and per atom (rows of 3, owned atoms), tallied
  // on the steps of the virial when the pair style has a request (SweptPair::
  // asymmetric_request). The per-atom virial (vatom, and A) of pairs with a ghost
  // canonical copy reaches the owner within the step.
  const double *asymmetric_virial() const override { return asym_virial; }
  const double *asymmetric_vatom() const override { return asym.atom; }
  // this rank's virial per type pair of the step's impulses (DPDRotAsym::BYTYPE request:
  // rows of NTYPEROW, see DPDRotAsym::Tally), on the steps of the global virial
  const double *type_virial() const override
  {
    return type_vir.empty() ? nullptr : type_vir.data();
  }

  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;

 protected:
  // the threads that sweep the work items of a phase (1: this style; the /omp style's)
  void set_threads(int n);

 private:
  // swept pairs per block: the lanes of its pairs in range stay in L2 between the
  // coefficient pass and the sweep
  static constexpr int SWEEP_BLOCK = 2048;

  double inertia;                 // I = inertia m R^2, the integrator's factor (init)
  double inertia_keyword;         // the inertia keyword's factor, 0 if not given
  std::string nospin_id;          // the nospin keyword's group, "" if not given
  int nospin_keyword;             // its index (init), -1 if not given
  // (group bit, nospin bit) of each integrator fix this fix knows (init): an atom of the
  // first group has a frozen spin if it is in the second
  std::vector<std::pair<int, int>> spin_owners;
  DPDRot::PairView pair_view;     // coefficients, kT, seed of the pair style (init)
  class NeighList *list;
  bool own_pairs = false;         // the pairs come from pair_style dpd/rot's own cells
  bigint built_at;                // neighbor build the sweep list belongs to
  // the sweep list of the last build (phases -> work items -> pairs), the candidates and
  // copies it was built from (kept: no allocation per build)
  DPDRot::SweepList sweep;
  std::vector<DPDRot::SweepCandidate> candidates;
  std::vector<std::vector<DPDRot::SweepCandidate>> thread_candidates;    // collect_pairs
  std::vector<DPDRot::SweepCopy> copies;
  // per type pair (setup, and on a change of dt): the squared cutoff, the mode constants
  std::vector<double> cutsq_by_mode;
  std::vector<DPDRot::ModeConstants> modes;
  double constants_dt = 0.0;
  void set_constants(double dt);
  // what one thread sweeps a block of a work item with: the pairs in range of the block
  // (their indices in the sweep list, active_k), their coefficient lanes and noise words
  struct Scratch {
    std::vector<int> active_k;
    DPDRot::UpdateLanes lanes;
    DPDRot::PairNoise::Lanes noise;
  };
  std::vector<Scratch> scratch;    // one per thread
  int nthreads = 1;               // threads per phase (fix shardlow/rot/omp: package omp)
  // each work item's share of the step's virial (the global virial, A, the type table),
  // summed in item order after its phase: the same sums for any number of threads
  std::vector<double> item_virial;
  int item_virial_row = 0;
  std::vector<double> dv, dw;     // increments of ghost canonical copies (reverse comm)
  bool ghost_pairs;               // several ranks: pairs between ghosts, comm per colour
  // several ranks: whether ghosts are exchanged before colour c (the owners' values
  // forward) and after colour c - 1 (the ghosts' increments back); ncolours + 1 entries
  std::vector<bool> exchange_before;
  // the ghost exchanges of this run (reported by post_run): wall time, steps swept
  double exchange_wall = 0.0;
  bigint exchange_steps = 0;
  template <class Call> void exchange(Call &&comm_call)
  {
    const double start = platform::walltime();
    comm_call();
    exchange_wall += platform::walltime() - start;
  }
  // canonical copy of each tag at the last build: an array by tag where tags are dense
  // enough (as LAMMPS's own atom map), else a hash
  bool canonical_by_array;
  tagint tag_range = 0;           // largest tag + 1 on this rank at the last build
  std::vector<int> canonical_by_tag;
  std::unordered_map<tagint, int> canonical_hash;
  DPDRot::PairNoise noise;
  int ncell[3], ncolour[3], ncolours;
  double cell_min;                // smallest cell side: cutoff + skin

  void check_setup();
  void resolve_inertia();
  void resolve_frozen_spins();
  bool spin_frozen(int i) const;
  double required_ghost_cutoff() const;
  int cell_count(double width) const;
  // build_sweep() in steps: the copies' canonical copies, images and inverse masses, the
  // candidate pairs with their (colour, cell) buckets, then the sweep list
  void build_sweep();
  void index_atoms();
  int canonical(tagint t) const
  {
    return canonical_by_array ? canonical_by_tag[t] : canonical_hash.at(t);
  }
  template <bool GHOSTS, bool TRICLINIC> void collect_pairs();
  // the cell grid as the list scan reads it: copies of the box, the grid and this rank's
  // place (first, last: at the low, high end of the processor grid), which the scan's
  // stores could otherwise alias
  struct CellGrid {
    double boxlo[3], prd[3];
    double lo[3], hi[3];    // this rank's sub-domain, fractional
    int ncell[3];
    const int *bucket_offset[3];    // per dimension and cell place: the bucket's term
    bool periodic[3], first[3], last[3];
  };
  std::vector<int> bucket_offset;    // cell_grid()'s terms
  CellGrid cell_grid();
  template <bool GHOSTS, bool TRICLINIC>
  int pair_bucket(const CellGrid &g, const double *xi, const double *xj) const;
  void image(int k, int c, int8_t *img) const;
  // the step's sweep, compiled for the scene: GHOSTS: canonical copies may be ghosts
  // (several ranks); VREMAP: Lees-Edwards image velocities; VIRIAL: tally the impulse
  // virial (global and/or per atom)
  template <bool GHOSTS, bool VREMAP, bool VIRIAL> void sweep_phases(double dt);
  int prepare_active(Scratch &s, int first, int last, double dt) const;
  template <bool GHOSTS, bool VREMAP, bool VIRIAL>
  void sweep_block(const Scratch &s, int n, double dt, double *part,
                   const DPDRotAsym::Tally &tally);
  void virial_reduce(int nitems);

  // the virial of the step besides the global one: the antisymmetric part and the
  // per-atom values (canonical copies, ghosts included), zeroed by virial_setup()
  DPDRot::SweptPair *pair;        // the pair style's contract (init): lists, the request for A
  double asym_virial[DPDRotAsym::NASYM];
  std::vector<double> asym_vatom;
  std::vector<double> type_vir;    // (ntypes + 1)^2 rows of NTYPEROW
  DPDRotAsym::Tally asym;         // this step's targets of A (nullptr: not tallied)
  bool reverse_virial;            // the reverse comm carries per-atom virials, not kicks
  void virial_setup();
  void tally_virial(int ci, int cj, const double *del, const double *J, double inv_dt,
                    double *part, const DPDRotAsym::Tally &tally);
};

}    // namespace LAMMPS_NS

#endif
#endif
