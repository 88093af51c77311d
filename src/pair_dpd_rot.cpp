/* ----------------------------------------------------------------------
   DPD-ROT: pair style dpd/rot.

   Rotational DPD with central and shear dissipation, rotational coupling with
   the lambda_ij = R_i/(R_i+R_j) weights, the (1 - r/rc)^s envelope and a linear
   or exponential conservative force, after Pan, Caswell & Karniadakis,
   Langmuir 26 (2010) 133. The physics of one pair is DPDRot::evaluate_pair
   (dpd_rot_kernel.h); the noise is counter-based (dpd_rot_noise.h).
------------------------------------------------------------------------- */

#include "pair_dpd_rot.h"
#include "pair_dpd_rot_impl.h"

#include "dpdrot_box.h"
#include "dpdrot_pair_io.h"
#include "dpdrot_threads.h"

#include "atom.h"
#include "citeme.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "my_page.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

static const char cite_pair_dpd_rot[] =
    "pair dpd/rot command: doi:10.1021/la902205x\n\n"
    "@Article{Pan10,\n"
    " author = {W. Pan and B. Caswell and G. E. Karniadakis},\n"
    " title = {Rheology, Microstructure and Migration in Brownian Colloidal Suspensions},\n"
    " journal = {Langmuir},\n"
    " year = 2010,\n"
    " volume = 26,\n"
    " pages = {133--142}\n"
    "}\n\n";

/* ---------------------------------------------------------------------- */

PairDPDRot::PairDPDRot(LAMMPS *lmp) :
    Pair(lmp), temperature(0.0), cut_global(0.0), seed(0), noise_kind(DPDRot::NOISE_GAUSSIAN),
    a(nullptr), gammaC(nullptr), gammaS(nullptr), sexp(nullptr), cut(nullptr), bexp(nullptr),
    box_checked(false)
{
  if (lmp->citeme) lmp->citeme->add(cite_pair_dpd_rot);
  writedata = 1;
  // the virial of noncentral pair forces must come from the pair loop itself
  no_virial_fdotr_compute = 1;
}

/* ---------------------------------------------------------------------- */

PairDPDRot::~PairDPDRot()
{
  if (copymode) return;
  delete own_list;
  delete own_ghost_list;
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(a);
    memory->destroy(gammaC);
    memory->destroy(gammaS);
    memory->destroy(sexp);
    memory->destroy(bexp);
    memory->destroy(cut);
  }
}

/* ---------------------------------------------------------------------- */

void PairDPDRot::compute(int eflag, int vflag)
{
  if (!box_checked || domain->box_change) check_periodic_images();
  refresh_own_list();
  ev_init(eflag, vflag);
  double **f = atom->f;
  double **torque = atom->torque;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const int inum = list->inum;
  const DPDRotAsym::Tally asym = asym_setup(1);
  auto tally = [&](int i, int j, double evdwl, double fx, double fy, double fz, double dx,
                   double dy, double dz) {
    ev_tally_xyz(i, j, nlocal, newton_pair, evdwl, 0.0, fx, fy, fz, dx, dy, dz);
    asym(i, j, nlocal, newton_pair, fx, fy, fz, dx, dy, dz);
  };

  eval_dispatch(0, inum, f, torque, tally);
  check_finite_forces();
}

/* ----------------------------------------------------------------------
   the antisymmetric virial of this step, where requested and the virial is tallied
------------------------------------------------------------------------- */

DPDRotAsym::Tally PairDPDRot::asym_setup(int nthreads)
{
  DPDRotAsym::Tally t;
  if (vflag_global && (asym_request & DPDRotAsym::GLOBAL)) {
    std::fill(asym_virial, asym_virial + DPDRotAsym::NASYM, 0.0);
    t.global = asym_virial;
  }
  if (vflag_global && (asym_request & DPDRotAsym::BYTYPE))
    t.attach_by_type(type_vir, atom->ntypes, atom->type);
  if (vflag_atom && (asym_request & DPDRotAsym::PERATOM)) {
    const size_t nall = atom->nlocal + atom->nghost;
    const size_t rows = static_cast<size_t>(nthreads) * atom->nmax;
    if (asym_vatom.size() < DPDRotAsym::NASYM * rows) asym_vatom.resize(DPDRotAsym::NASYM * rows);
    std::fill_n(asym_vatom.begin(), DPDRotAsym::NASYM * nthreads * nall, 0.0);
    t.atom = asym_vatom.data();
  }
  return t;
}

