/* -*- c++ -*- ----------------------------------------------------------
   DPD-ROT: the sweep list of fix shardlow/rot (no LAMMPS dependency).

   At each neighbor build the fix scans its list for the candidate pairs (within
   cutoff + skin, each once, with the bucket colour * ncells + cell of its midpoint)
   and the copies of the atoms; this class turns them into LAMMPS SSA's three levels:

     phases (colours)  -> work items (the non-empty cells of a colour)  -> pairs

   Two work items of one phase never share an atom (their cells are a cell apart), so
   they may be swept in any order or at once (threads); within an item the pairs are
   swept in a fixed order: by tags, dealt out with a stride (STRIDE) so that consecutive
   pairs rarely share an atom. What the sweep reads of a pair is stored in that order,
   one array per field (structure of arrays): its reach (every step), its coefficient
   lanes' inputs and its sequential update's.
------------------------------------------------------------------------- */

#ifndef DPDROT_SWEEP_LIST_H
#define DPDROT_SWEEP_LIST_H

#include "dpd_rot_kernel.h"
#include "dpd_rot_shardlow.h"

#include <cstdint>
#include <vector>

namespace DPDRot {

// what a pair reads of each copy (owned or ghost) of an atom: the copy's radius, type, its
// canonical copy and periodic image relative to it (the Lees-Edwards velocity offset), and
// the canonical copy's velocity and spin change per unit impulse (inv_inertia 0 for a
// frozen spin, -1 for zero radius)
struct SweepCopy {
  double radius, inv_mass, inv_inertia;
  int type, canonical;
  int8_t img[3];
};

// one candidate pair as the list scan finds it: its two positional copies (tag_i < tag_j)
// and its bucket colour * ncells + cell
struct SweepCandidate {
  int64_t tag_i, tag_j;
  int i, j;
  int bucket;
};

// the per-type-pair tables the list reads, flat at index itype * stride + jtype
struct SweepTypeTables {
  const Kind *kinds;
  const double *cutsq;
  int stride;
};

class SweepList {
 public:
  static constexpr int STRIDE = 16;    // interleaving of a cell's pairs

  // phase c holds the items [phase_begin[c], phase_begin[c + 1]), item w the pairs
  // [item_begin[w], item_begin[w + 1])
  std::vector<int> phase_begin, item_begin;

  // per pair, in sweep order. Reach: its two positional copies and squared cutoff.
  std::vector<int> i, j;
  std::vector<double> cutsq;
  // the coefficient lanes: tags (the noise), type pair (index of the mode constants),
  // shear, and the inverse masses of its modes
  std::vector<int64_t> tag_i, tag_j;
  std::vector<int> mode;
  std::vector<uint8_t> shear;
  std::vector<double> mu_par, inv_mu_par, mu_rot;
  // the sequential update: canonical copies, lambda_ij, inverse masses and moments, and
  // the images of i's and j's copies (6 per pair)
  std::vector<int> ci, cj;
  std::vector<double> lam_ij, inv_mi, inv_mj, inv_Ii, inv_Ij;
  std::vector<int8_t> img;
  // the envelope of every pair, or ENV_GENERAL where they differ (or lanes do not pay)
  Envelope uniform_env = ENV_GENERAL;

  int npairs() const { return static_cast<int>(i.size()); }
  int nphases() const { return static_cast<int>(phase_begin.size()) - 1; }
  int nitems() const { return static_cast<int>(item_begin.size()) - 1; }

  // The list of one build from its candidates (reordered in place; tags in [0,
  // tag_range)) over nphases * ncells buckets and the atoms' copies, its items' pairs
  // written on nthreads OpenMP threads (the same list for any number). Returns -1, or the
  // first index in sweep order of a pair with shear friction and an atom of zero radius
  // (the caller's error).
  int build(std::vector<SweepCandidate> &candidates, int64_t tag_range, int nphases,
            int ncells, const SweepCopy *copies, const SweepTypeTables &types,
            int nthreads = 1);

 private:
  std::vector<SweepCandidate> sorted;        // build's buffer (kept: no allocation per build)
  // its counting sorts: each thread's places per key, the first place of each key
  std::vector<int> slots, tag_begin, bucket_begin;
  void resize(int n);
};

}    // namespace DPDRot

#endif
