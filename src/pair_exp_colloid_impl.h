/* -*- c++ -*- ----------------------------------------------------------
   DPD-ROT: the exp/colloid pair loop, shared by exp/colloid and exp/colloid/omp.
   The force law is DPDRot::conservative<CONS_EXP>, the same code dpd/rot uses.
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_EXP_COLLOID_IMPL_H
#define LMP_PAIR_EXP_COLLOID_IMPL_H

#include "pair_exp_colloid.h"

#include "dpdrot_ev_dispatch.h"

#include "atom.h"
#include "force.h"
#include "neigh_list.h"

#include <cmath>

namespace LAMMPS_NS {

template <int EVFLAG, int EFLAG, int NEWTON_PAIR, class Tally>
void PairExpColloid::eval_range(int iifrom, int iito, double **f, Tally &&tally)
{
  const double *const *const x = atom->x;
  const int *const type = atom->type;
  const int nlocal = atom->nlocal;
  const int ntp1 = atom->ntypes + 1;
  const double *const special_lj = force->special_lj;
  const int *const ilist = list->ilist;
  const int *const numneigh = list->numneigh;
  int **const firstneigh = list->firstneigh;
  const double *const cutsq_flat = cutsq[0];

  for (int ii = iifrom; ii < iito; ++ii) {
    const int i = ilist[ii];
    const double xi0 = x[i][0], xi1 = x[i][1], xi2 = x[i][2];
    const int itype = type[i];
    const int *const jlist = firstneigh[i];
    const int jnum = numneigh[i];
    const DPDRot::PairCoeffs *const coeff_row = &coeffs[itype * ntp1];
    const double *const cutsq_row = &cutsq_flat[itype * ntp1];
    double fi0 = 0.0, fi1 = 0.0, fi2 = 0.0;

    for (int jj = 0; jj < jnum; ++jj) {
      int j = jlist[jj];
      const double factor_lj = special_lj[sbmask(j)];
      j &= NEIGHMASK;
      const double dx = xi0 - x[j][0];
      const double dy = xi1 - x[j][1];
      const double dz = xi2 - x[j][2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      const int jtype = type[j];
      if (rsq >= cutsq_row[jtype] || rsq < DPDRot::RSQ_MIN) continue;

      const DPDRot::PairCoeffs &c = coeff_row[jtype];
      const double r = std::sqrt(rsq);
      double energy = 0.0;
      const double fmag =
          DPDRot::conservative<DPDRot::CONS_EXP, EFLAG != 0>(c, r, 1.0 - r * c.rcinv, energy);
      const double fpair = factor_lj * fmag / r;
      fi0 += dx * fpair;
      fi1 += dy * fpair;
      fi2 += dz * fpair;
      if (NEWTON_PAIR || j < nlocal) {
        f[j][0] -= dx * fpair;
        f[j][1] -= dy * fpair;
        f[j][2] -= dz * fpair;
      }
      if (EVFLAG) tally(i, j, EFLAG ? factor_lj * energy : 0.0, fpair, dx, dy, dz);
    }
    f[i][0] += fi0;
    f[i][1] += fi1;
    f[i][2] += fi2;
  }
}

template <class Tally>
void PairExpColloid::eval_dispatch(int iifrom, int iito, double **f, Tally &&tally)
{
  dispatch_ev(evflag, eflag_either, force->newton_pair, [&](auto ev, auto e, auto np) {
    eval_range<decltype(ev)::value, decltype(e)::value, decltype(np)::value>(iifrom, iito, f,
                                                                              tally);
  });
}

}    // namespace LAMMPS_NS

#endif
