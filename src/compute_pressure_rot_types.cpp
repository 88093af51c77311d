/* ----------------------------------------------------------------------
   DPD-ROT: compute pressure/rot/types.

   The virial stress sum r_a F_b / V of the pairs of each type pair, nine
   components, from pair dpd/rot's forces (columns 1-9) and from fix
   shardlow/rot's impulses (columns 10-18), and the same of the forces' parts
   normal to r_ij (19-27, 28-36: the shear friction and its noise, which carry
   the torques): which pairs and which parts of the force carry a suspension's
   stress. Summed over the rows, the first nine
   columns are compute pressure/rot NULL pair, the last nine compute
   pressure/rot NULL fix (when dpd/rot is the only pair style).
------------------------------------------------------------------------- */

#include "compute_pressure_rot_types.h"

#include "dpdrot_asym_virial.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "update.h"

#include <algorithm>

using namespace LAMMPS_NS;

ComputePressureRotTypes::ComputePressureRotTypes(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), sources(lmp)
{
  if (narg != 3)
    error->all(FLERR, "Compute pressure/rot/types takes no arguments after its style, got {}",
               narg > 3 ? arg[3] : "");
  if (igroup != 0)
    error->all(FLERR, "Compute pressure/rot/types must use group all, not {}", arg[1]);
  const int n = atom->ntypes;
  array_flag = 1;
  size_array_rows = n * (n + 1) / 2;
  size_array_cols = 4 * DPDRotAsym::NVIRIAL;
  extarray = 0;
  pressflag = 1;
  timeflag = 1;
  memory->create(array, size_array_rows, size_array_cols, "pressure/rot/types:array");
}

ComputePressureRotTypes::~ComputePressureRotTypes()
{
  memory->destroy(array);
}

void ComputePressureRotTypes::init()
{
  sources.init(style, true, true, DPDRotAsym::BYTYPE);
  if (!sources.any_source())
    error->all(FLERR, "Compute pressure/rot/types needs pair style dpd/rot");
  const size_t n = DPDRotAsym::type_table_size(atom->ntypes);
  pair_part.assign(n, 0.0);
  fix_part.assign(n, 0.0);
  mine.assign(2 * n, 0.0);
  all.assign(2 * n, 0.0);
}

void ComputePressureRotTypes::compute_array()
{
  invoked_array = update->ntimestep;
  if (update->vflag_global != invoked_array)
    error->all(FLERR, "Virial was not tallied on needed timestep");
  sources.sum_by_type(pair_part.data(), fix_part.data());
  const size_t n = pair_part.size();
  std::copy(pair_part.begin(), pair_part.end(), mine.begin());
  std::copy(fix_part.begin(), fix_part.end(), mine.begin() + n);
  MPI_Allreduce(mine.data(), all.data(), static_cast<int>(2 * n), MPI_DOUBLE, MPI_SUM, world);

  const double volume = domain->dimension == 3 ? domain->xprd * domain->yprd * domain->zprd
                                               : domain->xprd * domain->yprd;
  const double scale = force->nktv2p / volume;
  const int stride = atom->ntypes + 1;
  constexpr int NV = DPDRotAsym::NVIRIAL, NR = DPDRotAsym::NTYPEROW;
  int row = 0;
  for (int i = 1; i < stride; i++)
    for (int j = i; j < stride; j++, row++) {
      const double *pair = &all[NR * (i * stride + j)], *fix = &all[n + NR * (i * stride + j)];
      for (int k = 0; k < NV; k++) {
        array[row][k] = scale * pair[k];
        array[row][NV + k] = scale * fix[k];
        array[row][2 * NV + k] = scale * pair[NV + k];
        array[row][3 * NV + k] = scale * fix[NV + k];
      }
    }
}
