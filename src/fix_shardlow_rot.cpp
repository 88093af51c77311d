/* ----------------------------------------------------------------------
   DPD-ROT: fix shardlow/rot.

   Shardlow splitting for pair style dpd/rot: the pair style computes only the
   conservative forces (integrated by fix nve/sphere or mvv/rot), while this fix
   sweeps the pairs at the start of every step and integrates each pair's friction
   and noise exactly (DPDRot::pair_update_coefficients, apply_pair_update),
   conserving linear and angular momentum to round-off.

   Parallel sweep, independent of the decomposition: space is cut into a global grid
   of cells no smaller than cutoff + skin (in fractional coordinates), each pair
   belongs to the cell of its midpoint at the last neighbor build, and the cells are
   coloured by the parity of their indices (the last cell of an odd periodic row gets a
   third colour). Two pairs that share a particle lie in the same or in adjacent cells,
   so the pairs of one colour in different cells are independent: a rank processes the cells whose
   centres it owns, each cell's pairs in an order fixed by their tags, and the
   colours follow one another with a forward communication of velocities and spins
   before and a reverse communication of their increments after (8 to 27 colours). Every particle is
   changed in one cell per colour, on one rank, through one copy, so the result does
   not depend on the number of ranks. A pair reads and changes the canonical copy of
   each particle (the owned one, else one ghost); a periodic image adds its Lees-Edwards
   velocity offset. On one rank every canonical copy is owned, so the sweep needs no
   communication and the pair style's neighbor list (each pair once) suffices; on
   several ranks a cell can hold pairs of two ghosts, so the fix takes every pair of
   two copies from the pair style's cells (or a LAMMPS list with ghost pairs) and
   needs a larger ghost cutoff.
------------------------------------------------------------------------- */

#include "fix_shardlow_rot.h"

#include "dpdrot_box.h"
#include "dpdrot_rows.h"
#include "dpdrot_threads.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

using namespace LAMMPS_NS;
using namespace FixConst;

/* velocity of the periodic image n (box vectors) relative to its original under fix
   deform remap v, as LAMMPS's own ghost communication adds it: u += sign h_rate n */
static inline void add_image_velocity(const double *h_rate, const int n0, const int n1,
                                      const int n2, const double sign, double *u)
{
  u[0] += sign * (n0 * h_rate[0] + n1 * h_rate[5] + n2 * h_rate[4]);
  u[1] += sign * (n1 * h_rate[1] + n2 * h_rate[3]);
  u[2] += sign * (n2 * h_rate[2]);
}

/* What an integrator fix says about the spins it moves: fix mvv/rot (and any fix that
   answers them) through LAMMPS's extract, "inertia" (k of I = k m R^2, a double) and
   "nospin_group" (the group whose spins it keeps constant, -1 for none, an int); stock fix
   nve/sphere (and its /omp variant) by its style: in 3d it moves every spin of its group
   with k = 0.4 (its disc option, k = 0.5, exists in 2d only). */
namespace {
constexpr double INERTIA_UNKNOWN = 0.0, INERTIA_MUST_BE_GIVEN = -1.0;
bool is_nve_sphere(const Fix *fix) { return utils::strmatch(fix->style, "^nve/sphere"); }
double spin_inertia_factor(Fix *fix, int dimension)
{
  int dim = -1;
  const auto *k = static_cast<const double *>(fix->extract("inertia", dim));
  if (k && dim == 0) return *k;
  if (is_nve_sphere(fix))
    return dimension == 3 ? DPDRot::SOLID_SPHERE_INERTIA : INERTIA_MUST_BE_GIVEN;
  return INERTIA_UNKNOWN;
}
/* the group whose spins an integrator fix keeps constant: -1 for none, -2 for integrators
   this fix does not know */
constexpr int NOSPIN_UNKNOWN = -2;
int spin_frozen_group(Fix *fix)
{
  int dim = -1;
  const auto *g = static_cast<const int *>(fix->extract("nospin_group", dim));
  if (g && dim == 0) return *g;
  if (is_nve_sphere(fix)) return -1;
  return NOSPIN_UNKNOWN;
}
}    // namespace

FixShardlowRot::FixShardlowRot(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), inertia(DPDRot::SOLID_SPHERE_INERTIA), inertia_keyword(0.0),
    nospin_keyword(-1), pair_view(),
    list(nullptr), built_at(-1), ghost_pairs(false), canonical_by_array(true), ncell{1, 1, 1},
    ncolour{1, 1, 1}, ncolours(0), cell_min(0.0), pair(nullptr), asym_virial{0.0, 0.0, 0.0},
    reverse_virial(false)
{
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "inertia") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix shardlow/rot inertia", error);
      inertia_keyword = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(inertia_keyword > 0.0))
        error->all(FLERR, "Fix shardlow/rot inertia factor must be > 0, got {}", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "nospin") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix shardlow/rot nospin", error);
      if (group->find(arg[iarg + 1]) < 0)
        error->all(FLERR, "Fix shardlow/rot nospin group {} does not exist", arg[iarg + 1]);
      nospin_id = arg[iarg + 1];
      iarg += 2;
    } else {
      error->all(FLERR, "Unknown fix shardlow/rot keyword: {}", arg[iarg]);
    }
  }
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag)
    error->all(FLERR, "Fix shardlow/rot requires atom_style sphere (radius, rmass, omega)");
  comm_forward = 6;
  comm_reverse = 9;    // kicks: 6; per-atom virial: 6 + 3 antisymmetric
  virial_global_flag = 1;
  virial_peratom_flag = 1;
  thermo_virial = 1;
}

int FixShardlowRot::setmask()
{
  return INITIAL_INTEGRATE;
}

