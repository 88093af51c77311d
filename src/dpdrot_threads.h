/* -*- c++ -*- ----------------------------------------------------------
   DPD-ROT: contiguous stretches of a loop on OpenMP threads, so that a threaded pass
   produces what the serial one does, in its order (the list scans of dpd/rot/omp and
   fix shardlow/rot/omp). No LAMMPS dependency; serial without OpenMP.
------------------------------------------------------------------------- */

#ifndef DPDROT_THREADS_H
#define DPDROT_THREADS_H

#include <cstdint>

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace DPDRot {

// f(t, nt, first, last) on each of nthreads threads (one team; serial for 1): thread t of
// the nt that run gets the items [first, last) of [0, n), the stretches in thread order.
// f may hold orphaned "omp barrier" / "omp single" directives of the team.
template <class F> inline void in_stretches(int nthreads, int n, F &&f)
{
#if defined(_OPENMP)
#pragma omp parallel num_threads(nthreads) if (nthreads > 1)
#endif
  {
#if defined(_OPENMP)
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
#else
    const int t = 0, nt = 1;
#endif
    const int first = static_cast<int>(static_cast<int64_t>(n) * t / nt);
    const int last = static_cast<int>(static_cast<int64_t>(n) * (t + 1) / nt);
    f(t, nt, first, last);
  }
}

}    // namespace DPDRot

#endif
