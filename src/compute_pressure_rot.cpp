/* ----------------------------------------------------------------------
   DPD-ROT: compute pressure/rot.

   p_ab = [sum m v_a v_b + sum r_a F_b] / V: component ab is the flux of
   b-momentum across planes of constant a. LAMMPS's compute pressure gives the
   six components it stores (xx yy zz xy xz yz, r_a F_b); the transposed ones are
   p_ba = p_ab - A_ab / V, with A the antisymmetric part of the virial that pair
   dpd/rot and fix shardlow/rot tally (dpdrot_asym_virial.h).
------------------------------------------------------------------------- */

#include "compute_pressure_rot.h"

#include "dpdrot_asym_virial.h"

#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "modify.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;

namespace {
/* compute pressure's arguments, checked first so that errors name this compute; it
   takes group all only */
int checked(LAMMPS *lmp, int narg, char **arg)
{
  check_stress_args(lmp, "pressure/rot", narg, arg, true);
  if (lmp->group->find(arg[1]) != 0)
    lmp->error->all(FLERR, "Compute pressure/rot must use group all, not {}", arg[1]);
  if (narg == 4 && strcmp(arg[3], "NULL") == 0)
    lmp->error->all(FLERR, "Compute pressure/rot with temperature NULL needs keywords that "
                    "leave out the kinetic part (virial, pair, fix, ...)");
  return narg;
}
}    // namespace

ComputePressureRot::ComputePressureRot(LAMMPS *lmp, int narg, char **arg) :
    ComputePressure(lmp, checked(lmp, narg, arg), arg), sources(lmp)
{
  delete[] vector;
  size_vector = 9;
  vector = new double[size_vector];
}

void ComputePressureRot::init()
{
  ComputePressure::init();
  sources.init(style, pairflag, fixflag, DPDRotAsym::GLOBAL, pairhybridflag ? pairhybrid : nullptr);
}

void ComputePressureRot::compute_vector()
{
  ComputePressure::compute_vector();    // vector[0..5], inv_volume
  double mine[DPDRotAsym::NASYM], A[DPDRotAsym::NASYM];
  sources.sum_global(mine);
  MPI_Allreduce(mine, A, DPDRotAsym::NASYM, MPI_DOUBLE, MPI_SUM, world);
  // yx zx zy from xy xz yz; in 2d only yx
  const int n = dimension == 3 ? DPDRotAsym::NASYM : 1;
  for (int k = 0; k < DPDRotAsym::NASYM; k++)
    vector[6 + k] = k < n ? vector[3 + k] - A[k] * inv_volume * nktv2p : 0.0;
}
