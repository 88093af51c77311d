/* -*- c++ -*- ----------------------------------------------------------
   DPD-ROT: pair style exp/colloid, the exponential colloid repulsion of
   Pan, Caswell & Karniadakis, Langmuir 26 (2010) 133, eq 12, standalone.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(exp/colloid,PairExpColloid);
// clang-format on
#else

#ifndef LMP_PAIR_EXP_COLLOID_H
#define LMP_PAIR_EXP_COLLOID_H

#include "pair.h"

#include "dpd_rot_kernel.h"

#include <vector>

namespace LAMMPS_NS {

class PairExpColloid : public Pair {
 public:
  PairExpColloid(class LAMMPS *);
  ~PairExpColloid() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;
  double single(int, int, int, int, double, double, double, double &) override;
  void *extract(const char *, int &) override;

  // pair loop over ilist[iifrom..iito), shared by the serial and OpenMP styles
  template <int EVFLAG, int EFLAG, int NEWTON_PAIR, class Tally>
  void eval_range(int iifrom, int iito, double **f, Tally &&tally);
  template <class Tally> void eval_dispatch(int iifrom, int iito, double **f, Tally &&tally);

 protected:
  double cut_global;
  double **a, **b, **cut;
  std::vector<DPDRot::PairCoeffs> coeffs;    // flat (ntypes+1)^2

  void allocate();
};

}    // namespace LAMMPS_NS

#endif
#endif
