/* ----------------------------------------------------------------------
   DPD-ROT: the sources of the antisymmetric virial for the package's computes.
------------------------------------------------------------------------- */

#include "dpdrot_asym_sources.h"

#include "atom.h"
#include "compute.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "group.h"
#include "modify.h"
#include "pair.h"

#include <algorithm>
#include <cctype>
#include <cstring>

using namespace LAMMPS_NS;

void LAMMPS_NS::check_stress_args(LAMMPS *lmp, const char *style, int narg, char **arg,
                                  bool pair_hybrid)
{
  Error *error = lmp->error;
  if (narg < 4) utils::missing_cmd_args(FLERR, fmt::format("compute {}", style), error);
  if (lmp->group->find(arg[1]) < 0)
    error->all(FLERR, "Could not find compute {} group ID {}", style, arg[1]);
  if (strcmp(arg[3], "NULL") != 0) {
    auto temp = lmp->modify->get_compute_by_id(arg[3]);
    if (!temp)
      error->all(FLERR, "Could not find compute {} temperature compute ID {}", style, arg[3]);
    if (!temp->tempflag)
      error->all(FLERR, "Compute {}: compute {} does not compute temperature", style, arg[3]);
  }
  for (int iarg = 4; iarg < narg; iarg++) {
    const char *word = arg[iarg];
    if (pair_hybrid && strcmp(word, "pair/hybrid") == 0) {
      if (iarg + 1 >= narg)
        utils::missing_cmd_args(FLERR, fmt::format("compute {} pair/hybrid", style), error);
      iarg++;
      if (iarg + 1 < narg && isdigit(arg[iarg + 1][0])) iarg++;
      continue;
    }
    bool known = false;
    for (const char *k : {"ke", "pair", "bond", "angle", "dihedral", "improper", "kspace", "fix", "virial"})
      known = known || strcmp(word, k) == 0;
    if (!known) error->all(FLERR, "Unknown compute {} keyword: {}", style, word);
  }
}

void AsymSources::init(const char *compute_style, bool pairs_wanted, bool fixes_wanted,
                       int request, Pair *pair_only)
{
  // every dpd/rot style that is a source: force->pair itself, or each matching hybrid
  // sub-style (the nsub-th match; a single match comes back for any nsub)
  using PairSource = std::pair<Pair *, DPDRotAsym::Source *>;
  std::vector<PairSource> all;
  if (force->pair)
    for (int nsub = 1;; nsub++) {
      Pair *p = force->pair_match("^dpd/rot", 0, nsub);
      auto source = dynamic_cast<DPDRotAsym::Source *>(p);
      if (!source || std::find(all.begin(), all.end(), PairSource(p, source)) != all.end()) break;
      all.emplace_back(p, source);
    }
  // fix shardlow/rot tallies A when its pair style has the request: ask every style
  for (auto &p : all) p.second->request_asymmetric_virial(request);

  pairs.clear();
  if (pairs_wanted) pairs = all;
  if (pair_only)
    if (auto source = dynamic_cast<DPDRotAsym::Source *>(pair_only))
      pairs.emplace_back(pair_only, source);
  fixes.clear();
  if (fixes_wanted)
    for (auto &ifix : modify->get_fix_list())
      if (auto source = dynamic_cast<DPDRotAsym::Source *>(ifix))
        if (ifix->thermo_virial) fixes.push_back(source);

  if (all.empty() && !warned && comm->me == 0) {
    error->warning(FLERR, "Compute {}: no pair style dpd/rot, so no antisymmetric virial: the "
                   "transposed components equal the stored ones", compute_style);
    warned = true;
  }
}

void AsymSources::sum_global(double *a) const
{
  std::fill(a, a + DPDRotAsym::NASYM, 0.0);
  for (auto &p : pairs)
    if (p.first->compute_flag)
      for (int k = 0; k < DPDRotAsym::NASYM; k++) a[k] += p.second->asymmetric_virial()[k];
  for (auto f : fixes)
    for (int k = 0; k < DPDRotAsym::NASYM; k++) a[k] += f->asymmetric_virial()[k];
}

void AsymSources::add_peratom(double *a, int npair) const
{
  constexpr int N = DPDRotAsym::NASYM;
  for (auto &p : pairs)
    if (p.first->compute_flag)
      if (const double *pa = p.second->asymmetric_vatom())
        for (int i = 0; i < N * npair; i++) a[i] += pa[i];
  // as compute stress/atom reads a fix's vatom: owned rows, none before the fix set it up
  for (auto f : fixes)
    if (const double *fa = f->asymmetric_vatom())
      for (int i = 0; i < N * atom->nlocal; i++) a[i] += fa[i];
}

void AsymSources::sum_by_type(double *pair_part, double *fix_part) const
{
  const size_t n = DPDRotAsym::type_table_size(atom->ntypes);
  std::fill_n(pair_part, n, 0.0);
  std::fill_n(fix_part, n, 0.0);
  for (auto &p : pairs)
    if (p.first->compute_flag)
      if (const double *t = p.second->type_virial())
        for (size_t k = 0; k < n; k++) pair_part[k] += t[k];
  for (auto f : fixes)
    if (const double *t = f->type_virial())
      for (size_t k = 0; k < n; k++) fix_part[k] += t[k];
}
