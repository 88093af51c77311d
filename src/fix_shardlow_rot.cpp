/* ----------------------------------------------------------------------
   DPD-ROT: fix shardlow/rot.

   Shardlow splitting for pair style dpd/rot: the pair style computes only the
   conservative forces (integrated by fix nve/sphere or mvv/rot), while this fix
   sweeps the pairs at the start of every step and integrates each pair's friction
   and noise exactly (DPDRot::exact_pair_impulse), conserving linear and angular
   momentum to round-off.

   Parallel sweep, independent of the decomposition: space is cut into a global grid
   of cells no smaller than cutoff + skin (in fractional coordinates), each pair
   belongs to the cell of its midpoint at the last neighbor build, and the cells are
   coloured by the parity of their indices (the last cell of an odd periodic row gets a
   third colour). Two pairs that share a particle lie in the same or in adjacent cells,
   so the pairs of one colour in different cells are independent: a rank processes the cells whose
   centres it owns, each cell's pairs in the order of their tags, and the eight
   colours follow one another with a forward communication of velocities and spins
   before and a reverse communication of their increments after (8 to 27 colours). Every particle is
   changed in one cell per colour, on one rank, through one copy, so the result does
   not depend on the number of ranks.
------------------------------------------------------------------------- */

#include "fix_shardlow_rot.h"

#include "pair_dpd_rot.h"

#include "dpdrot_box.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <tuple>

using namespace LAMMPS_NS;
using namespace FixConst;

FixShardlowRot::FixShardlowRot(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), inertia(0.4), pair(nullptr), list(nullptr), built_at(-1),
    ncell{1, 1, 1}, ncolour{1, 1, 1}, ncolours(0), cell_min(0.0)
{
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "inertia") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix shardlow/rot inertia", error);
      inertia = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(inertia > 0.0))
        error->all(FLERR, "Fix shardlow/rot inertia factor must be > 0, got {}", arg[iarg + 1]);
      iarg += 2;
    } else {
      error->all(FLERR, "Unknown fix shardlow/rot keyword: {}", arg[iarg]);
    }
  }
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag)
    error->all(FLERR, "Fix shardlow/rot requires atom_style sphere (radius, rmass, omega)");
  comm_forward = 6;
  comm_reverse = 6;
  virial_global_flag = 1;
  thermo_virial = 1;
}

int FixShardlowRot::setmask()
{
  return INITIAL_INTEGRATE;
}

void FixShardlowRot::init()
{
  pair = dynamic_cast<PairDPDRot *>(force->pair);
  if (!pair || !utils::strmatch(force->pair_style, "^dpd/rot"))
    error->all(FLERR, "Fix shardlow/rot requires pair_style dpd/rot (not inside hybrid)");
  if (!pair->conservative_only)
    error->all(FLERR, "Fix shardlow/rot: pair dpd/rot is not in conservative-only mode");
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "Fix shardlow/rot requires ghost velocities: use comm_modify vel yes");

  // the sweep must act before the Verlet half step that uses the new velocities
  bool seen_self = false;
  for (auto &ifix : modify->get_fix_list()) {
    if (ifix == this) seen_self = true;
    else if (ifix->time_integrate && !seen_self)
      error->all(FLERR, "Fix shardlow/rot must be defined before the integrator fix {} ({})",
                 ifix->id, ifix->style);
  }

  noise = DPDRot::PairNoise(static_cast<uint32_t>(pair->noise_seed()),
                            DPDRot::STREAM_PAIR_UPDATE);
  // each pair once, also between ghosts (half list, newton off, with ghost neighbors)
  neighbor->add_request(this, NeighConst::REQ_GHOST | NeighConst::REQ_NEWTON_OFF);
  cell_min = force->pair->cutforce + neighbor->skin;

  // every pair whose midpoint lies in a cell this rank owns must be present
  const double need = required_ghost_cutoff();
  if (comm->get_comm_cutoff() < need) {
    comm->cutghostuser = need;
    if (comm->me == 0)
      utils::logmesg(lmp, "Fix shardlow/rot: ghost cutoff raised to {:.6g}\n", need);
  }
}

void FixShardlowRot::init_list(int, NeighList *ptr)
{
  list = ptr;
}