void FixShardlowRot::init()
{
  // any pair style that offers the contract (dpd/rot and its variants; not hybrid)
  pair = dynamic_cast<DPDRot::SweptPair *>(force->pair);
  if (!pair)
    error->all(FLERR, "Fix shardlow/rot requires pair_style dpd/rot (not inside hybrid), "
               "found pair_style {}", force->pair_style ? force->pair_style : "none");
  // the pair style (initialised just before) keeps the conservative forces, this fix
  // takes the friction and noise
  pair->use_conservative_only();
  pair_view = pair->view();
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "Fix shardlow/rot requires ghost velocities: use comm_modify vel yes");

  // a second sweep would integrate every pair's friction and noise twice per step (a
  // solvent started from rest heats to about twice kT): one fix, whatever its group
  for (auto &other : modify->get_fix_by_style("^shardlow/rot"))
    if (other != this)
      error->all(FLERR, "Fix shardlow/rot {} and fix {} are both defined: use one fix "
                 "shardlow/rot (it sweeps every pair of its group)", id, other->id);

  // the sweep must act before the Verlet half step that uses the new velocities
  bool seen_self = false;
  for (auto &ifix : modify->get_fix_list()) {
    if (ifix == this) seen_self = true;
    else if (ifix->time_integrate && !seen_self)
      error->all(FLERR, "Fix shardlow/rot must be defined before the integrator fix {} ({})",
                 ifix->id, ifix->style);
  }
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "Fix shardlow/rot does not support run_style respa: use run_style verlet");
  resolve_inertia();
  resolve_frozen_spins();

  noise = DPDRot::PairNoise(static_cast<uint32_t>(pair_view.seed), DPDRot::STREAM_PAIR_UPDATE);
  ghost_pairs = comm->nprocs > 1;
  // the sweep's cells belong to ranks by their place in the processor grid
  if (ghost_pairs && comm->style != Comm::BRICK)
    error->all(FLERR, "Fix shardlow/rot on several MPI ranks needs comm_style brick "
               "(a processor grid), not comm_style tiled");
  // one rank: the pair style's half list (its own, or LAMMPS's shared); several ranks:
  // each pair once, also between ghosts, from the pair style's cells where it has its own
  // list, else LAMMPS's half list with ghost neighbors (newton off: j > i), which LAMMPS
  // builds only from standard bins
  // (a LAMMPS list arrives through init_list; with the same requests as the last run
  // LAMMPS keeps the lists and does not call it again: list keeps its value)
  own_pairs = pair->own_neighbor_list() != nullptr;
  if (ghost_pairs && own_pairs) pair->request_ghost_pairs();
  else if (ghost_pairs) {
    if (neighbor->style != Neighbor::BIN)
      error->all(FLERR, "Fix shardlow/rot on several MPI ranks needs neighbor style bin "
                 "(a list with ghost pairs) where pair_style dpd/rot uses LAMMPS's list");
    neighbor->add_request(this, NeighConst::REQ_GHOST | NeighConst::REQ_NEWTON_OFF);
  } else if (own_pairs) list = pair->own_neighbor_list();
  else neighbor->add_request(this);
  cell_min = force->pair->cutforce + neighbor->skin;

  // every pair whose midpoint lies in a cell this rank owns must be present
  const double need = required_ghost_cutoff();
  if (ghost_pairs && comm->get_comm_cutoff() < need) {
    comm->cutghostuser = need;
    if (comm->me == 0)
      utils::logmesg(lmp, "Fix shardlow/rot: ghost cutoff raised to {:.6g}\n", need);
  }
}

/* one inertia factor for the spins: the integrators' (fix mvv/rot's inertia keyword, fix
   nve/sphere's 0.4, or 0.5 with disc); an inertia keyword here may only repeat it, and
   is the factor used under integrators this fix does not know */
void FixShardlowRot::resolve_inertia()
{
  inertia = inertia_keyword > 0.0 ? inertia_keyword : DPDRot::SOLID_SPHERE_INERTIA;
  const Fix *source = nullptr;
  for (auto &ifix : modify->get_fix_list()) {
    double k = ifix->time_integrate ? spin_inertia_factor(ifix, domain->dimension)
                                    : INERTIA_UNKNOWN;
    if (k == INERTIA_MUST_BE_GIVEN) {
      if (!(inertia_keyword > 0.0))
        error->all(FLERR, "Fix shardlow/rot cannot read the inertia factor of fix {} ({}) in "
                   "2d (0.4, or 0.5 with disc): give it with the inertia keyword",
                   ifix->id, ifix->style);
      k = inertia_keyword;
    }
    if (k <= 0.0) continue;
    if (!source) {
      source = ifix;
      if (!(inertia_keyword > 0.0)) inertia = k;
    }
    if (k == inertia) continue;
    if (inertia_keyword > 0.0)
      error->all(FLERR,
                 "Fix shardlow/rot inertia {} does not match the inertia factor {} of fix {} "
                 "({}): give both the same factor, or drop the keyword to use the integrator's",
                 inertia_keyword, k, ifix->id, ifix->style);
    error->all(FLERR,
               "Fix shardlow/rot: fixes {} and {} integrate spins with different inertia "
               "factors {} and {}, and this fix has one", source->id, ifix->id, inertia, k);
  }
}

/* the spins that stay constant (an infinite moment of inertia in the pair update): those
   the integrator fix of each atom keeps constant (fix mvv/rot's nospin group); a nospin
   keyword here may only repeat that, and decides under integrators this fix does not
   know */
void FixShardlowRot::resolve_frozen_spins()
{
  nospin_keyword = -1;
  if (!nospin_id.empty()) {
    nospin_keyword = group->find(nospin_id);
    if (nospin_keyword < 0)
      error->all(FLERR, "Fix shardlow/rot nospin group {} does not exist", nospin_id);
  }
  spin_owners.clear();
  for (auto &ifix : modify->get_fix_list()) {
    if (!ifix->time_integrate) continue;
    const int g = spin_frozen_group(ifix);
    if (g == NOSPIN_UNKNOWN) continue;
    spin_owners.push_back({ifix->groupbit, g < 0 ? 0 : group->bitmask[g]});
    // every atom of both groups must have the same verdict
    if (nospin_id.empty()) continue;
    const int keyword_bit = group->bitmask[nospin_keyword];
    const int fix_bit = spin_owners.back().second;
    const int *const mask = atom->mask;
    tagint first = MAXTAGINT, first_all;
    for (int i = 0; i < atom->nlocal; i++)
      if ((mask[i] & groupbit) && (mask[i] & ifix->groupbit) &&
          !(mask[i] & fix_bit) != !(mask[i] & keyword_bit))
        first = std::min(first, atom->tag[i]);
    MPI_Allreduce(&first, &first_all, 1, MPI_LMP_TAGINT, MPI_MIN, world);
    if (first_all != MAXTAGINT)
      error->all(FLERR,
                 "Fix shardlow/rot nospin group {} does not match the nospin group {} of fix {} "
                 "({}) at atom {}: give both the same group, or drop the keyword to use the "
                 "integrator's",
                 nospin_id, g < 0 ? "(none)" : group->names[g], ifix->id, ifix->style, first_all);
  }
}

