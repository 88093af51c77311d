/* ----------------------------------------------------------------------
   DPD-ROT: fix mvv/rot/omp (fix_mvv_rot_omp.h).
------------------------------------------------------------------------- */

#include "fix_mvv_rot_omp.h"

#include "comm.h"

using namespace LAMMPS_NS;

/* the threads of package omp (comm->nthreads), as LAMMPS's /omp styles */
void FixMVVRotOMP::init()
{
  FixMVVRot::init();
  nthreads = comm->nthreads;
}
