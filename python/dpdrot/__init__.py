"""DPD-ROT analysis and run helpers (numpy/scipy/matplotlib from Debian)."""

from .runner import Build, LammpsError, run_deck, parse_thermo  # noqa: F401
from .stats import block_average, BlockStats  # noqa: F401