/* ----------------------------------------------------------------------
   a blow-up (time step too large for the frictions) stops with a clear error
   instead of spreading NaN; a scan of the local forces costs ~0.2% of the loop
------------------------------------------------------------------------- */

void PairDPDRot::check_finite_forces() const
{
  const double *const *const f = atom->f;
  for (int i = 0; i < atom->nlocal; i++)
    if (!std::isfinite(f[i][0] + f[i][1] + f[i][2]))
      error->one(FLERR,
                 "Pair dpd/rot: non-finite force on atom {} at step {} (particles too close "
                 "or time step too large for the frictions?)",
                 atom->tag[i], update->ntimestep);
}

/* ---------------------------------------------------------------------- */

void PairDPDRot::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  memory->create(a, n + 1, n + 1, "pair:a");
  memory->create(gammaC, n + 1, n + 1, "pair:gammaC");
  memory->create(gammaS, n + 1, n + 1, "pair:gammaS");
  memory->create(sexp, n + 1, n + 1, "pair:s");
  memory->create(bexp, n + 1, n + 1, "pair:b");
  memory->create(cut, n + 1, n + 1, "pair:cut");
  for (int i = 0; i <= n; i++)
    for (int j = 0; j <= n; j++) {
      setflag[i][j] = 0;
      cutsq[i][j] = a[i][j] = gammaC[i][j] = gammaS[i][j] = bexp[i][j] = cut[i][j] = 0.0;
      sexp[i][j] = 1.0;
    }
  coeffs.assign((n + 1) * (n + 1), DPDRot::PairCoeffs());
  kinds.assign((n + 1) * (n + 1), DPDRot::Kind());
  coeff_stride = n + 1;
}

/* ----------------------------------------------------------------------
   pair_style dpd/rot T cutoff seed [noise gaussian|uniform] [neigh own|lammps]
------------------------------------------------------------------------- */

void PairDPDRot::settings(int narg, char **arg)
{
  if (narg < 3) utils::missing_cmd_args(FLERR, "pair_style dpd/rot", error);

  temperature = utils::numeric(FLERR, arg[0], false, lmp);
  cut_global = utils::numeric(FLERR, arg[1], false, lmp);
  seed = utils::inumeric(FLERR, arg[2], false, lmp);
  if (temperature < 0.0)
    error->all(FLERR, "Pair style dpd/rot temperature {} must be >= 0", arg[0]);
  if (cut_global <= 0.0) error->all(FLERR, "Pair style dpd/rot cutoff {} must be > 0", arg[1]);
  if (seed <= 0) error->all(FLERR, "Pair style dpd/rot seed {} must be a positive integer", arg[2]);

  noise_kind = DPDRot::NOISE_GAUSSIAN;
  neigh_own = true;
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "noise") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style dpd/rot noise", error);
      if (strcmp(arg[iarg + 1], "gaussian") == 0) noise_kind = DPDRot::NOISE_GAUSSIAN;
      else if (strcmp(arg[iarg + 1], "uniform") == 0) noise_kind = DPDRot::NOISE_UNIFORM;
      else
        error->all(FLERR, "Unknown pair_style dpd/rot noise kind {}: use gaussian or uniform",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "neigh") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style dpd/rot neigh", error);
      if (strcmp(arg[iarg + 1], "own") == 0) neigh_own = true;
      else if (strcmp(arg[iarg + 1], "lammps") == 0) neigh_own = false;
      else
        error->all(FLERR, "Unknown pair_style dpd/rot neigh choice {}: use own or lammps",
                   arg[iarg + 1]);
      iarg += 2;
    } else {
      error->all(FLERR, "Unknown pair_style dpd/rot keyword: {}", arg[iarg]);
    }
  }
  noise = DPDRot::PairNoise(static_cast<uint32_t>(seed), DPDRot::STREAM_PAIR_FORCE);

  // reset cutoffs that were explicitly set
  if (allocated)
    for (int i = 1; i <= atom->ntypes; i++)
      for (int j = i; j <= atom->ntypes; j++)
        if (setflag[i][j]) cut[i][j] = cut_global;
}

