/* ----------------------------------------------------------------------
   DPD-ROT: fix mvv/rot.

   Modified velocity Verlet (Groot & Warren, J. Chem. Phys. 107 (1997) 4423)
   for positions, velocities and spins:
     x  += dt v + dt^2 F / 2m
     v~  = v + lambda dt F/m,   W~ = W + lambda dt T/I   (seen by the pair style)
     F', T' from x, v~, W~
     v   = v~ + (1/2 - lambda) dt F/m + dt F'/2m,  and the same for W.
   Only the increments (from the stored F, T) are kept between the two halves,
   never a velocity, so velocities that fix deform ... remap v changes in between
   stay consistent. With lambda = 1/2 the update is fix nve/sphere, bit for bit.
------------------------------------------------------------------------- */

#include "fix_mvv_rot.h"

#include "dpdrot_pair_io.h"

#include "dpd_rot_shardlow.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "neighbor.h"
#include "pair.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

static constexpr int NSTORE = 6;    // F (3) and T (3)

namespace {
// v += c f, component by component (the same arithmetic as fix nve/sphere)
inline void kick(double *v, double c, const double *f)
{
  v[0] += c * f[0];
  v[1] += c * f[1];
  v[2] += c * f[2];
}
inline void copy3(double *dst, const double *src)
{
  dst[0] = src[0];
  dst[1] = src[1];
  dst[2] = src[2];
}
}    // namespace

/* ---------------------------------------------------------------------- */

FixMVVRot::FixMVVRot(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), lambda(0.5), inertia(DPDRot::SOLID_SPHERE_INERTIA), dtv(0.0), dtf(0.0), dtl(0.0),
    rotate(true), nospin_group(-1), nospin_bit(0), use_stored(false), first_step(true),
    stored_step(-1), fstore(nullptr)
{
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Fix mvv/rot requires atom_style sphere (per-atom radius, rmass, omega, "
                      "torque)");

  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "lambda") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix mvv/rot lambda", error);
      lambda = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (lambda <= 0.0 || lambda > 1.0)
        error->all(FLERR, "Fix mvv/rot lambda {} must be in (0, 1]", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "inertia") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix mvv/rot inertia", error);
      inertia = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (inertia <= 0.0)
        error->all(FLERR, "Fix mvv/rot inertia factor {} must be > 0", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "nospin") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix mvv/rot nospin", error);
      if (group->find(arg[iarg + 1]) < 0)
        error->all(FLERR, "Fix mvv/rot nospin group {} does not exist", arg[iarg + 1]);
      nospin_id = arg[iarg + 1];
      iarg += 2;
    } else {
      error->all(FLERR, "Unknown fix mvv/rot keyword: {}", arg[iarg]);
    }
  }

  time_integrate = 1;
  restart_global = 1;
  restart_peratom = 1;

  FixMVVRot::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++)
    for (int k = 0; k < NSTORE; k++) fstore[i][k] = 0.0;
}

/* ---------------------------------------------------------------------- */

FixMVVRot::~FixMVVRot()
{
  if (copymode) return;
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(fstore);
}

/* ---------------------------------------------------------------------- */

int FixMVVRot::setmask()
{
  return INITIAL_INTEGRATE | FINAL_INTEGRATE;
}

/* ---------------------------------------------------------------------- */

void FixMVVRot::init()
{
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "Fix mvv/rot does not support run_style respa: use run_style verlet");
  reset_dt();

  // the group whose spins stay constant (looked up again: groups may change between runs)
  nospin_group = nospin_group_index();
  nospin_bit = nospin_group < 0 ? 0 : group->bitmask[nospin_group];

  // skip the spin update when no pair can exert a torque: a scene pays only for what it
  // uses. A lone pair style may say so through extract ("torque_free", an int: dpd/rot
  // with gammaS = 0 everywhere); under hybrid a sub-style's word would not cover the others
  rotate = true;
  int dim = -1;
  if (force->pair && !utils::strmatch(force->pair_style, "^hybrid")) {
    const auto *torque_free = static_cast<const int *>(force->pair->extract("torque_free", dim));
    if (torque_free && dim == 0 && *torque_free) rotate = false;
  }

  if (rotate) {
    const double *radius = atom->radius;
    const int *mask = atom->mask;
    for (int i = 0; i < atom->nlocal; i++)
      if ((mask[i] & groupbit) && !(mask[i] & nospin_bit) && radius[i] <= 0.0)
        error->one(FLERR,
                   "Fix mvv/rot needs a positive radius for atom {} to integrate its spin "
                   "(set its diameter, use gammaS = 0 so that no torque acts, or freeze its "
                   "spin with nospin)",
                   atom->tag[i]);
  }
  const double *rmass = atom->rmass;
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if ((mask[i] & groupbit) && !(rmass[i] > 0.0))
      error->one(FLERR, "Fix mvv/rot needs a positive mass for atom {}", atom->tag[i]);
}

