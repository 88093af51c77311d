/* -*- c++ -*- ----------------------------------------------------------
   DPD-ROT: the compile-time flags of a pair loop from a pair style's run-time
   ones, shared by dpd/rot and exp/colloid (and their /omp variants).
------------------------------------------------------------------------- */

#ifndef LMP_DPDROT_EV_DISPATCH_H
#define LMP_DPDROT_EV_DISPATCH_H

#include <type_traits>

namespace LAMMPS_NS {

// run(EVFLAG, EFLAG, NEWTON_PAIR), each a std::integral_constant<int, 0 or 1>, as the OPT
// package specialises its loops: energy and virial tallying, energy, newton_pair
template <class Run>
inline void dispatch_ev(int evflag, int eflag_either, int newton_pair, Run &&run)
{
  using Off = std::integral_constant<int, 0>;
  using On = std::integral_constant<int, 1>;
  if (!evflag) {
    if (newton_pair) run(Off(), Off(), On());
    else run(Off(), Off(), Off());
  } else if (eflag_either) {
    if (newton_pair) run(On(), On(), On());
    else run(On(), On(), Off());
  } else {
    if (newton_pair) run(On(), Off(), On());
    else run(On(), Off(), Off());
  }
}

}    // namespace LAMMPS_NS

#endif