/* whether the spin of atom i (owned or ghost) stays constant */
bool FixShardlowRot::spin_frozen(int i) const
{
  const int m = atom->mask[i];
  for (const auto &owner : spin_owners)
    if (m & owner.first) return m & owner.second;
  return nospin_keyword >= 0 && (m & group->bitmask[nospin_keyword]);
}

void FixShardlowRot::init_list(int, NeighList *ptr)
{
  list = ptr;
}

/* errors about the box show at setup (also for run 0); no impulses exist yet */
void FixShardlowRot::setup(int vflag)
{
  v_init(vflag);
  virial_setup();
  check_setup();
  built_at = -1;    // atoms, lists and coefficients may all have changed since the last run
  set_constants(update->dt);
}

/* a cell whose centre a rank owns reaches half a cell beyond its sub-domain, and the
   particles of its pairs sit up to half a pair distance (< cutoff + skin) further, at
   the last neighbor build. For a box that changes (fix deform, shrink-wrapping) the
   bound holds for any box: cells are shorter than 1.5 (cutoff + skin) along periodic
   dimensions (>= 2 per row) and than 2 (cutoff + skin) along the others. */
double FixShardlowRot::required_ghost_cutoff() const
{
  double half_cell = 0.0;
  if (domain->deform_flag || domain->nonperiodic == 2) {
    half_cell = (domain->nonperiodic ? 1.0 : 0.75) * cell_min;
  } else {
    double width[3];
    box_widths(domain, width);
    for (int d = 0; d < 3; d++)
      half_cell = std::max(half_cell, 0.5 * width[d] / std::max(1, cell_count(width[d])));
  }
  return half_cell + 0.5 * cell_min + neighbor->skin;
}

int FixShardlowRot::cell_count(double width) const
{
  return std::max(1, static_cast<int>(width / cell_min));
}

void FixShardlowRot::check_setup()
{
  double width[3];
  box_widths(domain, width);
  const int periodic[3] = {domain->xperiodic, domain->yperiodic, domain->zperiodic};
  for (int d = 0; d < 3; d++) {
    const int n = cell_count(width[d]);
    if (periodic[d] && n < 2)
      error->all(FLERR,
                 "Fix shardlow/rot needs periodic box widths of at least 2 (cutoff + skin) "
                 "= {}, found {} along {}", 2.0 * cell_min, width[d], "xyz"[d]);
    ncell[d] = n;
    // parity colours; an odd periodic row closes with a third colour
    ncolour[d] = ncell[d] == 1 ? 1 : (periodic[d] && ncell[d] % 2) ? 3 : 2;
  }
  // Ghosts are exchanged only between colours whose classes differ along a dimension
  // with several ranks. Two ranks differ in their place along such a dimension, where
  // cells of one class lie a cell apart; so within a run of colours that agree there, no
  // particle is touched by two ranks, and each rank's view of the particles it touches
  // (the owners' values before the run plus its own increments) is exact. The colour
  // order, and with it the trajectory, is that of any other decomposition.
  ncolours = ncolour[0] * ncolour[1] * ncolour[2];
  exchange_before.assign(ncolours + 1, ghost_pairs);
  for (int c = 1; c < ncolours; c++) {
    const int prev[3] = {(c - 1) % ncolour[0], (c - 1) / ncolour[0] % ncolour[1],
                         (c - 1) / (ncolour[0] * ncolour[1])};
    const int cur[3] = {c % ncolour[0], c / ncolour[0] % ncolour[1], c / (ncolour[0] * ncolour[1])};
    bool differ = false;
    for (int d = 0; d < 3; d++) differ = differ || (comm->procgrid[d] > 1 && prev[d] != cur[d]);
    exchange_before[c] = ghost_pairs && differ;
  }
  if (ghost_pairs && comm->get_comm_cutoff() < required_ghost_cutoff())
    error->all(FLERR, "Fix shardlow/rot needs a ghost cutoff of {}, have {}",
               required_ghost_cutoff(), comm->get_comm_cutoff());
}

/* the sweep list of the current neighbor build: candidate pairs (within cutoff +
   skin), each once, with the cell of its midpoint, ordered by colour, cell, tags */
void FixShardlowRot::build_sweep()
{
  if (ghost_pairs && own_pairs) list = pair->ghost_neighbor_list();
  check_setup();
  index_atoms();
  // the list scan compiled for the decomposition and the box at hand
  DPDRot::dispatch_flags(
      [&](auto ghosts, auto triclinic) {
        collect_pairs<decltype(ghosts)::value, decltype(triclinic)::value>();
      },
      ghost_pairs, domain->triclinic != 0);
  const DPDRot::SweepTypeTables types = {pair_view.kinds, cutsq_by_mode.data(), pair_view.stride};
  const int bad = sweep.build(candidates, tag_range, ncolours, ncell[0] * ncell[1] * ncell[2],
                              copies.data(), types, nthreads);
  if (bad >= 0)
    error->one(FLERR, "Fix shardlow/rot: atoms {} and {} have shear friction but zero radius",
               sweep.tag_i[bad], sweep.tag_j[bad]);
  built_at = neighbor->lastcall;
}

/* periodic image of copy k relative to the canonical copy c: their separation in box
   vectors, an integer up to round-off (h_inv has zero tilts for an orthogonal box) */
