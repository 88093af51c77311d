/* ----------------------------------------------------------------------
   DPD-ROT plugin entry point: registers every style of the package with
   LAMMPS ("plugin load dpdrotplugin.so", or LAMMPS_PLUGIN_PATH).
------------------------------------------------------------------------- */

#include "lammpsplugin.h"
#include "version.h"

#include <cstring>

#include "compute_pressure_rot.h"
#include "compute_pressure_rot_types.h"
#include "compute_stress_rot_atom.h"
#include "fix_mvv_rot.h"
#include "fix_reneighbor_shear.h"
#include "fix_shardlow_rot.h"
#include "pair_dpd_rot.h"
#include "pair_exp_colloid.h"
#ifdef DPDROT_HAVE_OPENMP
#include "fix_mvv_rot_omp.h"
#include "fix_shardlow_rot_omp.h"
#include "pair_dpd_rot_omp.h"
#include "pair_exp_colloid_omp.h"
#endif

using namespace LAMMPS_NS;

namespace {
template <class Style> Pair *make_pair(LAMMPS *lmp) { return new Style(lmp); }
template <class Style> Fix *make_fix(LAMMPS *lmp, int narg, char **arg)
{
  return new Style(lmp, narg, arg);
}
template <class Style> Compute *make_compute(LAMMPS *lmp, int narg, char **arg)
{
  return new Style(lmp, narg, arg);
}

void register_style(lammpsplugin_regfunc reg, void *lmp, void *handle, const char *style,
                    const char *name, const char *info, void *creator)
{
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.style = style;
  plugin.name = name;
  plugin.info = info;
  plugin.author = "DPD-ROT developers";
  // pair styles are made from (lmp), fixes and computes from (lmp, narg, arg)
  if (strcmp(style, "fix") == 0 || strcmp(style, "compute") == 0)
    plugin.creator.v2 = (lammpsplugin_factory2 *) creator;
  else plugin.creator.v1 = (lammpsplugin_factory1 *) creator;
  plugin.handle = handle;
  (*reg)(&plugin, lmp);
}
}    // namespace

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto reg = (lammpsplugin_regfunc) regfunc;
  register_style(reg, lmp, handle, "pair", "dpd/rot",
                 "rotational DPD of Pan, Caswell & Karniadakis (DPD-ROT)",
                 (void *) &make_pair<PairDPDRot>);
  register_style(reg, lmp, handle, "pair", "exp/colloid",
                 "exponential colloid repulsion (DPD-ROT)", (void *) &make_pair<PairExpColloid>);
  register_style(reg, lmp, handle, "fix", "mvv/rot",
                 "modified velocity Verlet with spins, Lees-Edwards safe (DPD-ROT)",
                 (void *) &make_fix<FixMVVRot>);
  register_style(reg, lmp, handle, "fix", "shardlow/rot",
                 "exact pairwise friction and noise for dpd/rot, Shardlow splitting (DPD-ROT)",
                 (void *) &make_fix<FixShardlowRot>);
  register_style(reg, lmp, handle, "fix", "reneighbor/shear",
                 "neighbor-list rebuilds by the displacements off the box's affine shear "
                 "(DPD-ROT)",
                 (void *) &make_fix<FixReneighborShear>);
  register_style(reg, lmp, handle, "compute", "pressure/rot",
                 "full (asymmetric) pressure tensor of noncentral forces (DPD-ROT)",
                 (void *) &make_compute<ComputePressureRot>);
  register_style(reg, lmp, handle, "compute", "pressure/rot/types",
                 "virial stress of dpd/rot and shardlow/rot per type pair (DPD-ROT)",
                 (void *) &make_compute<ComputePressureRotTypes>);
  register_style(reg, lmp, handle, "compute", "stress/rot/atom",
                 "full (asymmetric) per-atom stress of noncentral forces (DPD-ROT)",
                 (void *) &make_compute<ComputeStressRotAtom>);
#ifdef DPDROT_HAVE_OPENMP
  register_style(reg, lmp, handle, "pair", "dpd/rot/omp",
                 "rotational DPD, OpenMP version (DPD-ROT)", (void *) &make_pair<PairDPDRotOMP>);
  register_style(reg, lmp, handle, "pair", "exp/colloid/omp",
                 "exponential colloid repulsion, OpenMP version (DPD-ROT)",
                 (void *) &make_pair<PairExpColloidOMP>);
  register_style(reg, lmp, handle, "fix", "mvv/rot/omp",
                 "fix mvv/rot with its per-atom loops on OpenMP threads (DPD-ROT)",
                 (void *) &make_fix<FixMVVRotOMP>);
  register_style(reg, lmp, handle, "fix", "shardlow/rot/omp",
                 "fix shardlow/rot with its work items on OpenMP threads (DPD-ROT)",
                 (void *) &make_fix<FixShardlowRotOMP>);
#endif
}
