/* ----------------------------------------------------------------------
   DPD-ROT: compute stress/rot/atom.

   Columns 1-6 are those of LAMMPS's compute stress/atom (stress x volume, the
   negative of the per-atom pressure: -(m v_a v_b + W_ab), W_ab the atom's half of
   sum r_a F_b); columns 7-9 are the transposed components yx zx zy, from
   W_ba = W_ab - A_ab with the atom's half of the antisymmetric virial A that pair
   dpd/rot and fix shardlow/rot tally (dpdrot_asym_virial.h).
------------------------------------------------------------------------- */

#include "compute_stress_rot_atom.h"

#include "dpdrot_asym_virial.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <algorithm>
#include <cstring>

using namespace LAMMPS_NS;

namespace {
int checked(LAMMPS *lmp, int narg, char **arg)
{
  check_stress_args(lmp, "stress/rot/atom", narg, arg, false);
  return narg;
}

bool has_keyword(int narg, char **arg, const char *word)
{
  for (int iarg = 4; iarg < narg; iarg++)
    if (strcmp(arg[iarg], word) == 0) return true;
  return false;
}
}    // namespace

ComputeStressRotAtom::ComputeStressRotAtom(LAMMPS *lmp, int narg, char **arg) :
    ComputeStressAtom(lmp, checked(lmp, narg, arg), arg), sources(lmp), stress9(nullptr),
    nmax9(0), base_stress(nullptr), reverse_asym(false)
{
  size_peratom_cols = 9;
  // as compute stress/atom: no keyword means every contribution
  pairflag = narg == 4 || has_keyword(narg, arg, "pair") || has_keyword(narg, arg, "virial");
  fixflag = narg == 4 || has_keyword(narg, arg, "fix") || has_keyword(narg, arg, "virial");
}

ComputeStressRotAtom::~ComputeStressRotAtom()
{
  memory->destroy(stress9);
}

void ComputeStressRotAtom::init()
{
  ComputeStressAtom::init();
  sources.init(style, pairflag, fixflag, DPDRotAsym::PERATOM);
}

void ComputeStressRotAtom::compute_peratom()
{
  constexpr int N = DPDRotAsym::NASYM;
  // columns 1-6: compute stress/atom, into its own array; it points array_atom at that
  // array whenever it makes it anew
  ComputeStressAtom::compute_peratom();
  if (array_atom != stress9) base_stress = array_atom;

  if (atom->nmax > nmax9) {
    memory->destroy(stress9);
    nmax9 = atom->nmax;
    memory->create(stress9, nmax9, 9, "stress/rot/atom:stress");
  }
  array_atom = stress9;

  // the atoms' A: pair styles tally ghosts too with newton, as their virial, and these
  // go to the owners as compute stress/atom sends its ghost rows
  const int nlocal = atom->nlocal;
  const int npair = force->newton ? nlocal + atom->nghost : nlocal;
  if (asym.size() < static_cast<size_t>(N) * atom->nmax) asym.resize(static_cast<size_t>(N) * atom->nmax);
  std::fill_n(asym.begin(), N * npair, 0.0);
  sources.add_peratom(asym.data(), npair);
  if (force->newton) {
    reverse_asym = true;
    comm->reverse_comm(this, N);
    reverse_asym = false;
  }

  // stress_ba = -(ke_ab + W_ab - A_ab) nktv2p = stress_ab + A_ab nktv2p
  const double nktv2p = force->nktv2p;
  const int *const mask = atom->mask;
  for (int i = 0; i < nlocal; i++) {
    const bool in = mask[i] & groupbit;
    for (int k = 0; k < 6; k++) stress9[i][k] = base_stress[i][k];
    for (int k = 0; k < N; k++)
      stress9[i][6 + k] = in ? base_stress[i][3 + k] + nktv2p * asym[N * i + k] : 0.0;
  }
}

int ComputeStressRotAtom::pack_reverse_comm(int n, int first, double *buf)
{
  if (!reverse_asym) return ComputeStressAtom::pack_reverse_comm(n, first, buf);
  constexpr int N = DPDRotAsym::NASYM;
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < N; k++) buf[m++] = asym[N * i + k];
  return m;
}

void ComputeStressRotAtom::unpack_reverse_comm(int n, int *list, double *buf)
{
  if (!reverse_asym) return ComputeStressAtom::unpack_reverse_comm(n, list, buf);
  constexpr int N = DPDRotAsym::NASYM;
  int m = 0;
  for (int k = 0; k < n; k++)
    for (int d = 0; d < N; d++) asym[N * list[k] + d] += buf[m++];
}

double ComputeStressRotAtom::memory_usage()
{
  return ComputeStressAtom::memory_usage() + static_cast<double>(nmax9) * 9 * sizeof(double) +
      static_cast<double>(asym.capacity()) * sizeof(double);
}
