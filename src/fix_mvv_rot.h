/* -*- c++ -*- ----------------------------------------------------------
   DPD-ROT: fix mvv/rot, Groot-Warren modified velocity Verlet for
   translation and rotation, safe under Lees-Edwards (fix deform remap v).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(mvv/rot,FixMVVRot);
// clang-format on
#else

#ifndef LMP_FIX_MVV_ROT_H
#define LMP_FIX_MVV_ROT_H

#include "fix.h"

#include <cmath>
#include <string>

namespace LAMMPS_NS {

class FixMVVRot : public Fix {
 public:
  FixMVVRot(class LAMMPS *, int, char **);
  ~FixMVVRot() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void reset_dt() override;

  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  // what a fix sweeping the pairs' friction needs of the integrator (fix shardlow/rot, whose
  // init comes first), through LAMMPS's extract: "inertia", the moment of inertia factor k
  // (I = k m R^2), a double; "nospin_group", the index of the group whose spins this fix
  // keeps constant (-1 if none), an int
  void *extract(const char *, int &) override;

 protected:
  int nthreads = 1;    // threads of the per-atom loops (fix mvv/rot/omp: package omp)
  double lambda;       // prediction weight of the new velocity
  double inertia;      // I = inertia * m * R^2
  double dtv, dtf, dtl;
  double runaway_vsq;    // (skin / dt)^2: a faster atom outruns the neighbor list
  bool rotate;         // integrate spins (off when no pair can exert a torque)
  std::string nospin_id;  // nospin keyword: spins of this group stay constant ("" none)
  int nospin_group;    // its index and bitmask, resolved in init (-1, 0 if none)
  int nospin_bit;
  int nospin_group_index() const;
  bool use_stored;     // first step after a setup continues from the stored forces
  bool first_step;     // the next initial_integrate is the first of a run
  bigint stored_step;  // timestep at which the stored forces were computed

  // per atom: force and torque of the last completed step. They give the
  // predictor increments (1/2 - lambda) dt F/m, applied on the velocity that the
  // atom carries then, so a Lees-Edwards remap of v in between stays correct; and
  // they let a later run or a restart continue exactly.
  double **fstore;

  void check_state(int i) const;
  // finite, and slower than the skin per step (a NaN fails the comparison)
  bool state_ok(const double *v, const double *w) const
  {
    return std::isfinite(v[0] + v[1] + v[2] + w[0] + w[1] + w[2]) &&
           v[0] * v[0] + v[1] * v[1] + v[2] * v[2] <= runaway_vsq;
  }

  // the per-atom arrays both halves of the step use, and the number of local atoms
  struct LocalArrays {
    double **x, **v, **f, **omega, **torque;
    const double *radius, *rmass;
    const int *mask;
    int nlocal;
  };
  LocalArrays local_arrays() const;
};

}    // namespace LAMMPS_NS

#endif
#endif
