/* ----------------------------------------------------------------------
   DPD-ROT: fix reneighbor/shear.

   LAMMPS rebuilds its lists when an atom has moved half the skin less the two largest
   moves of the box's corners (Neighbor::check_distance). Under fix deform xy a corner
   moves by gdot Ly per time unit, so in fast Lees-Edwards flow the tilt alone spends the
   skin within a step or two, whatever the atoms do. What the lists need is weaker. With
   D_i = x_i - xhold_i - (dxy / Ly) yhold_i e_x, the displacement since the build less
   the affine shear of the box (dxy the change of the tilt; y may be measured from any
   origin, this fix takes the box's lower face), D is the same for every
   periodic image of an atom (an image n_y boxes up moves by n_y dxy more along x and
   its yhold is n_y Ly higher), and for any pair
     r_ij(t) - r_ij(build) = D_i - D_j + (dxy / Ly) (yhold_i - yhold_j) e_x,
   with |yhold_i - yhold_j| <= |r_ij(t)| + 2 max|D|. So every pair within its cutoff
   (<= rc, the largest) was within cutoff + skin at the build, and in the list, while
     2 max|D| + (|dxy| / Ly) (rc + 2 max|D|) < skin.
   This fix checks that after each step's position update and asks for a rebuild
   (force_reneighbor) when it fails; LAMMPS's own check is turned off by neigh_modify
   once yes. Any other change of the box (lengths, xz, yz, origin) or of the owned atoms
   rebuilds at once, and so does a D of half the narrowest sub-domain (LAMMPS migrates
   atoms by at most one sub-domain); fix deform forces its own rebuild at a flip. The box
   must have yz = 0: a z image is shifted by (xz, yz, Lz), and with yz != 0 its affine
   shift under a change of xy is not its owner's. The bound covers pairs within the pair
   styles' cutoffs; a consumer reaching further (an occasional list with a larger cutoff)
   is not covered. LAMMPS's "Dangerous builds" stays 0: its check is never called.
------------------------------------------------------------------------- */

#include "fix_reneighbor_shear.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"
#include "utils.h"

#include "dpdrot_box.h"

#include <algorithm>
#include <cmath>
#include <mpi.h>

using namespace LAMMPS_NS;
using namespace FixConst;

FixReneighborShear::FixReneighborShear(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
{
  if (narg != 3)
    error->all(FLERR, "Illegal fix reneighbor/shear command: unknown argument {} (the fix "
                      "takes none)", arg[3]);
  if (igroup != 0) error->all(FLERR, "Fix reneighbor/shear must be applied to group all");
  force_reneighbor = 1;
  next_reneighbor = -1;
  scalar_flag = 1;
  global_freq = 1;
  extscalar = 0;
  std::fill(hold_box, hold_box + 9, 0.0);
}

int FixReneighborShear::setmask()
{
  int mask = 0;
  mask |= POST_INTEGRATE;
  mask |= POST_NEIGHBOR;
  return mask;
}

void FixReneighborShear::init()
{
  if (!neighbor->build_once)
    error->all(FLERR, "Fix reneighbor/shear decides every neighbor list rebuild: it needs "
                      "neigh_modify once yes (LAMMPS's own check would still rebuild on the "
                      "box's moving corners)");
  if (neighbor->skin <= 0.0)
    error->all(FLERR, "Fix reneighbor/shear needs a neighbor skin > 0 (got {})",
               neighbor->skin);
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "Fix reneighbor/shear does not support run_style respa");
  if (modify->get_fix_by_style("^reneighbor/shear").size() > 1)
    error->all(FLERR, "More than one fix reneighbor/shear");
  // a z image is shifted by (xz, yz, Lz): with yz != 0 its affine shift under a change of
  // xy is not the owner's, and the bound does not hold
  if (domain->yz != 0.0)
    error->all(FLERR, "Fix reneighbor/shear needs a box without yz tilt (yz = {}): its bound "
                      "holds for a changing xy tilt alone", domain->yz);
  // energy minimization never calls this fix, and neigh_modify once yes would freeze its lists
  if (update->whichflag == 2)
    error->all(FLERR, "Fix reneighbor/shear cannot be used with minimize (unfix it and use "
                      "neigh_modify once no)");
  // the check must see the positions the forces will: no later fix may move atoms after it
  const auto &fixes = modify->get_fix_list();
  bool after = false;
  for (size_t k = 0; k < fixes.size(); k++) {
    if (fixes[k] == this) {
      after = true;
    } else if (after && (modify->fmask[k] & POST_INTEGRATE)) {
      error->all(FLERR, "Fix reneighbor/shear must be the last fix with a post_integrate "
                        "step: fix {} ({}) comes after it", fixes[k]->id, fixes[k]->style);
    }
  }
}

