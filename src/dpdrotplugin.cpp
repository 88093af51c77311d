/* ----------------------------------------------------------------------
   DPD-ROT plugin entry point: registers every style of the package with
   LAMMPS ("plugin load dpdrotplugin.so", or LAMMPS_PLUGIN_PATH).
------------------------------------------------------------------------- */

#include "lammpsplugin.h"
#include "version.h"

#include "pair_dpd_rot.h"
#ifdef DPDROT_HAVE_OPENMP
#include "pair_dpd_rot_omp.h"
#endif

using namespace LAMMPS_NS;

namespace {
template <class Style> Pair *make_pair(LAMMPS *lmp) { return new Style(lmp); }
template <class Style> Fix *make_fix(LAMMPS *lmp, int narg, char **arg)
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
  plugin.creator.v1 = (lammpsplugin_factory1 *) creator;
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
#ifdef DPDROT_HAVE_OPENMP
  register_style(reg, lmp, handle, "pair", "dpd/rot/omp",
                 "rotational DPD, OpenMP version (DPD-ROT)", (void *) &make_pair<PairDPDRotOMP>);
#endif
}