/* ----------------------------------------------------------------------
   pair_coeff I J a gammaC gammaS s [cutoff] [exp b]
------------------------------------------------------------------------- */

void PairDPDRot::coeff(int narg, char **arg)
{
  if (narg < 6) utils::missing_cmd_args(FLERR, "pair_coeff (dpd/rot)", error);
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  const double a_one = utils::numeric(FLERR, arg[2], false, lmp);
  const double gammaC_one = utils::numeric(FLERR, arg[3], false, lmp);
  const double gammaS_one = utils::numeric(FLERR, arg[4], false, lmp);
  const double s_one = utils::numeric(FLERR, arg[5], false, lmp);
  if (gammaC_one < 0.0) error->all(FLERR, "Pair dpd/rot gammaC {} must be >= 0", arg[3]);
  if (gammaS_one < 0.0) error->all(FLERR, "Pair dpd/rot gammaS {} must be >= 0", arg[4]);
  if (s_one <= 0.0) error->all(FLERR, "Pair dpd/rot envelope exponent s {} must be > 0", arg[5]);

  // the law's keyword (DPDRot::FORCE_LAWS) or none after the optional cutoff
  auto law_keyword = [](const char *word) -> const DPDRot::ForceLawTraits * {
    for (const auto &law : DPDRot::FORCE_LAWS)
      if (law.keyword[0] && strcmp(word, law.keyword) == 0) return &law;
    return nullptr;
  };
  double cut_one = cut_global;
  double b_one = 0.0;    // b > 0 selects the exponential law (DPDRot::force_law)
  int iarg = 6;
  if (iarg < narg && !law_keyword(arg[iarg])) {
    cut_one = utils::numeric(FLERR, arg[iarg], false, lmp);
    if (cut_one <= 0.0) error->all(FLERR, "Pair dpd/rot cutoff {} must be > 0", arg[iarg]);
    iarg++;
  }
  while (iarg < narg) {
    const DPDRot::ForceLawTraits *law = law_keyword(arg[iarg]);
    if (!law) error->all(FLERR, "Unknown pair_coeff (dpd/rot) keyword: {}", arg[iarg]);
    if (iarg + 1 + law->nvalues > narg)
      utils::missing_cmd_args(FLERR, fmt::format("pair_coeff (dpd/rot) {}", law->keyword), error);
    if (law->law == DPDRot::CONS_EXP) {
      b_one = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (b_one <= 0.0) error->all(FLERR, "Pair dpd/rot exp b {} must be > 0", arg[iarg + 1]);
    }
    iarg += 1 + law->nvalues;
  }

  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      a[i][j] = a_one;
      gammaC[i][j] = gammaC_one;
      gammaS[i][j] = gammaS_one;
      sexp[i][j] = s_one;
      cut[i][j] = cut_one;
      bexp[i][j] = b_one;
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0) error->all(FLERR, "Incorrect args for pair coefficients (dpd/rot)");
}

/* ---------------------------------------------------------------------- */

void PairDPDRot::init_style()
{
  if (!atom->radius_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR,
               "Pair style dpd/rot requires per-atom radius, omega and torque "
               "(atom_style sphere)");
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "Pair style dpd/rot requires ghost atoms store velocity: "
                      "use comm_modify vel yes");
  for (int k = 1; k < 4; k++)
    if (force->special_lj[k] != 0.0 && force->special_lj[k] != 1.0)
      error->all(FLERR, "Pair style dpd/rot supports special_bonds lj factors of 0 or 1 only, "
                        "got {}", force->special_lj[k]);
  // the own list where the scene allows it, else LAMMPS's
  std::string why;
  own_list_active = neigh_own && own_list_possible(why);
  if (neigh_own && !own_list_active && comm->me == 0)
    utils::logmesg(lmp, "Pair dpd/rot: LAMMPS's neighbor list ({})\n", why);
  if (own_list_active) {
    paged_list(own_list, own_list_pages, false);
    list = own_list;
    own_list_build = -1;
    ghost_pairs_requested = false;
  } else {
    neighbor->add_request(this);
  }
  box_checked = false;
  // computes pressure/rot and stress/rot/atom, initialised after this, renew theirs
  asym_request = DPDRotAsym::NONE;
  // full dynamics unless a fix shardlow/rot, initialised after this, takes the friction
  // and noise over (use_conservative_only)
  conservative_only = false;
}