inline void FixShardlowRot::image(int k, int c, int8_t *img) const
{
  if (k == c) {
    img[0] = img[1] = img[2] = 0;
    return;
  }
  const double *const xk = atom->x[k], *const xc = atom->x[c];
  const double d[3] = {xk[0] - xc[0], xk[1] - xc[1], xk[2] - xc[2]};
  const double *const h_inv = domain->h_inv;
  img[0] = static_cast<int8_t>(std::lround(h_inv[0] * d[0] + h_inv[5] * d[1] + h_inv[4] * d[2]));
  img[1] = static_cast<int8_t>(std::lround(h_inv[1] * d[1] + h_inv[3] * d[2]));
  img[2] = static_cast<int8_t>(std::lround(h_inv[2] * d[2]));
}

/* canonical copy of each atom on this rank (the owned one, else the first ghost), and
   what a pair reads of each copy: its image relative to the canonical copy and the
   canonical copy's velocity and spin change per unit impulse */
void FixShardlowRot::index_atoms()
{
  const tagint *const tag = atom->tag;
  const int nall = atom->nlocal + atom->nghost;
  tagint max_tag = 0;
  for (int i = 0; i < nall; i++) max_tag = std::max(max_tag, tag[i]);
  canonical_by_array = max_tag <= std::max<tagint>(1000000, 4 * static_cast<tagint>(nall));
  tag_range = max_tag + 1;
  canonical_hash.clear();
  if (canonical_by_array) {
    canonical_by_tag.resize(max_tag + 1);
    for (int i = nall - 1; i >= 0; i--) canonical_by_tag[tag[i]] = i;    // lowest index wins
  } else {
    canonical_hash.reserve(nall);
    for (int i = 0; i < nall; i++) canonical_hash.emplace(tag[i], i);
  }
  // dv = ftm2v J / m, as the integrators convert force to velocity; a frozen spin has an
  // infinite moment (0), a free one of zero radius none (-1: an error where a shear pair
  // needs it). The canonical copy has the lowest index: its row comes first.
  const double ftm2v = force->ftm2v;
  copies.resize(nall);
  for (int k = 0; k < nall; k++) {
    DPDRot::SweepCopy &row = copies[k];
    row.radius = atom->radius[k];
    row.type = atom->type[k];
    row.canonical = canonical(tag[k]);
    image(k, row.canonical, row.img);
    if (row.canonical == k) {
      const double R = atom->radius[k];
      row.inv_mass = ftm2v / atom->rmass[k];
      row.inv_inertia = spin_frozen(k) ? 0.0 : R > 0.0 ? ftm2v / (inertia * atom->rmass[k] * R * R)
                                                       : -1.0;
    } else {
      row.inv_mass = copies[row.canonical].inv_mass;
      row.inv_inertia = copies[row.canonical].inv_inertia;
    }
  }
}

/* the cell grid of this build, with this rank's sub-domain in fractional coordinates and
   the terms of the buckets */
FixShardlowRot::CellGrid FixShardlowRot::cell_grid()
{
  CellGrid g;
  const int periodic[3] = {domain->xperiodic, domain->yperiodic, domain->zperiodic};
  for (int d = 0; d < 3; d++) {
    g.boxlo[d] = domain->boxlo[d];
    g.prd[d] = domain->prd[d];
    g.lo[d] = domain->triclinic ? domain->sublo_lamda[d]
                                : (domain->sublo[d] - domain->boxlo[d]) / domain->prd[d];
    g.hi[d] = domain->triclinic ? domain->subhi_lamda[d]
                                : (domain->subhi[d] - domain->boxlo[d]) / domain->prd[d];
    g.ncell[d] = ncell[d];
    g.periodic[d] = periodic[d];
    g.first[d] = comm->myloc[d] == 0;
    g.last[d] = comm->myloc[d] == comm->procgrid[d] - 1;
  }
  // a bucket colour * ncells + cell is a sum of one term per dimension, of the cell's
  // place q along it: its colour class (parity; the last cell of an odd periodic row has
  // the third) and q, times their strides
  bucket_offset.resize(ncell[0] + ncell[1] + ncell[2]);
  int *offset = bucket_offset.data();
  int colour_stride = ncell[0] * ncell[1] * ncell[2], cell_stride = 1;
  for (int d = 0; d < 3; d++) {
    g.bucket_offset[d] = offset;
    for (int q = 0; q < ncell[d]; q++) {
      const int cq = (ncolour[d] == 3 && q == ncell[d] - 1) ? 2 : (ncolour[d] == 1 ? 0 : q & 1);
      offset[q] = cq * colour_stride + q * cell_stride;
    }
    offset += ncell[d];
    colour_stride *= ncolour[d];
    cell_stride *= ncell[d];
  }
  return g;
}

/* the bucket colour * ncells + cell of the midpoint of a pair's two copies, or -1 where
   this rank does not sweep this representation of the pair: on several ranks it sweeps
   the one with its midpoint in the box and in a cell whose centre lies in its sub-domain
   [lo, hi), on one rank the only one, wrapped into the box */
template <bool GHOSTS, bool TRICLINIC>
inline int FixShardlowRot::pair_bucket(const CellGrid &g, const double *xi, const double *xj) const
{
  double mid[3] = {0.5 * (xi[0] + xj[0]), 0.5 * (xi[1] + xj[1]), 0.5 * (xi[2] + xj[2])};
  double s[3];
  if (TRICLINIC) domain->x2lamda(mid, s);
  else
    for (int d = 0; d < 3; d++) s[d] = (mid[d] - g.boxlo[d]) / g.prd[d];
  int bucket = 0;
  for (int d = 0; d < 3; d++) {
    if (g.periodic[d]) {
      if (!GHOSTS) s[d] -= std::floor(s[d]);
      else if (s[d] < 0.0 || s[d] >= 1.0) return -1;
    }
    // clamped before the conversion: no branch on the pair's cell
    const int n = g.ncell[d];
    const int q = static_cast<int>(std::min(n - 1.0, std::max(0.0, std::floor(s[d] * n))));
    bucket += g.bucket_offset[d][q];
    if (!GHOSTS) continue;
    const double centre = (q + 0.5) / n;
    // non-periodic edges: cells beyond the outer sub-domains belong to them
    if (!(centre >= g.lo[d] || (g.first[d] && !g.periodic[d])) ||
        !(centre < g.hi[d] || (g.last[d] && !g.periodic[d])))
      return -1;
  }
  return bucket;
}