void FixReneighborShear::remember()
{
  const int nlocal = atom->nlocal;
  const double *const *x = atom->x;
  xhold.resize(3 * static_cast<size_t>(nlocal));
  for (int i = 0; i < nlocal; i++)
    for (int d = 0; d < 3; d++) xhold[3 * i + d] = x[i][d];
  nhold = nlocal;
  const double box[9] = {domain->xprd, domain->yprd, domain->zprd, domain->xy, domain->xz,
                         domain->yz, domain->boxlo[0], domain->boxlo[1], domain->boxlo[2]};
  std::copy(box, box + 9, hold_box);
  // half the narrowest sub-domain of the build: an atom migrates to a neighbouring
  // sub-domain at most, and its fractional displacement is that of D (the flow streams
  // with the fractional y)
  double width[3], sub = HUGE_VAL;
  box_widths(domain, width);
  for (int d = 0; d < 3; d++)
    sub = std::min(sub, domain->triclinic
                            ? (domain->subhi_lamda[d] - domain->sublo_lamda[d]) * width[d]
                            : domain->subhi[d] - domain->sublo[d]);
  MPI_Allreduce(&sub, &half_subdomain, 1, MPI_DOUBLE, MPI_MIN, world);
  half_subdomain *= 0.5;
}

void FixReneighborShear::setup_post_neighbor()
{
  remember();
}

void FixReneighborShear::post_neighbor()
{
  remember();
}

void FixReneighborShear::post_integrate()
{
  const int nlocal = atom->nlocal;
  const double *const *x = atom->x;
  // any change of the box but its xy tilt (exact: fix deform xy leaves the rest alone)
  const double box[9] = {domain->xprd, domain->yprd, domain->zprd, 0.0, domain->xz,
                         domain->yz, domain->boxlo[0], domain->boxlo[1], domain->boxlo[2]};
  bool changed = nlocal != nhold;
  for (int k = 0; k < 9; k++)
    if (k != 3 && box[k] != hold_box[k]) changed = true;
  const double dxy = domain->xy - hold_box[3];
  const double shear = dxy / hold_box[1];

  // one reduction: changed, max |D|^2
  double local[2] = {changed ? 1.0 : 0.0, 0.0};
  if (!changed) {
    for (int i = 0; i < nlocal; i++) {
      const double *h = &xhold[3 * i];
      const double dx = x[i][0] - h[0], dy = x[i][1] - h[1], dz = x[i][2] - h[2];
      // the affine shift from the box's lower y face, where fix deform's streaming
      // velocity (h_rate lamda) is 0: any other origin is as correct, only less sparing
      const double ax = dx - shear * (h[1] - hold_box[7]);
      local[1] = std::max(local[1], ax * ax + dy * dy + dz * dz);
    }
  }
  double all[2];
  MPI_Allreduce(local, all, 2, MPI_DOUBLE, MPI_MAX, world);

  const double skin = neighbor->skin;
  const double cut = neighbor->cutneighmax - skin;
  const double drift = std::sqrt(all[1]);
  const double reach = 2.0 * drift + std::fabs(shear) * (cut + 2.0 * drift);
  if (all[0] > 0.0 || reach >= skin || drift >= half_subdomain) {
    next_reneighbor = update->ntimestep;
    builds++;
  }
}

double FixReneighborShear::compute_scalar()
{
  return static_cast<double>(builds);
}

double FixReneighborShear::memory_usage()
{
  return static_cast<double>(xhold.capacity()) * sizeof(double);
}