/* ----------------------------------------------------------------------
   the own list replaces LAMMPS's half list (newton on) for this style alone: atomic
   systems without neighbor exclusions, the style not inside hybrid, forces computed
------------------------------------------------------------------------- */

bool PairDPDRot::own_list_possible(std::string &why) const
{
  if (force->pair != this) why = "inside pair_style hybrid";
  else if (!force->newton_pair) why = "newton_pair off";
  else if (atom->molecular != Atom::ATOMIC) why = "a molecular system";
  else if (neighbor->nex_type || neighbor->nex_group || neighbor->nex_mol)
    why = "neigh_modify exclude";
  else if (neighbor->includegroup) why = "neigh_modify include";
  else if (!compute_flag) why = "pair_modify compute no";
  else if (utils::strmatch(update->integrate_style, "^respa")) why = "run_style respa";
  return why.empty();
}

/* ----------------------------------------------------------------------
   after each neighbor build: the half list from per-type cells, each pair within
   its type pair's cutoff + skin once (as LAMMPS's half/bin/newton list)
------------------------------------------------------------------------- */

void PairDPDRot::refresh_own_list()
{
  if (!own_list_active || own_list_build == neighbor->ncalls) return;
  own_list_build = neighbor->ncalls;
  const int ntypes = atom->ntypes;
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const double skin = neighbor->skin;
  std::vector<double> range_sq((ntypes + 1) * (ntypes + 1), 0.0);
  for (int i = 1; i <= ntypes; i++)
    for (int j = 1; j <= ntypes; j++)
      if (cutsq[i][j] > 0.0) {
        const double r = std::sqrt(cutsq[i][j]) + skin;
        range_sq[i * (ntypes + 1) + j] = r * r;
      }
  DPDRot::TypeCells::Geometry geometry{domain->triclinic != 0,
                                       {domain->boxlo[0], domain->boxlo[1], domain->boxlo[2]},
                                       {domain->prd[0], domain->prd[1], domain->prd[2]}};
  cells.setup(ntypes, range_sq.data(), geometry);
  cells.bin(flat_rows(atom->x), atom->type, nall);

  paged_list(own_list, own_list_pages, false);
  fill_list(own_list, own_list_pages, nlocal, false);
  if (!ghost_pairs_requested) return;
  paged_list(own_ghost_list, own_ghost_list_pages, true);
  fill_list(own_ghost_list, own_ghost_list_pages, nall, true);
}

/* a list of this style's own, with pages of the current neigh_modify one/page, one per
   thread of comm->nthreads (NeighList::setup_pages; made anew when any of them changed);
   ghost: rows for every copy (NeighList::grow) */
void PairDPDRot::paged_list(NeighList *&l, int &pages, bool ghost)
{
  if (l && l->pgsize == neighbor->pgsize && l->oneatom == neighbor->oneatom &&
      pages == comm->nthreads)
    return;
  delete l;
  l = new NeighList(lmp);
  l->ghost = ghost ? 1 : 0;
  l->setup_pages(neighbor->pgsize, neighbor->oneatom);
  pages = comm->nthreads;
}

/* the rows of atoms [0, nrows) of list l from the cells: the half list of the owned atoms,
   or (all_copies) every pair of two copies once; contiguous stretches of rows on threads,
   each into its own page */
void PairDPDRot::fill_list(NeighList *l, int pages, int nrows, bool all_copies)
{
  const int nlocal = atom->nlocal;
  const double *const x = flat_rows(atom->x);
  l->grow(nlocal, nlocal + atom->nghost);
  const int nthreads = std::max(1, std::min(list_threads, pages));
  // a row that overflows stops its thread; the error is raised after the threads (an
  // error inside an OpenMP region would abort instead of reporting)
  int too_many = nrows, page_full = nrows;
  DPDRot::in_stretches(nthreads, nrows, [&](int t, int, int first, int last) {
    MyPage<int> *const page = l->ipage + t;
    page->reset();
    for (int i = first; i < last; i++) {
      int *const out = page->vget();
      const int n = all_copies
          ? cells.neighbors<true>(i, x, atom->type, atom->tag, nlocal, out, l->oneatom)
          : cells.neighbors<false>(i, x, atom->type, atom->tag, nlocal, out, l->oneatom);
      if (n < 0) {
#if defined(_OPENMP)
#pragma omp critical(dpdrot_list_overflow)
#endif
        too_many = std::min(too_many, i);
        break;
      }
      l->ilist[i] = i;
      l->numneigh[i] = n;
      l->firstneigh[i] = out;
      page->vgot(n);
      if (page->status()) {
#if defined(_OPENMP)
#pragma omp critical(dpdrot_list_overflow)
#endif
        page_full = std::min(page_full, i);
        break;
      }
    }
  });
  if (too_many < nrows)
    error->one(FLERR, "Pair dpd/rot: more than {} neighbors of atom {}: boost neigh_modify one",
               l->oneatom, atom->tag[too_many]);
  if (page_full < nrows)
    error->one(FLERR, "Pair dpd/rot: neighbor list overflow, boost neigh_modify one");
  l->inum = std::min(nrows, nlocal);
  l->gnum = nrows - l->inum;
}