/* the candidate pairs of the neighbor list that carry friction, each once, with their
   bucket colour * ncells + cell */
template <bool GHOSTS, bool TRICLINIC> void FixShardlowRot::collect_pairs()
{
  const double *const x = flat_rows(atom->x);
  const int *const type = atom->type;
  const int *const mask = atom->mask;
  const tagint *const tag = atom->tag;
  const int ntotal = list->inum + list->gnum;
  const int nlocal = atom->nlocal;
  const bool newton_pair = force->newton_pair;
  const CellGrid grid = cell_grid();

  // contiguous stretches of the list, one per thread, joined in stretch order: the
  // candidates of a serial scan, in its order
  if (static_cast<int>(thread_candidates.size()) < nthreads) thread_candidates.resize(nthreads);
  std::vector<size_t> offset(nthreads + 1, 0);
  DPDRot::in_stretches(nthreads, ntotal, [&](int t, int nt, int first, int last) {
    std::vector<DPDRot::SweepCandidate> &out = nt == 1 ? candidates : thread_candidates[t];
    out.clear();
    for (int ii = first; ii < last; ii++) {
      const int i0 = list->ilist[ii];
      if (!(mask[i0] & groupbit)) continue;
      const int *const jlist = list->firstneigh[i0];
      const int jnum = list->numneigh[i0];
      for (int jj = 0; jj < jnum; jj++) {
        const int j0 = jlist[jj] & NEIGHMASK;
        if (!(mask[j0] & groupbit)) continue;
        // LAMMPS's ghost list holds each pair once with j > i, the pair style's in either
        // order; the half list of one rank too, except that without newton a pair across
        // the boundary appears from both sides
        if (GHOSTS ? (!own_pairs && j0 <= i0) : (!newton_pair && j0 >= nlocal && tag[j0] < tag[i0]))
          continue;
        const DPDRot::Kind kind = pair_view.kind(type[i0], type[j0]);
        if (pair_view.coeff(type[i0], type[j0]).gammaC <= 0.0 && !kind.shear) continue;
        const int bucket = pair_bucket<GHOSTS, TRICLINIC>(grid, x + 3 * i0, x + 3 * j0);
        if (GHOSTS && bucket < 0) continue;
        // ordered by an index, not a branch: the tags' order is a coin toss
        const int ends[2] = {i0, j0};
        const int swap = tag[j0] < tag[i0];
        const int i = ends[swap], j = ends[1 - swap];
        out.push_back({tag[i], tag[j], i, j, bucket});
      }
    }
    if (nt > 1) {
      offset[t + 1] = out.size();
#if defined(_OPENMP)
#pragma omp barrier
#pragma omp single
#endif
      {
        for (int u = 0; u < nt; u++) offset[u + 1] += offset[u];
        candidates.resize(offset[nt]);
      }
      std::copy(out.begin(), out.end(), candidates.begin() + offset[t]);
    }
  });
}

/* zero what this step's virial tallies besides the global virial (v_init zeroes that):
   the per-atom virial of every copy, since a canonical copy can be a ghost, and the
   antisymmetric part where the pair style has a request */
void FixShardlowRot::virial_setup()
{
  const int request = pair->asymmetric_request();
  const int nall = atom->nlocal + atom->nghost;
  asym = DPDRotAsym::Tally();
  if (vflag_global && (request & DPDRotAsym::GLOBAL)) {
    std::fill(asym_virial, asym_virial + DPDRotAsym::NASYM, 0.0);
    asym.global = asym_virial;
  }
  if (vflag_global && (request & DPDRotAsym::BYTYPE))
    asym.attach_by_type(type_vir, atom->ntypes, atom->type);
  if (!vflag_atom) return;
  // Fix::v_setup sizes vatom for the owned atoms and zeroes those rows only
  if (maxvatom < atom->nmax) {
    maxvatom = atom->nmax;
    memory->destroy(vatom);
    memory->create(vatom, maxvatom, 6, "shardlow/rot:vatom");
  }
  if (nall) std::fill_n(vatom[0], 6 * nall, 0.0);
  if (request & DPDRotAsym::PERATOM) {
    const size_t rows = atom->nmax;
    if (asym_vatom.size() < DPDRotAsym::NASYM * rows) asym_vatom.resize(DPDRotAsym::NASYM * rows);
    std::fill_n(asym_vatom.begin(), DPDRotAsym::NASYM * nall, 0.0);
    asym.atom = asym_vatom.data();
  }
}

void FixShardlowRot::initial_integrate(int vflag)
{
  v_init(vflag);
  virial_setup();
  // a box that changed at the end of the last step (fix deform) left the ghosts at
  // their old images: refresh them before pairs are formed across the boundary
  if (domain->box_change) comm->forward_comm();
  const double dt = update->dt;
  if (dt != constants_dt) set_constants(dt);
  if (neighbor->lastcall != built_at) build_sweep();
  // increments of ghost canonical copies: zero between colours (pack_reverse_comm)
  if (static_cast<int>(dv.size()) < 3 * atom->nmax) {
    dv.assign(3 * atom->nmax, 0.0);
    dw.assign(3 * atom->nmax, 0.0);
  }
  // a scene pays only for what it uses: one rank has no ghost canonical copies, a
  // box at rest no image velocities, most steps no virial
  DPDRot::dispatch_flags(
      [&](auto ghosts, auto vremap, auto virial) {
        sweep_phases<decltype(ghosts)::value, decltype(vremap)::value, decltype(virial)::value>(dt);
      },
      ghost_pairs, domain->deform_vremap != 0, vflag_global || vflag_atom);
  exchange_steps++;
  // the per-atom virial of ghost canonical copies goes to their owners
  if (ghost_pairs && vflag_atom) {
    reverse_virial = true;
    comm->reverse_comm(this, asym.atom ? 6 + DPDRotAsym::NASYM : 6);
    reverse_virial = false;
  }
}

