"""DPD-ROT analysis and run helpers (numpy/scipy/matplotlib from Debian)."""

from .runner import (Build, LammpsError, loop_times, parse_thermo,  # noqa: F401
                     read_dump_box, read_dump_frames, read_pair_table, run_deck)
from .stats import (BlockStats, block_average, diffusion_coefficient,  # noqa: F401
                    msd_multi_origin)
from .structure import rdf  # noqa: F401
from .flow import (RPFFit, centre_fit, local_shear_rate, rpf_shear_stress,  # noqa: F401
                   rpf_viscosity, shear_viscosity)
