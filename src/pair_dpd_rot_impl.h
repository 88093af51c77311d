/* -*- c++ -*- ----------------------------------------------------------
   DPD-ROT: the dpd/rot pair loop, shared by dpd/rot and dpd/rot/omp.
   Templated on EVFLAG/EFLAG/NEWTON_PAIR (as LAMMPS's OPT package), on the
   noise kind, and on DISSIPATIVE (0 under fix shardlow/rot: conservative forces
   only); the per-pair physics is dispatched on the type pair's DPDRot::Kind to
   inlined specialisations of DPDRot::evaluate_pair.
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_DPD_ROT_IMPL_H
#define LMP_PAIR_DPD_ROT_IMPL_H

#include "pair_dpd_rot.h"

#include "dpdrot_ev_dispatch.h"
#include "dpdrot_rows.h"

#include "atom.h"
#include "force.h"
#include "neigh_list.h"
#include "update.h"

#include <algorithm>
#include <cmath>

namespace LAMMPS_NS {

template <int EVFLAG, int EFLAG, int NEWTON_PAIR, int NOISE, int DISSIPATIVE, class Tally>
void PairDPDRot::eval_range(int iifrom, int iito, double **f, double **torque, Tally &&tally)
{
  const double *const x = flat_rows(atom->x);
  const double *const v = flat_rows(atom->v);
  const double *const omega = flat_rows(atom->omega);
  double *const fj_rows = flat_rows(f);
  double *const tj_rows = flat_rows(torque);
  const double *const radius = atom->radius;
  const int *const type = atom->type;
  const tagint *const tag = atom->tag;
  const int nlocal = atom->nlocal;
  const int ntp1 = atom->ntypes + 1;
  const double *const special_lj = force->special_lj;
  const uint64_t step = static_cast<uint64_t>(update->ntimestep);
  const int *const ilist = list->ilist;
  const int *const numneigh = list->numneigh;
  int **const firstneigh = list->firstneigh;
  const double *const cutsq_flat = cutsq[0];

  constexpr int CHUNK = 64;
  int near_j[CHUNK];
  double near_rsq[CHUNK];

  DPDRot::PairState ps;
  DPDRot::PairResult res;
  ps.noise_scale = 1.0 / std::sqrt(update->dt);

  for (int ii = iifrom; ii < iito; ++ii) {
    const int i = ilist[ii];
    const double xi0 = x[3 * i], xi1 = x[3 * i + 1], xi2 = x[3 * i + 2];
    const double vi0 = v[3 * i], vi1 = v[3 * i + 1], vi2 = v[3 * i + 2];
    const int itype = type[i];
    const double radi = radius[i];
    const tagint tagi = tag[i];
    const int *const jlist = firstneigh[i];
    const int jnum = numneigh[i];
    const DPDRot::Kind *const kind_row = &kinds[itype * ntp1];
    const DPDRot::PairCoeffs *const coeff_row = &coeffs[itype * ntp1];
    const double *const cutsq_row = &cutsq_flat[itype * ntp1];
    double fi0 = 0.0, fi1 = 0.0, fi2 = 0.0, ti0 = 0.0, ti1 = 0.0, ti2 = 0.0;
    if (DISSIPATIVE) {    // i's spin, for its shear pairs (the kernel does not write ps)
      ps.wi[0] = omega[3 * i];
      ps.wi[1] = omega[3 * i + 1];
      ps.wi[2] = omega[3 * i + 2];
    }

    // the neighbors in range are gathered first, without branches, in chunks: about
    // half the list lies in the skin shell, at random, and a branch there would
    // mispredict every other time
    for (int chunk = 0; chunk < jnum; chunk += CHUNK) {
      const int chunk_end = std::min(jnum, chunk + CHUNK);
      int in_range = 0;
      for (int jj = chunk; jj < chunk_end; ++jj) {
        const int jraw = jlist[jj];
        const int j = jraw & NEIGHMASK;
        const double dx = xi0 - x[3 * j], dy = xi1 - x[3 * j + 1], dz = xi2 - x[3 * j + 2];
        const double rsq = dx * dx + dy * dy + dz * dz;
        near_j[in_range] = j;
        near_rsq[in_range] = rsq;
        // special_bonds factors are 0 or 1 (checked in init_style): 0 excludes the pair;
        // special_lj[0] = 1 for ordinary neighbors
        in_range += (rsq < cutsq_row[type[j]]) & (rsq >= DPDRot::RSQ_MIN) &
            (special_lj[sbmask(jraw)] != 0.0);
      }
      for (int n = 0; n < in_range; ++n) {
        const int j = near_j[n];
        ps.rsq = near_rsq[n];
        ps.del[0] = xi0 - x[3 * j];
        ps.del[1] = xi1 - x[3 * j + 1];
        ps.del[2] = xi2 - x[3 * j + 2];
        const int jtype = type[j];

        const DPDRot::Kind kind = kind_row[jtype];
        const bool shear = DISSIPATIVE && kind.shear;
        if (!DISSIPATIVE) {
          DPDRot::evaluate_conservative_kind<EFLAG != 0>(kind, coeff_row[jtype], ps, res);
        } else {
          ps.dv[0] = vi0 - v[3 * j];
          ps.dv[1] = vi1 - v[3 * j + 1];
          ps.dv[2] = vi2 - v[3 * j + 2];
          if (shear) {
            ps.wj[0] = omega[3 * j];
            ps.wj[1] = omega[3 * j + 1];
            ps.wj[2] = omega[3 * j + 2];
            ps.lam_ij = DPDRot::lambda_weight(radi, radius[j]);
            ps.lam_ji = 1.0 - ps.lam_ij;
            noise.draw<NOISE, true>(step, tagi, tag[j], ps.xi_par, ps.xi);
          } else {
            noise.draw<NOISE, false>(step, tagi, tag[j], ps.xi_par, ps.xi);
          }
          DPDRot::evaluate_pair_kind<EFLAG != 0>(kind, coeff_row[jtype], ps, res);
        }

        fi0 += res.f[0];
        fi1 += res.f[1];
        fi2 += res.f[2];
        if (shear) {
          ti0 += res.ti[0];
          ti1 += res.ti[1];
          ti2 += res.ti[2];
        }
        if (NEWTON_PAIR || j < nlocal) {
          fj_rows[3 * j] -= res.f[0];
          fj_rows[3 * j + 1] -= res.f[1];
          fj_rows[3 * j + 2] -= res.f[2];
          if (shear) {
            tj_rows[3 * j] += res.tj[0];
            tj_rows[3 * j + 1] += res.tj[1];
            tj_rows[3 * j + 2] += res.tj[2];
          }
        }
        if (EVFLAG)
          tally(i, j, EFLAG ? res.energy : 0.0, res.f[0], res.f[1], res.f[2], ps.del[0],
                ps.del[1], ps.del[2]);
      }
    }
    f[i][0] += fi0;
    f[i][1] += fi1;
    f[i][2] += fi2;
    torque[i][0] += ti0;
    torque[i][1] += ti1;
    torque[i][2] += ti2;
  }
}

template <class Tally>
void PairDPDRot::eval_dispatch(int iifrom, int iito, double **f, double **torque, Tally &&tally)
{
  const bool gauss = noise_kind == DPDRot::NOISE_GAUSSIAN;
  dispatch_ev(evflag, eflag_either, force->newton_pair, [&](auto ev, auto e, auto np) {
    constexpr int EV = decltype(ev)::value, E = decltype(e)::value, NP = decltype(np)::value;
    if (conservative_only)
      eval_range<EV, E, NP, DPDRot::NOISE_GAUSSIAN, 0>(iifrom, iito, f, torque, tally);
    else if (gauss)
      eval_range<EV, E, NP, DPDRot::NOISE_GAUSSIAN, 1>(iifrom, iito, f, torque, tally);
    else
      eval_range<EV, E, NP, DPDRot::NOISE_UNIFORM, 1>(iifrom, iito, f, torque, tally);
  });
}

}    // namespace LAMMPS_NS

#endif