void FixShardlowRot::set_threads(int n)
{
  nthreads = std::max(1, n);
}

/* Phase by phase (colour), with the ghost exchanges between them; the work items of a
   phase share no atom, so they run on nthreads threads in any order, and each item's
   share of the virial is summed in item order after the phase. Within an item, block by
   block: a block's lanes (about 200 bytes per pair in range) are swept while they are in
   cache, in the item's order. */
template <bool GHOSTS, bool VREMAP, bool VIRIAL> void FixShardlowRot::sweep_phases(double dt)
{
  if (static_cast<int>(scratch.size()) < nthreads) scratch.resize(nthreads);
  auto sweep_item = [&](int w, int thread) {
    Scratch &s = scratch[thread];
    double *const part =
        VIRIAL ? item_virial.data() + static_cast<size_t>(item_virial_row) * w : nullptr;
    // this item's targets of A: its own global and type sums, the shared per-atom rows
    DPDRotAsym::Tally tally = asym;
    if (VIRIAL && tally.global) tally.global = part + 6;
    if (VIRIAL && tally.by_type) tally.by_type = part + 6 + DPDRotAsym::NASYM;
    const int end = sweep.item_begin[w + 1];
    for (int k = sweep.item_begin[w]; k < end; k += SWEEP_BLOCK) {
      const int n = prepare_active(s, k, std::min(k + SWEEP_BLOCK, end), dt);
      sweep_block<GHOSTS, VREMAP, VIRIAL>(s, n, dt, part, tally);
    }
  };
  if (VIRIAL) {
    item_virial_row = 6 + DPDRotAsym::NASYM +
        (asym.by_type ? static_cast<int>(DPDRotAsym::type_table_size(atom->ntypes)) : 0);
    item_virial.assign(static_cast<size_t>(item_virial_row) * sweep.nitems(), 0.0);
  }
  for (int colour = 0; colour < ncolours; colour++) {
    if (exchange_before[colour]) exchange([&] { comm->forward_comm(this); });
    const int first = sweep.phase_begin[colour], last = sweep.phase_begin[colour + 1];
#if defined(_OPENMP)
    if (nthreads > 1) {
      // static: a thread takes the same stretch of the cell order (the same region of the
      // box) in every phase, so the atoms it changes stay in its core's caches
#pragma omp parallel for num_threads(nthreads) schedule(static)
      for (int w = first; w < last; w++) sweep_item(w, omp_get_thread_num());
    } else
#endif
      for (int w = first; w < last; w++) sweep_item(w, 0);
    if (exchange_before[colour + 1]) exchange([&] { comm->reverse_comm(this, 6); });
  }
  if (VIRIAL) virial_reduce(sweep.nitems());
}

/* the items' shares of the step's virial, summed in item order */
void FixShardlowRot::virial_reduce(int nitems)
{
  const double *part = item_virial.data();
  const size_t ntype = item_virial_row - 6 - DPDRotAsym::NASYM;
  for (int w = 0; w < nitems; w++, part += item_virial_row) {
    if (vflag_global)
      for (int k = 0; k < 6; k++) virial[k] += part[k];
    if (asym.global)
      for (int k = 0; k < DPDRotAsym::NASYM; k++) asym.global[k] += part[6 + k];
    if (asym.by_type)
      for (size_t k = 0; k < ntype; k++) asym.by_type[k] += part[6 + DPDRotAsym::NASYM + k];
  }
}

/* what the sweep's ghost exchanges cost on several ranks (the run's log): how many per
   step, and their wall time on the slowest rank (its waits included) */
void FixShardlowRot::post_run()
{
  if (!ghost_pairs || exchange_steps == 0) return;
  double wall = 0.0;
  MPI_Allreduce(&exchange_wall, &wall, 1, MPI_DOUBLE, MPI_MAX, world);
  const int per_step = 2 * static_cast<int>(std::count(exchange_before.begin(),
                                                       exchange_before.end() - 1, true));
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "Fix shardlow/rot: {} colours, {} ghost exchanges per step; {:.4g} s in "
                   "them over {} steps ({:.4g} us per exchange, slowest rank)\n",
                   ncolours, per_step, wall, exchange_steps,
                   1e6 * wall / (static_cast<double>(per_step) * exchange_steps));
  exchange_wall = 0.0;
  exchange_steps = 0;
}

/* positions stay fixed during the sweep: the pairs in range among the swept pairs
   [first, last) of one work item, their geometry and their noise, found where no pair
   waits for another's velocities, into the lanes [0, n) of s; returns n */
