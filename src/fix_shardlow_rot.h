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
#include "pair_dpd_rot.h"

#include "dpd_rot_noise.h"
#include "dpd_rot_shardlow.h"
#include "dpdrot_asym_virial.h"

#include <cstdint>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace LAMMPS_NS {

class FixShardlowRot : public Fix {
 public:
  FixShardlowRot(class LAMMPS *, int, char **);

  int setmask() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  void setup(int) override;
  void initial_integrate(int) override;
  void post_run() override;

  // The stress of noncentral forces (computes pressure/rot and stress/rot/atom): this
  // rank's antisymmetric virial A of the step's impulses (J/dt along r_ij, as the
  // virial), xy xz yz, and per atom (rows of 3, owned atoms), tallied on the steps of the
  // virial when the pair style has a request (PairDPDRot::request_asymmetric_virial).
  // The per-atom virial (vatom, and A) of pairs with a ghost canonical copy reaches the
  // owner within the step.
  const double *asymmetric_virial() const { return asym_virial; }
  const double *asymmetric_vatom() const { return asym.atom; }
  // this rank's virial per type pair of the step's impulses (DPDRotAsym::BYTYPE request:
  // rows of NTYPEROW, see DPDRotAsym::Tally), on the steps of the global virial
  const double *type_virial() const { return type_vir.empty() ? nullptr : type_vir.data(); }

  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;

 private:
  // one candidate pair of the sweep as the list scan finds it: the two copies (local or
  // ghost) whose positions form the pair, their tags and its (colour, cell) bucket. Only
  // these records are sorted; what the sweep reads of a pair is stored in sweep order.
  struct Candidate {
    tagint tag_i, tag_j;
    int i, j;             // positional copies, tag(i) < tag(j)
    int bucket;           // colour * ncells + cell
  };

  // what every step reads of a swept pair to find whether it is in range
  struct SweepReach {
    int i, j;
    double cutsq;
  };

  static constexpr int SWEEP_STRIDE = 16;    // interleaving of a cell's pairs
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
  PairDPDRot::View pair_view;     // coefficients, kT, seed of the pair style (init)
  class NeighList *list;
  bool own_pairs = false;         // the pairs come from pair_style dpd/rot's own cells
  bigint built_at;                // neighbor build the sweep list belongs to
  // the last build's candidates, and order_sweep's buffer (kept: no allocation per build)
  std::vector<Candidate> candidates, candidates_sorted;
  std::vector<int> sort_slots, bucket_begin;    // order_sweep's counting sorts
  // the swept pairs in sweep order: reach[k], prep[k] and core[k] are pair k;
  // pairs [colour_begin[c], colour_begin[c+1]) have colour c
  std::vector<int> colour_begin;
  std::vector<SweepReach> reach;
  // the pairs in range of a block of swept pairs (SWEEP_BLOCK of one colour): lanes
  // [0, n), each with its index in the sweep (active_k), its geometry and its update
  // coefficients (positions and noise stay fixed during the sweep); found in a
  // branch-free pass, so that no loop mispredicts on the skin shell
  std::vector<int> active_k;
  // what the coefficient lanes read: per swept pair its tags, type pair and inertia terms
  // (order_sweep), per type pair its mode constants (set_constants, at each build and
  // time step); the envelope of the lanes (ENV_GENERAL: the scalar passes) and the lanes
  struct PrepPair {
    tagint tag_i, tag_j;
    int mode;             // index in modes and pair_view: itype * pair_view.stride + jtype
    bool shear;
    DPDRot::InertiaConstants inertia;
  };
  std::vector<PrepPair> prep;
  // what the sequential sweep reads of each swept pair, one cache line per pair
  struct alignas(64) SweepCore {
    int ci, cj;
    double lam_ij;
    DPDRot::PairInertia inertia;
    bool shear;
    int8_t img_i[3], img_j[3];
  };
  std::vector<SweepCore> core;
  std::vector<DPDRot::ModeConstants> modes;
  DPDRot::Envelope lanes_env = DPDRot::ENV_GENERAL;
  bigint constants_at = -1;
  double constants_dt = 0.0;
  DPDRot::UpdateLanes lanes;
  DPDRot::PairNoise::Lanes noise_lanes;
  void set_constants(double dt);
  std::vector<double> dv, dw;     // increments of ghost canonical copies (reverse comm)
  // what a pair reads of each of its two copies (index_atoms, per copy at the last build):
  // the copy's radius, type, canonical copy and periodic image relative to it (Lees-Edwards
  // velocity offset), and the canonical copy's velocity and spin change per unit impulse
  // (inv_inertia 0 for a frozen spin, -1 for zero radius)
  struct CopyRow {
    double radius, inv_mass, inv_inertia;
    int type, canonical;
    int8_t img[3];
  };
  std::vector<CopyRow> copies;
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
  // candidate pairs with their (colour, cell) buckets, then the pairs in sweep order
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
  void order_sweep();
  int prepare_active(int first, int last, double dt);
  // GHOSTS: canonical copies may be ghosts (several ranks); VREMAP: Lees-Edwards image
  // velocities; VIRIAL: accumulate the impulse virial (global and/or per atom)
  template <bool GHOSTS, bool VREMAP, bool VIRIAL> void sweep_block(int n, double dt);

  // the virial of the step besides the global one: the antisymmetric part and the
  // per-atom values (canonical copies, ghosts included), zeroed by virial_setup()
  PairDPDRot *pair;               // the pair style (init): the request for A
  double asym_virial[DPDRotAsym::NASYM];
  std::vector<double> asym_vatom;
  std::vector<double> type_vir;    // (ntypes + 1)^2 rows of NTYPEROW
  DPDRotAsym::Tally asym;         // this step's targets of A (nullptr: not tallied)
  bool reverse_virial;            // the reverse comm carries per-atom virials, not kicks
  void virial_setup();
  void tally_virial(int ci, int cj, const double *del, const double *J, double inv_dt);
};

}    // namespace LAMMPS_NS

#endif
#endif