/* ---------------------------------------------------------------------- */

void FixMVVRot::reset_dt()
{
  dtv = update->dt;
  dtf = 0.5 * update->dt * force->ftm2v;
  dtl = lambda * update->dt * force->ftm2v;
  runaway_vsq = neighbor->skin > 0.0 ? std::pow(neighbor->skin / update->dt, 2) : HUGE_VAL;
}

void *FixMVVRot::extract(const char *str, int &dim)
{
  dim = 0;
  if (strcmp(str, "inertia") == 0) return &inertia;
  if (strcmp(str, "nospin_group") == 0) {
    nospin_group = nospin_group_index();    // groups may have changed since the last init
    return &nospin_group;
  }
  return nullptr;
}

int FixMVVRot::nospin_group_index() const
{
  if (nospin_id.empty()) return -1;
  const int g = group->find(nospin_id);
  if (g < 0) error->all(FLERR, "Fix mvv/rot nospin group {} does not exist", nospin_id);
  return g;
}

/* ----------------------------------------------------------------------
   a run that starts where the stored forces were computed continues from them
   (exactly as if it had never stopped); otherwise from the forces setup computed
------------------------------------------------------------------------- */

void FixMVVRot::setup(int /*vflag*/)
{
  use_stored = (stored_step == update->ntimestep);
  first_step = true;
}

/* ---------------------------------------------------------------------- */

FixMVVRot::LocalArrays FixMVVRot::local_arrays() const
{
  int nlocal = atom->nlocal;
  if (igroup == atom->firstgroup) nlocal = atom->nfirst;
  return {atom->x,      atom->v,     atom->f,    atom->omega, atom->torque,
          atom->radius, atom->rmass, atom->mask, nlocal};
}

/* ---------------------------------------------------------------------- */

void FixMVVRot::initial_integrate(int /*vflag*/)
{
  const auto [x, v, f, omega, torque, radius, rmass, mask, nlocal] = local_arrays();

  // first step of a run: either continue from the stored forces, or store the ones
  // setup computed; afterwards final_integrate keeps fstore equal to f and torque
  if (first_step) {
    for (int i = 0; i < nlocal; i++)
      if (mask[i] & groupbit) {
        if (use_stored) {
          copy3(f[i], fstore[i]);
          if (rotate) copy3(torque[i], fstore[i] + 3);
        } else {
          copy3(fstore[i], f[i]);
          if (rotate) copy3(fstore[i] + 3, torque[i]);
        }
      }
    first_step = use_stored = false;
  }

  const double dtlrotate = dtl / inertia;
  // each atom on its own: any number of threads gives the same numbers
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthreads) schedule(static) if (nthreads > 1)
#endif
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    // position from the half-step velocity, then the predicted velocity v~
    const double dtfm = dtf / rmass[i];
    const double dtlm = dtl / rmass[i];
    for (int d = 0; d < 3; d++) {
      const double vhalf = v[i][d] + dtfm * f[i][d];
      x[i][d] += dtv * vhalf;
      v[i][d] += dtlm * f[i][d];
    }
    // fstore holds F and T of this step: the correction (1/2 - lambda) dt F/m is
    // applied in final_integrate, on whatever velocity the atom carries by then. A
    // frozen spin (nospin) feels its torque but keeps its value.
    if (rotate && !(mask[i] & nospin_bit))
      kick(omega[i], dtlrotate / (radius[i] * radius[i] * rmass[i]), torque[i]);
  }
}

/* ---------------------------------------------------------------------- */