int FixShardlowRot::prepare_active(Scratch &s, int first, int last, double dt) const
{
  const double *const x = flat_rows(atom->x);
  // the geometry goes straight into the lanes: every candidate writes its slot, the count
  // advances only for pairs in range
  DPDRot::UpdateLanes &lanes = s.lanes;
  lanes.resize(SWEEP_BLOCK);
  s.active_k.resize(SWEEP_BLOCK);
  double *__restrict dx = lanes.dx.data(), *__restrict dy = lanes.dy.data(),
                     *__restrict dz = lanes.dz.data(), *__restrict rsq = lanes.rsq.data();
  int *__restrict kidx = s.active_k.data();
  const int *__restrict pi = sweep.i.data(), *__restrict pj = sweep.j.data();
  const double *__restrict cutsq = sweep.cutsq.data();
  int n = 0;
  for (int k = first; k < last; k++) {
    const double *const xi = x + 3 * pi[k], *const xj = x + 3 * pj[k];
    const double d0 = xi[0] - xj[0], d1 = xi[1] - xj[1], d2 = xi[2] - xj[2];
    const double r2 = d0 * d0 + d1 * d1 + d2 * d2;
    dx[n] = d0;
    dy[n] = d1;
    dz[n] = d2;
    rsq[n] = r2;
    kidx[n] = k;
    n += (r2 < cutsq[k]) & (r2 >= DPDRot::RSQ_MIN);
  }

  const double kT = pair_view.kT;
  const uint64_t step = static_cast<uint64_t>(update->ntimestep);
  if (sweep.uniform_env == DPDRot::ENV_GENERAL) {
    // the scalar pass (pair_update, library exp), for envelopes the lanes do not evaluate
    // and builds whose vectors are too narrow to pay
    DPDRot::PairUpdate out{};
    double xi_par = 0.0, xi[3] = {0.0, 0.0, 0.0};
    for (int a = 0; a < n; a++) {
      const int k = kidx[a];
      const int mode = sweep.mode[k];
      const DPDRot::InertiaConstants m = {sweep.mu_par[k], sweep.inv_mu_par[k], sweep.mu_rot[k]};
      DPDRot::dispatch_friction(pair_view.kinds[mode], [&](auto spec) {
        using S = decltype(spec);
        noise.draw<DPDRot::NOISE_GAUSSIAN, S::shear>(step, sweep.tag_i[k], sweep.tag_j[k],
                                                    xi_par, xi);
        DPDRot::pair_update<S::env, DPDRot::ExpLibrary, false, S::shear>(
            dx[a], dy[a], dz[a], rsq[a], modes[mode], m, kT, dt, xi_par, xi[0], xi[1], xi[2],
            out);
      });
      lanes.set(a, out);
    }
    return n;
  }

  // the coefficient pass on SIMD lanes: the noise of the lanes' tags, then the update,
  // which gathers each lane's constants by its index in the sweep list
  DPDRot::PairNoise::Lanes &nl = s.noise;
  nl.resize(n);
  {
    const int64_t *__restrict ti = sweep.tag_i.data(), *__restrict tj = sweep.tag_j.data();
    const uint8_t *__restrict sh = sweep.shear.data();
    uint64_t *__restrict tag_i = nl.tag_i.data(), *__restrict tag_j = nl.tag_j.data();
    uint8_t *__restrict shear = nl.shear.data();
    for (int a = 0; a < n; a++) {
      const int k = kidx[a];
      tag_i[a] = ti[k];
      tag_j[a] = tj[k];
      shear[a] = sh[k];
    }
  }
  noise.gaussian_lanes(n, step, nl, lanes.xi_par.data(), lanes.xi0.data(), lanes.xi1.data(),
                       lanes.xi2.data());
  const DPDRot::LaneSources src = {kidx, sweep.mode.data(), modes.data(), sweep.mu_par.data(),
                                   sweep.inv_mu_par.data(), sweep.mu_rot.data()};
  DPDRot::dispatch_fixed_envelope(sweep.uniform_env, [&](auto env) {
    DPDRot::pair_update_lanes<decltype(env)::value>(n, kT, dt, src, lanes);
  });
  return n;
}

/* per type pair: the squared cutoff and the mode constants, which depend on the time
   step */
void FixShardlowRot::set_constants(double dt)
{
  const double kT = pair_view.kT;
  const int ntypes = atom->ntypes;
  const int stride = pair_view.stride;
  modes.resize(static_cast<size_t>(stride) * stride);
  cutsq_by_mode.assign(static_cast<size_t>(stride) * stride, 0.0);
  for (int it = 1; it <= ntypes; it++)
    for (int jt = 1; jt <= ntypes; jt++) {
      modes[it * stride + jt] =
          DPDRot::mode_constants(pair_view.coeff(it, jt), pair_view.kind(it, jt).shear, kT, dt);
      cutsq_by_mode[it * stride + jt] = force->pair->cutsq[it][jt];
    }
  constants_dt = dt;
}

/* the pair updates of lanes [0, n) of s, in order */
template <bool GHOSTS, bool VREMAP, bool VIRIAL>
void FixShardlowRot::sweep_block(const Scratch &s, int n, double dt, double *part,
                                 const DPDRotAsym::Tally &tally)
{
  double *const v = flat_rows(atom->v);
  double *const omega = flat_rows(atom->omega);
  const int *const mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double inv_dt = 1.0 / dt;
  // Lees-Edwards: a periodic image moves with the box (fix deform remap v)
  const double *const h_rate = domain->h_rate;
  const int deform_bit = domain->deform_groupbit;
  // an owned copy changes in place; a ghost canonical copy collects its increment
  auto kick = [&](int c, const double *dvel, const double *dspin) {
    double *vc = (!GHOSTS || c < nlocal) ? v + 3 * c : &dv[3 * c];
    double *wc = (!GHOSTS || c < nlocal) ? omega + 3 * c : &dw[3 * c];
    for (int d = 0; d < 3; d++) {
      vc[d] += dvel[d];
      wc[d] += dspin[d];
    }
  };

  const DPDRot::UpdateLanes &lanes = s.lanes;
  double dvij[3], wi[3], wj[3], J[3];
  DPDRot::PairUpdate pu;
  for (int a = 0; a < n; a++) {
    const int k = s.active_k[a];
    const int ci = sweep.ci[k], cj = sweep.cj[k];
    const double del[3] = {lanes.dx[a], lanes.dy[a], lanes.dz[a]};
    lanes.get(a, pu);

    // ghost canonical copies carry the increments of this colour in dv, dw (owned ones
    // have zero there)
    for (int d = 0; d < 3; d++) {
      dvij[d] = v[3 * ci + d] - v[3 * cj + d];
      wi[d] = omega[3 * ci + d];
      wj[d] = omega[3 * cj + d];
      if (GHOSTS) {
        dvij[d] += dv[3 * ci + d] - dv[3 * cj + d];
        wi[d] += dw[3 * ci + d];
        wj[d] += dw[3 * cj + d];
      }
    }
    if (VREMAP) {
      const int8_t *const img = sweep.img.data() + 6 * static_cast<size_t>(k);
      if (mask[ci] & deform_bit) add_image_velocity(h_rate, img[0], img[1], img[2], 1.0, dvij);
      if (mask[cj] & deform_bit) add_image_velocity(h_rate, img[3], img[4], img[5], -1.0, dvij);
    }
    const bool shear = sweep.shear[k];
    const double lam_ij = sweep.lam_ij[k], lam_ji = 1.0 - lam_ij;
    if (shear) DPDRot::apply_pair_update<true>(pu, del, dvij, wi, wj, lam_ij, lam_ji, J);
    else DPDRot::apply_pair_update<false>(pu, del, dvij, wi, wj, lam_ij, lam_ji, J);
    const double inv_mi = sweep.inv_mi[k], inv_mj = sweep.inv_mj[k];

    double dvel_i[3] = {J[0] * inv_mi, J[1] * inv_mi, J[2] * inv_mi};
    double dvel_j[3] = {-J[0] * inv_mj, -J[1] * inv_mj, -J[2] * inv_mj};
    double dspin_i[3] = {0.0, 0.0, 0.0}, dspin_j[3] = {0.0, 0.0, 0.0};
    if (shear) {
      const double mom[3] = {del[1] * J[2] - del[2] * J[1], del[2] * J[0] - del[0] * J[2],
                             del[0] * J[1] - del[1] * J[0]};
      const double si = lam_ij * sweep.inv_Ii[k], sj = lam_ji * sweep.inv_Ij[k];
      for (int d = 0; d < 3; d++) {
        dspin_i[d] = -si * mom[d];
        dspin_j[d] = -sj * mom[d];
      }
    }
    kick(ci, dvel_i, dspin_i);
    kick(cj, dvel_j, dspin_j);
    if (VIRIAL) tally_virial(ci, cj, del, J, inv_dt, part, tally);
  }
}

