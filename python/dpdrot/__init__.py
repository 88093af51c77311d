"""DPD-ROT analysis and run helpers (numpy/scipy/matplotlib from Debian).

  params     the shipped parameter set (potentials/suspension.lmp) for Python
  runner     run decks through build/lmp          readers   every output file format
  decks      shared decks (the suspension builder)  stats     block averages, standard errors
  structure  g(r), plane g, Q6, contact angles, strings and psi6 (any periodic box)
  flow       reverse Poiseuille, velocity profiles    rheology  Lees-Edwards viscosity, eqs 14-17
  hydro      single-sphere references               solvent   solvent viscosity and diffusion
  study      recorded studies: one resumable LAMMPS process per case of a deck
  figure     the examples' figure recipe (Agg, PNG + CSV, printed comparison)
  migration_model  the suspension-balance model of the reverse-Poiseuille channel
             (Brownian osmotic term; Frank et al. 2003's model family): steady phi(y)"""

from .runner import Build, LammpsError, run_deck  # noqa: F401
from .readers import (list_builds, loop_times, parse_thermo, read_ave_chunk, read_ave_time,  # noqa: F401
                      read_csv, read_dump_box, read_dump_cells, read_dump_frames,
                      read_last_dump, read_pair_table, rows_by)
from .stats import (BlockStats, block_average, cautious_mean, combine_replicas, correlated_mean,  # noqa: F401
                    diffusion_coefficient, mean_sem, msd_multi_origin, ratio_error)
from .structure import rdf  # noqa: F401
from .flow import (Banding, Profile, RPFFit, centre_fit, chunk_profile, fold_halves,  # noqa: F401
                   lees_edwards_banding, local_shear_rate, local_viscosity, rpf_shear_stress,
                   rpf_viscosity, shear_rate_profile, slab_stress, sphere_volume_fraction, velocity_profile)
from .rheology import lees_edwards_viscosity  # noqa: F401