void FixMVVRot::final_integrate()
{
  [[maybe_unused]] const auto [x, v, f, omega, torque, radius, rmass, mask, nlocal] =
      local_arrays();

  // (1/2 - lambda) dt: the part of the old force the predictor did not apply
  const bool correct = lambda != 0.5;
  const double dtc = dtf - dtl;
  const double dtfrotate = dtf / inertia;
  const double dtcrotate = dtc / inertia;

  // the state check of every atom folded into one flag (no call per atom); a flagged
  // step finds the atom and stops with its message
  bool suspect = false;
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthreads) schedule(static) if (nthreads > 1) \
    reduction(|| : suspect)
#endif
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (correct) kick(v[i], dtc / rmass[i], fstore[i]);
    kick(v[i], dtf / rmass[i], f[i]);
    copy3(fstore[i], f[i]);
    if (rotate) {
      if (!(mask[i] & nospin_bit)) {
        const double rr = radius[i] * radius[i] * rmass[i];
        if (correct) kick(omega[i], dtcrotate / rr, fstore[i] + 3);
        kick(omega[i], dtfrotate / rr, torque[i]);
      }
      copy3(fstore[i] + 3, torque[i]);
    }
    suspect = suspect || !state_ok(v[i], omega[i]);
  }
  if (suspect)
    for (int i = 0; i < nlocal; i++)
      if (mask[i] & groupbit) check_state(i);
  stored_step = update->ntimestep;
}

/* ----------------------------------------------------------------------
   a blow-up stops the run with a clear message instead of spreading NaN: a non-finite
   state, or an atom that would cross more than the neighbor skin in one step (the
   neighbor lists can then miss pairs; thermal speeds are far below it)
------------------------------------------------------------------------- */

void FixMVVRot::check_state(int i) const
{
  const double *v = atom->v[i];
  const double *w = atom->omega[i];
  if (state_ok(v, w)) return;
  if (!std::isfinite(v[0] + v[1] + v[2] + w[0] + w[1] + w[2]))
    error->one(FLERR,
               "Fix mvv/rot: non-finite velocity or spin of atom {} at step {} "
               "(time step too large for the frictions?)",
               atom->tag[i], update->ntimestep);
  const double vsq = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  if (vsq > runaway_vsq)
    error->one(FLERR,
               "Fix mvv/rot: atom {} at step {} moves {:.3g} per step, more than the neighbor "
               "skin {}: the run has blown up (time step too large for the frictions?)",
               atom->tag[i], update->ntimestep, std::sqrt(vsq) * dtv, neighbor->skin);
}

/* ---------------------------------------------------------------------- */

double FixMVVRot::memory_usage()
{
  return (double) atom->nmax * NSTORE * sizeof(double);
}

void FixMVVRot::grow_arrays(int nmax)
{
  memory->grow(fstore, nmax, NSTORE, "mvv/rot:fstore");
}

void FixMVVRot::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int k = 0; k < NSTORE; k++) fstore[j][k] = fstore[i][k];
}

int FixMVVRot::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < NSTORE; k++) buf[k] = fstore[i][k];
  return NSTORE;
}

int FixMVVRot::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < NSTORE; k++) fstore[nlocal][k] = buf[k];
  return NSTORE;
}

int FixMVVRot::pack_restart(int i, double *buf)
{
  buf[0] = NSTORE + 1;
  for (int k = 0; k < NSTORE; k++) buf[k + 1] = fstore[i][k];
  return NSTORE + 1;
}

void FixMVVRot::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  for (int k = 0; k < NSTORE; k++) fstore[nlocal][k] = extra[nlocal][m++];
}

int FixMVVRot::size_restart(int /*nlocal*/)
{
  return NSTORE + 1;
}

int FixMVVRot::maxsize_restart()
{
  return NSTORE + 1;
}

void FixMVVRot::write_restart(FILE *fp)
{
  if (comm->me == 0) {
    double list[4] = {DPDRotIO::version_marker(), static_cast<double>(stored_step), lambda,
                      inertia};
    int n = 4 * sizeof(double);
    fwrite(&n, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 4, fp);
  }
}

void FixMVVRot::restart(char *buf)
{
  auto list = (double *) buf;
  // version 0 (before the marker) starts with the stored step (>= -1)
  const int version = DPDRotIO::marked_version(list[0]);
  DPDRotIO::check_version(lmp, "Fix mvv/rot", version);
  if (version > 0) list++;
  stored_step = static_cast<bigint>(list[0]);
  // a changed integrator setting starts afresh from the forces setup computes
  if (list[1] != lambda || list[2] != inertia) stored_step = -1;
}