/* the impulse over the step acts as the mean force J/dt along r_ij; each pair is swept
   once, on one rank, and each canonical copy gets half of it. The global sums go to the
   work item's share (part, tally's global and type rows). */
void FixShardlowRot::tally_virial(int ci, int cj, const double *del, const double *J,
                                  double inv_dt, double *part, const DPDRotAsym::Tally &tally)
{
  const double w[6] = {del[0] * J[0] * inv_dt, del[1] * J[1] * inv_dt, del[2] * J[2] * inv_dt,
                       del[0] * J[1] * inv_dt, del[0] * J[2] * inv_dt, del[1] * J[2] * inv_dt};
  if (vflag_global)
    for (int k = 0; k < 6; k++) part[k] += w[k];
  if (vflag_atom)
    for (int k = 0; k < 6; k++) {
      vatom[ci][k] += 0.5 * w[k];
      vatom[cj][k] += 0.5 * w[k];
    }
  tally(ci, cj, atom->nlocal, 1, J[0] * inv_dt, J[1] * inv_dt, J[2] * inv_dt, del[0], del[1],
        del[2]);
}

int FixShardlowRot::pack_forward_comm(int n, int *list_, double *buf, int pbc_flag, int *pbc)
{
  const double *const *const v = atom->v;
  const double *const *const omega = atom->omega;
  const int *const mask = atom->mask;
  // ghost images across a Lees-Edwards boundary move with the box (fix deform remap v);
  // pbc[3..5] repeat pbc[1..2] for a tilted box, and an orthogonal box has no tilt rate
  double du[3] = {0.0, 0.0, 0.0};
  if (pbc_flag && domain->deform_vremap)
    add_image_velocity(domain->h_rate, pbc[0], pbc[1], pbc[2], 1.0, du);
  int m = 0;
  for (int k = 0; k < n; k++) {
    const int j = list_[k];
    const bool shift = pbc_flag && domain->deform_vremap && (mask[j] & domain->deform_groupbit);
    buf[m++] = v[j][0] + (shift ? du[0] : 0.0);
    buf[m++] = v[j][1] + (shift ? du[1] : 0.0);
    buf[m++] = v[j][2] + (shift ? du[2] : 0.0);
    buf[m++] = omega[j][0];
    buf[m++] = omega[j][1];
    buf[m++] = omega[j][2];
  }
  return m;
}

void FixShardlowRot::unpack_forward_comm(int n, int first, double *buf)
{
  double **v = atom->v;
  double **omega = atom->omega;
  int m = 0;
  for (int i = first; i < first + n; i++) {
    v[i][0] = buf[m++];
    v[i][1] = buf[m++];
    v[i][2] = buf[m++];
    omega[i][0] = buf[m++];
    omega[i][1] = buf[m++];
    omega[i][2] = buf[m++];
  }
}

/* a ghost's increments go to its owner and are cleared for the next colour; after the
   sweep, its per-atom virial */
int FixShardlowRot::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  if (reverse_virial) {
    for (int i = first; i < first + n; i++) {
      for (int k = 0; k < 6; k++) buf[m++] = vatom[i][k];
      if (asym.atom)
        for (int k = 0; k < DPDRotAsym::NASYM; k++) buf[m++] = asym.atom[DPDRotAsym::NASYM * i + k];
    }
    return m;
  }
  for (int i = first; i < first + n; i++) {
    for (int d = 0; d < 3; d++) buf[m++] = std::exchange(dv[3 * i + d], 0.0);
    for (int d = 0; d < 3; d++) buf[m++] = std::exchange(dw[3 * i + d], 0.0);
  }
  return m;
}

void FixShardlowRot::unpack_reverse_comm(int n, int *list_, double *buf)
{
  // owners apply the increments; a ghost relays them in a later (earlier-staged) swap
  const int nlocal = atom->nlocal;
  int m = 0;
  if (reverse_virial) {
    for (int k = 0; k < n; k++) {
      const int j = list_[k];
      for (int d = 0; d < 6; d++) vatom[j][d] += buf[m++];
      if (asym.atom)
        for (int d = 0; d < DPDRotAsym::NASYM; d++) asym.atom[DPDRotAsym::NASYM * j + d] += buf[m++];
    }
    return;
  }
  for (int k = 0; k < n; k++) {
    const int j = list_[k];
    double *vj = j < nlocal ? atom->v[j] : &dv[3 * j];
    double *wj = j < nlocal ? atom->omega[j] : &dw[3 * j];
    for (int d = 0; d < 3; d++) vj[d] += buf[m++];
    for (int d = 0; d < 3; d++) wj[d] += buf[m++];
  }
}