/* ----------------------------------------------------------------------
   the noise of a pair is a function of the two atom IDs: if two periodic images
   of j were within the cutoff of i, both would get the same noise and the
   fluctuation-dissipation balance would break. Periodic widths must be >= 2 rc.
------------------------------------------------------------------------- */

void PairDPDRot::check_periodic_images()
{
  // the largest cutoff of this style's own type pairs: under pair_style hybrid the
  // sub-style's Pair::init() never runs, so cutforce is not set there
  double cutmax = 0.0;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (setflag[i][j]) cutmax = std::max(cutmax, cut[i][j]);
  double width[3];
  box_widths(domain, width);
  const int periodic[3] = {domain->xperiodic, domain->yperiodic, domain->zperiodic};
  for (int d = 0; d < 3; d++)
    if (periodic[d] && width[d] < 2.0 * cutmax)
      error->all(FLERR,
                 "Pair style dpd/rot needs periodic box widths of at least twice the cutoff "
                 "({}), found {} along {}: a pair's periodic images would share their noise",
                 cutmax, width[d], "xyz"[d]);
  box_checked = true;
}

/* ---------------------------------------------------------------------- */

void PairDPDRot::coeffs_to_kernel(int i, int j)
{
  const int ntp1 = atom->ntypes + 1;
  DPDRot::PairCoeffs c;
  c.a = a[i][j];
  c.b = bexp[i][j];
  c.gammaC = gammaC[i][j];
  c.gammaS = gammaS[i][j];
  c.s = sexp[i][j];
  c.rc = cut[i][j];
  c.finalize(kT());
  coeffs[i * ntp1 + j] = coeffs[j * ntp1 + i] = c;
  kinds[i * ntp1 + j] = kinds[j * ntp1 + i] = DPDRot::Kind::of(c);
}

/* ---------------------------------------------------------------------- */

double PairDPDRot::init_one(int i, int j)
{
  if (setflag[i][j] == 0)
    error->all(FLERR,
               "Pair dpd/rot coefficients for types {} {} are not set "
               "(DPD coefficients do not mix)", i, j);

  a[j][i] = a[i][j];
  gammaC[j][i] = gammaC[i][j];
  gammaS[j][i] = gammaS[i][j];
  sexp[j][i] = sexp[i][j];
  bexp[j][i] = bexp[i][j];
  cut[j][i] = cut[i][j];
  coeffs_to_kernel(i, j);
  return cut[i][j];
}

/* ---------------------------------------------------------------------- */

bool PairDPDRot::any_shear() const
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (kinds[i * coeff_stride + j].shear) return true;
  return false;
}

/* ----------------------------------------------------------------------
   kT = boltz T, as stock pair_style dpd: T is in the unit system's temperature units
------------------------------------------------------------------------- */

double PairDPDRot::kT() const
{
  return force->boltz * temperature;
}

PairDPDRot::View PairDPDRot::view() const
{
  return {coeffs.data(), kinds.data(), coeff_stride, kT(), seed};
}

/* ---------------------------------------------------------------------- */

void PairDPDRot::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  DPDRotIO::write_pair_tables(fp, atom->ntypes, setflag, {a, gammaC, gammaS, sexp, cut, bexp});
}

/* ---------------------------------------------------------------------- */

void PairDPDRot::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  DPDRotIO::read_pair_tables(lmp, fp, atom->ntypes, setflag, {a, gammaC, gammaS, sexp, cut, bexp});
}

