/* ----------------------------------------------------------------------
   DPD-ROT: pair style dpd/rot/omp.
------------------------------------------------------------------------- */

#include "pair_dpd_rot_omp.h"
#include "pair_dpd_rot_impl.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "force.h"
#include "neigh_list.h"
#include "suffix.h"

using namespace LAMMPS_NS;

PairDPDRotOMP::PairDPDRotOMP(LAMMPS *lmp) : PairDPDRot(lmp), DPDRotThrOMP(lmp)
{
  suffix_flag |= Suffix::OMP;
  respa_enable = 0;
}

/* ---------------------------------------------------------------------- */

void PairDPDRotOMP::compute(int eflag, int vflag)
{
  if (!box_checked || domain->box_change) check_periodic_images();
  ev_init(eflag, vflag);
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  compute_threaded(this, eflag, vflag, atom, list, comm->nthreads,
                   [&](int ifrom, int ito, ThrData *thr) {
    auto tally = [&](int i, int j, double evdwl, double fx, double fy, double fz, double dx,
                     double dy, double dz) {
      ev_tally_xyz_thr(this, i, j, nlocal, newton_pair, evdwl, 0.0, fx, fy, fz, dx, dy, dz, thr);
    };
    eval_dispatch(ifrom, ito, thr->get_f(), thr->get_torque(), tally);
  });
  check_finite_forces();
}

/* ---------------------------------------------------------------------- */

double PairDPDRotOMP::memory_usage()
{
  double bytes = memory_usage_thr();
  bytes += PairDPDRot::memory_usage();
  return bytes;
}