/* errors about the box show at setup (also for run 0); no impulses exist yet */
void FixShardlowRot::setup(int vflag)
{
  v_init(vflag);
  check_setup();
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
  if (comm->get_comm_cutoff() < required_ghost_cutoff())
    error->all(FLERR, "Fix shardlow/rot needs a ghost cutoff of {}, have {}",
               required_ghost_cutoff(), comm->get_comm_cutoff());
}

/* the sweep list of the current neighbor build: candidate pairs (within cutoff +
   skin), each once, with the cell of its midpoint, ordered by colour, cell, tags */
void FixShardlowRot::build_sweep()
{
  check_setup();
  const double *const *const x = atom->x;
  const int *const type = atom->type;
  const int *const mask = atom->mask;
  const tagint *const tag = atom->tag;
  const int ntotal = list->inum + list->gnum;
  const int periodic[3] = {domain->xperiodic, domain->yperiodic, domain->zperiodic};

  // this rank's sub-domain in fractional coordinates
  double lo[3], hi[3];
  if (domain->triclinic) {
    for (int d = 0; d < 3; d++) {
      lo[d] = domain->sublo_lamda[d];
      hi[d] = domain->subhi_lamda[d];
    }
  } else {
    for (int d = 0; d < 3; d++) {
      lo[d] = (domain->sublo[d] - domain->boxlo[d]) / domain->prd[d];
      hi[d] = (domain->subhi[d] - domain->boxlo[d]) / domain->prd[d];
    }
  }

  // canonical copy of each atom on this rank: the owned one, else the first ghost
  canonical.clear();
  canonical.reserve(atom->nlocal + atom->nghost);
  for (int i = 0; i < atom->nlocal + atom->nghost; i++) canonical.emplace(tag[i], i);

  sweep.clear();
  for (int ii = 0; ii < ntotal; ii++) {
    const int i0 = list->ilist[ii];
    if (!(mask[i0] & groupbit)) continue;
    const int *const jlist = list->firstneigh[i0];
    for (int jj = 0; jj < list->numneigh[i0]; jj++) {
      const int j0 = jlist[jj] & NEIGHMASK;
      if (j0 <= i0 || !(mask[j0] & groupbit)) continue;
      const int kind = pair->pair_kind(type[i0], type[j0]);
      const DPDRot::PairCoeffs &c = pair->pair_coeffs(type[i0], type[j0]);
      if (c.gammaC <= 0.0 && !(DPDRot::kind_has_shear(kind) && c.gammaS > 0.0)) continue;

      double mid[3] = {0.5 * (x[i0][0] + x[j0][0]), 0.5 * (x[i0][1] + x[j0][1]),
                       0.5 * (x[i0][2] + x[j0][2])};
      double s[3];
      if (domain->triclinic) domain->x2lamda(mid, s);
      else
        for (int d = 0; d < 3; d++) s[d] = (mid[d] - domain->boxlo[d]) / domain->prd[d];

      // one periodic representation of each pair: the one with its midpoint in the box
      int q[3];
      bool take = true;
      for (int d = 0; d < 3 && take; d++) {
        if (periodic[d] && (s[d] < 0.0 || s[d] >= 1.0)) take = false;
        q[d] = std::min(ncell[d] - 1, std::max(0, static_cast<int>(std::floor(s[d] * ncell[d]))));
        const double centre = (q[d] + 0.5) / ncell[d];
        const bool last = comm->myloc[d] == comm->procgrid[d] - 1;
        const bool first = comm->myloc[d] == 0;
        // non-periodic edges: cells beyond the outer sub-domains belong to them
        if (!(centre >= lo[d] || (first && !periodic[d])) ||
            !(centre < hi[d] || (last && !periodic[d])))
          take = false;
      }
      if (!take) continue;

      SweepPair sp;
      const bool ordered = tag[i0] < tag[j0];
      sp.i = ordered ? i0 : j0;
      sp.j = ordered ? j0 : i0;
      sp.ci = canonical.at(tag[sp.i]);
      sp.cj = canonical.at(tag[sp.j]);
      sp.tag_i = tag[sp.i];
      sp.tag_j = tag[sp.j];
      int cq[3];
      for (int d = 0; d < 3; d++)
        cq[d] = (ncolour[d] == 3 && q[d] == ncell[d] - 1) ? 2 : (ncolour[d] == 1 ? 0 : q[d] & 1);
      sp.colour = cq[0] + ncolour[0] * (cq[1] + ncolour[1] * cq[2]);
      sp.cell = (q[2] * ncell[1] + q[1]) * ncell[0] + q[0];
      sweep.push_back(sp);
    }
  }
  std::sort(sweep.begin(), sweep.end(), [](const SweepPair &a, const SweepPair &b) {
    return std::tie(a.colour, a.cell, a.tag_i, a.tag_j) <
        std::tie(b.colour, b.cell, b.tag_i, b.tag_j);
  });
  ncolours = ncolour[0] * ncolour[1] * ncolour[2];
  colour_begin.assign(ncolours + 1, 0);
  int k = 0;
  for (int c = 0; c <= ncolours; c++) {
    while (k < static_cast<int>(sweep.size()) && sweep[k].colour < c) k++;
    colour_begin[c] = k;
  }
  built_at = neighbor->lastcall;
}