/* ---------------------------------------------------------------------- */

void PairDPDRot::write_restart_settings(FILE *fp)
{
  DPDRotIO::write_version(fp);
  fwrite(&temperature, sizeof(double), 1, fp);
  fwrite(&cut_global, sizeof(double), 1, fp);
  fwrite(&seed, sizeof(int), 1, fp);
  fwrite(&noise_kind, sizeof(int), 1, fp);
  fwrite(&mix_flag, sizeof(int), 1, fp);
}

/* ---------------------------------------------------------------------- */

void PairDPDRot::read_restart_settings(FILE *fp)
{
  DPDRotIO::read_versioned(lmp, fp, "Pair style dpd/rot", temperature);
  DPDRotIO::read_setting(lmp, fp, cut_global);
  DPDRotIO::read_setting(lmp, fp, seed);
  DPDRotIO::read_setting(lmp, fp, noise_kind);
  DPDRotIO::read_setting(lmp, fp, mix_flag);
  // the counter-based stream needs no state beyond the seed
  noise = DPDRot::PairNoise(static_cast<uint32_t>(seed), DPDRot::STREAM_PAIR_FORCE);
}

/* ---------------------------------------------------------------------- */

/* the law's keyword and value where it is not the default (the steepness b selects it) */
static void print_coeff_tail(FILE *fp, double b)
{
  if (b > 0.0) fprintf(fp, " %s %.15g", DPDRot::force_law_traits(DPDRot::CONS_EXP).keyword, b);
  fputc('\n', fp);
}

void PairDPDRot::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++) {
    fprintf(fp, "%d %.15g %.15g %.15g %.15g %.15g", i, a[i][i], gammaC[i][i], gammaS[i][i],
            sexp[i][i], cut[i][i]);
    print_coeff_tail(fp, bexp[i][i]);
  }
}

void PairDPDRot::write_data_all(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fprintf(fp, "%d %d %.15g %.15g %.15g %.15g %.15g", i, j, a[i][j], gammaC[i][j],
              gammaS[i][j], sexp[i][j], cut[i][j]);
      print_coeff_tail(fp, bexp[i][j]);
    }
}

/* ----------------------------------------------------------------------
   conservative part only (dissipative and random forces need velocities)
------------------------------------------------------------------------- */

double PairDPDRot::single(int, int, int itype, int jtype, double rsq, double,
                          double factor_dpd, double &fforce)
{
  fforce = 0.0;
  if (rsq < DPDRot::RSQ_MIN || rsq >= cutsq[itype][jtype]) return 0.0;
  // along a unit del the kernel's force is F(r)/r, LAMMPS's fforce
  DPDRot::PairState ps;
  ps.rsq = rsq;
  ps.del[0] = 1.0;
  ps.del[1] = ps.del[2] = 0.0;
  DPDRot::PairResult res;
  const int ij = itype * coeff_stride + jtype;
  DPDRot::evaluate_conservative_kind<true>(kinds[ij], coeffs[ij], ps, res);
  fforce = factor_dpd * res.f[0];
  return factor_dpd * res.energy;
}

/* ---------------------------------------------------------------------- */

void *PairDPDRot::extract(const char *str, int &dim)
{
  dim = 2;
  if (strcmp(str, "a") == 0) return (void *) a;
  if (strcmp(str, "gammaC") == 0) return (void *) gammaC;
  if (strcmp(str, "gammaS") == 0) return (void *) gammaS;
  if (strcmp(str, "cut") == 0) return (void *) cut;
  dim = 0;
  if (strcmp(str, "temperature") == 0) return (void *) &temperature;
  if (strcmp(str, "torque_free") == 0) {
    torque_free = any_shear() ? 0 : 1;
    return (void *) &torque_free;
  }
  return nullptr;
}

/* ---------------------------------------------------------------------- */

double PairDPDRot::memory_usage()
{
  double bytes = Pair::memory_usage() +
      static_cast<double>(asym_vatom.capacity() + type_vir.capacity()) * sizeof(double) +
      static_cast<double>(cells.memory_bytes());
  if (own_list_active) bytes += own_list->memory_usage();
  if (own_list_active && own_ghost_list) bytes += own_ghost_list->memory_usage();
  return bytes;
}
