/* ----------------------------------------------------------------------
   DPD-ROT: fix shardlow/rot/omp (fix_shardlow_rot_omp.h).
------------------------------------------------------------------------- */

#include "fix_shardlow_rot_omp.h"

#include "comm.h"

using namespace LAMMPS_NS;

/* the threads of package omp (comm->nthreads), as LAMMPS's /omp styles */
void FixShardlowRotOMP::init()
{
  FixShardlowRot::init();
  set_threads(comm->nthreads);
}