void FixShardlowRot::initial_integrate(int vflag)
{
  v_init(vflag);
  if (neighbor->lastcall != built_at) build_sweep();
  const int nall = atom->nlocal + atom->nghost;
  if (static_cast<int>(dv.size()) < 3 * atom->nmax) {
    dv.resize(3 * atom->nmax);
    dw.resize(3 * atom->nmax);
  }
  double **v = atom->v;
  double **omega = atom->omega;
  const double dt = update->dt;

  for (int colour = 0; colour < ncolours; colour++) {
    comm->forward_comm(this);
    std::fill(dv.begin(), dv.begin() + 3 * nall, 0.0);
    std::fill(dw.begin(), dw.begin() + 3 * nall, 0.0);
    sweep_colour(colour, dt);
    comm->reverse_comm(this);
    for (int i = 0; i < atom->nlocal; i++)
      for (int d = 0; d < 3; d++) {
        v[i][d] += dv[3 * i + d];
        omega[i][d] += dw[3 * i + d];
      }
  }
}

void FixShardlowRot::sweep_colour(int colour, double dt)
{
  const double *const *const x = atom->x;
  const double *const *const v = atom->v;
  const double *const *const omega = atom->omega;
  const double *const radius = atom->radius;
  const double *const rmass = atom->rmass;
  const int *const type = atom->type;
  const int ntp1 = atom->ntypes + 1;
  const double *const cutsq_flat = force->pair->cutsq[0];
  const double kT = pair->kT();
  const uint64_t step = static_cast<uint64_t>(update->ntimestep);
  const double inv_dt = 1.0 / dt;

  DPDRot::PairState ps;
  DPDRot::PairInertia m;
  double J[3];
  for (int k = colour_begin[colour]; k < colour_begin[colour + 1]; k++) {
    const SweepPair &sp = sweep[k];
    const int i = sp.i, j = sp.j, ci = sp.ci, cj = sp.cj;
    ps.del[0] = x[i][0] - x[j][0];
    ps.del[1] = x[i][1] - x[j][1];
    ps.del[2] = x[i][2] - x[j][2];
    ps.rsq = ps.del[0] * ps.del[0] + ps.del[1] * ps.del[1] + ps.del[2] * ps.del[2];
    const int itype = type[i], jtype = type[j];
    if (ps.rsq >= cutsq_flat[itype * ntp1 + jtype] || ps.rsq < 1.0e-20) continue;

    // the state of the canonical copies; the positional copy's velocity carries the
    // Lees-Edwards offset of its image
    for (int d = 0; d < 3; d++) {
      ps.dv[d] = (v[i][d] + dv[3 * ci + d]) - (v[j][d] + dv[3 * cj + d]);
      ps.wi[d] = omega[i][d] + dw[3 * ci + d];
      ps.wj[d] = omega[j][d] + dw[3 * cj + d];
    }
    const int kind = pair->pair_kind(itype, jtype);
    const bool shear = DPDRot::kind_has_shear(kind);
    ps.lam_ij = DPDRot::lambda_weight(radius[i], radius[j]);
    ps.lam_ji = 1.0 - ps.lam_ij;
    if (shear) noise.draw<DPDRot::NOISE_GAUSSIAN, true>(step, sp.tag_i, sp.tag_j, ps.xi_par, ps.xi);
    else noise.draw<DPDRot::NOISE_GAUSSIAN, false>(step, sp.tag_i, sp.tag_j, ps.xi_par, ps.xi);
    m.inv_mi = 1.0 / rmass[i];
    m.inv_mj = 1.0 / rmass[j];
    m.inv_Ii = shear ? 1.0 / (inertia * rmass[i] * radius[i] * radius[i]) : 0.0;
    m.inv_Ij = shear ? 1.0 / (inertia * rmass[j] * radius[j] * radius[j]) : 0.0;
    if (shear && !(std::isfinite(m.inv_Ii) && std::isfinite(m.inv_Ij)))
      error->one(FLERR, "Fix shardlow/rot: atoms {} and {} have shear friction but zero radius",
                 sp.tag_i, sp.tag_j);
    DPDRot::exact_pair_impulse_kind(kind, pair->pair_coeffs(itype, jtype), kT, dt, ps, m, J);

    for (int d = 0; d < 3; d++) {
      dv[3 * ci + d] += J[d] * m.inv_mi;
      dv[3 * cj + d] -= J[d] * m.inv_mj;
    }
    if (shear) {
      const double mx = ps.del[1] * J[2] - ps.del[2] * J[1];
      const double my = ps.del[2] * J[0] - ps.del[0] * J[2];
      const double mz = ps.del[0] * J[1] - ps.del[1] * J[0];
      const double si = ps.lam_ij * m.inv_Ii, sj = ps.lam_ji * m.inv_Ij;
      dw[3 * ci + 0] -= si * mx;
      dw[3 * ci + 1] -= si * my;
      dw[3 * ci + 2] -= si * mz;
      dw[3 * cj + 0] -= sj * mx;
      dw[3 * cj + 1] -= sj * my;
      dw[3 * cj + 2] -= sj * mz;
    }
    if (vflag_global) {
      // the impulse over the step acts as the mean force J/dt along r_ij
      virial[0] += ps.del[0] * J[0] * inv_dt;
      virial[1] += ps.del[1] * J[1] * inv_dt;
      virial[2] += ps.del[2] * J[2] * inv_dt;
      virial[3] += ps.del[0] * J[1] * inv_dt;
      virial[4] += ps.del[0] * J[2] * inv_dt;
      virial[5] += ps.del[1] * J[2] * inv_dt;
    }
  }
}

