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
  list_threads = comm->nthreads;
  refresh_own_list();
  ev_init(eflag, vflag);
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int newton_pair = force->newton_pair;
  const int nthreads = comm->nthreads;
  // the antisymmetric virial: per thread (global: a slot each; per atom: a block of nall
  // rows each, as Pair::vatom; per type pair: a table each), summed in thread order
  constexpr int SLOT = 8;
  const DPDRotAsym::Tally asym = asym_setup(nthreads);
  if (asym.global) asym_thr.assign(SLOT * nthreads, 0.0);
  const size_t table = asym.by_type ? type_vir.size() : 0;
  if (table) type_thr.assign(table * nthreads, 0.0);
  compute_threaded(this, eflag, vflag, atom, list, nthreads,
                   [&](int ifrom, int ito, ThrData *thr) {
    const int tid = thr->get_tid();
    DPDRotAsym::Tally asym_mine = asym;
    asym_mine.global = asym.global ? &asym_thr[SLOT * tid] : nullptr;
    asym_mine.by_type = table ? &type_thr[table * tid] : nullptr;
    if (asym.atom) asym_mine.atom = asym.atom + static_cast<size_t>(DPDRotAsym::NASYM) * tid * nall;
    auto tally = [&](int i, int j, double evdwl, double fx, double fy, double fz, double dx,
                     double dy, double dz) {
      ev_tally_xyz_thr(this, i, j, nlocal, newton_pair, evdwl, 0.0, fx, fy, fz, dx, dy, dz, thr);
      asym_mine(i, j, nlocal, newton_pair, fx, fy, fz, dx, dy, dz);
    };
    eval_dispatch(ifrom, ito, thr->get_f(), thr->get_torque(), tally);
    if (asym.atom) data_reduce_thr(asym.atom, nall, nthreads, DPDRotAsym::NASYM, tid);
  });
  if (asym.global)
    for (int t = 0; t < nthreads; t++)
      for (int k = 0; k < DPDRotAsym::NASYM; k++) asym.global[k] += asym_thr[SLOT * t + k];
  for (int t = 0; t < (table ? nthreads : 0); t++)
    for (size_t k = 0; k < table; k++) asym.by_type[k] += type_thr[table * t + k];
  check_finite_forces();
}

/* ---------------------------------------------------------------------- */

double PairDPDRotOMP::memory_usage()
{
  double bytes = memory_usage_thr();
  bytes += PairDPDRot::memory_usage();
  bytes += static_cast<double>(asym_thr.capacity() + type_thr.capacity()) * sizeof(double);
  return bytes;
}
