"""DPD-ROT analysis and run helpers (numpy/scipy/matplotlib from Debian)."""

from .runner import Build, LammpsError, parse_thermo, read_dump_frames, run_deck  # noqa: F401
from .stats import (BlockStats, block_average, diffusion_coefficient,  # noqa: F401
                    msd_multi_origin)