int FixShardlowRot::pack_forward_comm(int n, int *list_, double *buf, int pbc_flag, int *pbc)
{
  const double *const *const v = atom->v;
  const double *const *const omega = atom->omega;
  const int *const mask = atom->mask;
  double dvx = 0.0, dvy = 0.0, dvz = 0.0;
  // ghost images across a Lees-Edwards boundary move with the box (fix deform remap v)
  if (pbc_flag && domain->deform_vremap) {
    const double *h_rate = domain->h_rate;
    dvx = pbc[0] * h_rate[0] + pbc[5] * h_rate[5] + pbc[4] * h_rate[4];
    dvy = pbc[1] * h_rate[1] + pbc[3] * h_rate[3];
    dvz = pbc[2] * h_rate[2];
  }
  int m = 0;
  for (int k = 0; k < n; k++) {
    const int j = list_[k];
    const bool shift = pbc_flag && domain->deform_vremap && (mask[j] & domain->deform_groupbit);
    buf[m++] = v[j][0] + (shift ? dvx : 0.0);
    buf[m++] = v[j][1] + (shift ? dvy : 0.0);
    buf[m++] = v[j][2] + (shift ? dvz : 0.0);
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

int FixShardlowRot::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    for (int d = 0; d < 3; d++) buf[m++] = dv[3 * i + d];
    for (int d = 0; d < 3; d++) buf[m++] = dw[3 * i + d];
  }
  return m;
}

void FixShardlowRot::unpack_reverse_comm(int n, int *list_, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; k++) {
    const int j = list_[k];
    for (int d = 0; d < 3; d++) dv[3 * j + d] += buf[m++];
    for (int d = 0; d < 3; d++) dw[3 * j + d] += buf[m++];
  }
}
